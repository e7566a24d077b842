// The trace importer's budgets (engine/gl_import/import_limits.h; docs/reliability.md, "Limits") and the costs
// that were not linear in the trace: each hostile trace is a few kilobytes of synthetic calls
// (trace_test_support.h) that ran for minutes or grew to gigabytes before. Each must now be refused at the call
// that goes over a budget (exit 2, naming the call, the count, the budget and its variable), quickly and in
// bounded memory, or import quickly. Times are the command's CPU seconds, not wall time, so that a busy machine
// does not fail them; memory is bounded with an address-space limit (`ulimit -v`), as CliEdges does for PNGs.
#include <sys/resource.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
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

// One triangle in a glBegin/glEnd.
SyntheticTrace& triangle(SyntheticTrace& t) {
    return t.call("glBegin", {kTriangles})
        .call("glVertex3f", {0.0, 0.0, -1.0})
        .call("glVertex3f", {0.5, 0.0, -1.0})
        .call("glVertex3f", {0.0, 0.5, -1.0})
        .call("glEnd");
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
        const Timed r =
            runTimed(env, "import-trace '" + trace + "' -o '" + out() + "' --frame " + std::to_string(frame));
        EXPECT_EQ(r.result.status, 2) << r.result.output;
        EXPECT_NE(r.result.output.find("lampa: " + trace + ": call "), std::string::npos) << r.result.output;
        EXPECT_NE(r.result.output.find(want.rfind("call ", 0) == 0 ? trace + ": " + want : want), std::string::npos)
            << "wanted: " << want << "\ngot: " << r.result.output;
        EXPECT_LT(r.cpuSeconds, kQuickSeconds) << r.result.output;
        EXPECT_FALSE(fs::exists(out()));
    }
    fs::path dir_;
};

// glCallLists with GL_FLOAT names: NaN, an infinity or 1e30 names no list. Converting it to an integer was
// undefined behaviour (the fuzzer's trace target reaches this call); it is refused naming the call.
TEST_F(TraceBudgets, AListNameThatIsNotANumberGLCanConvertIsRefused) {
    for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 1e30f}) {
        SyntheticTrace t;
        t.start().call("glNewList", {1ull, kCompile});
        triangle(t).call("glEndList");
        const uint64_t lists = t.next();
        std::string blob(4, '\0');
        std::memcpy(blob.data(), &bad, 4);
        t.call("glCallLists", {1ull, 0x1406ull /* GL_FLOAT */, Blob{blob}}).call("glXSwapBuffers", {0ull, 0ull});
        expectRefused(t, "call " + std::to_string(lists) + " glCallLists: a list name of ");
    }
}

// The review's trace: a frame that calls a one-triangle list 10^6 times (one glCallLists, a 1 MB trace) ran
// past 150 s and 450 MB and climbing. It is refused at the glCallLists, before any list of it runs.
TEST_F(TraceBudgets, AMillionListCallsInOneFrameAreRefusedAtOnce) {
    SyntheticTrace t;
    t.start().call("glNewList", {1ull, kCompile});
    triangle(t).call("glEndList").call("glCallList", {1ull});
    const uint64_t lists = t.next();
    t.call("glCallLists", {1000000ull, kUbyte, Blob{std::string(1000000, '\1')}}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(lists) + " glCallLists: frame 0 expands 1000001 list calls, over the "
                     "budget of 65536 (LAMPA_MAX_TRACE_FRAME_LIST_CALLS=N raises it)");
    // Raised, the same trace goes on to the next budget: the frame's draws (one a list run).
    expectRefused(t, "glEnd: frame 0 has 1001 draws, over the budget of 1000 (LAMPA_MAX_TRACE_FRAME_DRAWS=N raises "
                     "it) (in list 1, called by call " + std::to_string(lists) + ")",
                  "LAMPA_MAX_TRACE_FRAME_LIST_CALLS=2000000 LAMPA_MAX_TRACE_FRAME_DRAWS=1000");
}

// Lists that call lists: ten calls of the next list at each of 8 levels is 10^7 list runs from one glCallList
// (10 s before). Counted as they expand, the nesting is refused at the call that crosses the budget, named with
// the lists it is in.
TEST_F(TraceBudgets, NestedListsAreCountedAsTheyExpand) {
    SyntheticTrace t;
    t.start();
    for (uint64_t k = 1; k <= 8; ++k) {
        t.call("glNewList", {k, kCompile});
        if (k < 8) t.call("glCallLists", {10ull, kUbyte, Blob{std::string(10, char(k + 1))}});
        else t.call("glTranslatef", {0.0, 0.0, 0.0});
        t.call("glEndList");
    }
    const uint64_t top = t.next();
    t.call("glCallList", {1ull}).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "list calls, over the budget of 65536 (LAMPA_MAX_TRACE_FRAME_LIST_CALLS=N raises it)");
    expectRefused(t, "(in list 1, called by call " + std::to_string(top) + ")");
    // The calls a frame runs, lists expanded: list 1 runs list 2, ten translations, ten times.
    SyntheticTrace c;
    c.start().call("glNewList", {2ull, kCompile});
    for (int i = 0; i < 10; ++i) c.call("glTranslatef", {0.0, 0.0, 0.0});
    c.call("glEndList").call("glNewList", {1ull, kCompile});
    const uint64_t inner = c.next();
    c.call("glCallLists", {10ull, kUbyte, Blob{std::string(10, '\2')}}).call("glEndList");
    const uint64_t call = c.next();
    c.call("glCallList", {1ull}).call("glXSwapBuffers", {0ull, 0ull});
    // 20 calls up to the glCallList (the swap is not run), 21 with list 1's one call, 31, 41, 51, 61 with the
    // runs of list 2: the fourth is refused at the glCallLists that makes it.
    ASSERT_EQ(call, 19u);
    expectRefused(c, "call " + std::to_string(inner) + " glCallLists: frame 0 runs 61 calls (display lists expanded), "
                     "over the budget of 60 (LAMPA_MAX_TRACE_FRAME_CALLS=N raises it) (in list 1, called by call " +
                     std::to_string(call) + ")", "LAMPA_MAX_TRACE_FRAME_CALLS=60");
}

// A list of 20,000 calls run once in each of 3,000 frames: each frame is small, the import is 6 x 10^7 calls
// (54 s). The budget of calls run from display lists over the whole import stops it (lowered here).
TEST_F(TraceBudgets, ListExpansionIsCountedOverTheWholeImport) {
    SyntheticTrace t;
    t.start().call("glNewList", {1ull, kCompile});
    for (int i = 0; i < 20000; ++i) t.call("glTranslatef", {0.0, 0.0, 0.0});
    t.call("glEndList");
    uint64_t call50 = 0;
    for (int f = 0; f < 3000; ++f) {
        if (f == 50) call50 = t.next();
        t.call("glCallList", {1ull}).call("glXSwapBuffers", {0ull, 0ull});
    }
    expectRefused(t, "call " + std::to_string(call50) + " glCallList: display lists run 1020000 calls in frames 0..50, "
                     "over the budget of 1000000 (LAMPA_MAX_TRACE_LIST_EXPANSION=N raises it)",
                  "LAMPA_MAX_TRACE_LIST_EXPANSION=1000000", 2999);
}

// glDeleteLists(1, 2^24) 200 times: every name of the range was looked up, 39 s for a 1 KB trace. Now only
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
    const Timed r = runTimed("", "import-trace '" + trace + "' -o '" + out() + "' --allow-empty");  // lists, no draw
    EXPECT_EQ(r.result.status, 0) << r.result.output;  // list 7 is outside 2..4 and 8..
    EXPECT_LT(r.cpuSeconds, kQuickSeconds);
    fs::remove(out());
    fs::remove(dir_ / "t.bin");
    const uint64_t call = t.next();
    t.call("glCallList", {3ull}).call("glXSwapBuffers", {0ull, 0ull});
    const auto gone = runLampa("import-trace '" + t.write(dir_ / "gone.trace") + "' -o '" + out() + "' --allow-empty");
    EXPECT_EQ(gone.status, 0) << gone.output;  // GL runs nothing for a deleted list
    EXPECT_NE(gone.output.find("warning: call " + std::to_string(call) + " glCallList: list 3 is not defined"),
              std::string::npos) << gone.output;
}

// The calls compiled into display lists, all lists together (held until a list is deleted or defined again).
TEST_F(TraceBudgets, CallsHeldInDisplayLists) {
    SyntheticTrace t;
    t.start();
    uint64_t eleventh = 0;
    for (uint64_t list = 1; list <= 3; ++list) {
        t.call("glNewList", {list, kCompile});
        for (int i = 0; i < 4; ++i) {
            if (list == 3 && i == 2) eleventh = t.next();
            t.call("glTranslatef", {0.0, 0.0, 0.0});
        }
        t.call("glEndList");
    }
    t.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(eleventh) + " glTranslatef: display lists hold 11 calls, over the "
                     "budget of 10 (LAMPA_MAX_TRACE_LISTED_CALLS=N raises it)", "LAMPA_MAX_TRACE_LISTED_CALLS=10");
    // A list defined again or deleted gives its calls back.
    SyntheticTrace again;
    again.start();
    for (int k = 0; k < 3; ++k) {
        again.call("glNewList", {1ull, kCompile});
        for (int i = 0; i < 4; ++i) again.call("glTranslatef", {0.0, 0.0, 0.0});
        again.call("glEndList").call("glNewList", {2ull, kCompile});
        for (int i = 0; i < 4; ++i) again.call("glTranslatef", {0.0, 0.0, 0.0});
        again.call("glEndList").call("glDeleteLists", {2ull, 1ull});
    }
    again.call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = again.write(dir_ / "t.trace");
    const auto r = runCommand("LAMPA_MAX_TRACE_LISTED_CALLS=8 " + std::string(LAMPA_BINARY) + " import-trace '" + trace +
                              "' -o '" + out() + "' --allow-empty");  // lists, no draw
    EXPECT_EQ(r.status, 0) << r.output;
}

// Draws and vertices of the imported frame, and vertices of one glBegin in an earlier frame (not collected,
// still held until its glEnd).
TEST_F(TraceBudgets, DrawsAndVerticesOfAFrame) {
    SyntheticTrace t;
    t.start();
    for (int i = 0; i < 3; ++i) triangle(t);
    const uint64_t third = t.next() - 1;
    t.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(third) + " glEnd: frame 0 has 3 draws, over the budget of 2 "
                     "(LAMPA_MAX_TRACE_FRAME_DRAWS=N raises it)", "LAMPA_MAX_TRACE_FRAME_DRAWS=2");
    expectRefused(t, "call " + std::to_string(third) + " glEnd: frame 0 has 9 vertices, over the budget of 8 "
                     "(LAMPA_MAX_TRACE_FRAME_VERTICES=N raises it)", "LAMPA_MAX_TRACE_FRAME_VERTICES=8");
    // Frame 0 is not the imported one: its vertices are not collected, but one glBegin still holds them.
    SyntheticTrace b;
    b.start();
    const uint64_t begin = b.next();
    b.call("glBegin", {kTriangles});
    for (int i = 0; i < 3; ++i) b.call("glVertex3f", {0.0, 0.0, -1.0});
    const uint64_t fourth = b.next();
    b.call("glVertex3f", {0.0, 0.0, -1.0}).call("glEnd").call("glXSwapBuffers", {0ull, 0ull});
    b.call("glClear", {0x4100ull});
    triangle(b).call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(b, "call " + std::to_string(fourth) + " glVertex3f: 4 vertices in one glBegin (call " +
                         std::to_string(begin) + "), over the budget of 3 (LAMPA_MAX_TRACE_FRAME_VERTICES=N raises it)",
                  "LAMPA_MAX_TRACE_FRAME_VERTICES=3", 1);
}

// glMaterial at every quad boundary of one glBegin(GL_QUADS) of 4,000 quads: each run of one material is its
// own draw, and each draw held a copy of all 16,000 vertices (5.6 GB, 42 s, a 2.5 GB .bin from a 230 KB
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
    EXPECT_NE(r.result.output.find(" 16000 vertices"), std::string::npos) << r.result.output;
    EXPECT_LT(r.cpuSeconds, kQuickSeconds);
    // 4 vertices and 6 indices a draw: positions, normals, indices well under 1 MB (2.5 GB before).
    EXPECT_LT(fs::file_size(dir_ / "t.bin"), uintmax_t(1) << 20);
}

// The review's texture: 16384x16384 RGBA with a 16-byte blob was refused only after 1 GiB of texels was
// allocated (1.1 GB RSS; under the 1 GB address limit, "out of memory", exit 70). The declared size, with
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

// The texel budget: images held by texture objects, and the textures built for the imported frame's draws
// (a parameter changed before each draw builds one for each, and each draw keeps its own).
TEST_F(TraceBudgets, TexelsHeld) {
    const std::string texels(16 * 16 * 4, '\x40');
    SyntheticTrace t;
    t.start();
    const uint64_t second = t.next() + 1;
    t.call("glTexImage2D", {kTexture2D, 0ull, kRgba, 16ull, 16ull, 0ull, kRgba, kUbyte, Blob{texels}});
    t.call("glTexImage2D", {kTexture2D, 1ull, kRgba, 16ull, 16ull, 0ull, kRgba, kUbyte, Blob{texels}});
    t.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(t, "call " + std::to_string(second) + " glTexImage2D: 2048 bytes of texels held, over the budget of "
                     "2000 (LAMPA_MAX_TRACE_TEXEL_BYTES=N raises it)", "LAMPA_MAX_TRACE_TEXEL_BYTES=2000");
    SyntheticTrace d;
    d.start().call("glTexParameteri", {kTexture2D, kMinFilter, kNearest}).call("glEnable", {kTexture2D});
    d.call("glTexImage2D", {kTexture2D, 0ull, kRgba, 16ull, 16ull, 0ull, kRgba, kUbyte, Blob{texels}});
    // Held: the image (1024), then the texture each draw holds (1024 each): 2048, 3072, 4096.
    for (int i = 0; i < 3; ++i) {
        d.call("glTexParameteri", {kTexture2D, kMagFilter, i % 2 ? kNearest : kLinear});
        triangle(d);
    }
    const uint64_t third = d.next() - 1;
    d.call("glXSwapBuffers", {0ull, 0ull});
    expectRefused(d, "call " + std::to_string(third) + " glEnd: 4096 bytes of texels held, over the budget of 4000 "
                     "(LAMPA_MAX_TRACE_TEXEL_BYTES=N raises it)", "LAMPA_MAX_TRACE_TEXEL_BYTES=4000");
    EXPECT_EQ(runCommand("LAMPA_MAX_TRACE_TEXEL_BYTES=4096 " + std::string(LAMPA_BINARY) + " import-trace '" +
                         d.write(dir_ / "t.trace") + "' -o '" + out() + "'").status, 0);
    // A parameter set to the value it holds before each draw changes nothing: one texture for all ten draws
    // (held 2048; xscreensaver gibson sets its filters and wraps before every draw).
    SyntheticTrace same;
    same.start().call("glTexParameteri", {kTexture2D, kMinFilter, kNearest}).call("glEnable", {kTexture2D});
    same.call("glTexImage2D", {kTexture2D, 0ull, kRgba, 16ull, 16ull, 0ull, kRgba, kUbyte, Blob{texels}});
    for (int i = 0; i < 10; ++i) {
        same.call("glTexParameteri", {kTexture2D, kMagFilter, kLinear});
        triangle(same);
    }
    same.call("glXSwapBuffers", {0ull, 0ull});
    const auto r = runCommand("LAMPA_MAX_TRACE_TEXEL_BYTES=2048 " + std::string(LAMPA_BINARY) + " import-trace '" +
                              same.write(dir_ / "same.trace") + "' -o '" + out() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
}

// A budget hit is not "not supported": --skip-unsupported does not skip it. A variable that is not a whole
// number is a usage error naming it. compare TRACE reads the same variables (its frame is an error case).
TEST_F(TraceBudgets, BudgetsAreNeverSkippedAndTheirVariablesAreChecked) {
    SyntheticTrace t;
    t.start();
    for (int i = 0; i < 3; ++i) triangle(t);
    t.call("glXSwapBuffers", {0ull, 0ull});
    const std::string trace = t.write(dir_ / "t.trace");
    auto r = runCommand("LAMPA_MAX_TRACE_FRAME_DRAWS=2 " + std::string(LAMPA_BINARY) + " import-trace '" + trace +
                        "' -o '" + out() + "' --skip-unsupported");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("frame 0 has 3 draws, over the budget of 2"), std::string::npos) << r.output;
    for (const char* bad : {"abc", "-1", "0", "1e6", ""}) {
        r = runCommand(std::string("LAMPA_MAX_TRACE_FRAME_DRAWS='") + bad + "' " + LAMPA_BINARY + " import-trace '" +
                       trace + "' -o '" + out() + "'");
        EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("LAMPA_MAX_TRACE_FRAME_DRAWS=" + std::string(bad) + ": expected a whole number"),
                  std::string::npos) << r.output;
    }
    r = runCommand("LAMPA_MAX_TRACE_FRAME_DRAWS=3 " + std::string(LAMPA_BINARY) + " import-trace '" + trace + "' -o '" +
                   out() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("budgets used: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" 3 draws, 9 vertices"), std::string::npos) << r.output;
    // compare in golden mode (no glretrace): the frame is an error case naming the budget, exit 2.
    const std::string golden = (dir_ / "golden").string(), cmp = (dir_ / "cmp").string();
    fs::create_directories(golden);
    r = runCommand("LAMPA_MAX_TRACE_FRAME_DRAWS=2 " + std::string(LAMPA_BINARY) + " compare '" + trace +
                   "' --frames 0 --out '" + cmp + "' --golden '" + golden + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    std::ifstream results(dir_ / "cmp" / "results.json");
    const std::string json((std::istreambuf_iterator<char>(results)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find("LAMPA_MAX_TRACE_FRAME_DRAWS"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lampa::test
