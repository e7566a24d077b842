// The trace importer's budgets (engine/gl_import/import_limits.h; docs/reliability.md, "Limits") and the costs
// that were not linear in the trace: each hostile trace is a few kilobytes of synthetic calls
// (trace_test_support.h) that ran for minutes or grew to gigabytes before. Each must now be refused at the call
// that goes over a budget (exit 2, naming the call, the count, the budget and its variable), quickly and in
// bounded memory, or import quickly. Times are the command's CPU seconds, not wall time, so that a busy machine
// does not fail them; memory is bounded with an address-space limit (`ulimit -v`), as CliEdges does for PNGs.
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kTriangles = 4, kQuads = 7, kCompile = 0x1300, kUbyte = 0x1401, kTexture2D = 0x0DE1,
                   kRgba = 0x1908, kMinFilter = 0x2801, kMagFilter = 0x2800,
                   kNearest = 0x2600, kLinear = 0x2601, kFrontAndBack = 0x0408, kDiffuse = 0x1201;

// Generous for a 2-core machine; 10x under tools/check_sanitize.sh. Before the budgets these traces took
// 10-150 s and more.
const double kQuickSeconds = std::getenv("LAMPA_SANITIZED") ? 20.0 : 2.0;
// ASan reserves terabytes of address space for its shadow: no address limit under tools/check_sanitize.sh.
// lampa import-trace starts at 200-400 MB of address space (its shared libraries).
const std::string kMemoryLimit = std::getenv("LAMPA_SANITIZED") ? "" : "ulimit -v 1000000; ";

struct Timed {
    CommandResult result;
    double cpuSeconds = 0;
};

// `ENV lampa ARGS` under the address-space limit, with the CPU seconds it took (its own and its children's).
Timed runTimed(const std::string& env, const std::string& args) {
    const auto cpu = [] {
        rusage u{};
        ::getrusage(RUSAGE_CHILDREN, &u);
        return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    };
    const double t0 = cpu();
    Timed t;
    t.result = runCommand(kMemoryLimit + env + " " + LAMPA_BINARY + " " + args);
    t.cpuSeconds = cpu() - t0;
    return t;
}

class TraceBudgets : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-budgets-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string out() const { return (dir_ / "t.gltf").string(); }
    // Imports frame `frame` of `t` with the environment `env`; expects exit 2 naming the trace and a call,
    // with `want` in the message (right after "TRACE: " when it starts with "call "), within kQuickSeconds,
    // and no output.
    void expectRefused(const SyntheticTrace& t, const std::string& want, const std::string& env = "",
                       uint64_t frame = 0) {
        const std::string trace = t.write(dir_ / "t.trace");
        const Timed r = runTimed(env, "import-trace '" + trace + "' -o '" + out() + "' --frame " + std::to_string(frame));
        EXPECT_EQ(r.result.status, 2) << r.result.output;
        EXPECT_NE(r.result.output.find("lampa: " + trace + ": call "), std::string::npos) << r.result.output;
        EXPECT_NE(r.result.output.find(want.rfind("call ", 0) == 0 ? trace + ": " + want : want), std::string::npos)
            << "wanted: " << want << "\ngot: " << r.result.output;
        EXPECT_LT(r.cpuSeconds, kQuickSeconds) << r.result.output;
        EXPECT_FALSE(fs::exists(out()));
    }
    fs::path dir_;
};

// the lists that exist in the range are visited, and they still go (and the others stay).
TEST_F(TraceBudgets, DeletingAHugeRangeOfListsIsLinear) {
    SyntheticTrace t;
    t.start();
    for (uint64_t list : {3ull, 7ull}) {
        t.call("glNewList", {list, kCompile}).call("glTranslatef", {0.0, 0.0, 0.0}).call("glEndList");
    }
    t.call("glDeleteLists", {2ull, 3ull});  // 2, 3, 4
    for (int i = 0; i < 200; ++i) t.call("glDeleteLists", {8ull, uint64_t(1) << 24});
    t.call("glCallList", {7ull});
    SyntheticTrace kept = t;
    kept.call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = kept.write(dir_ / "t.trace");
    const Timed r = runTimed("", "import-trace '" + trace + "' -o '" + out() + "'");
    EXPECT_EQ(r.result.status, 0) << r.result.output;  // list 7 is outside 2..4 and 8..
    EXPECT_LT(r.cpuSeconds, kQuickSeconds);
    fs::remove(out());
    fs::remove(dir_ / "t.bin");
    const uint64_t call = t.next();
    t.call("glCallList", {3ull}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(call) + " glCallList: list 3 is not defined");
}

// trace). Each draw now holds the vertices its triangles use.
TEST_F(TraceBudgets, MaterialChangesInsideOneBeginHoldEachDrawsOwnVertices) {
    SyntheticTrace t;
    t.start().call("glBegin", {kQuads});
    for (int q = 0; q < 4000; ++q) {
        t.call("glMaterialfv", {kFrontAndBack, kDiffuse, std::vector<float>{float(q % 2), 0.5f, 0.5f, 1}});
        for (int k = 0; k < 4; ++k) t.call("glVertex3f", {double(k & 1), double(k >> 1), -1.0 - q * 1e-4});
    }
    t.call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace");
    const Timed r = runTimed("", "import-trace '" + trace + "' -o '" + out() + "'");
    ASSERT_EQ(r.result.status, 0) << r.result.output;
    EXPECT_NE(r.result.output.find("4000 draws"), std::string::npos) << r.result.output;
    EXPECT_LT(r.cpuSeconds, kQuickSeconds);
    // 4 vertices and 6 indices a draw: positions, normals, indices well under 1 MB (2.5 GB before).
    EXPECT_LT(fs::file_size(dir_ / "t.bin"), uintmax_t(1) << 20);
}

// the unpack alignment, is checked against the blob first -- also for an image compiled into a list.
TEST_F(TraceBudgets, ATextureLargerThanItsBlobIsRefusedBeforeAllocating) {
    const Arg huge = Blob{std::string(16, 'x')};
    SyntheticTrace t;
    t.start();
    const uint64_t tex = t.next();
    t.call("glTexImage2D", {kTexture2D, 0ull, kRgba, 16384ull, 16384ull, 0ull, kRgba, kUbyte, huge});
    t.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(tex) + " glTexImage2D: the pixels blob holds 16 bytes, the unpack "
                     "state reads 1073741824");
    SyntheticTrace l;
    l.start().call("glNewList", {1ull, kCompile});
    const uint64_t compiled = l.next();
    l.call("glTexImage2D", {kTexture2D, 0ull, kRgba, 16384ull, 16384ull, 0ull, kRgba, kUbyte, huge});
    l.call("glEndList").call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(l, "call " + std::to_string(compiled) + " glTexImage2D: the pixels blob holds 16 bytes");
    // RGB rows of 3 texels at the default alignment 4: rows of 12 bytes, the last one 9: 2 rows need 21.
    SyntheticTrace a;
    a.start();
    const uint64_t rgb = a.next();
    a.call("glTexImage2D", {kTexture2D, 0ull, kRgba, 3ull, 2ull, 0ull, 0x1907ull, kUbyte, Blob{std::string(20, 'x')}});
    a.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(a, "call " + std::to_string(rgb) + " glTexImage2D: the pixels blob holds 20 bytes, the unpack state "
                     "reads 21");
}

}  // namespace
}  // namespace lampa::test
