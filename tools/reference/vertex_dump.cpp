#include "reference/vertex_dump.h"

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/error.h"
#include "io/output_files.h"

namespace lampa::reference {
namespace {

uint32_t bitsOf(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

}  // namespace

std::string vertexDumpText(const Scene& scene, const std::vector<VertexColor>& colors) {
    std::string out = "draw\tnode\tvertex\tr\tg\tb\ta\tr_bits\tg_bits\tb_bits\ta_bits\n";
    char line[256];
    for (const VertexColor& c : colors) {
        const std::string& node = c.draw < scene.draws.size() ? scene.draws[c.draw].nodeName : std::string();
        std::snprintf(line, sizeof line, "\t%zu\t%.9g\t%.9g\t%.9g\t%.9g\t%08x\t%08x\t%08x\t%08x\n", c.vertex,
                      c.color.r, c.color.g, c.color.b, c.color.a, bitsOf(c.color.r), bitsOf(c.color.g),
                      bitsOf(c.color.b), bitsOf(c.color.a));
        out += std::to_string(c.draw) + "\t" + node + line;
    }
    return out;
}

void writeVertexDump(const std::string& path, const Scene& scene, const std::vector<VertexColor>& colors) {
    OutputFiles out;
    out.write(path, vertexDumpText(scene, colors));
    out.commit();
}

}  // namespace lampa::reference
