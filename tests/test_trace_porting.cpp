// The porting user's day (issue 21), driven on one program of our own that lampa takes only in part
// (tests/trace_programs/trace_partial.c: blending, a wide line strip and points, which lampa reproduces, and an
// evaluator patch, which it refuses): `lampa capture`, `trace-info --coverage`, `compare TRACE` (default frames;
// the refused frames still show the program's snapshot and coverage), `trace-info --state-at`, `compare --skip-unsupported` (approximate
// everywhere: results.json, the console, the report's badge; exit 6, never a pass), `render` of the approximate
// scene, `compare A.png B.png` against an RGB snapshot (RGB by default, said so), and the report in headless
// Chromium. One capture serves every step.
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "trace_test_support.h"

namespace lampa::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

// The patch the evaluator draws (trace_partial.c: control points x 200..300): every pixel where the approximate
// import differs from the program lies in its columns; the blended quads, the lines and the points are exact.
constexpr int kPatchLeft = 199, kPatchRight = 301;

#ifdef LAMPA_TRACE_PROGRAM_DIR
TEST(TracePorting, CaptureCoveragePartialCompareAndReport) {
    LAMPA_REQUIRE_RETRACE();
    const fs::path dir = fs::temp_directory_path() / ("lampa-porting-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string trace = (dir / "partial.trace").string();

    // 1. lampa capture: no DISPLAY (a private X server), GLX, the program ends by itself after its 3 frames.
    const auto cap = runCommand("env -u DISPLAY " + std::string(LAMPA_BINARY) + " capture -o '" + trace + "' -- '" +
                                (std::string(LAMPA_TRACE_PROGRAM_DIR) + "/trace_partial'"));
    ASSERT_EQ(cap.status, 0) << cap.output;
    EXPECT_NE(cap.output.find("(3 frames, "), std::string::npos) << cap.output;
    EXPECT_NE(cap.output.find("GLX, the program ended"), std::string::npos) << cap.output;

    // 2. Coverage before any work: the evaluator calls, each kind counted with its first call.
    const auto cov = runLampa("trace-info '" + trace + "' --coverage --json");
    ASSERT_EQ(cov.status, 0) << cov.output;
    const std::string covText = runLampa("trace-info '" + trace + "' --coverage").output;
    EXPECT_NE(covText.find("glEvalMesh2: not supported \u00d73 first at"), std::string::npos) << covText;
    EXPECT_EQ(covText.find("GL_BLEND"), std::string::npos) << "blending is reproduced, not refused: " << covText;
    EXPECT_EQ(covText.find("GL_LINE_STRIP"), std::string::npos) << covText;

    // 2b. The GL state at a call, as qapitrace shows it: at the first glLineWidth, the blend function set before it
    //     (blending itself off again) and the line width.
    const auto dump = runLampa("trace-info '" + trace + "' --dump");
    std::smatch lw;
    ASSERT_TRUE(std::regex_search(dump.output, lw, std::regex(R"((\d+) glLineWidth\(width = 3\))"))) << dump.output;
    const auto at = runLampa("trace-info '" + trace + "' --state-at " + lw[1].str());
    ASSERT_EQ(at.status, 0) << at.output;
    const nlohmann::json state = nlohmann::json::parse(at.output.substr(at.output.find('{')));
    EXPECT_EQ(state["groups"]["GL_COLOR_BUFFER_BIT"]["blendSrcRGB"], "GL_SRC_ALPHA") << at.output;
    EXPECT_EQ(state["groups"]["GL_COLOR_BUFFER_BIT"]["blend"], false) << at.output;
    EXPECT_EQ(state["groups"]["GL_LINE_BIT"]["lineWidth"], 3.0) << at.output;

    // 3. compare without --skip-unsupported: the default frames (1 and 2 of a 3-frame trace) are refused, each
    //    case an error that still shows the program's snapshot and the frame's coverage.
    const fs::path refused = dir / "refused";
    const auto r1 = runLampa("compare '" + trace + "' --out '" + refused.string() + "'");
    EXPECT_EQ(r1.status, 2) << r1.output;
    EXPECT_NE(r1.output.find("lampa import-trace --skip-unsupported skips such calls"), std::string::npos) << r1.output;
    const nlohmann::json j1 = readJson(refused / "results.json");
    ASSERT_EQ(j1["cases"].size(), 2u) << j1.dump(1);
    for (const nlohmann::json& c : j1["cases"]) {
        SCOPED_TRACE(c["name"].get<std::string>());
        EXPECT_EQ(c["status"], "error");
        EXPECT_NE(c["message"].get<std::string>().find("glMap2f: not supported"), std::string::npos);
        ASSERT_TRUE(c["images"]["snapshot"].is_string());
        EXPECT_EQ(readPng((refused / c["images"]["snapshot"].get<std::string>()).string()).width, 320);
        ASSERT_TRUE(c["coverage"].is_object());
        EXPECT_EQ(c["coverage"]["frame"], c["frame"]);
        EXPECT_EQ(c["coverage"]["refusals"].size(), 4u) << c["coverage"].dump();
    }
    EXPECT_EQ(j1["cases"][0]["frame"].get<int>() + j1["cases"][1]["frame"].get<int>(), 3) << "frames 1 and 2";
    {
        std::ifstream in(refused / "report.html");
        const std::string html{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        EXPECT_NE(html.find("Vulkan: not started (no case was drawn)"), std::string::npos) << "not \"Vulkan: ()\"";
        EXPECT_NE(html.find("snapshot.png"), std::string::npos);
    }

    // 4. compare --skip-unsupported: approximate everywhere, exit 6, no case a pass.
    const fs::path partial = dir / "partial";
    const auto r2 = runLampa("compare '" + trace + "' --skip-unsupported --out '" + partial.string() + "'");
    EXPECT_EQ(r2.status, 6) << r2.output;
    EXPECT_NE(r2.output.find("approximate: 2 of 2 cases"), std::string::npos) << r2.output;
    const nlohmann::json j2 = readJson(partial / "results.json");
    EXPECT_EQ(j2["schemaVersion"], 3);
    EXPECT_EQ(j2["skipUnsupported"], true);
    EXPECT_EQ(j2["summary"]["approximate"], 2);
    EXPECT_EQ(j2["summary"]["pass"], 0);
    if (runCommand("python3 -c 'import jsonschema'").status == 0 || underCi()) {
        const auto v = runCommand((std::string("python3 '") + LAMPA_SOURCE_DIR + "/tools/ci_contract/validate_json.py' '" + LAMPA_SOURCE_DIR + "/docs/schema/compare-results.schema.json' '") + (partial / "results.json").string() + "'");
        EXPECT_EQ(v.status, 0) << v.output;
    }
    std::string importedScene;
    for (const nlohmann::json& c : j2["cases"]) {
        SCOPED_TRACE(c["name"].get<std::string>());
        EXPECT_NE(c["status"], "pass");
        ASSERT_TRUE(c["approximate"].is_string());
        EXPECT_NE(c["message"].get<std::string>().rfind("approximate: ", 0), std::string::npos);
        // Only the patch is missing: every differing pixel is in its columns.
        const Image snap = readPng((partial / c["images"]["snapshot"].get<std::string>()).string());
        const Image lampa = readPng((partial / c["images"]["lampa"].get<std::string>()).string());
        ASSERT_EQ(snap.rgba.size(), lampa.rgba.size());
        size_t outside = 0, inside = 0, translucent = 0;
        for (int y = 0; y < snap.height; ++y)
            for (int x = 0; x < snap.width; ++x) {
                if (!std::equal(snap.pixel(x, y), snap.pixel(x, y) + 3, lampa.pixel(x, y)))
                    ++(x >= kPatchLeft && x <= kPatchRight ? inside : outside);
                translucent += lampa.pixel(x, y)[3] != 255;
            }
        EXPECT_EQ(translucent, 0u) << "trace mode writes lampa's image as judged, RGB (opaque), as the snapshot";
        EXPECT_EQ(outside, 0u) << "blending, lines and points differ from the program";
        EXPECT_GT(inside, 5000u) << "the refused patch is missing from lampa's image";
        importedScene = (partial / c["importedScene"].get<std::string>()).string();
    }

    // 5. render of the approximate scene says so; compare of its PNG (alpha from the program's blending) with the
    //    RGB snapshot compares RGB by default, and says so.
    const std::string png = (dir / "render.png").string();
    const auto rr = runLampa("render '" + importedScene + "' -o '" + png + "'");
    EXPECT_EQ(rr.status, 0) << rr.output;
    EXPECT_NE(rr.output.find("lampa: approximate: "), std::string::npos) << rr.output;
    const std::string snapPng = (partial / j2["cases"][0]["images"]["snapshot"].get<std::string>()).string();
    EXPECT_FALSE(readPng(snapPng).fileAlpha) << "the kept snapshot is RGB, as glretrace wrote it";
    const auto rgb = runLampa("compare '" + png + "' '" + snapPng + "'");
    EXPECT_NE(rgb.output.find("comparing RGB: "), std::string::npos) << rgb.output;
    const auto rgba = runLampa("compare '" + png + "' '" + snapPng + "' --channels rgba");
    std::smatch m1, m2;
    const std::regex count(R"((\d+) of 76800 pixels differ)");
    ASSERT_TRUE(std::regex_search(rgb.output, m1, count)) << rgb.output;
    ASSERT_TRUE(std::regex_search(rgba.output, m2, count)) << rgba.output;
    EXPECT_LT(std::stoul(m1[1]), std::stoul(m2[1])) << "the blended pixels' alpha (< 255) counts only with rgba";

    // 6. The report in a browser: the badge on both cases and in the summary, the snapshot and lampa's image
    //    shown the same way (both opaque, both 320x240).
    if (runCommand("command -v chromium").status != 0) {
        if (underCi()) FAIL() << "chromium is missing (tools/setup.sh installs it)";
        fs::remove_all(dir);
        return;
    }
    std::string html;
    {
        std::ifstream in(partial / "report.html");
        html.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const char* probe = R"(<script>
window.addEventListener('load',function(){
 var out={badges:document.querySelectorAll('.badge').length,cards:[]};
 document.querySelectorAll('.case').forEach(function(c){
  var imgs={};c.querySelectorAll('figure img').forEach(function(i){imgs[i.alt]=[i.naturalWidth,i.naturalHeight];});
  out.cards.push({title:c.querySelector('h2').textContent,imgs:imgs,text:c.querySelector('.nums').textContent});});
 var pre=document.createElement('pre');pre.id='probe';pre.textContent=JSON.stringify(out);document.body.appendChild(pre);});
</script>)";
    html.insert(html.rfind("</body>"), probe);
    std::ofstream(partial / "probe.html") << html;
    const auto dom = runCommand("timeout 120 chromium --headless --disable-gpu --no-sandbox --user-data-dir=" +
                                (dir / "profile").string() + " --virtual-time-budget=5000 --dump-dom file://" +
                                (partial / "probe.html").string() + " 2>/dev/null");
    ASSERT_EQ(dom.status, 0) << dom.output.substr(0, 2000);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom.output, m, std::regex("<pre id=\"probe\">([^<]*)</pre>"))) << dom.output.substr(0, 2000);
    std::string text = m[1].str();
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"&quot;", "\""}, {"&amp;", "&"}})
        for (size_t p = 0; (p = text.find(from, p)) != std::string::npos;) text.replace(p, from.size(), to);
    const nlohmann::json seen = nlohmann::json::parse(text);
    EXPECT_EQ(seen["badges"], 2 + 2 + 1) << "each case's summary row and card, and the run's line: " << text;
    ASSERT_EQ(seen["cards"].size(), 2u) << text;
    for (const nlohmann::json& card : seen["cards"]) {
        EXPECT_NE(card["title"].get<std::string>().find("approximate"), std::string::npos) << text;
        EXPECT_NE(card["text"].get<std::string>().find("glEvalMesh2: not supported"), std::string::npos) << text;
        EXPECT_EQ(card["imgs"]["snapshot (the program, glretrace)"], nlohmann::json::array({320, 240})) << text;
        EXPECT_EQ(card["imgs"]["lampa"], nlohmann::json::array({320, 240})) << text;
    }
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace lampa::test
