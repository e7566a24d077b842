// The CI contract of lampa compare (docs/ci.md): goldens, exit codes, shards, JUnit, the JSON keys.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using test::runLampa;

Image blank(int w, int h) {
    Image i;
    i.width = w;
    i.height = h;
    i.rgba.assign(size_t(w) * size_t(h) * 4, 0);
    return i;
}

class CompareCi : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa_test_ci_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& n) const { return (dir_ / n).string(); }
    static std::string scene(const char* n) { return std::string(LAMPA_SOURCE_DIR) + "/scenes/" + n; }
    nlohmann::json results(const std::string& out) const {
        std::ifstream in(path(out) + "/results.json");
        return nlohmann::json::parse(in);
    }
    std::string suite(const std::string& extra) const {
        return "compare " + scene("demo_cull.gltf") + " " + scene("demo_diffuse.gltf") + " --scene all --size 48x32 " +
               extra;
    }
    fs::path dir_;
};

TEST_F(CompareCi, GoldenRoundTripMissingChangedAndResized) {
    auto r = runLampa(suite("--golden " + path("g") + " --update-golden --out " + path("o1")));
    ASSERT_EQ(r.status, 0) << r.output;
    // demo_cull has four scenes: every one is a case now.
    for (int s = 0; s < 4; ++s)
        EXPECT_TRUE(fs::exists(path("g/demo_cull-s" + std::to_string(s) + "-main.png"))) << s;
    EXPECT_NE(r.output.find("[golden new]"), std::string::npos) << r.output;
    r = runLampa(suite("--golden " + path("g") + " --update-golden --out " + path("o1b")));
    EXPECT_NE(r.output.find("[golden unchanged]"), std::string::npos) << r.output;
    r = runLampa(suite("--golden " + path("g") + " --out " + path("o2") + " --junit " + path("j.xml")));
    ASSERT_EQ(r.status, 0) << r.output;

    // One pixel changed: a failure naming the worst pixel and the count, in the output and in JUnit.
    const std::string g = path("g/demo_diffuse-s0-main.png");
    Image img = readPng(g);
    img.rgba[(5 * img.width + 7) * 4] ^= 0x40;
    writePng(g, img);
    r = runLampa(suite("--golden " + path("g") + " --out " + path("o3") + " --junit " + path("j3.xml")));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("1 pixels over tolerance 0"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("at (7,5)"), std::string::npos) << r.output;
    std::ifstream jx(path("j3.xml"));
    const std::string junit((std::istreambuf_iterator<char>(jx)), {});
    EXPECT_NE(junit.find("<failure message=\"1 pixels over tolerance 0"), std::string::npos) << junit;
    EXPECT_NE(junit.find("tests=\"5\" failures=\"1\" errors=\"0\""), std::string::npos) << junit;
    const nlohmann::json j = results("o3");
    EXPECT_EQ(j["schemaVersion"], 2);
    EXPECT_EQ(j["summary"]["fail"], 1);
    EXPECT_EQ(j["cases"][0]["name"], "demo_diffuse-s0-main");
    EXPECT_EQ(j["cases"][0]["vsGolden"]["maxDelta"]["any"]["x"], 7);
    EXPECT_TRUE(j["cases"][0]["vsVulkan"].is_null());
    // Tolerating it at the fail level but not the warn level: a warning, exit 0.
    r = runLampa(suite("--golden " + path("g") + " --out " + path("o3w") + " --max-fraction 50% --warn-fraction 0"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("1 warn"), std::string::npos) << r.output;

    // Missing: a failure that names the file. Another size: exit 5.
    fs::remove(g);
    r = runLampa(suite("--golden " + path("g") + " --out " + path("o4")));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(g + " is missing"), std::string::npos) << r.output;
    writePng(g, blank(4, 4));
    r = runLampa(suite("--golden " + path("g") + " --out " + path("o5")));
    EXPECT_EQ(r.status, 5) << r.output;
    // An orphan is listed, not removed.
    fs::copy_file(g, path("g/gone-s0-main.png"));
    r = runLampa(suite("--golden " + path("g") + " --update-golden --out " + path("o6")));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("[golden changed]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("orphaned golden (no case names it; not removed): " + path("g/gone-s0-main.png")),
              std::string::npos) << r.output;
}

TEST_F(CompareCi, AnErrorCaseExitsTwoWithFixedKeys) {
    const auto r = runLampa("compare " + scene("demo_diffuse.gltf") + " " + path("missing.gltf") +
                            " --size 32x32 --golden " + path("g") + " --update-golden --out " + path("o"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("error cases (exit 2):"), std::string::npos) << r.output;
    const nlohmann::json j = results("o");
    const nlohmann::json& e = j["cases"][0];
    EXPECT_EQ(e["status"], "error");
    EXPECT_EQ(e["name"], "missing-sx-load");
    EXPECT_TRUE(e["camera"].is_null());
    EXPECT_TRUE(e["cameraIndex"].is_null());
    EXPECT_TRUE(e["width"].is_null());
    // Fixed keys: the error case has exactly the keys of a passing case.
    std::set<std::string> ka, kb;
    for (auto& [k, v] : e.items()) ka.insert(k);
    for (auto& [k, v] : j["cases"][1].items()) kb.insert(k);
    EXPECT_EQ(ka, kb);
}

TEST_F(CompareCi, ShardsSplitTheSortedCaseListDisjointly) {
    ASSERT_EQ(runLampa(suite("--golden " + path("g") + " --update-golden --out " + path("all"))).status, 0);
    std::multiset<std::string> seen;
    for (int k = 1; k <= 3; ++k) {
        const std::string out = "s" + std::to_string(k);
        const auto r = runLampa(suite("--golden " + path("g") + " --shard " + std::to_string(k) + "/3 --out " + path(out)));
        ASSERT_EQ(r.status, 0) << r.output;
        const nlohmann::json j = results(out);
        EXPECT_EQ(j["shard"]["totalCases"], 5);
        for (const auto& c : j["cases"]) seen.insert(c["name"].get<std::string>());
    }
    std::multiset<std::string> all;
    const nlohmann::json unsharded = results("all");
    for (const auto& c : unsharded["cases"]) all.insert(c["name"].get<std::string>());
    EXPECT_EQ(seen, all);
    EXPECT_EQ(runLampa(suite("--golden " + path("g") + " --shard 4/3 --out " + path("x"))).status, 2);
}

TEST_F(CompareCi, JunitValidatesAgainstTheJenkinsSchema) {
    fs::create_directories(path("g"));  // empty: every case fails (missing golden)
    ASSERT_EQ(runLampa(suite("--golden " + path("g") + " --out " + path("o") + " --junit " + path("j.xml"))).status, 1);
    if (std::system("command -v xmllint >/dev/null 2>&1") != 0) {
        if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "xmllint missing under CI=true";
        GTEST_SKIP() << "xmllint missing (apt-get install libxml2-utils; tools/setup.sh installs it)";
    }
    const auto v = test::runCommand("xmllint --noout --schema " + std::string(LAMPA_SOURCE_DIR) + "/tests/junit.xsd " +
                                    path("j.xml"));
    EXPECT_EQ(v.status, 0) << v.output;
}

TEST_F(CompareCi, JsonToStdoutAndPercentages) {
    const Image a = blank(8, 8);
    writePng(path("a.png"), a);
    const auto r = test::runCommand("{ " + std::string(LAMPA_BINARY) + " compare " + path("a.png") + " " + path("a.png") +
                                    " --max-fraction 50% --json - 2>/dev/null; }");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists("-"));
    const nlohmann::json j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["status"], "pass");
    EXPECT_EQ(j["maxFraction"], 0.5);
    EXPECT_TRUE(j["maxDelta"]["any"]["x"].is_null());
}

}  // namespace
}  // namespace lampa
