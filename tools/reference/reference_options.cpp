#include "reference/reference_options.h"

#include <charconv>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace lampa::reference {
namespace {

bool parseInt(const std::string& s, int& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parseFloat(const std::string& s, float& out) {
    try {
        size_t used = 0;
        out = std::stof(s, &used);
        return used == s.size();
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

glm::ivec2 parseSize(const std::string& text, const std::string& option) {
    const size_t x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h) || w < 1 ||
        h < 1 || w > 16384 || h > 16384)
        throw UsageError(option + " " + text + ": expected WIDTHxHEIGHT, e.g. 512x512 (1..16384 each)");
    return {w, h};
}

glm::vec4 parseColor(const std::string& text, const std::string& option) {
    std::vector<float> v;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
        float f = 0;
        if (!parseFloat(part, f) || !(f >= 0.0f && f <= 1.0f))
            throw UsageError(option + " " + text + ": components must be numbers in [0,1], e.g. 0,0,0,1");
        v.push_back(f);
    }
    if (v.size() != 3 && v.size() != 4) throw UsageError(option + " " + text + ": expected R,G,B or R,G,B,A");
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

GlBackend parseBackend(const std::string& text) {
    if (text == "osmesa") return GlBackend::OSMesa;
    if (text == "egl") return GlBackend::Egl;
    throw UsageError("--backend " + text + ": expected osmesa or egl");
}

ClipConvention parseConvention(const std::string& text) {
    if (text == "gl") return ClipConvention::Gl;
    if (text == "vulkan") return ClipConvention::Vulkan;
    throw UsageError("--convention " + text + ": expected gl or vulkan");
}

TextChunks provenanceText(const ReferenceRenderer& renderer, ClipConvention convention, const std::string& scene,
                          const std::string& camera) {
    const ReferenceInfo info = renderer.info();
    return {{"renderer", renderer.rendererText(convention)},
            {"GL_RENDERER", info.glRenderer},
            {"GL_VERSION", info.glVersion},
            {"scene", scene},
            {"camera", camera}};
}

}  // namespace lampa::reference
