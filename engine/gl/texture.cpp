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

namespace {
glm::vec4 combineArgument(CombineSource s, CombineOperand o, const glm::vec4& t, const glm::vec4& p, const glm::vec4& k,
                          const glm::vec4& primary) {
    const glm::vec4 v = s == CombineSource::Texture ? t : s == CombineSource::Constant ? k : s == CombineSource::PrimaryColor ? primary : p;
    switch (o) {
        case CombineOperand::OneMinusSrcColor: return 1.0f - v;
        case CombineOperand::SrcAlpha: return glm::vec4(v.a);
        case CombineOperand::OneMinusSrcAlpha: return glm::vec4(1.0f - v.a);
        default: return v;
    }
}
glm::vec4 combineFunction(CombineFunc f, const glm::vec4& a0, const glm::vec4& a1, const glm::vec4& a2) {
    switch (f) {
        case CombineFunc::Modulate: return a0 * a1;
        case CombineFunc::Add: return a0 + a1;
        case CombineFunc::AddSigned: return (a0 + -0.5f) + a1;
        case CombineFunc::Interpolate: return a0 * a2 + a1 * (1.0f - a2);
        case CombineFunc::Subtract: return a0 - a1;
        case CombineFunc::Dot3Rgb:
        case CombineFunc::Dot3Rgba: {
            const glm::vec3 x = glm::vec3(a0) * 2.0f + -1.0f, y = glm::vec3(a1) * 2.0f + -1.0f;
            return glm::vec4((x.z * y.z + x.y * y.y) + x.x * y.x);
        }
        default: return a0;
    }
}
bool combineClamps(CombineFunc f) {
    return f == CombineFunc::Add || f == CombineFunc::AddSigned || f == CombineFunc::Subtract || f == CombineFunc::Dot3Rgb ||
           f == CombineFunc::Dot3Rgba;
}
}  // namespace

glm::vec4 combineColour(const CombineState& c, const glm::vec4& t, const glm::vec4& p, const glm::vec4& k) {
    return combineColour(c, t, p, k, p);
}

glm::vec4 combineColour(const CombineState& c, const glm::vec4& t, const glm::vec4& p, const glm::vec4& k,
                        const glm::vec4& primary) {
    glm::vec4 a[6];
    for (size_t i = 0; i < 3; ++i) {
        a[i] = combineArgument(c.rgbSource[i], c.rgbOperand[i], t, p, k, primary);
        a[3 + i] = combineArgument(c.alphaSource[i], c.alphaOperand[i], t, p, k, primary);
    }
    glm::vec4 out = combineFunction(c.rgb, a[0], a[1], a[2]);
    if (c.rgbScale == 1 && combineClamps(c.rgb)) out = glm::clamp(out, 0.0f, 1.0f);
    if (c.rgb != CombineFunc::Dot3Rgba) {
        float alpha = combineFunction(c.alpha, a[3], a[4], a[5]).a;
        if (c.alphaScale == 1 && combineClamps(c.alpha)) alpha = std::clamp(alpha, 0.0f, 1.0f);
        out.a = alpha;
    }
    if (c.rgbScale != 1 || c.alphaScale != 1) out = glm::clamp(out * glm::vec4(glm::vec3(c.rgbScale), c.alphaScale), 0.0f, 1.0f);
    return out;
}

glm::vec4 environmentColour(const TexEnvState& env, InternalFormat f, const glm::vec4& t, const glm::vec4& p,
                            const glm::vec4& primary) {
    const bool c = hasColour(f), a = hasAlpha(f);
    switch (env.mode) {
        case TexEnvMode::Replace: return glm::vec4(c ? glm::vec3(t) : glm::vec3(p), a ? t.a : p.a);
        case TexEnvMode::Decal: return glm::vec4(a ? glm::vec3(t) * t.a + glm::vec3(p) * (1.0f - t.a) : glm::vec3(t), p.a);
        case TexEnvMode::Add:
            return glm::vec4(c ? glm::clamp(glm::vec3(t) + glm::vec3(p), 0.0f, 1.0f) : glm::vec3(p), a ? t.a * p.a : p.a);
        case TexEnvMode::Blend: {
            const glm::vec3 blended = glm::vec3(env.color) * glm::vec3(t) + glm::vec3(p) * (1.0f - glm::vec3(t));
            return glm::vec4(c ? blended : glm::vec3(p), a ? t.a * p.a : p.a);
        }
        case TexEnvMode::Combine:
            return combineColour(env.combine, glm::vec4(c ? glm::vec3(t) : glm::vec3(0.0f), a ? t.a : 1.0f), p, env.color, primary);
        default: return p * t;
    }
}

}  // namespace lampa
