// lampa import-trace against the program's own pixels: glxgears captured by apitrace under Xvfb at test time,
// each frame snapshotted by glretrace (the program's calls on Mesa) and imported, then drawn by both lampa
// renderers. Also the primitive decomposition rules and the refusals that name a call.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/image.h"
#include "gl_import/primitive_assembly.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;
using gl_import::PrimitiveMode;

fs::path scratch(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("lampa-import-" + name + "-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

// Pixels whose RGB differ (the snapshot is RGB: alpha is not compared), and their positions.
std::vector<size_t> rgbDiff(const Image& a, const Image& b) {
    std::vector<size_t> out;
    if (a.width != b.width || a.height != b.height) return {size_t(-1)};
    for (size_t i = 0; i < size_t(a.width) * size_t(a.height); ++i)
        for (int c = 0; c < 3; ++c)
            if (a.rgba[4 * i + size_t(c)] != b.rgba[4 * i + size_t(c)]) {
                out.push_back(i);
                break;
            }
    return out;
}

TEST(TraceImport, QuadSplitsAreMesas) {
    // Quad (a, b, c, d) -> (a, b, d), (b, c, d): the provoking vertex d last in both.
    EXPECT_EQ(gl_import::triangleIndices(PrimitiveMode::Quads, 9), (std::vector<uint32_t>{0, 1, 3, 1, 2, 3, 4, 5, 7, 5, 6, 7}));
    // Quad strip quad i = (v2i+2, v2i, v2i+1, v2i+3), split as above; a trailing odd vertex is dropped.
    EXPECT_EQ(gl_import::triangleIndices(PrimitiveMode::QuadStrip, 7), (std::vector<uint32_t>{2, 0, 3, 0, 1, 3, 4, 2, 5, 2, 3, 5}));
    EXPECT_TRUE(gl_import::triangleIndices(PrimitiveMode::QuadStrip, 3).empty());
    EXPECT_EQ(gl_import::triangleIndices(PrimitiveMode::TriangleStrip, 4), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
    // Line and point modes are not decomposed: the sequence as glTF's mode of the same number reads it.
    EXPECT_EQ(gl_import::drawIndices(PrimitiveMode::Lines, 5), (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(gl_import::drawIndices(PrimitiveMode::LineLoop, 3), (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(gl_import::drawIndices(PrimitiveMode::LineStrip, 1).empty());
    EXPECT_EQ(gl_import::drawIndices(PrimitiveMode::Points, 1), (std::vector<uint32_t>{0}));
}

// glxgears frames 1, 2 and 10 (frame 0: glretrace's snapshot of the first frame on Xvfb is mostly black,
// the window not yet shown; docs/trace-import.md).
TEST(TraceImport, GlxgearsFramesMatchTheProgramsPixels) {
    LAMPA_REQUIRE_CAPTURE_TOOLS();
    if (runCommand("command -v glxgears >/dev/null && command -v glretrace >/dev/null").status != 0) {
        if (underCi()) FAIL() << "glxgears (mesa-utils) or glretrace (apitrace) not installed (CI=true)";
        GTEST_SKIP() << "skipped: glxgears (mesa-utils) or glretrace (apitrace) not installed";
    }
    const fs::path dir = scratch("gears");
    const std::string t = (dir / "gears.trace").string();
    captureGlxgears(t, 3);
    ASSERT_TRUE(fs::exists(t));

    for (int frame : {1, 2, 10}) {
        SCOPED_TRACE("frame " + std::to_string(frame));
        const std::string f = std::to_string(frame), scene = (dir / ("f" + f + ".gltf")).string();
        const auto imp = runLampa("import-trace '" + t + "' -o '" + scene + "' --frame " + f);
        ASSERT_EQ(imp.status, 0) << imp.output;
        // "... calls up to N ...": the frame's swap call, which glretrace snapshots.
        const size_t at = imp.output.find("calls up to ");
        ASSERT_NE(at, std::string::npos) << imp.output;
        const std::string swap = std::to_string(std::stoull(imp.output.substr(at + 12)));
        const fs::path snapDir = dir / ("snap" + f);
        fs::create_directories(snapDir);
        const auto snap = runCommand(withXvfb("800x600x24") + "glretrace -s '" + snapDir.string() +
                                     "/' -S " + swap + " '" + t + "'");
        std::string png = std::string(10 - swap.size(), '0') + swap + ".png";
        ASSERT_TRUE(fs::exists(snapDir / png)) << snap.output;
        const std::string gl = (dir / ("gl" + f + ".png")).string(), vk = (dir / ("vk" + f + ".png")).string(),
                          glvk = (dir / ("glvk" + f + ".png")).string();
        // The file's viewport (320x240) and clear colour are used: no --size, no --background.
        ASSERT_EQ(runLampa("reference '" + scene + "' -o '" + gl + "' --convention gl").status, 0);
        ASSERT_EQ(runLampa("reference '" + scene + "' -o '" + glvk + "' --convention vulkan").status, 0);
        const auto r = runLampa("render '" + scene + "' -o '" + vk + "'");
        ASSERT_EQ(r.status, 0) << r.output;
        const Image program = readPng((snapDir / png).string()), ref = readPng(gl), refVk = readPng(glvk),
                    lampa = readPng(vk);
        ASSERT_EQ(program.width, 320);
        ASSERT_EQ(program.height, 240);
        EXPECT_EQ(rgbDiff(program, ref).size(), 0u) << "reference (gl) vs the program's snapshot " << (snapDir / png);
        EXPECT_EQ(lampa.rgba, refVk.rgba) << "render vs reference (vulkan): " << vk << " " << glvk;
        // render vs snapshot: only tie-rule pixels, i.e. pixels where the two reference conventions differ.
        const std::vector<size_t> ties = rgbDiff(ref, refVk);
        for (size_t p : rgbDiff(program, lampa))
            EXPECT_TRUE(std::find(ties.begin(), ties.end(), p) != ties.end())
                << "pixel (" << p % 320 << "," << p / 320 << ") differs and is no tie-rule pixel";
    }

    // Bad input names what is wrong: a frame past the end says how many there are; no output is left.
    const std::string out = (dir / "past.gltf").string();
    const auto past = runLampa("import-trace '" + t + "' -o '" + out + "' --frame 1000000");
    EXPECT_EQ(past.status, 2);
    EXPECT_NE(past.output.find("--frame 1000000: the trace has "), std::string::npos) << past.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir / "past.bin"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lampa::test
