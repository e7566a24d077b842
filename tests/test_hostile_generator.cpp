// lampa's own hostile-input generator (docs/reliability.md, "Hostile inputs"): every leaf of a real scene
// file replaced, one at a time, by values at the edges (floats at and past FLT_MAX, denormals, -0, huge and
// negative integers, fractions where indices go, wrong JSON types, NUL and overlong strings) and every
// object key removed, one at a time. Each generated document goes through the loader in-process: it must
// load or be refused with InputError / UsageError naming the file, nothing else (a crash ends the test
// binary; the sanitizer build in .ci/run turns memory errors into failures). A sample of the loaded and
// the refused cases also goes through `lampa render` and `lampa reference`: exit 0 with a PNG, or exit 2
// with a message naming the file and nothing written; never a signal, never 70.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/gltf_loader.h"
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

}  // namespace
}  // namespace lampa
