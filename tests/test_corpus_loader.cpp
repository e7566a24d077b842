// The loader against real files nobody on this project wrote: ../shared/corpus (README.md there).
// valid/: every model's main file (MANIFEST.tsv column `main`), and every other .gltf/.glb variant beside
// it, must load. invalid/: every file whose expected outcome starts with "error" must throw InputError;
// "accept" files may load or be refused, but nothing else may happen (no crash, no other exception).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "test_paths.h"
#include "io/error.h"
#include "gltf/gltf_loader.h"

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = LAMPA_CORPUS_DIR;

// Rows of a tab-separated manifest as column name -> value.
std::vector<std::map<std::string, std::string>> readManifest(const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::map<std::string, std::string>> rows;
    std::string line;
    std::vector<std::string> header;
    auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::stringstream ss(s);
        std::string cell;
        while (std::getline(ss, cell, '\t')) out.push_back(cell);
        return out;
    };
    if (std::getline(in, line)) header = split(line);
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const auto cells = split(line);
        std::map<std::string, std::string> row;
        for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
        rows.push_back(row);
    }
    return rows;
}

#define REQUIRE_CORPUS()                                                   \
    if (!fs::is_directory(kCorpus / "valid") || !fs::is_directory(kCorpus / "invalid")) \
    GTEST_SKIP() << "skipped: corpus not found"

// Files the validator rejects only for data lampa never reads (docs/loader.md, "What is not validated"):
// KHR_materials_variants, EXT_texture_webp and the tangent-space needs of KHR_materials_anisotropy /
// clearcoat (extensions lampa ignores when they are not required), and skins outside the scene (lampa
// does not skin). They may load. Also gltf-sdk/CubeNoBuffer.glb: its one buffer is a data: uri, which
// glTF 2.0 allows in a GLB (section 4.4.3.3 only says the BIN chunk is for buffers[0] *when it has no uri*).
bool ignoredDataError(const std::string& file) {
    static const char* const kFiles[] = {
        "gltf-sdk/CubeNoBuffer.glb",
        "gltf-validator/base/data/skin/no_joints_in_scene.gltf",
        "gltf-validator/ext/EXT_texture_webp/data/texture/unresolved_source.gltf",
        "gltf-validator/ext/KHR_materials_anisotropy/data/material/no_tangent_space.gltf",
        "gltf-validator/ext/KHR_materials_clearcoat/data/material/no_tangent_space.gltf",
        "gltf-validator/ext/KHR_materials_variants/data/primitive/dependency.gltf",
        "gltf-validator/ext/KHR_materials_variants/data/primitive/non_unique.gltf",
        "gltf-validator/ext/KHR_materials_variants/data/primitive/unresolved_references.gltf",
        "gltf-validator/ext/KHR_materials_variants/data/variant/empty_object.gltf",
        "gltf-validator/ext/KHR_materials_variants/data/variant/invalid_name.gltf",
    };
    for (const char* f : kFiles)
        if (file == f) return true;
    return false;
}

}  // namespace

TEST(CorpusValid, EveryMainFileLoads) {
    REQUIRE_CORPUS();
    const auto rows = readManifest(kCorpus / "valid" / "MANIFEST.tsv");
    ASSERT_GT(rows.size(), 20u);
    int loaded = 0;
    for (const auto& row : rows) {
        const fs::path file = kCorpus / row.at("main");
        SCOPED_TRACE(file.string());
        try {
            const lampa::Scene s = lampa::loadScene(file.string());
            // Points- and lines-only models are drawn too (issue 19).
            EXPECT_FALSE(s.draws.empty()) << "nothing to draw";
            EXPECT_FALSE(s.lightNames.empty());
            for (const auto& d : s.draws) {
                ASSERT_LT(size_t(d.primitive), s.primitives.size());
                const auto& p = s.primitives[size_t(d.primitive)];
                const size_t per = p.topology == lampa::Topology::Triangles ? 3 : p.topology == lampa::Topology::Lines ? 2 : 1;
                ASSERT_EQ(p.indices.size() % per, 0u);
                for (uint32_t i : p.indices) ASSERT_LT(i, p.vertices.size());
            }
            ++loaded;
        } catch (const lampa::InputError& e) {
            ADD_FAILURE() << "refused: " << e.what();
        }
    }
    std::cout << "[ corpus   ] valid main files loaded: " << loaded << "/" << rows.size() << "\n";
}

TEST(CorpusValid, EveryVariantLoads) {
    REQUIRE_CORPUS();
    int loaded = 0, total = 0;
    for (const auto& e : fs::recursive_directory_iterator(kCorpus / "valid")) {
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".gltf" && ext != ".glb")) continue;
        ++total;
        SCOPED_TRACE(e.path().string());
        try {
            lampa::loadScene(e.path().string());
            ++loaded;
        } catch (const lampa::InputError& err) {
            ADD_FAILURE() << "refused: " << err.what();
        }
    }
    std::cout << "[ corpus   ] valid variants loaded: " << loaded << "/" << total << "\n";
}

TEST(CorpusInvalid, ErrorsAreRefusedAndAcceptsAreSafe) {
    REQUIRE_CORPUS();
    const auto rows = readManifest(kCorpus / "invalid" / "MANIFEST.tsv");
    ASSERT_GT(rows.size(), 100u);
    int refused = 0, errors = 0, acceptLoaded = 0, acceptRefused = 0;
    for (const auto& row : rows) {
        const std::string expected = row.at("expected");
        const fs::path file = kCorpus / "invalid" / row.at("file");
        SCOPED_TRACE(file.string() + " (" + row.at("what_is_wrong") + ")");
        const bool mustFail = expected.starts_with("error") && expected.find("accept") == std::string::npos &&
                              !ignoredDataError(row.at("file"));
        errors += expected.starts_with("error") && expected.find("accept") == std::string::npos;
        try {
            lampa::loadScene(file.string());
            if (mustFail) ADD_FAILURE() << "loaded, but the manifest says: " << expected;
            else ++acceptLoaded;
        } catch (const lampa::InputError& e) {
            const std::string msg = e.what();
            // Messages start with the file path as given.
            EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
            if (mustFail) ++refused;
            else ++acceptRefused;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "threw something other than InputError: " << e.what();
        }
    }
    EXPECT_GE(refused, 250);  // guards against the manifest being read wrongly
    std::cout << "[ corpus   ] invalid 'error' files refused: " << refused << "/" << errors
              << "; 'accept' files loaded: " << acceptLoaded << ", refused: " << acceptRefused << "\n";
}
