#include "gl/texture.h"

#include <algorithm>
#include <cmath>

namespace lampa {
namespace {

// glTF's sampler values are GL's (glTF 2.0 section 5.26): the ones of gl_enums' tables, less GL_CLAMP and
// GL_CLAMP_TO_BORDER, which glTF does not allow. An absent wrap is 0 (tinygltf) and means REPEAT.
bool wrapFromGl(int v, TexWrap& out) {
    const std::optional<TexWrap> w = v == 0 ? TexWrap::Repeat : enumFromGl<TexWrap>(uint32_t(v));
    if (!w || *w == TexWrap::Clamp || *w == TexWrap::ClampToBorder) return false;
    out = *w;
    return true;
}

TexLevel halve(const TexLevel& src) {
    TexLevel dst;
    dst.width = std::max(1u, src.width / 2);
    dst.height = std::max(1u, src.height / 2);
    dst.pixels.resize(size_t(dst.width) * dst.height * 4);
    auto at = [&](uint32_t x, uint32_t y, int c) -> unsigned {
        x = std::min(x, src.width - 1);
        y = std::min(y, src.height - 1);
        return src.pixels[(size_t(y) * src.width + x) * 4 + size_t(c)];
    };
    for (uint32_t y = 0; y < dst.height; ++y)
        for (uint32_t x = 0; x < dst.width; ++x)
            for (int c = 0; c < 4; ++c) {
                const unsigned sum = at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) +
                                     at(2 * x + 1, 2 * y + 1, c);
                dst.pixels[(size_t(y) * dst.width + x) * 4 + size_t(c)] = uint8_t((sum + 2) / 4);
            }
    return dst;
}

}  // namespace

float quantizedLodBias(float bias) {
    const float clamped = std::min(std::max(bias, -16.0f), 16.0f);
    return std::round(clamped * 256.0f) / 256.0f;
}

float samplerLodBias(const TexSampler& s) { return quantizedLodBias(s.lodBias); }

TexMinFilter minFilterOf(const TexSampler& s) {
    const bool linear = s.min == TexFilter::Linear;
    if (!s.mipmapped) return linear ? TexMinFilter::Linear : TexMinFilter::Nearest;
    if (s.mip == TexFilter::Linear) return linear ? TexMinFilter::LinearMipmapLinear : TexMinFilter::NearestMipmapLinear;
    return linear ? TexMinFilter::LinearMipmapNearest : TexMinFilter::NearestMipmapNearest;
}

void setMinFilter(TexSampler& s, TexMinFilter f) {
    // Table 3.20: the first word filters within a level, the one after MIPMAP between the two nearest levels.
    s.min = f == TexMinFilter::Linear || f == TexMinFilter::LinearMipmapNearest || f == TexMinFilter::LinearMipmapLinear
                ? TexFilter::Linear
                : TexFilter::Nearest;
    s.mipmapped = f != TexMinFilter::Nearest && f != TexMinFilter::Linear;
    // Not mipmapped: mip keeps its default (unused).
    if (s.mipmapped)
        s.mip = f == TexMinFilter::NearestMipmapLinear || f == TexMinFilter::LinearMipmapLinear ? TexFilter::Linear
                                                                                              : TexFilter::Nearest;
}

bool samplerFromGl(int magFilter, int minFilter, int wrapS, int wrapT, TexSampler& out) {
    TexSampler s;
    if (!wrapFromGl(wrapS, s.wrapS) || !wrapFromGl(wrapT, s.wrapT)) return false;
    const std::optional<TexFilter> mag = magFilter == 0 ? TexFilter::Linear : enumFromGl<TexFilter>(uint32_t(magFilter));
    const std::optional<TexMinFilter> min =
        minFilter == 0 ? TexMinFilter::LinearMipmapLinear : enumFromGl<TexMinFilter>(uint32_t(minFilter));
    if (!mag || !min) return false;
    s.mag = *mag;
    setMinFilter(s, *min);
    out = s;
    return true;
}

std::vector<TexLevel> buildMipLevels(TexLevel base) {
    std::vector<TexLevel> levels;
    levels.push_back(std::move(base));
    while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(halve(levels.back()));
    return levels;
}

}  // namespace lampa
