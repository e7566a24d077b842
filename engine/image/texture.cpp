#include "image/texture.h"

#include <algorithm>

namespace lampa {
namespace {

constexpr int kNearest = 0x2600, kLinear = 0x2601;
constexpr int kNearestMipNearest = 0x2700, kLinearMipNearest = 0x2701, kNearestMipLinear = 0x2702,
              kLinearMipLinear = 0x2703;
constexpr int kRepeat = 0x2901, kClampToEdge = 0x812F, kMirroredRepeat = 0x8370;

bool wrapFromGl(int v, TexWrap& out) {
    switch (v) {
        case 0:
        case kRepeat: out = TexWrap::Repeat; return true;
        case kClampToEdge: out = TexWrap::ClampToEdge; return true;
        case kMirroredRepeat: out = TexWrap::MirroredRepeat; return true;
        default: return false;
    }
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

bool samplerFromGl(int magFilter, int minFilter, int wrapS, int wrapT, TexSampler& out) {
    TexSampler s;
    if (!wrapFromGl(wrapS, s.wrapS) || !wrapFromGl(wrapT, s.wrapT)) return false;
    switch (magFilter) {
        case 0:
        case kLinear: s.mag = TexFilter::Linear; break;
        case kNearest: s.mag = TexFilter::Nearest; break;
        default: return false;
    }
    switch (minFilter) {
        case kNearest: s.min = TexFilter::Nearest; s.mipmapped = false; break;
        case kLinear: s.min = TexFilter::Linear; s.mipmapped = false; break;
        case kNearestMipNearest: s.min = TexFilter::Nearest; s.mip = TexFilter::Nearest; break;
        case kLinearMipNearest: s.min = TexFilter::Linear; s.mip = TexFilter::Nearest; break;
        case kNearestMipLinear: s.min = TexFilter::Nearest; s.mip = TexFilter::Linear; break;
        case 0:
        case kLinearMipLinear: s.min = TexFilter::Linear; s.mip = TexFilter::Linear; break;
        default: return false;
    }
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
