#include "lampa/cli_common.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace lampa::cli {

void endProcess(int code) {
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(code);
}

void parseSize(const std::string& text, int& width, int& height) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 1 ||
        h < 1 || w > 16384 || h > 16384)
        throw UsageError("--size " + text + ": expected WxH with 1 <= W,H <= 16384, e.g. 1280x720");
    width = w;
    height = h;
}

glm::vec4 parseColor(const std::string& text) {
    auto bad = [&] {
        return UsageError("--background " + text + ": expected R,G,B[,A] in [0,1] or #rrggbb[aa]");
    };
    glm::vec4 c(0, 0, 0, 1);
    if (!text.empty() && text[0] == '#') {
        const std::string hex = text.substr(1);
        if (hex.size() != 6 && hex.size() != 8) throw bad();
        for (size_t i = 0; i < hex.size(); i += 2) {
            char* end = nullptr;
            const std::string byte = hex.substr(i, 2);
            const long v = std::strtol(byte.c_str(), &end, 16);
            if (*end) throw bad();
            c[int(i / 2)] = float(v) / 255.0f;
        }
        return c;
    }
    std::vector<float> parts;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const float v = std::strtof(item.c_str(), &end);
        if (item.empty() || *end || !(v >= 0.0f && v <= 1.0f)) throw bad();
        parts.push_back(v);
    }
    if (parts.size() != 3 && parts.size() != 4) throw bad();
    for (size_t i = 0; i < parts.size(); ++i) c[int(i)] = parts[i];
    return c;
}

}  // namespace lampa::cli
