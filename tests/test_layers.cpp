// The engine's folders are layers (docs/architecture.md "Layers"): a file includes only its own folder and
// the folders below it. This test reads every engine source and fails on an include that points up, naming
// the file, the line and both folders.
#include <gtest/gtest.h>

#include "test_paths.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

// Lowest first. Each folder may include the folders at or before its own position.
const std::vector<std::string> kLayers = {"io", "image", "gl", "scene", "gltf", "trace", "gl_import", "vk"};

int rank(const std::string& folder) {
    for (size_t i = 0; i < kLayers.size(); ++i)
        if (kLayers[i] == folder) return int(i);
    return -1;
}

// Which folders a folder may include besides its own and the lower ones: trace is beside the model layers
// (it reads apitrace's format and needs only io), vk draws scenes and may not see gl_import or trace.
bool allowed(const std::string& from, const std::string& to) {
    if (from == to) return true;
    if (from == "trace") return to == "io";
    if (from == "vk") return to != "gl_import" && to != "trace" && rank(to) < rank(from);
    return rank(to) >= 0 && rank(to) < rank(from);
}

TEST(Layers, NoEngineIncludePointsUpTheLayers) {
    const fs::path engine = fs::path(LAMPA_SOURCE_DIR) / "engine";
    const std::regex include(R"re(^\s*#\s*include\s+"([a-z_]+)/[^"]+")re");
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(engine)) {
        if (!entry.is_regular_file()) continue;
        const std::string ext = entry.path().extension().string();
        if (ext != ".h" && ext != ".cpp") continue;
        const std::string from = entry.path().parent_path().filename().string();
        ASSERT_GE(rank(from), 0) << entry.path() << ": engine/" << from << " is not a known layer";
        ++files;
        std::ifstream in(entry.path());
        std::string line;
        for (int no = 1; std::getline(in, line); ++no) {
            std::smatch m;
            if (!std::regex_search(line, m, include)) continue;
            const std::string to = m[1];
            if (rank(to) < 0) continue;  // not an engine folder (shaders' gpu_state.h has none)
            EXPECT_TRUE(allowed(from, to)) << entry.path().lexically_relative(engine).string() << ":" << no
                                           << ": engine/" << from << " includes engine/" << to << ": " << line;
        }
    }
    EXPECT_GT(files, 100);  // the walk saw the engine
}

TEST(Layers, TheRuleRefusesAnUpwardInclude) {
    EXPECT_FALSE(allowed("io", "gl"));
    EXPECT_FALSE(allowed("gl", "scene"));
    EXPECT_FALSE(allowed("scene", "gltf"));
    EXPECT_FALSE(allowed("vk", "gl_import"));
    EXPECT_FALSE(allowed("trace", "gl"));
    EXPECT_TRUE(allowed("gltf", "io"));
    EXPECT_TRUE(allowed("gl_import", "trace"));
}

}  // namespace
