// `lampa compare TRACE --frames ... --out DIR` (tools/compare/trace_suite.h): glxgears captured at test time;
// each frame snapshotted by glretrace, imported and drawn by both lampa renderers, judged against the
// program's own pixels, written as the scene suite's results.json and report.html.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

TEST(TraceCompare, GlxgearsFramesAgainstTheProgramsPixels) {
    LAMPA_REQUIRE_CAPTURE_TOOLS();
    if (runCommand("command -v glxgears >/dev/null && command -v glretrace >/dev/null").status != 0) {
        if (underCi()) FAIL() << "glxgears (mesa-utils) or glretrace (apitrace) not installed (CI=true)";
        GTEST_SKIP() << "skipped: glxgears (mesa-utils) or glretrace (apitrace) not installed";
    }
    const fs::path dir = fs::temp_directory_path() / ("lampa-trace-compare-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // From the program to its report in one command (issue 21 item 6): compare --program captures glxgears
    // (lampa capture's rules: no DISPLAY, so a private X server; GLX; stopped after the frames asked for) and keeps
    // the capture in --out, which the later runs here read.
    const fs::path out = dir / "out";
    const auto run = runCommand("env -u DISPLAY " + std::string(LAMPA_BINARY) +
                                " compare --program 'glxgears -geometry 320x240' --frames 1,2 --out '" + out.string() + "'");
    ASSERT_EQ(run.status, 0) << run.output;
    const std::string t = (out / "glxgears.trace").string();
    ASSERT_TRUE(fs::is_regular_file(t)) << run.output;
    {
        auto reader = trace::TraceReader::openFile(t);
        EXPECT_EQ(trace::indexFrames(reader).frames.size(), 3u) << "cut to the frames compared (0-2)";
    }
    EXPECT_NE(run.output.find("2 cases: 2 pass"), std::string::npos) << run.output;
    std::ifstream in(out / "results.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["mode"], "trace");
    if (runCommand("python3 -c 'import jsonschema'").status == 0 || underCi()) {
        const auto v = runCommand("python3 '" + std::string(LAMPA_SOURCE_DIR) + "/tools/ci_contract/validate_json.py' '" +
                                  std::string(LAMPA_SOURCE_DIR) + "/docs/schema/compare-results.schema.json' '" +
                                  (out / "results.json").string() + "'");
        EXPECT_EQ(v.status, 0) << v.output;
    }
    EXPECT_EQ(j["trace"], t);
    ASSERT_EQ(j["cases"].size(), 2u);
    for (const nlohmann::json& c : j["cases"]) {
        SCOPED_TRACE(c["name"].get<std::string>());
        EXPECT_EQ(c["status"], "pass");
        EXPECT_EQ(c["name"].get<std::string>().rfind("glxgears-s0-program-f", 0), 0u);
        // The import is exact: the gl-convention reference is the program's pixels.
        EXPECT_EQ(c["glVsSnapshot"]["differing"], 0);
        // lampa (Vulkan) differs from the program only where the two conventions split a tie, each named.
        EXPECT_EQ(c["snapshotTieRule"]["lightingPixels"], 0);
        EXPECT_EQ(c["tieRulePixels"].size(), c["snapshotTieRule"]["tieRulePixels"].get<size_t>());
        EXPECT_EQ(c["vsSnapshot"]["differing"], c["snapshotTieRule"]["tieRulePixels"]);
        for (const char* img : {"snapshot", "lampa", "diffSnapshot", "referenceGl", "referenceVulkan"})
            EXPECT_TRUE(fs::is_regular_file(out / c["images"][img].get<std::string>())) << img;
        const std::string scene = (out / c["importedScene"].get<std::string>()).string();
        EXPECT_TRUE(fs::is_regular_file(scene));
        // The imported scene in the case folder renders as `lampa render` would (its .bin beside it); the case's
        // lampa.png is that image as it was judged, RGB (every alpha 255, as the snapshot's).
        EXPECT_EQ(runLampa("render '" + scene + "' -o '" + (dir / "again.png").string() + "' -q").status, 0);
        Image again = readPng((dir / "again.png").string());
        for (size_t i = 3; i < again.rgba.size(); i += 4) again.rgba[i] = 255;
        EXPECT_EQ(again.rgba, readPng((out / c["images"]["lampa"].get<std::string>()).string()).rgba);
        EXPECT_TRUE(c["approximate"].is_null());
        ASSERT_TRUE(c["coverage"].is_object());
        EXPECT_EQ(c["coverage"]["refusals"].size(), 0u);
        EXPECT_EQ(c["coverage"]["frame"], c["frame"]);
        TextChunks text;
        const Image snap = readPng((out / c["images"]["snapshot"].get<std::string>()).string(), &text);
        bool glretrace = false;
        for (const auto& [k, v] : text) glretrace = glretrace || (k == "Renderer" && v.rfind("glretrace", 0) == 0);
        EXPECT_TRUE(glretrace) << "the snapshot's provenance names glretrace";
        EXPECT_EQ(snap.width, 320);
        EXPECT_EQ(snap.height, 240);
    }
    std::ifstream report(out / "report.html");
    const std::string html{std::istreambuf_iterator<char>(report), std::istreambuf_iterator<char>()};
    EXPECT_NE(html.find("snapshot (the program, glretrace)"), std::string::npos);
    EXPECT_NE(html.find("the program's own pixels"), std::string::npos);

    // The kept capture is an input inside --out, which another run there would replace whole: refused at once.
    const auto inside = runLampa("compare '" + t + "' --frames 1 --out '" + out.string() + "'");
    EXPECT_EQ(inside.status, 2) << inside.output;
    EXPECT_NE(inside.output.find("which holds an earlier run that this one replaces whole"), std::string::npos)
        << inside.output;
    EXPECT_TRUE(fs::is_regular_file(t));

    // A size other than the program's cannot match its pixels: exit 5 (sizes differ), said per case.
    const auto sized = runLampa("compare '" + t + "' --frames 1 --size 64x48 --out '" + (dir / "sized").string() + "'");
    EXPECT_EQ(sized.status, 5) << sized.output;
    EXPECT_NE(sized.output.find("fail  glxgears-s0-program-f1:"), std::string::npos) << sized.output;  // not "pass"
    EXPECT_NE(sized.output.find("(the snapshot is 320x240, lampa drew 64x48)"), std::string::npos) << sized.output;

    // A frame past the end says how many frames there are; nothing is written.
    const auto past = runLampa("compare '" + t + "' --frames 1,100000 --out '" + (dir / "past").string() + "'");
    EXPECT_EQ(past.status, 2) << past.output;
    EXPECT_NE(past.output.find("--frames 100000: the trace has "), std::string::npos) << past.output;
    EXPECT_FALSE(fs::exists(dir / "past" / "results.json"));
    EXPECT_EQ(runLampa("compare '" + t + "' --frames 1,,2 --out '" + (dir / "bad").string() + "'").status, 2);
    // Goldens work for trace frames as for scenes (no snapshot taken): written, judged, a missing one fails.
    const std::string g = (dir / "goldens").string();
    EXPECT_EQ(runLampa("compare '" + t + "' --frames 1 --golden '" + g + "' --update-golden --out '" + (dir / "g1").string() + "'")
                  .status, 0);
    EXPECT_TRUE(fs::is_regular_file(dir / "goldens" / "glxgears-s0-program-f1.png"));
    const auto judged = runLampa("compare '" + t + "' --frames 1,2 --golden '" + g + "' --out '" + (dir / "g2").string() + "'");
    EXPECT_EQ(judged.status, 1) << judged.output;
    EXPECT_NE(judged.output.find("pass  glxgears-s0-program-f1"), std::string::npos) << judged.output;
    EXPECT_NE(judged.output.find("glxgears-s0-program-f2.png is missing"), std::string::npos) << judged.output;
    EXPECT_EQ(runLampa("compare '" + t + "' --frames 1 --camera 0 --out '" + (dir / "c").string() + "'").status, 2);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace lampa::test
