// The CI contract of lampa compare (docs/ci.md): goldens, exit codes, shards, JUnit, the JSON keys.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <vector>
#include <iterator>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compare/compare_results.h"
#include "compare/junit_xml.h"
#include "image/image.h"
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

// A shell word for any bytes (quotes, blanks, bytes that are not UTF-8).
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Fake shards for the merge's checks: a hand-written results.json as lampa writes it (golden mode, every key)
// and tiny PNGs, no render. One case drawing `image` (relative to its shard folder), of w x h pixels.
nlohmann::json fakeCase(const std::string& name, const std::string& image, int w = 2, int h = 2) {
    nlohmann::json c = nlohmann::json::object();
    for (const char* k : {"camera", "cameraIndex", "float", "frame", "glVsSnapshot", "glVsVulkanReference", "golden",
                          "goldenUpdate", "importedScene", "message", "snapshotTieRule", "tieRule", "tieRulePixels",
                          "traceCall", "vsGl", "vsGolden", "vsSnapshot", "vsVulkan", "coverage", "approximate"})
        c[k] = nullptr;
    c["name"] = name;
    c["scene"] = name + ".gltf";
    c["sceneIndex"] = 0;
    c["status"] = "pass";
    c["sizeMismatch"] = false;
    c["width"] = w;
    c["height"] = h;
    c["validationMessages"] = 0;
    c["timingsMs"] = {{"lampa", nullptr}, {"referenceGl", nullptr}, {"referenceVulkan", nullptr}};
    c["images"] = nlohmann::json::object();
    for (const char* k : {"lampa", "referenceGl", "referenceVulkan", "diffGl", "diffVulkan", "diffGolden", "snapshot",
                          "diffSnapshot"})
        c["images"][k] = nullptr;
    c["images"]["lampa"] = image;
    return c;
}

// Shard K/N of a run of `total` cases, at --size 2x2.
nlohmann::json fakeShard(size_t k, size_t n, size_t total, const std::vector<nlohmann::json>& cases) {
    return {{"schemaVersion", 3},
            {"tool", "lampa compare"},
            {"lampaVersion", "0.1.0"},
            {"mode", "golden"},
            {"device", {{"vulkan", "v"}, {"vulkanDriver", "d"}, {"reference", nullptr}, {"GL_RENDERER", nullptr},
                        {"GL_VERSION", nullptr}}},
            {"convention", nullptr},
            {"goldenDir", "goldens"},
            {"trace", nullptr},
            {"snapshotter", nullptr},
            {"coverage", nullptr},
            {"skipUnsupported", false},
            {"tolerance", 0},
            {"maxFraction", 0.0},
            {"warnTolerance", 0},
            {"warnFraction", 0.0},
            {"size", {{"width", 2}, {"height", 2}}},
            {"background", nullptr},
            {"float", false},
            {"shard", {{"index", k}, {"count", n}, {"totalCases", total}}},
            {"summary", {{"cases", cases.size()}, {"pass", cases.size()}, {"warn", 0}, {"fail", 0}, {"error", 0},
                         {"approximate", 0}}},
            {"cases", cases}};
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
    // A shard folder: its results.json, and a PNG of each case's size at each image path it names.
    void writeShard(const std::string& name, const nlohmann::json& doc) const {
        fs::create_directories(path(name));
        std::ofstream(path(name) + "/results.json") << doc.dump(1);
        for (const auto& c : doc["cases"])
            for (const auto& [k, v] : c["images"].items()) {
                if (v.is_null()) continue;
                const fs::path f = fs::path(path(name)) / v.get<std::string>();
                fs::create_directories(f.parent_path());
                if (!fs::exists(fs::symlink_status(f))) writePng(f.string(), blank(c["width"], c["height"]));
            }
    }
    // `lampa compare --merge` of the named shard folders into `out`.
    test::CommandResult merge(const std::vector<std::string>& shards, const std::string& out,
                              const std::string& extra = "") const {
        std::string args;
        for (const std::string& s : shards) args += " " + quoted(path(s));
        return runLampa("compare --merge" + args + " --out " + quoted(path(out)) + " " + extra);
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
    EXPECT_EQ(j["schemaVersion"], 3);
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
    // Orphans are not removed: one line says how many (issue 23: 38 lines for one scene before), --verbose lists
    // each; -q leaves out the passing cases and the summary.
    fs::copy_file(g, path("g/gone-s0-main.png"));
    fs::copy_file(g, path("g/gone-s1-main.png"));
    r = runLampa(suite("--golden " + path("g") + " --update-golden --out " + path("o6")));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("[golden changed]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("2 goldens in " + path("g") + " name no case of this run (not removed; --verbose lists them)"),
              std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("orphaned golden (no case names it"), std::string::npos) << r.output;
    r = runLampa(suite("--golden " + path("g") + " --verbose --out " + path("o7")));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("orphaned golden (no case names it; not removed): " + path("g/gone-s0-main.png")),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("orphaned golden (no case names it; not removed): " + path("g/gone-s1-main.png")),
              std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(path("g/gone-s0-main.png")));
    r = runLampa(suite("--golden " + path("g") + " -q --out " + path("o8")));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, "") << "-q: nothing for a run that passed";
}

// --out holds only the latest run (issue 23 item 3): a run into a folder holding an earlier one replaces it whole
// (no junit.xml or case folder of the earlier run left beside the new results.json); a failed run leaves the
// earlier one as it was; an input inside that folder is refused; a folder of other files is written into.
TEST_F(CompareCi, OutHoldsOnlyTheLatestRun) {
    const std::string out = path("out");
    auto r = runLampa("compare " + scene("demo_cull.gltf") + " " + scene("demo_diffuse.gltf") + " --size 48x32 --out " +
                      out + " --junit " + out + "/junit.xml -q");
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(fs::exists(path("out/junit.xml")));
    ASSERT_TRUE(fs::is_directory(path("out/demo_cull-s0-main")));
    r = runLampa("compare " + scene("demo_diffuse.gltf") + " --size 48x32 --out " + out + " -q");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(path("out/junit.xml"))) << "the earlier run's junit.xml stayed";
    EXPECT_FALSE(fs::exists(path("out/demo_cull-s0-main"))) << "the earlier run's case stayed";
    EXPECT_TRUE(fs::is_regular_file(path("out/demo_diffuse-s0-main/lampa.png")));
    EXPECT_EQ(results("out")["cases"].size(), 1u);
    for (const auto& e : fs::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find(".lampa-"), std::string::npos) << "left behind: " << e.path();
    // A run that fails (its --junit cannot be written) leaves the earlier run as it was.
    std::ofstream(path("file")) << "a file, not a folder";
    const std::string before = test::fileText(path("out/results.json"));
    r = runLampa("compare " + scene("demo_cull.gltf") + " --size 48x32 --out " + out + " --junit " + path("file/j.xml"));
    EXPECT_EQ(r.status, 4) << r.output;
    EXPECT_EQ(test::fileText(path("out/results.json")), before);
    // An input inside the folder the run would replace is refused before any work.
    fs::copy_file(scene("demo_diffuse.gltf"), path("out/copy.gltf"));
    r = runLampa("compare " + path("out/copy.gltf") + " --out " + out);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("which holds an earlier run that this one replaces whole"), std::string::npos) << r.output;
    // A folder without results.json is not a run's: its files stay.
    fs::create_directories(path("mine"));
    std::ofstream(path("mine/notes.txt")) << "mine";
    r = runLampa("compare " + scene("demo_diffuse.gltf") + " --size 48x32 --out " + path("mine") + " -q");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(test::fileText(path("mine/notes.txt")), "mine");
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

using test::fileText;

// results.json without timings (the only thing a merge may not reproduce), as JSON.
nlohmann::json withoutTimings(nlohmann::json j) {
    for (auto& c : j["cases"]) c["timingsMs"] = nullptr;
    return j;
}

// `text` with every span from `start` up to (not including) the first of `stops` removed (std::regex is far
// too slow on a report).
std::string withoutSpans(const std::string& text, const std::string& start, const std::string& stops) {
    std::string out;
    size_t at = 0;
    for (size_t s; (s = text.find(start, at)) != std::string::npos;) {
        out.append(text, at, s - at);
        const size_t e = text.find_first_of(stops, s + start.size());
        at = e == std::string::npos ? text.size() : e;
    }
    return out + text.substr(at);
}

std::set<std::string> filesUnder(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out.insert(e.path().lexically_relative(dir).generic_string());
    return out;
}

TEST_F(CompareCi, MergedShardsEqualAnUnshardedRun) {
    // A missing scene too: its error case must survive the merge.
    const std::string cases = suite(path("missing.gltf") + " ");
    ASSERT_EQ(runLampa(cases + "--out " + path("all") + " --junit " + path("all.xml")).status, 2);
    for (int k = 0; k < 3; ++k) {  // separate processes, as on three runners; K from a Kubernetes index
        const auto r = test::runCommand("JOB_COMPLETION_INDEX=" + std::to_string(k) + " " + std::string(LAMPA_BINARY) +
                                        " " + cases + "--shard-count 3 --out " + path("s" + std::to_string(k + 1)));
        EXPECT_TRUE(r.status == 0 || r.status == 2) << r.output;
        EXPECT_EQ(results("s" + std::to_string(k + 1))["shard"]["index"], k + 1);
    }
    const auto m = runLampa("compare --merge " + path("s1") + " " + path("s2") + " " + path("s3") + " --out " +
                            path("merged") + " --junit " + path("merged.xml"));
    EXPECT_EQ(m.status, 2) << m.output;  // the run's exit code: an error case
    EXPECT_EQ(withoutTimings(results("merged")), withoutTimings(results("all")));
    // time="..." attributes: the closing quote is the first '"' after the opening one.
    EXPECT_EQ(withoutSpans(fileText(path("merged.xml")), "time=\"", "\""),
              withoutSpans(fileText(path("all.xml")), "time=\"", "\""));
    EXPECT_EQ(withoutSpans(fileText(path("merged/report.html")), "timings:", "\n<"),
              withoutSpans(fileText(path("all/report.html")), "timings:", "\n<"));
    EXPECT_EQ(filesUnder(path("merged")), filesUnder(path("all")));
    EXPECT_EQ(fileText(path("merged/demo_cull-s2-main/lampa.png")), fileText(path("all/demo_cull-s2-main/lampa.png")));

    // Refused, naming what is wrong; nothing written.
    const auto missing = runLampa("compare --merge " + path("s1") + " " + path("s3") + " --out " + path("m2"));
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.output.find("shard 2/3 is missing"), std::string::npos) << missing.output;
    const auto twice = runLampa("compare --merge " + path("s1") + " " + path("s1") + " --out " + path("m3"));
    EXPECT_EQ(twice.status, 2);
    EXPECT_NE(twice.output.find("is also"), std::string::npos) << twice.output;
    const int t2 = runLampa(cases + "--tolerance 3 --shard 2/3 --out " + path("t2")).status;
    ASSERT_TRUE(t2 == 0 || t2 == 2) << t2;
    const auto other = runLampa("compare --merge " + path("s1") + " " + path("t2") + " " + path("s3") + " --out " + path("m4"));
    EXPECT_EQ(other.status, 2);
    EXPECT_NE(other.output.find("another run"), std::string::npos) << other.output;
    for (const char* m : {"m2", "m3", "m4"}) EXPECT_FALSE(fs::exists(path(m) + "/results.json")) << m;
    EXPECT_EQ(runLampa(cases + "--shard-count 3 --out " + path("x")).status, 2);  // no JOB_COMPLETION_INDEX
}

// The fake shards merge (the control for the refusals below): two cases, their images copied, --out made.
TEST_F(CompareCi, FakeShardsMerge) {
    writeShard("s1", fakeShard(1, 2, 2, {fakeCase("a", "a/lampa.png")}));
    writeShard("s2", fakeShard(2, 2, 2, {fakeCase("b", "b/lampa.png")}));
    const auto m = merge({"s1", "s2"}, "out", "--junit " + quoted(path("out/junit.xml")));
    ASSERT_EQ(m.status, 0) << m.output;
    EXPECT_EQ(filesUnder(path("out")),
              (std::set<std::string>{"a/lampa.png", "b/lampa.png", "junit.xml", "report.html", "results.json"}));
    EXPECT_EQ(results("out")["size"], (nlohmann::json{{"width", 2}, {"height", 2}}));
}

// Trace mode: a case's imported frame is a .gltf and the .bin it names beside it; the merge copies both, so
// the merged scene loads (it copied the .gltf alone).
TEST_F(CompareCi, MergeCopiesAnImportedScenesBuffer) {
    nlohmann::json a = fakeCase("a", "a/lampa.png");
    a["importedScene"] = "a/p-f0.gltf";
    writeShard("s1", fakeShard(1, 1, 1, {a}));
    std::ofstream(path("s1/a/p-f0.gltf")) << "{}";
    std::ofstream(path("s1/a/p-f0.bin")) << "buffer";
    const auto m = merge({"s1"}, "out");
    ASSERT_EQ(m.status, 0) << m.output;
    EXPECT_EQ(filesUnder(path("out")), (std::set<std::string>{"a/lampa.png", "a/p-f0.gltf", "a/p-f0.bin", "report.html",
                                                              "results.json"}));
    // The buffer is checked as every file of a case: a symbolic link is refused.
    fs::remove(path("s1/a/p-f0.bin"));
    fs::create_symlink("/etc/hostname", path("s1/a/p-f0.bin"));
    const auto bad = merge({"s1"}, "out2");
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("symbolic link"), std::string::npos) << bad.output;
}

// An image is a plain file inside its shard folder: not a symbolic link (to a file inside or out), not
// reached through a linked folder, not a folder. Refused naming the shard's results.json, the case and the key.
TEST_F(CompareCi, MergeCopiesOnlyPlainFilesInsideTheShard) {
    writeShard("s2", fakeShard(2, 2, 2, {fakeCase("b", "b/lampa.png")}));
    std::ofstream(path("secret")) << "not for the report";
    const auto refused = [&](const std::function<void(const std::string&)>& make, const std::string& expected) {
        fs::remove_all(path("s1"));
        writeShard("s1", fakeShard(1, 2, 2, {fakeCase("a", "a/lampa.png")}));
        make(path("s1"));
        const auto m = merge({"s1", "s2"}, "out");
        EXPECT_EQ(m.status, 2) << m.output;
        EXPECT_NE(m.output.find(path("s1") + "/results.json: cases[0] (a): images.lampa: a/lampa.png" + expected),
                  std::string::npos) << m.output;
        EXPECT_FALSE(fs::exists(path("out"))) << expected;
    };
    refused([&](const std::string& s1) {
        fs::remove(s1 + "/a/lampa.png");
        fs::create_symlink(path("secret"), s1 + "/a/lampa.png");
    }, " is a symbolic link, not a plain file");
    refused([&](const std::string& s1) {  // a link inside the folder is still a link
        fs::rename(s1 + "/a/lampa.png", s1 + "/a/real.png");
        fs::create_symlink("real.png", s1 + "/a/lampa.png");
    }, " is a symbolic link, not a plain file");
    fs::create_directories(path("elsewhere"));
    refused([&](const std::string& s1) {
        fs::rename(s1 + "/a/lampa.png", path("elsewhere/lampa.png"));
        fs::remove(s1 + "/a");
        fs::create_directory_symlink(path("elsewhere"), s1 + "/a");
    }, " is " + fs::canonical(path("elsewhere")).string() + "/lampa.png, outside the shard's folder");
    refused([&](const std::string& s1) {
        fs::remove(s1 + "/a/lampa.png");
        fs::create_directory(s1 + "/a/lampa.png");
    }, " is a directory, not a plain file");
    refused([&](const std::string& s1) { fs::remove(s1 + "/a/lampa.png"); }, ": not in " + path("s1"));  // missing
}

// Shards of one run have one run's settings: a shard at another --size, tolerance or --float is another run,
// named with both files and the key; so is a case not drawn at the run's --size.
TEST_F(CompareCi, MergeRefusesShardsOfAnotherRunsSettings) {
    writeShard("s1", fakeShard(1, 2, 2, {fakeCase("a", "a/lampa.png")}));
    const auto refused = [&](nlohmann::json s2, const std::string& expected) {
        fs::remove_all(path("s2"));
        writeShard("s2", s2);
        const auto m = merge({"s1", "s2"}, "out");
        EXPECT_EQ(m.status, 2) << m.output;
        EXPECT_NE(m.output.find(expected), std::string::npos) << m.output;
        EXPECT_FALSE(fs::exists(path("out"))) << expected;
    };
    const std::string other = path("s2") + "/results.json: another run than " + path("s1") + "/results.json: ";
    nlohmann::json s2 = fakeShard(2, 2, 2, {fakeCase("b", "b/lampa.png", 4, 4)});
    s2["size"] = {{"width", 4}, {"height", 4}};
    refused(s2, other + "its \"size\" is {\"height\":4,\"width\":4}, there {\"height\":2,\"width\":2}");
    s2["size"] = nullptr;  // each scene's own size: still not the first shard's 2x2
    refused(s2, other + "its \"size\" is null");
    s2 = fakeShard(2, 2, 2, {fakeCase("b", "b/lampa.png")});
    s2["tolerance"] = 3;
    refused(s2, other + "its \"tolerance\" is 3, there 0");
    s2["tolerance"] = 0;
    s2["float"] = true;
    refused(s2, other + "its \"float\" is true, there false");
    s2["float"] = false;
    s2["background"] = {1, 0, 0, 1};
    refused(s2, other + "its \"background\" is [1,0,0,1], there null");
    refused(fakeShard(2, 2, 2, {fakeCase("b", "b/lampa.png", 4, 4)}),
            path("s2") + "/results.json: cases[0] (b): drawn at 4x4, the run's --size is 2x2");
}

// Every path of the merged run is one file: no image at results.json, report.html or the --junit file, none
// at another case's image, none where another needs a folder.
TEST_F(CompareCi, MergeRefusesImagePathsThatClash) {
    writeShard("s1", fakeShard(1, 2, 2, {fakeCase("a", "a/lampa.png")}));
    const auto refused = [&](const std::string& image, const std::string& expected, const std::string& extra = "") {
        fs::remove_all(path("s2"));
        writeShard("s2", fakeShard(2, 2, 2, {fakeCase("b", image)}));
        const auto m = merge({"s1", "s2"}, "out", extra);
        EXPECT_EQ(m.status, 2) << image << ": " << m.output;
        EXPECT_NE(m.output.find(path("s2") + "/results.json: cases[0] (b): images.lampa: " + expected),
                  std::string::npos) << m.output;
        EXPECT_FALSE(fs::exists(path("out"))) << image;
    };
    refused("results.json", "results.json is also the merged results.json");
    refused("report.html", "report.html is also the merged report.html");
    refused("./report.html", "./report.html is also the merged report.html");
    refused("ci/junit.xml", "ci/junit.xml is also the --junit file", "--junit " + quoted(path("out/ci/junit.xml")));
    refused("a/lampa.png", "a/lampa.png is also " + path("s1") + "/results.json: cases[0] (a): images.lampa");
    refused("a/lampa.png/x.png", "a/lampa.png/x.png needs a folder a/lampa.png, which is " + path("s1") +
                                     "/results.json: cases[0] (a): images.lampa");
}

// A merge that fails leaves nothing it made: no --out (nor its parents) after a refused input or a failed
// output, and a folder that was there before stays, with what it held.
TEST_F(CompareCi, AFailedMergeLeavesNothingBehind) {
    writeShard("s1", fakeShard(1, 2, 2, {fakeCase("a", "a/lampa.png")}));
    writeShard("s2", fakeShard(2, 2, 2, {fakeCase("b", "b/lampa.png")}));
    // Inputs fine, an output that cannot be written (its folder would be inside a file): exit 4 after --out was
    // made. (A missing folder is made: io/output_files.h.)
    std::ofstream(path("missing")) << "a file, not a folder";
    auto m = merge({"s1", "s2"}, "new/deep/out", "--junit " + quoted(path("missing/junit.xml")));
    EXPECT_EQ(m.status, 4) << m.output;
    EXPECT_FALSE(fs::exists(path("new"))) << m.output;
    m = merge({"s1"}, "new/deep/out");  // refused: shard 2/2 is missing
    EXPECT_EQ(m.status, 2) << m.output;
    EXPECT_FALSE(fs::exists(path("new"))) << m.output;
    // An --out that was there: case a's folder is made and its image written, then b's image path is a
    // folder (exit 4): a's folder goes again; the folder, its file and the empty folders that were there stay.
    fs::create_directories(path("kept/b/lampa.png"));
    std::ofstream(path("kept/note.txt")) << "mine";
    m = merge({"s1", "s2"}, "kept");
    EXPECT_EQ(m.status, 4) << m.output;
    EXPECT_NE(m.output.find("kept/b/lampa.png"), std::string::npos) << m.output;
    EXPECT_EQ(filesUnder(path("kept")), std::set<std::string>{"note.txt"});
    EXPECT_FALSE(fs::exists(path("kept/a")));
    EXPECT_TRUE(fs::is_directory(path("kept/b/lampa.png")));
}

// docs/ci.md's GitHub Actions matrix and Kubernetes Indexed Job: valid YAML, and their lampa commands run as
// written (build/lampa is this build; the scene glob is two demo scenes; goldens made first).
TEST_F(CompareCi, DocumentedCiJobs) {
    if (test::runCommand("python3 -c 'import yaml'").status != 0) {
        if (test::underCi()) FAIL() << "python3-yaml not installed (CI=true)";
        GTEST_SKIP() << "skipped: python3-yaml not installed";
    }
    const auto list = test::runCommand("python3 " + std::string(LAMPA_SOURCE_DIR) + "/tools/ci_contract/doc_commands.py " +
                                       std::string(LAMPA_SOURCE_DIR) + "/docs/ci.md");
    ASSERT_EQ(list.status, 0) << list.output;
    std::vector<std::string> commands;
    std::istringstream lines(list.output);
    for (std::string line; std::getline(lines, line);) commands.push_back(line.substr(line.find('\t') + 1));
    ASSERT_EQ(commands.size(), 3u) << list.output;
    const auto substitute = [&](std::string c, const std::string& from, const std::string& to) {
        for (size_t at = 0; (at = c.find(from, at)) != std::string::npos; at += to.size()) c.replace(at, from.size(), to);
        return c;
    };
    const auto local = [&](std::string c) {
        c = substitute(c, "build/lampa", LAMPA_BINARY);
        c = substitute(c, "scenes/*.gltf", scene("demo_cull.gltf") + " " + scene("demo_diffuse.gltf"));
        return substitute(c, "/results/", path("k8s") + "/");
    };
    const std::string cd = "cd " + dir_.string() + " && ";
    ASSERT_EQ(test::runCommand(cd + local(substitute(commands[0], "--shard ${{ matrix.shard }}/3 --out out-${{ matrix.shard }}",
                                                     "--update-golden --out gold"))).status, 0);
    for (int k = 1; k <= 3; ++k) {
        const auto r = test::runCommand(cd + local(substitute(commands[0], "${{ matrix.shard }}", std::to_string(k))));
        EXPECT_EQ(r.status, 0) << r.output;
    }
    const auto merged = test::runCommand(cd + "mkdir -p merged && " + local(commands[1]));
    EXPECT_EQ(merged.status, 0) << merged.output;
    EXPECT_EQ(results("merged")["summary"]["pass"], 5);
    EXPECT_TRUE(fs::is_regular_file(path("merged/junit.xml")));
    fs::create_directories(path("k8s"));
    for (int k = 0; k < 3; ++k) {
        const auto r = test::runCommand(cd + "JOB_COMPLETION_INDEX=" + std::to_string(k) + " sh -c '" + local(commands[2]) + "'");
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_TRUE(fs::is_regular_file(path("k8s/out-" + std::to_string(k) + "/results.json")));
    }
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

// Names and messages hold whatever bytes a path holds; the JUnit file is still well-formed XML 1.0 that the
// schema accepts: U+FFFF, U+FFFE, U+0001, a lone surrogate (CESU-8) and a byte that is not UTF-8 become
// U+FFFD, in attributes and in text; what XML allows (é, a tab, a line break) is kept.
TEST_F(CompareCi, JunitHoldsOnlyWhatXmlAllows) {
    if (std::system("command -v xmllint >/dev/null 2>&1") != 0) {
        if (test::underCi()) FAIL() << "xmllint missing under CI=true";
        GTEST_SKIP() << "xmllint missing (apt-get install libxml2-utils)";
    }
    const std::string hostile = "a\xEF\xBF\xBF" "b\x01" "c\xEF\xBF\xBE" "d\xED\xA0\x80" "e\xFF" "f";
    compare::RunInfo run;
    run.mode = "golden";
    std::vector<compare::CaseResult> cases(2);
    cases[0].name = "case-" + hostile;
    cases[0].key.scene = "dir/scene-" + hostile + ".gltf";
    cases[0].status = "fail";
    cases[0].message = "caf\xC3\xA9\tline\nmessage-" + hostile;
    cases[1].name = "error-" + hostile;
    cases[1].status = "error";
    cases[1].message = "<&'\">";
    const std::string xml = compare::junitXml(run, cases);
    std::ofstream(path("j.xml"), std::ios::binary) << xml;
    const auto v = test::runCommand("xmllint --noout --schema " + std::string(LAMPA_SOURCE_DIR) + "/tests/junit.xsd " +
                                    path("j.xml"));
    EXPECT_EQ(v.status, 0) << v.output << xml;
    // Each forbidden character one U+FFFD; the surrogate is three ill-formed bytes, so three.
    const std::string r = "\xEF\xBF\xBD";
    const std::string clean = "a" + r + "b" + r + "c" + r + "d" + r + r + r + "e" + r + "f";
    EXPECT_NE(xml.find("name=\"case-" + clean + "\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("classname=\"scene-" + clean + "\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("caf\xC3\xA9&#9;line&#10;message-" + clean + "</failure>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("message=\"&lt;&amp;&apos;&quot;&gt;\""), std::string::npos) << xml;
}

// One small HTML tokenizer's view of the report: every tag with its attributes, as a browser would split
// them (HTML 13.2.5: double-, single- and unquoted values).
struct Tag {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attributes;
};
std::vector<Tag> tagsOf(const std::string& html) {
    std::vector<Tag> out;
    for (size_t at = html.find('<'); at != std::string::npos; at = html.find('<', at)) {
        size_t i = at + 1;
        Tag t;
        while (i < html.size() && !std::isspace(static_cast<unsigned char>(html[i])) && html[i] != '>') t.name += html[i++];
        for (;;) {
            while (i < html.size() && (std::isspace(static_cast<unsigned char>(html[i])) || html[i] == '/')) ++i;
            if (i >= html.size() || html[i] == '>') break;
            std::string name, value;
            while (i < html.size() && !std::isspace(static_cast<unsigned char>(html[i])) && html[i] != '=' &&
                   html[i] != '>')
                name += html[i++];
            if (i < html.size() && html[i] == '=') {
                ++i;
                if (html[i] == '"' || html[i] == '\'') {
                    const size_t end = html.find(html[i], i + 1);
                    value = html.substr(i + 1, end - i - 1);
                    i = end + 1;
                } else {
                    while (i < html.size() && !std::isspace(static_cast<unsigned char>(html[i])) && html[i] != '>')
                        value += html[i++];
                }
            }
            t.attributes.emplace_back(name, value);
        }
        out.push_back(t);
        at = i;
    }
    return out;
}

// Case and folder names are data, never markup or a scheme: a name such as javascript:alert(1), a quote
// of either kind or <script> in a name or an image path gives escaped text, and every href, src, data-a/-b
// and CSS url('...') is a relative file URL (percent-encoded per segment, "./" before a segment with ':').
TEST_F(CompareCi, ReportNamesAreTextAndLinksAreRelativeFiles) {
    compare::RunInfo run;
    run.mode = "golden";
    const std::vector<std::string> names = {"javascript:alert(1)", "it's", "say \"hi\"", "<script>alert(2)</script>",
                                            "x' onerror='alert(3)"};
    std::vector<compare::CaseResult> cases;
    for (const std::string& n : names) {
        compare::CaseResult c;
        c.name = n;
        c.key.scene = n + ".gltf";
        c.status = "fail";
        c.message = n;
        c.width = c.height = 4;
        c.vsGolden = ImageDiff{};
        c.vsGolden->width = c.vsGolden->height = 4;
        c.vsGolden->any = {9, 1, 2};  // a worst pixel: the CSS url('...') crops are drawn
        c.lampaPng = n + "/lampa.png";
        c.diffGoldenPng = n + "/diff-golden.png";
        c.goldenPath = path(n + "/golden.png");
        cases.push_back(c);
    }
    const std::string html = compare::reportHtml(run, cases, dir_.string());
    EXPECT_EQ(html.find("<script", html.find("<script") + 1), std::string::npos) << "a second <script>";
    const std::set<std::string> tags = {"html", "head", "meta", "title", "/title", "style", "h1", "/h1", "/style", "/head", "body",
        "p", "/p", "br", "button", "/button", "table", "thead", "tr", "th", "/th", "/tr", "/thead", "tbody",
        "td", "/td", "a", "/a", "/tbody", "/table", "span", "/span", "div", "h2", "/h2", "/div", "figure", "img",
        "figcaption", "/figcaption", "/figure", "script", "/script", "/body", "/html", "input"};
    const std::set<std::string> attributes = {"charset", "class", "id", "href", "src", "alt", "style", "data-a",
                                              "data-b", "data-k", "onclick", "type", "min", "max", "value",
                                              "aria-label", "oninput", "title"};
    const std::regex url(R"(^(\./)?(\.\./)*[A-Za-z0-9%._~-]+(/[A-Za-z0-9%._~-]+)*$)");
    size_t links = 0, crops = 0;
    const std::string script = html.substr(html.find("<script>"));
    for (const Tag& t : tagsOf(html.substr(0, html.find("<script>")))) {
        if (t.name == "!DOCTYPE") continue;
        EXPECT_TRUE(tags.count(t.name)) << "tag " << t.name;
        for (const auto& [name, value] : t.attributes) {
            EXPECT_TRUE(attributes.count(name)) << "attribute " << name << "=" << value << " of <" << t.name << ">";
            if (name == "href" && value.starts_with("#")) continue;  // a card of this page
            if (name == "href" || name == "src" || name == "data-a" || name == "data-b") {
                ++links;
                EXPECT_TRUE(std::regex_match(value, url)) << name << "=" << value;
            }
            if (name == "oninput") EXPECT_EQ(value, "onion(this)");  // the onion skin's slider, no case text
            if (name == "onclick") {
                EXPECT_TRUE(std::regex_match(value, std::regex(R"(^(show|flip)\('[a-z0-9]+'\)$)"))) << value;
            }
            if (name == "style" && value.find("url(") != std::string::npos) {
                ++crops;
                const size_t open = value.find("url('") + 5, close = value.find("')", open);
                ASSERT_NE(close, std::string::npos) << value;
                EXPECT_TRUE(std::regex_match(value.substr(open, close - open), url)) << value;
            }
        }
    }
    EXPECT_GE(links, names.size() * 4);
    EXPECT_EQ(crops, names.size() * 3);  // golden, lampa, diff
    EXPECT_NE(html.find("href=\"./javascript%3Aalert%281%29/lampa.png\""), std::string::npos);
    EXPECT_NE(html.find("href=\"#javascript%3Aalert%281%29\""), std::string::npos);
    EXPECT_NE(html.find("fail: &lt;script&gt;alert(2)&lt;/script&gt;</h2>"), std::string::npos);
    EXPECT_NE(html.find("fail: x&#39; onerror=&#39;alert(3)</h2>"), std::string::npos);
    EXPECT_NE(html.find("say &quot;hi&quot;"), std::string::npos);
    EXPECT_EQ(html.find("it's"), std::string::npos);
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
