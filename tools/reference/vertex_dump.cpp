#include "reference/vertex_dump.h"

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.h"

namespace lampa::reference {
namespace {

struct FileCloser {
    void operator()(FILE* f) const { std::fclose(f); }
};

uint32_t bitsOf(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

}  // namespace

void writeVertexDump(const std::string& path, const Scene& scene, const std::vector<VertexColor>& colors) {
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    bool ok = true;
    {
        std::unique_ptr<FILE, FileCloser> f(std::fopen(tmp.c_str(), "w"));
        if (!f) throw OutputError(path + ": cannot write: " + std::strerror(errno));
        ok = std::fprintf(f.get(), "draw\tnode\tvertex\tr\tg\tb\ta\tr_bits\tg_bits\tb_bits\ta_bits\n") > 0;
        for (const VertexColor& c : colors) {
            const std::string& node = c.draw < scene.draws.size() ? scene.draws[c.draw].nodeName : std::string();
            ok = ok && std::fprintf(f.get(), "%zu\t%s\t%zu\t%.9g\t%.9g\t%.9g\t%.9g\t%08x\t%08x\t%08x\t%08x\n", c.draw,
                                    node.c_str(), c.vertex, c.color.r, c.color.g, c.color.b, c.color.a,
                                    bitsOf(c.color.r), bitsOf(c.color.g), bitsOf(c.color.b), bitsOf(c.color.a)) > 0;
        }
        ok = ok && std::fflush(f.get()) == 0;
    }
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        std::remove(tmp.c_str());
        throw OutputError(path + ": cannot write: " + err);
    }
}

}  // namespace lampa::reference
