// Every input a fuzzer ever crashed on (tests/fuzz/regressions/<target>/) replayed through the same entry
// functions the fuzzers drive (tests/fuzz/fuzz_targets.h), in the ordinary build: each must return
// normally. The project's own scenes go through the gltf and extension targets too, so the replay path
// itself is exercised even where no regression input is kept.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_paths.h"
#include "fuzz/fuzz_targets.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST(FuzzRegressions, EveryKeptInputReturnsNormally) {
    const fs::path root = fs::path(LAMPA_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
    size_t replayed = 0;
    for (const fuzz::Target& t : fuzz::targets()) {
        const fs::path dir = root / t.name;
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir)) {
            if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
            const std::vector<uint8_t> b = bytesOf(e.path());
            SCOPED_TRACE(e.path().string());
            EXPECT_NO_THROW(t.run(b.data(), b.size()));
            ++replayed;
        }
    }
    std::printf("replayed %zu kept fuzz inputs\n", replayed);
}

// The committed seeds (tests/fuzz/seeds/<target>/: views files, shard results.json files, the captures of
// tests/trace_programs) through their targets, as the first inputs of every fuzzing run.
TEST(FuzzRegressions, EveryCommittedSeedReturnsNormally) {
    const fs::path root = fs::path(LAMPA_SOURCE_DIR) / "tests" / "fuzz" / "seeds";
    size_t seeds = 0;
    for (const char* name : {"views", "shard", "trace", "state"}) {
        const fuzz::Target* t = fuzz::findTarget(name);
        ASSERT_TRUE(t) << name;
        for (const auto& e : fs::directory_iterator(root / name)) {
            const std::vector<uint8_t> b = bytesOf(e.path());
            SCOPED_TRACE(e.path().string());
            EXPECT_NO_THROW(t->run(b.data(), b.size()));
            ++seeds;
        }
    }
    EXPECT_GE(seeds, 20u);
}

TEST(FuzzRegressions, TargetsTakeTheProjectsOwnScenesAndEmptyInput) {
    const fuzz::Target* gltf = fuzz::findTarget("gltf");
    const fuzz::Target* extension = fuzz::findTarget("extension");
    ASSERT_TRUE(gltf && extension && fuzz::findTarget("png") && fuzz::findTarget("state") && fuzz::findTarget("trace") &&
                fuzz::findTarget("views") && fuzz::findTarget("shard"));
    for (const fuzz::Target& t : fuzz::targets()) EXPECT_NO_THROW(t.run(nullptr, 0)) << t.name;
    for (const auto& e : fs::directory_iterator(fs::path(LAMPA_SOURCE_DIR) / "scenes")) {
        if (e.path().extension() != ".gltf") continue;
        std::vector<uint8_t> b = bytesOf(e.path());
        EXPECT_NO_THROW(gltf->run(b.data(), b.size())) << e.path();
        // The scene's LAMPA_fixed_function objects, as the extension seed corpus holds them.
        const nlohmann::json doc = nlohmann::json::parse(b);
        nlohmann::json seed = nlohmann::json::object();
        if (doc.contains("scenes") && doc["scenes"][0].contains("extensions"))
            seed["scene"] = doc["scenes"][0]["extensions"].value("LAMPA_fixed_function", nlohmann::json());
        if (doc.contains("materials") && doc["materials"][0].contains("extensions"))
            seed["material"] = doc["materials"][0]["extensions"].value("LAMPA_fixed_function", nlohmann::json());
        const std::string text = seed.dump();
        EXPECT_NO_THROW(extension->run(reinterpret_cast<const uint8_t*>(text.data()), text.size())) << e.path();
    }
}

}  // namespace
}  // namespace lampa
