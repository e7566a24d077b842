// The `lampa render` command as a user runs it: exit codes, messages, no stale output, provenance chunks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "image/image.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

using test::runLampa;
using CliResult = test::CommandResult;

class RenderCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-render-cli-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string room() const { return std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf"; }
    fs::path dir_;
};

TEST_F(RenderCli, RendersTheRoomWithProvenance) {
    const CliResult r = runLampa("render " + room() + " -o " + path("room.png") + " --size 160x90 --camera door");
    ASSERT_EQ(r.status, 0) << r.output;
    TextChunks text;
    const Image img = readPng(path("room.png"), &text);
    EXPECT_EQ(img.width, 160);
    EXPECT_EQ(img.height, 90);
    std::string device, camera;
    for (const auto& [k, v] : text) {
        if (k == "Device") device = v;
        if (k == "Camera") camera = v;
    }
    EXPECT_FALSE(device.empty());
    EXPECT_EQ(camera, "door");
    // The image is not empty: the room is lit.
    int lit = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) lit += (img.rgba[i] + img.rgba[i + 1] + img.rgba[i + 2]) > 60;
    EXPECT_GT(lit, 160 * 90 / 2);
}

// Small things a user meets: a misspelt option is answered with the right one; a non-PNG name is warned about
// (the file is a PNG); a README given as a scene says it is no glTF; --state and --camera says which wins.
TEST_F(RenderCli, HelpfulMessagesForCommonSlips) {
    const CliResult misspelt = runLampa("render " + room() + " -o " + path("a.png") + " --sise 8x8");
    EXPECT_EQ(misspelt.status, 2);
    EXPECT_NE(misspelt.output.find("(did you mean --size?)"), std::string::npos) << misspelt.output;
    const CliResult jpg = runLampa("render " + room() + " -o " + path("a.jpg") + " --size 8x8");
    EXPECT_EQ(jpg.status, 0) << jpg.output;
    EXPECT_NE(jpg.output.find("warning: -o " + path("a.jpg") + ": lampa writes PNG"), std::string::npos) << jpg.output;
    EXPECT_NO_THROW(readPng(path("a.jpg")));
    const CliResult png = runLampa("reference " + room() + " -o " + path("b.PNG") + " --size 8x8");
    EXPECT_EQ(png.output.find("warning"), std::string::npos) << png.output;
    const std::string readme = std::string(LAMPA_SOURCE_DIR) + "/README.md";
    const CliResult notGltf = runLampa("render " + readme + " -o " + path("c.png"));
    EXPECT_EQ(notGltf.status, 2);
    EXPECT_NE(notGltf.output.find(readme + ": not a glTF file"), std::string::npos) << notGltf.output;
    const std::string state = std::string(LAMPA_SOURCE_DIR) + "/docs/example-state.json";
    const CliResult both = runLampa("render " + room() + " -o " + path("d.png") + " --state " + state + " --camera door");
    EXPECT_EQ(both.status, 0) << both.output;
    EXPECT_NE(both.output.find("warning: --state and --camera: the state file's camera is used"), std::string::npos)
        << both.output;
}

TEST_F(RenderCli, MissingSceneIsExitTwoNamingTheFileAndLeavesTheOutputAsItWas) {
    const std::string out = path("earlier.png");
    std::ofstream(out) << "old";
    const CliResult r = runLampa("render " + path("nope.gltf") + " -o " + out);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("nope.gltf"), std::string::npos) << r.output;
    std::ifstream in(out);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "old") << "a failed run must leave the output path as it was";
}

TEST_F(RenderCli, BadInputNamesTheObject) {
    const std::string scene = path("bad.gltf");
    std::ofstream(scene) << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":3}]})";
    const CliResult r = runLampa("render " + scene + " -o " + path("bad.png"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("bad.gltf"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("nodes[0]"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("bad.png")));
}

TEST_F(RenderCli, UsageErrorsAreExitTwo) {
    EXPECT_EQ(runLampa("render " + room() + " -o " + path("a.png") + " --size 0x10").status, 2);
    EXPECT_EQ(runLampa("render " + room() + " -o " + path("a.png") + " --camera nosuchcamera").status, 2);
    EXPECT_EQ(runLampa("render " + room()).status, 2);  // -o is required
    EXPECT_EQ(runLampa("frobnicate").status, 2);
    EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(RenderCli, UnwritableOutputIsExitFour) {
    std::ofstream(path("file")) << "a file, not a folder";
    const CliResult r = runLampa("render " + room() + " -o " + path("file/a.png") + " --size 32x32");
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_NE(r.output.find("file/a.png"), std::string::npos) << r.output;
}

// One rule for missing output folders in every command (issue 23 item 1): they are made, as compare --out's.
TEST_F(RenderCli, MissingOutputFoldersAreMade) {
    const CliResult r = runLampa("render " + room() + " -o " + path("no/such/dir/a.png") + " --size 32x32");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(path("no/such/dir/a.png")));
    const CliResult all = runLampa("render " + room() + " --camera all -o " + path("shots/room.png") + " --size 32x32");
    EXPECT_EQ(all.status, 0) << all.output;
    EXPECT_TRUE(fs::is_regular_file(path("shots/room-door.png"))) << all.output;
}

TEST_F(RenderCli, HelpAndVersion) {
    EXPECT_EQ(runLampa("--version").status, 0);
    const CliResult h = runLampa("render --help");
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.output.find("--camera"), std::string::npos);
}

}  // namespace
}  // namespace lampa
