#include "viewer/screenshot.h"

#include <cstdio>
#include <filesystem>

#include "io/error.h"

namespace lampa::viewer {

std::string statePathFor(const std::string& pngPath) {
    std::filesystem::path p(pngPath);
    p.replace_extension(".json");
    return p.string();
}

std::string nextScreenshotPath(const std::string& dir, const std::string& scenePath, const std::string& suffix) {
    const std::string stem = std::filesystem::path(scenePath).stem().string();
    for (int i = 1; i < 100000; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "-%04d%s.png", i, suffix.c_str());
        const std::filesystem::path p = std::filesystem::path(dir) / ("lampa-" + stem + name);
        std::error_code ec;
        if (!std::filesystem::exists(p, ec)) return p.string();
    }
    throw OutputError(dir + ": no free screenshot name");
}

}  // namespace lampa::viewer
