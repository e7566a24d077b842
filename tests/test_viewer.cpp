// `lampa view` as the tests drive it: under a private Xvfb (tools/with_xvfb.sh; skipped when Xvfb is not installed), its screenshot
// equals `lampa render` of the same scene, camera and size byte for byte; a scripted session that resizes
// the window and presses every switch produces no Vulkan validation message; without a display it exits 2.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "scene/state_json.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

using CliResult = test::CommandResult;
CliResult run(const std::string& cmd) { return test::runCommand(cmd); }

bool haveXvfb() { return run("command -v Xvfb").status == 0; }

std::string lampa() { return LAMPA_BINARY; }
std::string room() { return std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf"; }

// Under a private X server (tools/with_xvfb.sh). Xvfb can fail to start on a loaded machine: retry that case.
CliResult runViewer(const std::string& args, const std::string& env = "") {
    CliResult r;
    for (int attempt = 0; attempt < 3; ++attempt) {
        r = run(env + " " + test::withXvfb("1280x1024x24") + lampa() + " view " + args);
        if (r.output.find("Xvfb failed to start") == std::string::npos) break;
    }
    return r;
}

class ViewerCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-view-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // Both images exist, have the same size and the same bytes.
    void expectSamePixels(const std::string& a, const std::string& b) {
        const Image ia = readPng(a), ib = readPng(b);
        EXPECT_EQ(ia.width, ib.width);
        EXPECT_EQ(ia.height, ib.height);
        EXPECT_TRUE(ia.rgba == ib.rgba) << a << " and " << b << " differ (kept in " << dir_ << ")";
    }
    fs::path dir_;
};

TEST_F(ViewerCli, WithoutADisplayExitsWithUsageCode) {
    const CliResult r = run("env -u DISPLAY -u WAYLAND_DISPLAY " + lampa() + " view " + room() + " --frames 1");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("DISPLAY"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("xvfb-run"), std::string::npos) << "the message says what to do: " << r.output;
}

// --frames 0 used to mean "no limit" and ran forever; 0 and negatives are usage errors, refused before any
// window opens (so no display is needed to check it).
TEST_F(ViewerCli, FramesMustBePositive) {
    for (const char* n : {"0", "-3"}) {
        const CliResult r = run("env -u DISPLAY -u WAYLAND_DISPLAY " + lampa() + " view " + room() + " --frames " + n);
        EXPECT_EQ(r.status, 2) << n << ": " << r.output;
        EXPECT_NE(r.output.find("--frames must be positive"), std::string::npos) << n << ": " << r.output;
    }
}

TEST_F(ViewerCli, ScreenshotEqualsRender) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    const CliResult v = runViewer(room() + " --camera door --size 320x180 --frames 3 --screenshot " + path("view.png"));
    ASSERT_EQ(v.status, 0) << v.output;
    const CliResult r = run(lampa() + " render " + room() + " --camera door --size 320x180 -q -o " + path("render.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    expectSamePixels(path("view.png"), path("render.png"));
    EXPECT_EQ(readPng(path("view.png")).width, 320);

    // The state saved beside the screenshot reproduces it through lampa render --state (size included).
    ASSERT_TRUE(fs::exists(path("view.json")));
    const CliResult s = run(lampa() + " render " + room() + " --state " + path("view.json") + " -q -o " + path("state.png"));
    ASSERT_EQ(s.status, 0) << s.output;
    expectSamePixels(path("view.png"), path("state.png"));
}

// --screenshot-ui saves the window as shown (issue 23 item 5): the panels are in it, opaque, and the scene between
// them is the scene --screenshot saves (the same render under the panels' gap).
TEST_F(ViewerCli, ScreenshotUiHasThePanelsAndTheSceneBetweenThem) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    const CliResult v = runViewer(room() + " --camera door --size 1280x720 --frames 2 --screenshot " + path("scene.png") +
                                  " --screenshot-ui " + path("ui.png"));
    ASSERT_EQ(v.status, 0) << v.output;
    const Image scene = readPng(path("scene.png")), ui = readPng(path("ui.png"));
    ASSERT_EQ(ui.width, 1280);
    ASSERT_EQ(ui.height, 720);
    ASSERT_EQ(scene.width, 1280);
    // The side panels (340 wide) are docked at the window's edges and the scene is drawn only between them
    // (viewer/scene_area.h): every pixel of that gap, full height, is the scene's, pixel for pixel (RGB).
    size_t same = 0, total = 0;
    for (int y = 0; y < 720; ++y)
        for (int x = 340; x < 940; ++x, ++total)
            same += std::equal(ui.pixel(x, y), ui.pixel(x, y) + 3, scene.pixel(x, y));
    EXPECT_EQ(same, total);
    // The panels cover their strips with ImGui's opaque dark background: not the scene there.
    size_t covered = 0;
    for (int y = 300; y < 400; ++y) {
        covered += !std::equal(ui.pixel(305, y), ui.pixel(305, y) + 3, scene.pixel(305, y));
        covered += !std::equal(ui.pixel(975, y), ui.pixel(975, y) + 3, scene.pixel(975, y));
    }
    EXPECT_GT(covered, 100u);
    EXPECT_EQ(ui.pixel(640, 360)[3], 255);
}

TEST_F(ViewerCli, EditedStateStartsTheViewerAndReproducesThroughRender) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    const CliResult base = runViewer(room() + " --size 160x90 --frames 1 --screenshot " + path("base.png"));
    ASSERT_EQ(base.status, 0) << base.output;
    // Edits as a user makes them in the panels: a light's colour, flat shading, the cull override, the size.
    nlohmann::json state = readStateFile(path("base.json"));
    state["gl"]["lights"][0]["diffuse"] = {0.2, 0.9, 0.4, 1.0};
    state["gl"]["shadeModel"] = "FLAT";
    state["gl"]["cullFace"] = "NONE";
    state["size"] = {200, 150};
    writeStateFile(path("edited.json"), state);
    const CliResult v = runViewer(room() + " --state " + path("edited.json") + " --frames 2 --screenshot " + path("view.png"));
    ASSERT_EQ(v.status, 0) << v.output;
    const CliResult r = run(lampa() + " render " + room() + " --state " + path("edited.json") + " -q -o " + path("render.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    expectSamePixels(path("view.png"), path("render.png"));
    EXPECT_EQ(readPng(path("view.png")).width, 200);
    // The viewer saved the state it drew: the edited one.
    const nlohmann::json saved = readStateFile(path("view.json"));
    EXPECT_EQ(saved["gl"], state["gl"]);
    EXPECT_FALSE(saved.contains("overrides")) << "state version 2 keeps cull face and two-side in gl";
}

// A frame where neither the state nor the panels changed draws and presents nothing (issue 24 item 1); a camera
// that turns every frame (--orbit) redraws the scene every frame. LAMPA_TIMING prints the counts.
TEST_F(ViewerCli, UnchangedFramesDrawNothingAndAMovingCameraRedrawsEveryFrame) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    auto counts = [](const std::string& output) {
        std::array<int, 4> c{-1, -1, -1, -1};
        const size_t at = output.find("lampa: view: ");
        if (at != std::string::npos)
            std::sscanf(output.c_str() + at, "lampa: view: %d frames: %d drew the scene, %d the panels alone, %d unchanged",
                        &c[0], &c[1], &c[2], &c[3]);
        return c;
    };
    const CliResult still = runViewer(room() + " --size 160x90 --frames 20", "LAMPA_TIMING=1");
    ASSERT_EQ(still.status, 0) << still.output;
    const std::array<int, 4> s = counts(still.output);
    EXPECT_EQ(s[0], 20) << still.output;
    EXPECT_EQ(s[1], 1) << still.output;  // the first frame only
    EXPECT_LE(s[2], 2) << still.output;  // the frame time shown settles, then nothing changes
    EXPECT_EQ(s[1] + s[2] + s[3], 20) << still.output;
    const CliResult moving = runViewer(room() + " --size 160x90 --frames 10 --orbit 2", "LAMPA_TIMING=1");
    ASSERT_EQ(moving.status, 0) << moving.output;
    const std::array<int, 4> m = counts(moving.output);
    EXPECT_EQ(m[0], 10) << moving.output;
    EXPECT_EQ(m[1], 10) << moving.output;
}

// lampa bench --viewer (issue 24): without a display it starts its own Xvfb, prints its ratios first and writes the
// JSON it documents; the still frames drew no scene. A report, never a gate on speed.
TEST_F(ViewerCli, BenchViewerPrintsRatiosFirstAndWritesItsJson) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    const CliResult r = run("env -u DISPLAY -u WAYLAND_DISPLAY " + lampa() + " bench --viewer " + room() +
                            " --size 160x90 --frames 2 --warmup 1 --json " + path("viewer.json"));
    ASSERT_EQ(r.status, 0) << r.output;
    const size_t head = r.output.find("lampa bench --viewer: "), ratio = r.output.find("move/scene"),
                 scene = r.output.find("  scene ");
    ASSERT_NE(head, std::string::npos) << r.output;
    EXPECT_LT(head, ratio) << r.output;
    EXPECT_LT(ratio, scene) << r.output;
    EXPECT_NE(r.output.find("display Xvfb :"), std::string::npos) << r.output;
    std::ifstream in(path("viewer.json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["schema"], "lampa-bench-viewer/1");
    EXPECT_EQ(j["width"], 160);
    EXPECT_EQ(j["height"], 90);
    for (const char* k : {"scene_only", "move", "panels", "still"}) {
        EXPECT_GT(j[k]["median_ms"].get<double>(), 0) << k;
        EXPECT_EQ(j[k]["block_ms"].size(), j["blocks"].get<size_t>()) << k;
    }
    EXPECT_GT(j["move_over_scene"].get<double>(), 0);
    EXPECT_EQ(j["still_draws"]["scene"], 0);
    EXPECT_EQ(j["still_draws"]["frames"], 2 * j["blocks"].get<int>());
    const CliResult two = run(lampa() + " bench --viewer " + room() + " " + room());
    EXPECT_EQ(two.status, 2) << two.output;
}

TEST_F(ViewerCli, BadStateFileIsAnInputError) {
    const CliResult r = run("echo '{\"lampa_state\": 9}' > " + path("bad.json") + " && " + lampa() + " view " + room() +
                            " --state " + path("bad.json") + " --frames 1");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("bad.json: lampa_state"), std::string::npos) << r.output;
}

TEST_F(ViewerCli, SelfTestHasNoValidationMessagesAndEndsWhereItStarted) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    const CliResult v = runViewer(room() + " --size 320x180 --frames 3 --self-test --screenshot " + path("self.png"),
                                  "LAMPA_VALIDATION=1");
    ASSERT_EQ(v.status, 0) << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("view self-test:"), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("333x277"), std::string::npos) << "the window was resized: " << v.output;
    const CliResult r = run(lampa() + " render " + room() + " --size 320x180 -q -o " + path("render.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    expectSamePixels(path("self.png"), path("render.png"));
}

// The explain panel (tools/viewer/explain_panel.h): the self-test picks the centre pixel, then turns lighting
// off and on again; the panel explains the pixel at each state, and each written value is the pixel `lampa
// render` writes for that state (the start state; the saved state with lighting off).
TEST_F(ViewerCli, ExplainPanelFollowsTheStateAndEqualsRender) {
    if (!haveXvfb()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_specular_shininess.gltf";
    const CliResult v = runViewer(scene + " --size 320x180 --frames 3 --self-test --screenshot " + path("self.png"),
                                  "LAMPA_VALIDATION=1");
    ASSERT_EQ(v.status, 0) << v.output;
    std::vector<std::array<int, 4>> written;
    for (size_t at = v.output.find("lampa: view: explain "); at != std::string::npos;
         at = v.output.find("lampa: view: explain ", at + 1)) {
        int x = 0, y = 0, w = 0, h = 0;
        std::array<int, 4> c{};
        ASSERT_EQ(std::sscanf(v.output.c_str() + at, "lampa: view: explain %d,%d (%dx%d): written %d,%d,%d,%d", &x, &y,
                              &w, &h, &c[0], &c[1], &c[2], &c[3]),
                  8)
            << v.output;
        EXPECT_EQ(x, 160);
        EXPECT_EQ(y, 90);
        written.push_back(c);
    }
    ASSERT_EQ(written.size(), 3u) << "start, lighting off, start again:\n" << v.output;
    const CliResult r = run(lampa() + " render " + scene + " --size 320x180 -q -o " + path("render.png"));
    ASSERT_EQ(r.status, 0) << r.output;
    const Image start = readPng(path("render.png"));
    const uint8_t* p = start.pixel(160, 90);
    EXPECT_EQ(written[0], (std::array<int, 4>{p[0], p[1], p[2], p[3]}));
    EXPECT_EQ(written[2], written[0]);
    nlohmann::json state = readStateFile(path("self.json"));
    state["gl"]["lighting"] = false;
    writeStateFile(path("off.json"), state);
    const CliResult o = run(lampa() + " render " + scene + " --state " + path("off.json") + " -q -o " + path("off.png"));
    ASSERT_EQ(o.status, 0) << o.output;
    const Image off = readPng(path("off.png"));
    const uint8_t* q = off.pixel(160, 90);
    EXPECT_EQ(written[1], (std::array<int, 4>{q[0], q[1], q[2], q[3]}));
    EXPECT_NE(written[1], written[0]) << "the centre pixel should change with lighting off";
}

}  // namespace
}  // namespace lampa
