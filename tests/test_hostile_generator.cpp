// lampa's own hostile-input generator (docs/reliability.md, "Hostile inputs"): every leaf of a real scene
// file replaced, one at a time, by values at the edges (floats at and past FLT_MAX, denormals, -0, huge and
// negative integers, fractions where indices go, wrong JSON types, NUL and overlong strings) and every
// object key removed, one at a time. Each generated document goes through the loader in-process: it must
// load or be refused with InputError / UsageError naming the file, nothing else (a crash ends the test
// binary; the sanitizer build in .ci/run turns memory errors into failures). A sample of the loaded and
// the refused cases also goes through `lampa render` and `lampa reference`: exit 0 with a PNG, or exit 2
// with a message naming the file and nothing written; never a signal, never 70.
// Then the classes of issue 22 (each test a few seconds): names (cameras called "..", "/abs", NUL, 300
// bytes, U+FFFF, invalid UTF-8), encodings (invalid UTF-8 reaching results.json), links (outputs that are
// symlinks or hard links to inputs), budgets (huge declared sizes and counts) and merge tampering (a shard's
// results.json naming images outside the shard, the merge's own outputs, a symlink).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/error.h"
#include "gltf/gltf_loader.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The edge values a number leaf takes (JSON has no NaN or infinity: 1e39 and 1e309 are how a file says
// "past float" and "past double").
std::vector<json> numberEdges() {
    return {json(0),           json(-0.0),        json(1.4e-45),     json(-1.4e-45),  json(3.4028235e38),
            json(1e39),        json(-1e39),       json(1e308),       json(-1),        json(2147483648LL),
            json(4294967297LL), json(9007199254740993ULL), json(0.5),  json("0"),       json(nullptr),
            json(true),        json::array(),     json::object()};
}
std::vector<json> stringEdges() {
    return {json(""), json(std::string("a\0b", 3)), json(std::string(100000, 'x')), json(7), json(nullptr)};
}
std::vector<json> boolEdges() { return {json(1), json("true"), json(nullptr), json::array()}; }

struct Counts {
    size_t generated = 0, loaded = 0, refused = 0;
    std::vector<std::string> loadedSamples, refusedSamples;  // file names kept for the CLI pass
};

class HostileGenerator : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-hostile-" + std::to_string(::getpid()) + "-" + GetParam());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const fs::path src = fs::path(LAMPA_SOURCE_DIR) / "scenes" / (GetParam() + ".gltf");
        std::ifstream in(src);
        base_ = json::parse(in);
        for (const json& b : base_.value("buffers", json::array()))
            if (b.contains("uri")) fs::copy_file(src.parent_path() / b["uri"].get<std::string>(), dir_ / b["uri"].get<std::string>());
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Loads one generated document; counts it and keeps every 199th of each outcome (at most 8) for the CLI
    // pass, which starts two processes per case.
    void tryDocument(const json& doc, Counts& c) {
        const std::string path = (dir_ / ("case" + std::to_string(c.generated++) + ".gltf")).string();
        std::ofstream(path) << doc.dump();
        bool loaded = false;
        try {
            (void)loadScene(path);
            loaded = true;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << "the message must start with the file: " << e.what();
        } catch (const UsageError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << path << ": " << doc.dump().substr(0, 200) << ": unexpected " << typeid(e).name() << ": "
                          << e.what();
        }
        std::vector<std::string>& keep = loaded ? c.loadedSamples : c.refusedSamples;
        size_t& n = loaded ? c.loaded : c.refused;
        if (n++ % 199 == 0 && keep.size() < 8) keep.push_back(path);
        else fs::remove(path);
    }

    // Every leaf replaced by each of its edge values, every object key removed: one change per document.
    void generate(json& node, Counts& c) {
        if (node.is_object()) {
            std::vector<std::string> keys;
            for (auto it = node.begin(); it != node.end(); ++it) keys.push_back(it.key());
            for (const std::string& k : keys) {
                json saved = node[k];
                node.erase(k);
                tryDocument(base_, c);
                node[k] = saved;
                generate(node[k], c);
            }
        } else if (node.is_array()) {
            // The first two and the last element: the rest of a long array (a node list, a matrix's 16
            // numbers) takes the same paths, and each mutation is a file write and a load.
            for (size_t i = 0; i < node.size(); ++i)
                if (i < 2 || i + 1 == node.size()) generate(node[i], c);
        } else {
            const json saved = node;
            const std::vector<json> edges = node.is_number() ? numberEdges() : node.is_string() ? stringEdges() : boolEdges();
            for (const json& v : edges) {
                if (v == saved) continue;
                node = v;
                tryDocument(base_, c);
            }
            node = saved;
        }
    }

    fs::path dir_;
    json base_;
};

TEST_P(HostileGenerator, EveryMutationLoadsOrIsRefusedNamingTheFile) {
    Counts c;
    generate(base_, c);
    std::printf("hostile generator: %s: %zu documents, %zu loaded, %zu refused, 0 crashed\n", GetParam().c_str(),
                c.generated, c.loaded, c.refused);
    // The generator reaches both outcomes, or it tests nothing.
    EXPECT_GT(c.refused, c.generated / 10);
    EXPECT_GT(c.loaded, 0u);

    // The CLI over a sample: render and reference give 0 with a PNG or 2 naming the file, nothing else.
    for (const std::string& path : c.loadedSamples) {
        for (const char* cmd : {"render", "reference"}) {
            const std::string out = path + "." + cmd + ".png";
            const auto r = test::runLampa(std::string(cmd) + " " + path + " -o " + out + " --size 16x16");
            EXPECT_TRUE(r.status == 0 || r.status == 2) << cmd << " " << path << ": exit " << r.status << "\n" << r.output;
            EXPECT_EQ(fs::exists(out), r.status == 0) << cmd << " " << path << "\n" << r.output;
        }
    }
    for (const std::string& path : c.refusedSamples) {
        const std::string out = path + ".png";
        const auto r = test::runLampa("render " + path + " -o " + out + " --size 16x16");
        EXPECT_EQ(r.status, 2) << path << "\n" << r.output;
        EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out));
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HostileGenerator,
                         ::testing::Values("demo_spot_cutoff", "demo_cull", "demo_color_material"));

// Every option of every headless subcommand at its edges: exit 0, 1 or 2 (or 4 for an output), never a
// signal, never an internal error, never a hang.
TEST(HostileCli, EveryOptionAtItsEdges) {
    const std::string room = std::string(LAMPA_SOURCE_DIR) + "/scenes/demo_diffuse.gltf";
    const fs::path dir = fs::temp_directory_path() / ("lampa-hostile-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string png = (dir / "a.png").string();
    ASSERT_EQ(test::runLampa("render " + room + " -o " + png + " --size 8x8 -q").status, 0);
    const std::vector<std::string> edges = {"''", "-", "--", "-1", "0", "2147483648", "99999999999999999999",
                                            "nan", "inf", "1e309", "0x10", "'a b'", std::string(5000, 'x')};
    struct Option {
        std::string prefix, option;
    };
    const std::string o = " -o " + (dir / "o.png").string() + " --size 8x8 ";
    const std::vector<Option> options = {
        {"render " + room + o, "--size"},       {"render " + room + o, "--camera"},
        {"render " + room + o, "--scene"},      {"render " + room + o, "--background"},
        {"render " + room + o, "--state"},      {"reference " + room + o, "--backend"},
        {"reference " + room + o, "--convention"}, {"reference " + room + o, "--camera"},
        {"compare " + png + " " + png, " --tolerance"}, {"compare " + png + " " + png, " --max-fraction"},
        {"compare " + png + " " + png, " --json"}, {"render", ""}, {"compare", ""}, {"reference", ""}};
    size_t runs = 0;
    for (const Option& opt : options)
        for (const std::string& v : edges) {
            // In the scratch folder: an edge value taken as a file name (--json 0x10) is written there.
            const auto r = test::runCommand("cd '" + dir.string() + "' && timeout 60 " + std::string(LAMPA_BINARY) + " " + opt.prefix + " " + opt.option +
                                            " " + v);
            ++runs;
            EXPECT_TRUE(r.status == 0 || r.status == 1 || r.status == 2 || r.status == 4)
                << opt.prefix << " " << opt.option << " " << v.substr(0, 40) << ": exit " << r.status << "\n" << r.output;
        }
    std::printf("hostile CLI: %zu runs\n", runs);
    fs::remove_all(dir);
}

// ---- Issue 22's classes: names, encodings, links, budgets, merge tampering ----

using test::fileText;

void writeBytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

// Every regular file and link under `dir`, relative, for "nothing else changed" checks.
std::set<std::string> entriesUnder(const fs::path& dir) {
    std::set<std::string> out;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it)
        if (!it->is_directory() || it->is_symlink()) out.insert(it->path().lexically_relative(dir).string());
    return out;
}

// A scratch folder per test (removed after it) holding demo_diffuse.gltf's buffer.
class HostileFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() / ("lampa-hostile-" + test + "-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        fs::copy_file(scenes() / "demo_diffuse.bin", dir_ / "demo_diffuse.bin");
    }
    void TearDown() override { fs::remove_all(dir_); }
    static fs::path scenes() { return fs::path(LAMPA_SOURCE_DIR) / "scenes"; }
    std::string path(const std::string& rel) const { return (dir_ / rel).string(); }

    // demo_diffuse.gltf as `file` in the scratch folder, with one more camera (and node) per name; a name may
    // hold any bytes: one that is not UTF-8 goes into the file as raw bytes (JSON has no escape for them).
    std::string sceneWithCameras(const std::string& file, const std::vector<std::string>& names) const {
        json doc = json::parse(fileText(scenes() / "demo_diffuse.gltf"));
        const json camera = doc["cameras"][0], node = doc["nodes"][7];
        std::vector<std::pair<std::string, std::string>> raw;  // placeholder -> bytes
        for (size_t i = 0; i < names.size(); ++i) {
            std::string name = names[i];
            try {
                (void)json(name).dump();
            } catch (const json::exception&) {  // not UTF-8: a placeholder, replaced in the text below
                raw.emplace_back("@raw" + std::to_string(i) + "@", name);
                name = raw.back().first;
            }
            json c = camera, n = node;
            c["name"] = name;
            n["name"] = name;
            n["camera"] = doc["cameras"].size();
            doc["cameras"].push_back(c);
            doc["scenes"][0]["nodes"].push_back(doc["nodes"].size());
            doc["nodes"].push_back(n);
        }
        std::string text = doc.dump(1);
        for (const auto& [placeholder, bytes] : raw) text.replace(text.find(placeholder), placeholder.size(), bytes);
        writeBytes(dir_ / file, text);
        return path(file);
    }

    // One real shard: `lampa compare` of demo_diffuse at 16x16 into `folder` (shard 1/1: it merges alone).
    std::string compareRun(const std::string& folder) const {
        const std::string scene = sceneWithCameras("shard_scene.gltf", {});
        const auto r = test::runLampa("compare '" + scene + "' --size 16x16 --out '" + path(folder) + "'");
        EXPECT_TRUE(r.status == 0 || r.status == 1) << r.output;
        return path(folder);
    }

    fs::path dir_;
};

class HostileNames : public HostileFiles {};
class HostileEncodings : public HostileFiles {};
class HostileLinks : public HostileFiles {};
class HostileBudgets : public HostileFiles {};
class HostileMerge : public HostileFiles {};

// Cameras (and their nodes) named like paths, with a NUL, 300 bytes long, U+FFFF: the scene loads, and
// `--camera all` writes one image per camera, each a plain file inside the output's folder, whatever the
// pattern.
TEST_F(HostileNames, CameraAllKeepsEveryImageInsideItsFolder) {
    const std::vector<std::string> names = {"..", ".", "../../escape", "/abs", "a/b", std::string("a\0b", 3),
                                            std::string(300, 'n'), "\xEF\xBF\xBF", "", "main"};
    const std::string scene = sceneWithCameras("names.gltf", names);
    ASSERT_NO_THROW({
        const Scene s = loadScene(scene);
        EXPECT_EQ(s.cameras.size(), names.size() + 1);
    });
    for (const std::string pattern : {"shot.png", "{camera}.png", "{index}-{camera}.png"}) {
        SCOPED_TRACE(pattern);
        fs::remove_all(dir_ / "out");
        fs::create_directories(dir_ / "out");
        const std::set<std::string> before = entriesUnder(dir_);
        const auto r = test::runLampa("render '" + scene + "' --camera all --size 8x8 -q -o '" + path("out/" + pattern) + "'");
        EXPECT_EQ(r.status, 0) << r.output;
        const std::set<std::string> written = entriesUnder(dir_ / "out");
        EXPECT_EQ(written.size(), names.size() + 1) << r.output;
        for (const std::string& f : written) {
            EXPECT_EQ(fs::path(f).parent_path(), fs::path()) << f;  // directly in out/
            EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / f)) << f;
            EXPECT_LE(f.size(), 255u) << f;
            EXPECT_EQ(fs::path(f).extension(), ".png") << f;
        }
        std::set<std::string> after = entriesUnder(dir_);
        for (const std::string& f : written) after.erase((fs::path("out") / f).string());
        EXPECT_EQ(after, before) << "nothing written outside out/";
    }
}

// {camera} as a folder of the pattern: a camera called ".." or "." must not climb out of (or collapse) it.
TEST_F(HostileNames, DotCameraNamesDoNotLeaveAPatternsFolder) {
    const std::string scene = sceneWithCameras("dots.gltf", {"..", "."});
    // fileNameComponent (io/file_names.h): a leading '.' becomes '_', so ".." is "_." and "." is "_".
    for (const char* d : {"out/main", "out/_.", "out/_"}) fs::create_directories(dir_ / d);
    const auto r = test::runLampa("render '" + scene + "' --camera all --size 8x8 -q -o '" + path("out/{camera}/x.png") + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "x.png")) << "a camera named .. wrote outside out/";
    EXPECT_FALSE(fs::exists(dir_ / "out" / "x.png")) << "a camera named . wrote into out/ itself";
    EXPECT_EQ(entriesUnder(dir_ / "out"), (std::set<std::string>{"main/x.png", "_./x.png", "_/x.png"}));
}

// A name that is not UTF-8 is not JSON: the scene is refused naming the file, nothing written.
TEST_F(HostileNames, InvalidUtf8NameIsRefusedNamingTheFile) {
    const std::string scene = sceneWithCameras("bad.gltf", {"caf\xE9", "\xC0\xAF"});
    const auto r = test::runLampa("render '" + scene + "' --camera all --size 8x8 -q -o '" + path("out.png") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(scene), std::string::npos) << r.output;
    for (const std::string& f : entriesUnder(dir_)) EXPECT_EQ(f.find("out"), std::string::npos) << f;
}

// Hostile but valid names reach results.json, the report and the image folders: the JSON is written and
// reads back with every camera name as given, and every image it names lies inside the --out folder.
TEST_F(HostileEncodings, HostileCameraNamesRoundTripThroughResultsJson) {
    const std::vector<std::string> names = {std::string("a\0b", 3), "\xEF\xBF\xBF", std::string(300, 'n'), "..", "a/b"};
    const std::string scene = sceneWithCameras("names.gltf", names);
    const auto r = test::runLampa("compare '" + scene + "' --size 8x8 --out '" + path("out") + "'");
    EXPECT_TRUE(r.status == 0 || r.status == 1) << r.output;
    ASSERT_TRUE(fs::is_regular_file(dir_ / "out" / "results.json")) << r.output;
    const json j = json::parse(fileText(dir_ / "out" / "results.json"));
    std::set<std::string> cameras;
    for (const json& c : j["cases"]) {
        cameras.insert(c["camera"].get<std::string>());
        for (const auto& [key, image] : c["images"].items()) {
            if (image.is_null()) continue;
            const fs::path rel(image.get<std::string>());
            EXPECT_FALSE(rel.is_absolute()) << rel;
            for (const auto& part : rel) EXPECT_NE(part, "..") << rel;
            EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / rel)) << rel;
        }
    }
    std::set<std::string> expected(names.begin(), names.end());
    expected.insert("main");
    EXPECT_EQ(cameras, expected);
    EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / "report.html"));
}

// A scene path that is not UTF-8 (Linux file names are bytes) reaches results.json's "scene": the results
// are still written, as valid JSON (UTF-8), and the run's exit code is the comparison's, never 70.
// Depends on the JSON writers' fix (another branch): before it, nlohmann's dump() throws on the bytes.
TEST_F(HostileEncodings, InvalidUtf8ScenePathStillWritesResultsJson) {
    const std::string scene = path("caf\xE9\xFF.gltf");
    fs::copy_file(scenes() / "demo_diffuse.gltf", scene);
    const auto r = test::runLampa("compare '" + scene + "' --size 8x8 --out '" + path("out") + "' --junit '" +
                                  path("out/junit.xml") + "'");
    EXPECT_TRUE(r.status == 0 || r.status == 1) << r.output;
    ASSERT_TRUE(fs::is_regular_file(dir_ / "out" / "results.json")) << r.output;
    json j;
    ASSERT_NO_THROW(j = json::parse(fileText(dir_ / "out" / "results.json"))) << "results.json is not valid UTF-8 JSON";
    ASSERT_EQ(j["cases"].size(), 1u);
    EXPECT_NE(j["cases"][0]["scene"].get<std::string>().find("caf"), std::string::npos);
    EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / "report.html"));
}

// Outputs that are links to the command's inputs — the views file, the scene, its buffer — are refused
// (exit 2, a clash of roles: docs/reliability.md) before anything is drawn, and the input is left as it was.
TEST_F(HostileLinks, ViewsAndCameraAllOutputsThatAreLinksToInputsAreRefused) {
    const std::string scene = sceneWithCameras("scene.gltf", {});
    const std::string sceneText = fileText(scene), binText = fileText(dir_ / "demo_diffuse.bin");
    struct Case {
        std::string link, target;
        bool hard;
    };
    for (const Case& c : {Case{"sym-views.png", "views.json", false}, Case{"sym-scene.png", "scene.gltf", false},
                          Case{"hard-bin.png", "demo_diffuse.bin", true}, Case{"hard-views.png", "views.json", true}}) {
        SCOPED_TRACE(c.link);
        const std::string views = "[{\"scene\": \"scene.gltf\", \"size\": [8, 8], \"output\": \"" + c.link + "\"}]";
        writeBytes(dir_ / "views.json", views);
        if (c.hard) fs::create_hard_link(dir_ / c.target, dir_ / c.link);
        else fs::create_symlink(c.target, dir_ / c.link);
        const auto r = test::runLampa("render --views '" + path("views.json") + "' -q");
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find(c.link), std::string::npos) << r.output;
        EXPECT_EQ(fileText(dir_ / "views.json"), views);
        EXPECT_EQ(fileText(scene), sceneText);
        EXPECT_EQ(fileText(dir_ / "demo_diffuse.bin"), binText);
        fs::remove(dir_ / c.link);
    }
    // --camera all: the one camera's image path is a symlink to the scene.
    fs::create_symlink("scene.gltf", dir_ / "shot-main.png");
    const auto r = test::runLampa("render '" + scene + "' --camera all --size 8x8 -q -o '" + path("shot.png") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(fileText(scene), sceneText);
}

// The merge's outputs that are links to a shard's files (its results.json, an image) are refused, exit 2 (a clash of
// roles), and the shard is left as it was.
TEST_F(HostileLinks, MergeOutputsThatAreLinksToTheShardAreRefused) {
    const std::string shard = compareRun("s1");
    const std::string results = fileText(dir_ / "s1" / "results.json");
    const json j = json::parse(results);
    const std::string lampaPng = j["cases"][0]["images"]["lampa"].get<std::string>();
    const std::string png = fileText(dir_ / "s1" / lampaPng);
    fs::create_directories(dir_ / "m1");
    fs::create_hard_link(dir_ / "s1" / "results.json", dir_ / "m1" / "results.json");
    auto r = test::runLampa("compare --merge '" + shard + "' --out '" + path("m1") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(fileText(dir_ / "s1" / "results.json"), results);
    fs::create_directories((dir_ / "m2" / lampaPng).parent_path());
    fs::create_symlink(dir_ / "s1" / lampaPng, dir_ / "m2" / lampaPng);
    r = test::runLampa("compare --merge '" + shard + "' --out '" + path("m2") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(fileText(dir_ / "s1" / lampaPng), png);
    EXPECT_FALSE(fs::exists(dir_ / "m2" / "results.json"));
}

// Sizes and counts far past any budget are refused from the declaration, at once (no allocation, no
// device): a views file's 16384x16384 view, 100 001 views, a glTF buffer of 2^50 bytes, a shard claiming
// 2^64 - 1 cases.
TEST_F(HostileBudgets, HugeDeclaredSizesAreRefusedBeforeAnyWork) {
    const std::string scene = sceneWithCameras("scene.gltf", {});
    const auto timed = [](const std::string& args) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = test::runLampa(args);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_LT(s, 10.0) << args.substr(0, 200);
        return r;
    };
    writeBytes(dir_ / "big.json", "[{\"scene\": \"scene.gltf\", \"size\": [16384, 16384], \"output\": \"big.png\"}]");
    auto r = timed("render --views '" + path("big.json") + "' -q");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("LAMPA_MAX_IMAGE_MEMORY"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "big.png"));

    std::string many = "[";
    for (int i = 0; i <= 100000; ++i) many += std::string(i ? "," : "") + "{\"scene\":\"s\",\"output\":\"" + std::to_string(i) + "\"}";
    writeBytes(dir_ / "many.json", many + "]");
    r = timed("render --views '" + path("many.json") + "' -q");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("over the limit of 100000"), std::string::npos) << r.output;

    json doc = json::parse(fileText(dir_ / "scene.gltf"));
    doc["buffers"][0]["byteLength"] = uint64_t(1) << 50;
    doc["accessors"][0]["count"] = uint64_t(1) << 40;
    writeBytes(dir_ / "huge.gltf", doc.dump());
    r = timed("render '" + path("huge.gltf") + "' --size 8x8 -q -o '" + path("huge.png") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(path("huge.gltf")), std::string::npos) << r.output;

    const std::string shard = compareRun("s1");
    json results = json::parse(fileText(dir_ / "s1" / "results.json"));
    results["shard"]["totalCases"] = UINT64_MAX;
    results["shard"]["count"] = uint64_t(1) << 62;
    writeBytes(dir_ / "s1" / "results.json", results.dump());
    r = timed("compare --merge '" + shard + "' --out '" + path("m") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "m" / "results.json"));
}

// A shard's results.json is input: an image path it names must be a file inside that shard. Tampered
// paths are refused, exit 2 naming the shard, with nothing written into --out or beside it.
void expectTamperedMergeRefused(const fs::path& dir, const std::string& shard, const std::string& key,
                                const json& value, const std::string& junit = "") {
    SCOPED_TRACE(key + " = " + value.dump());
    const fs::path resultsPath = fs::path(shard) / "results.json";
    const std::string original = fileText(resultsPath);
    json j = json::parse(original);
    if (key == "importedScene") j["cases"][0][key] = value;
    else j["cases"][0]["images"][key] = value;
    writeBytes(resultsPath, j.dump(1));
    fs::remove_all(dir / "m");
    const std::set<std::string> before = entriesUnder(dir);
    const auto r = test::runLampa("compare --merge '" + shard + "' --out '" + (dir / "m").string() + "'" +
                                  (junit.empty() ? "" : " --junit '" + junit + "'"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(shard), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "m" / "results.json"));
    std::set<std::string> after = entriesUnder(dir);
    for (auto it = after.begin(); it != after.end();) it = it->rfind("m", 0) == 0 ? after.erase(it) : std::next(it);
    EXPECT_EQ(after, before);
    writeBytes(resultsPath, original);
}

TEST_F(HostileMerge, ImagePathsLeavingTheShardAreRefused) {
    const std::string shard = compareRun("s1");
    writeBytes(dir_ / "x.png", "outside");
    for (const json& v : {json("../x.png"), json("a/../../x.png"), json(path("x.png")), json("/etc/passwd"), json(".")})
        expectTamperedMergeRefused(dir_, shard, "lampa", v);
    expectTamperedMergeRefused(dir_, shard, "importedScene", json("../x.png"));
}

// Depends on the merge verification being hardened (another branch): an image named like one of the
// merge's own outputs (results.json, report.html, the JUnit file) would be overwritten by it, or overwrite
// it, and is refused instead.
TEST_F(HostileMerge, ImagePathsNamingTheMergesOwnOutputsAreRefused) {
    const std::string shard = compareRun("s1");
    writeBytes(dir_ / "s1" / "junit.xml", "a file the tampered results.json names");
    for (const char* name : {"results.json", "report.html"}) expectTamperedMergeRefused(dir_, shard, "lampa", json(name));
    expectTamperedMergeRefused(dir_, shard, "lampa", json("junit.xml"), path("m/junit.xml"));
}

// Depends on the merge verification being hardened (another branch): an image that is a symlink (to a
// file outside the shard) is refused, and the file it points to is copied nowhere.
TEST_F(HostileMerge, ASymlinkImageIsRefused) {
    const std::string shard = compareRun("s1");
    const json j = json::parse(fileText(dir_ / "s1" / "results.json"));
    const std::string lampaPng = j["cases"][0]["images"]["lampa"].get<std::string>();
    writeBytes(dir_ / "secret.txt", "secret bytes");
    fs::remove(dir_ / "s1" / lampaPng);
    fs::create_symlink(dir_ / "secret.txt", dir_ / "s1" / lampaPng);
    const auto r = test::runLampa("compare --merge '" + shard + "' --out '" + path("m") + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(lampaPng), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "m" / "results.json"));
    if (fs::exists(dir_ / "m"))
        for (const std::string& f : entriesUnder(dir_ / "m"))
            EXPECT_NE(fileText(dir_ / "m" / f), "secret bytes") << f;
}

}  // namespace
}  // namespace lampa
