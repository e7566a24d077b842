// Batch rendering (`lampa render --views`, `--camera all`) and `lampa bench` as a user runs them: a batch's
// images equal single renders pixel for pixel, a views file is checked as untrusted input (exit 2 naming the
// file and the entry, nothing written), outputs are all or nothing, the progress line stays off pipes; bench
// prints its ratios first and writes the JSON it documents. No test here times anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

using test::runLampa;
using CliResult = test::CommandResult;

class BatchCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-batch-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    static std::string scene(const std::string& name) { return std::string(LAMPA_SOURCE_DIR) + "/scenes/" + name; }
    void writeFile(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    // The pixels of one `lampa render` of the same view.
    Image single(const std::string& args, const std::string& name) const {
        const CliResult r = runLampa("render " + args + " -q -o " + path(name));
        EXPECT_EQ(r.status, 0) << r.output;
        return readPng(path(name));
    }
    fs::path dir_;
};

void expectSamePixels(const Image& a, const Image& b, const std::string& what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    size_t differing = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        differing += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2] ||
                     a.rgba[i + 3] != b.rgba[i + 3];
    EXPECT_EQ(differing, 0u) << what;
}

// Two scenes, interleaved in the list (each is still loaded once), cameras by name and index, a state file,
// sizes in both spellings, a background: every image equals the single render of the same view.
TEST_F(BatchCli, ViewsEqualSingleRendersPixelForPixel) {
    const std::string state = std::string(LAMPA_SOURCE_DIR) + "/docs/example-state.json";
    writeFile("views.json", "[\n"
                            " {\"scene\": \"" + scene("room.gltf") + "\", \"camera\": \"door\", \"size\": [96, 54], \"output\": \"a.png\"},\n"
                            " {\"scene\": \"" + scene("demo_spot_cutoff.gltf") + "\", \"size\": \"64x48\", \"output\": \"b.png\"},\n"
                            " {\"scene\": \"" + scene("room.gltf") + "\", \"camera\": 1, \"size\": [80, 60], \"background\": \"0.2,0.3,0.4\", \"output\": \"c.png\"},\n"
                            " {\"scene\": \"" + scene("room.gltf") + "\", \"state\": \"" + state + "\", \"size\": [64, 36], \"output\": \"d.png\"}\n"
                            "]\n");
    const CliResult r = runLampa("render --views " + path("views.json"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("wrote 4 image(s) from 2 scene(s)"), std::string::npos) << r.output;
    // Not a terminal: no progress line.
    EXPECT_EQ(r.output.find("[1/4]"), std::string::npos) << r.output;
    expectSamePixels(readPng(path("a.png")), single(scene("room.gltf") + " --camera door --size 96x54", "a1.png"), "a");
    expectSamePixels(readPng(path("b.png")), single(scene("demo_spot_cutoff.gltf") + " --size 64x48", "b1.png"), "b");
    expectSamePixels(readPng(path("c.png")),
                     single(scene("room.gltf") + " --camera 1 --size 80x60 --background 0.2,0.3,0.4", "c1.png"), "c");
    expectSamePixels(readPng(path("d.png")), single(scene("room.gltf") + " --state " + state + " --size 64x36", "d1.png"), "d");
}

TEST_F(BatchCli, CameraAllWritesOneImagePerCameraEqualToSingleRenders) {
    const CliResult r = runLampa("render " + scene("room.gltf") + " --camera all --size 72x40 -q -o " + path("room.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(r.output.empty()) << r.output;  // -q: no summary, no progress
    for (const char* cam : {"door", "table", "eye_level"})
        expectSamePixels(readPng(path(std::string("room-") + cam + ".png")),
                         single(scene("room.gltf") + " --size 72x40 --camera " + cam, std::string("s-") + cam + ".png"), cam);
    const CliResult pattern = runLampa("render " + scene("room.gltf") + " --camera all --size 8x8 -q -o " + path("{index}_{camera}.png"));
    ASSERT_EQ(pattern.status, 0) << pattern.output;
    EXPECT_TRUE(fs::exists(path("0_door.png")) && fs::exists(path("2_eye_level.png")));
}

// A terminal gets the updating line (script(1) gives the command a pseudo-terminal); -q silences it.
TEST_F(BatchCli, ProgressLineOnlyOnATerminal) {
    if (test::runCommand("command -v script").status != 0) GTEST_SKIP() << "skipped: script(1) not found";
    const std::string cmd = std::string(LAMPA_BINARY) + " render " + scene("room.gltf") + " --camera all --size 8x8 -o " + path("t.png");
    const CliResult tty = test::runCommand("script -qec '" + cmd + "' /dev/null");
    ASSERT_EQ(tty.status, 0) << tty.output;
    EXPECT_NE(tty.output.find("\r\033[K[3/3] "), std::string::npos) << tty.output;
    const CliResult quiet = test::runCommand("script -qec '" + cmd + " -q' /dev/null");
    ASSERT_EQ(quiet.status, 0) << quiet.output;
    EXPECT_EQ(quiet.output.find("[1/3]"), std::string::npos) << quiet.output;
}

// Untrusted input: each problem is exit 2 with the file and the entry named, and nothing is written.
TEST_F(BatchCli, BadViewsFileIsExitTwoNamingTheFileAndTheEntry) {
    const std::string room = scene("room.gltf");
    const std::string ok = "{\"scene\": \"" + room + "\", \"size\": [8, 8], \"output\": \"ok.png\"}";
    const struct {
        std::string views, message;
    } cases[] = {
        {"{\"views\": []}", "must be a JSON array of views"},
        {"[]", "names no views"},
        {"[" + ok + ", {\"scene\": \"" + room + "\"}]", "[1].output: missing"},
        {"[" + ok + ", {\"scene\": \"" + room + "\", \"output\": \"x.png\", \"size\": [0, 8]}]", "[1].size[0]"},
        {"[" + ok + ", {\"scene\": \"" + room + "\", \"output\": \"x.png\", \"size\": \"big\"}]", "[1].size"},
        {"[" + ok + ", {\"scene\": \"" + room + "\", \"output\": \"x.png\", \"camera\": \"door\", \"state\": \"s.json\"}]",
         "[1]: gives both \"camera\" and \"state\""},
        {"[" + ok + ", {\"scene\": \"" + room + "\", \"output\": \"x.png\", \"zoom\": 2}]", "[1].zoom: unknown property"},
        {"[" + ok + ", " + ok + "]", "[1].output: \"" + path("ok.png") + "\" is also the output of [0]"},
        {"[" + ok + ", {\"scene\": \"" + path("nope.gltf") + "\", \"output\": \"x.png\"}]", "[1].scene: "},
        {"[" + ok + ", {\"scene\": \"" + room + "\", \"output\": \"x.png\", \"camera\": \"attic\"}]", "[1]: "},
        {"[" + ok + ", {\"scene\": 7, \"output\": \"x.png\"}]", "[1].scene"},
        {"[1, 2", "not valid JSON"},
    };
    for (const auto& c : cases) {
        writeFile("bad.json", c.views);
        const CliResult r = runLampa("render --views " + path("bad.json"));
        EXPECT_EQ(r.status, 2) << c.views << "\n" << r.output;
        EXPECT_NE(r.output.find(path("bad.json")), std::string::npos) << c.views << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.views << "\n" << r.output;
        EXPECT_FALSE(fs::exists(path("ok.png"))) << c.views;  // all or nothing: the good view is not written
    }
    const CliResult mixed = runLampa("render " + room + " --views " + path("bad.json"));
    EXPECT_EQ(mixed.status, 2) << mixed.output;
    EXPECT_NE(mixed.output.find("--views takes no SCENE"), std::string::npos) << mixed.output;
}

// A view that fails late (its camera) leaves an earlier view's existing output as it was.
TEST_F(BatchCli, AFailedBatchLeavesEveryOutputAsItWas) {
    writeFile("a.png", "old");
    writeFile("views.json", "[{\"scene\": \"" + scene("room.gltf") + "\", \"size\": [8, 8], \"output\": \"a.png\"},"
                            " {\"scene\": \"" + scene("demo_diffuse.gltf") + "\", \"camera\": \"attic\", \"output\": \"b.png\"}]");
    const CliResult r = runLampa("render --views " + path("views.json"));
    EXPECT_EQ(r.status, 2) << r.output;
    std::ifstream in(path("a.png"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "old");
    EXPECT_FALSE(fs::exists(path("b.png")));
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir_)) left.push_back(e.path().filename().string());
    EXPECT_EQ(left.size(), 2u);  // a.png and views.json: no temporaries left behind
}

// bench: ratios first, every documented field, one case per camera; never a speed check.
TEST_F(BatchCli, BenchPrintsRatiosFirstAndWritesItsJson) {
    const CliResult r = runLampa("bench " + scene("room.gltf") + " " + scene("demo_diffuse.gltf") +
                                 " --size 32x24 --frames 2 --warmup 1 --json " + path("bench.json"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.rfind("lampa bench: 32x24, 2 frame(s)", 0), 0u) << r.output;
    const size_t ratios = r.output.find("lampa/ref"), perFrame = r.output.find("per frame, ms");
    ASSERT_NE(ratios, std::string::npos) << r.output;
    EXPECT_LT(ratios, perFrame) << r.output;
    EXPECT_NE(r.output.find("start-up, ms"), std::string::npos) << r.output;
    std::ifstream in(path("bench.json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["schema"], "lampa-bench/1");
    EXPECT_EQ(j["size"], nlohmann::json::array({32, 24}));
    ASSERT_TRUE(j["cases"].is_array());
    size_t roomCases = 0;
    for (const auto& c : j["cases"]) {
        roomCases += c["scene"].get<std::string>().ends_with("room.gltf");
        for (const char* k : {"lampa_over_reference", "lit_over_unlit", "min_over_min_reference"}) EXPECT_GT(c[k].get<double>(), 0) << k;
        for (const char* k : {"lampa", "reference", "lampa_unlit"}) {
            EXPECT_GT(c[k]["median_ms"].get<double>(), 0) << k;
            EXPECT_LE(c[k]["min_ms"].get<double>(), c[k]["median_ms"].get<double>()) << k;
        }
        EXPECT_GT(c["triangles"].get<int>(), 0);
        EXPECT_GT(c["vertices"].get<int>(), 0);
        EXPECT_TRUE(c["vertex_invocations"].is_null()) << "counted only with --vertex-count";
    }
    EXPECT_EQ(roomCases, 3u);             // door, table, eye_level
    EXPECT_EQ(j["cases"].size(), 4u);     // + the demo's one camera
    ASSERT_EQ(j["startup"].size(), 2u);
    for (const char* k : {"load_ms", "instance_ms", "device_ms", "upload_ms", "pipeline_ms", "first_frame_ms",
                          "encode_ms", "reference_first_frame_ms"})
        EXPECT_GT(j["startup"][0][k].get<double>(), 0) << k;
    EXPECT_GE(j["startup"][0]["readback_ms"].get<double>(), 0) << "0: the colour image read in place";
    EXPECT_GT(j["peak_rss_mib"]["process"].get<double>(), j["peak_rss_mib"]["lampa"].get<double>() * 0.99);
    const CliResult bad = runLampa("bench " + scene("room.gltf") + " --frames 0");
    EXPECT_EQ(bad.status, 2) << bad.output;
    const CliResult none = runLampa("bench " + path("nope.gltf") + " --size 8x8 --frames 1");
    EXPECT_EQ(none.status, 2) << none.output;
}

// --vertex-count: one frame's vertex-shader invocations on both renderers, from the drivers' own counters
// (pipeline-statistics queries). Both draw the same indexed triangles through Mesa's draw module, so the
// counts agree; a renderer shades each vertex at least once and each triangle corner at most once.
TEST_F(BatchCli, BenchCountsVertexShaderInvocations) {
    const CliResult r = runLampa("bench " + scene("room.gltf") + " --camera door --size 32x24 --frames 1 --warmup 0 "
                                 "--vertex-count --json " + path("count.json"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("vertex-shader invocations per frame"), std::string::npos) << r.output;
    std::ifstream in(path("count.json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["cases"].size(), 1u);
    const nlohmann::json& c = j["cases"][0];
    ASSERT_TRUE(c["vertex_invocations"].is_object()) << c.dump();
    const uint64_t lampa = c["vertex_invocations"]["lampa"].get<uint64_t>();
    const uint64_t gl = c["vertex_invocations"]["reference"].get<uint64_t>();
    EXPECT_EQ(lampa, gl);
    EXPECT_GE(lampa, c["vertices"].get<uint64_t>());
    EXPECT_LE(lampa, 3 * c["triangles"].get<uint64_t>());
}

}  // namespace
}  // namespace lampa
