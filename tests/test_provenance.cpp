// One provenance set on every PNG lampa writes (issue 9 item 5; docs/ci.md "PNG provenance"): render,
// reference, compare's images, an image compare's diff and the viewer's screenshot carry the same keys for
// the same job, with the scene path as given (relative stays relative, an absolute one is made relative),
// the scene index, camera, size, background, and the state file with the SHA-256 of its bytes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "image/image.h"
#include "io/sha256.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using Text = std::map<std::string, std::string>;

Text textOf(const fs::path& png) {
    TextChunks chunks;
    readPng(png.string(), &chunks);
    Text t;
    for (const auto& [k, v] : chunks) {
        EXPECT_EQ(t.count(k), 0u) << png << ": key " << k << " twice";
        t[k] = v;
    }
    for (const auto& [k, v] : t)
        EXPECT_TRUE(v.empty() || v[0] != '/') << png << ": " << k << " = " << v << " is a machine's absolute path";
    return t;
}

std::string fileSha256(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return sha256Hex(bytes);
}

class Provenance : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-prov-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }
    // `lampa ARGS` run from the source folder, so that scene paths can be given relative.
    test::CommandResult lampaInSource(const std::string& args) const {
        return test::runCommand("cd " + std::string(LAMPA_SOURCE_DIR) + " && " + LAMPA_BINARY + " " + args);
    }
    std::string out(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

// The job's keys, equal on every image of the same job.
void expectJob(const Text& t, const std::string& what, const std::string& size) {
    EXPECT_EQ(t.at("Software").rfind("lampa ", 0), 0u) << what;
    EXPECT_EQ(t.count("Renderer"), 1u) << what;
    EXPECT_EQ(t.count("Source") ? t.at("Source") : "", "scenes/demo_cull.gltf") << what;
    EXPECT_EQ(t.count("Scene index") ? t.at("Scene index") : "", "2") << what;
    EXPECT_EQ(t.count("Camera") ? t.at("Camera") : "", "main") << what;
    EXPECT_EQ(t.count("Size") ? t.at("Size") : "", size) << what;
    EXPECT_EQ(t.count("Background") ? t.at("Background") : "", "0.25,0.5,0,1") << what;
}

TEST_F(Provenance, RenderReferenceAndCompareWriteTheOneSet) {
    const std::string job = "scenes/demo_cull.gltf --scene 2 --size 48x32 --background 0.25,0.5,0,1";
    ASSERT_EQ(lampaInSource("render " + job + " -o " + out("r.png")).status, 0);
    ASSERT_EQ(lampaInSource("reference " + job + " -o " + out("g.png")).status, 0);
    const Text render = textOf(dir_ / "r.png"), ref = textOf(dir_ / "g.png");
    expectJob(render, "render", "48x32");
    expectJob(ref, "reference", "48x32");
    EXPECT_EQ(render.at("Renderer"), "lampa render (Vulkan)");
    EXPECT_EQ(render.count("Device") + render.count("Driver"), 2u);
    EXPECT_EQ(ref.count("GL_RENDERER") + ref.count("GL_VERSION"), 2u);
    EXPECT_EQ(ref.at("Renderer").rfind("lampa reference (osmesa, convention gl)", 0), 0u) << ref.at("Renderer");

    // compare's case images: lampa's, both references, both heat maps (named as compare's).
    const test::CommandResult c = lampaInSource("compare " + job + " --out " + out("cmp"));
    ASSERT_EQ(c.status, 0) << c.output;
    int images = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / "cmp")) {
        if (e.path().extension() != ".png") continue;
        ++images;
        const Text t = textOf(e.path());
        expectJob(t, e.path().filename().string(), "48x32");
        const bool diff = e.path().filename().string().rfind("diff-", 0) == 0;
        EXPECT_EQ(t.at("Renderer").rfind("lampa compare (diff", 0) == 0, diff) << e.path() << ": " << t.at("Renderer");
    }
    EXPECT_EQ(images, 5);

    // An image compare's heat map names both images, relative as given.
    const test::CommandResult d =
        test::runCommand("cd " + dir_.string() + " && " + LAMPA_BINARY + " compare r.png g.png --diff d.png");
    ASSERT_EQ(d.status, 0) << d.output;
    EXPECT_EQ(textOf(dir_ / "d.png").at("Source"), "r.png vs g.png");
}

TEST_F(Provenance, AbsoluteScenePathIsMadeRelative) {
    const std::string scene = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_cull.gltf";
    ASSERT_EQ(lampaInSource("render " + scene + " --scene 2 --size 16x16 -o " + out("a.png")).status, 0);
    EXPECT_EQ(textOf(dir_ / "a.png").at("Source"), "scenes/demo_cull.gltf");
}

TEST_F(Provenance, StateFileAndItsDigest) {
    const std::string state = "docs/example-state.json";
    ASSERT_EQ(lampaInSource("render scenes/room.gltf --state " + state + " --size 32x18 -o " + out("s.png")).status, 0);
    const Text t = textOf(dir_ / "s.png");
    EXPECT_EQ(t.count("State file") ? t.at("State file") : "", state);
    const std::string digest = fileSha256(fs::path(LAMPA_SOURCE_DIR) / state);
    EXPECT_EQ(t.count("State SHA-256") ? t.at("State SHA-256") : "", digest);
    EXPECT_EQ(t.at("Size"), "32x18");
}

// The viewer's screenshot: the same set, with the state file written beside it and its digest.
TEST_F(Provenance, ViewerScreenshot) {
    if (test::runCommand("command -v Xvfb").status != 0) {
        if (test::underCi()) FAIL() << "Xvfb is missing (tools/setup.sh installs it)";
        GTEST_SKIP() << "skipped: Xvfb not installed";
    }
    test::CommandResult v;
    for (int attempt = 0; attempt < 3; ++attempt) {  // Xvfb can fail to start on a loaded machine
        v = test::runCommand("cd " + std::string(LAMPA_SOURCE_DIR) + " && " + test::withXvfb("640x480x24") +
                             LAMPA_BINARY + " view scenes/demo_cull.gltf --scene 2 --size 48x32 --frames 2" +
                             " --screenshot " + out("v.png"));
        if (v.output.find("Xvfb failed to start") == std::string::npos) break;
    }
    ASSERT_EQ(v.status, 0) << v.output;
    const Text t = textOf(dir_ / "v.png");
    EXPECT_EQ(t.at("Renderer"), "lampa view (Vulkan)");
    EXPECT_EQ(t.at("Source"), "scenes/demo_cull.gltf");
    EXPECT_EQ(t.at("Scene index"), "2");
    EXPECT_EQ(t.at("Size"), "48x32");
    EXPECT_EQ(t.count("Background"), 1u);
    ASSERT_EQ(t.count("State file"), 1u);
    const fs::path statePath = fs::path(LAMPA_SOURCE_DIR) / t.at("State file");
    EXPECT_EQ(fs::canonical(statePath), fs::canonical(dir_ / "v.json")) << t.at("State file");
    EXPECT_EQ(t.at("State SHA-256"), fileSha256(dir_ / "v.json"));
}

// SHA-256 itself: FIPS 180-4's examples and the padding edges.
TEST(Sha256, KnownDigests) {
    EXPECT_EQ(sha256Hex(std::string("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex(std::string("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256Hex(std::string("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace lampa
