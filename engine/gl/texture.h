// A texture as both renderers receive it: RGBA8 texels (never sRGB: fixed-function GL does no sRGB
// decoding), every mip level already built on the CPU (buildMipLevels), and GL's sampler state.
// Neither GL nor Vulkan ever generates mip levels, so both sample the very same texels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_enums.h"
#include "gl/gl_state.h"

namespace lampa {

// GL's sampler state of a texture object (GL 2.1 section 3.8.4; the enums and their GL values: gl_enums.h).
// Wraps are Repeat, ClampToEdge or MirroredRepeat (the ones glTF allows); the minification filter is kept as
// its two halves (minFilterOf / setMinFilter give GL's one value).
struct TexSampler {
    TexWrap wrapS = TexWrap::Repeat, wrapT = TexWrap::Repeat;
    TexFilter mag = TexFilter::Linear;
    TexFilter min = TexFilter::Linear;  // the filter within one level
    bool mipmapped = true;              // a *_MIPMAP_* minification filter
    TexFilter mip = TexFilter::Linear;  // between levels (mipmapped only)
    // GL 1.4 GL_TEXTURE_LOD_BIAS, as the program gave it (the texture object's plus the unit's): added to
    // lambda (GL 2.1 section 3.8.8); the sampler gets samplerLodBias() of it.
    float lodBias = 0;
    // EXT_texture_filter_anisotropic's GL_TEXTURE_MAX_ANISOTROPY_EXT (1.2 sampler "maxAnisotropy"): 1 is off.
    float maxAnisotropy = 1;
    // GL 1.2 GL_TEXTURE_MIN_LOD / MAX_LOD (1.2 sampler "minLod", "maxLod"): lambda clamped to them (GL 2.1 section
    // 3.8.8); GL's defaults -1000 and 1000 clamp nothing.
    float minLod = -1000, maxLod = 1000;

    bool operator==(const TexSampler&) const = default;
};

// The bias the sampler applies: Mesa 22.3's state tracker (st_convert_sampler) clamps the sum to [-16, 16]
// and rounds it to a multiple of 1/256 before llvmpipe's sampler sees it. Measured (trace_textures, biases 0.6
// and -0.8 over the program's own mip levels): rounded to the nearest 1/256, 0 pixels against the program;
// floored, 1,492 pixels; unrounded, 702.
float samplerLodBias(const TexSampler& s);
// One bias so clamped and rounded (Mesa's util_quantize_lod_bias): samplerLodBias is this of the sampler's.
float quantizedLodBias(float bias);

struct TexLevel {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> pixels;  // RGBA8, rows top (glTF's v = 0) first, tightly packed
};

struct Texture {
    std::string name;              // "textures[N] (images[M])" for messages
    std::vector<TexLevel> levels;  // levels[0] is the image; more only when sampler.mipmapped
    TexSampler sampler;
    // The base internal format (GL 2.1 table 3.15; LAMPA_fixed_function 1.2 texture "baseFormat"): which of R, G,
    // B and A the texture has, the row of tables 3.22-3.23 a texture environment reads. The texels are RGBA8 with
    // a missing component 255 (ALPHA (1, 1, 1, A), LUMINANCE (L, L, L, 1), INTENSITY (I, I, I, I), RGB (R, G, B,
    // 1)), which GL_MODULATE multiplies by exactly; the other environments take Cf or Af for it.
    InternalFormat baseFormat = InternalFormat::Rgba;
    // Some node copies framebuffer pixels into level 0 (1.2 node "copies", gl_state.h TextureCopy): the copied
    // texels are the framebuffer's RGBA, so the renderers read the texture through its base format (Vulkan: the
    // view's swizzle, e.g. LUMINANCE (R, R, R, 1); GL: the internal format) rather than the stored layout above.
    bool copyTarget = false;
};

// Whether a base format has colour (R, G, B or L or I) and alpha (A or I) components (table 3.15).
inline constexpr bool hasColour(InternalFormat f) { return f != InternalFormat::Alpha; }
inline constexpr bool hasAlpha(InternalFormat f) {
    return f == InternalFormat::Alpha || f == InternalFormat::LuminanceAlpha || f == InternalFormat::Intensity ||
           f == InternalFormat::Rgba;
}
// GL 2.1 tables 3.22-3.23 as lampa draws them: DECAL is defined for RGB and RGBA only (undefined for the others),
// and ADD and BLEND treat INTENSITY apart (the alpha takes It too), which lampa does not carry. The reason, or nullptr.
inline const char* texEnvProblem(TexEnvMode mode, InternalFormat f) {
    if (mode == TexEnvMode::Decal && f != InternalFormat::Rgb && f != InternalFormat::Rgba)
        return "GL_DECAL of a texture other than RGB or RGBA (undefined in GL): not supported";
    if ((mode == TexEnvMode::Add || mode == TexEnvMode::Blend) && f == InternalFormat::Intensity)
        return "GL_ADD or GL_BLEND of an INTENSITY texture: not supported";
    return nullptr;
}

// GL_COMBINE of one unit (GL 2.1 section 3.8.13, tables 3.24-3.25) on the CPU, for explain: the texel as the base
// format gives it (a missing colour 0, a missing alpha 1), the previous colour (unit 0: the primary colour) and
// GL_TEXTURE_ENV_COLOR, in the operation order of fixed_function.frag's combine() (Mesa 22.3's program).
glm::vec4 combineColour(const CombineState& c, const glm::vec4& texel, const glm::vec4& previous, const glm::vec4& constant);
// ... of a unit past 0, whose PRIMARY_COLOR (`primary`, the fragment's colour) is not its PREVIOUS.
glm::vec4 combineColour(const CombineState& c, const glm::vec4& texel, const glm::vec4& previous, const glm::vec4& constant,
                        const glm::vec4& primary);
// One unit's texture environment (GL 2.1 tables 3.22-3.25) on the CPU, for explain, as fixed_function.frag's
// environment() and combine compute it: the texel of a texture of base format `f` (as stored: a missing component
// 1), the previous colour, the fragment's primary colour (GL_COMBINE's PRIMARY_COLOR).
glm::vec4 environmentColour(const TexEnvState& env, InternalFormat f, const glm::vec4& texel, const glm::vec4& previous,
                            const glm::vec4& primary);

// GL_CLAMP (GL 2.1 section 3.8.7) as lampa draws it: with GL_LINEAR for both filters and no mip levels, the
// default border colour and a base format other than ALPHA (textures.cpp: the border is then one of Vulkan's own
// border colours; with two filters or levels the clamped coordinate would change lambda). The reason, or nullptr.
inline const char* clampProblem(const Texture& t) {
    const TexSampler& s = t.sampler;
    if (s.wrapS != TexWrap::Clamp && s.wrapT != TexWrap::Clamp) return nullptr;
    if (s.mag != TexFilter::Linear || s.min != TexFilter::Linear || s.mipmapped)
        return "GL_CLAMP with other than GL_LINEAR for both filters (no mip levels): not supported";
    if (t.baseFormat == InternalFormat::Alpha) return "GL_CLAMP of an ALPHA texture: not supported";
    return nullptr;
}

// GL_TEXTURE_MIN_FILTER's value for the sampler's min, mipmapped and mip (GL 2.1 table 3.20), and back.
TexMinFilter minFilterOf(const TexSampler& s);
void setMinFilter(TexSampler& s, TexMinFilter f);

// glTF sampler values (GL enums) -> TexSampler; absent filters (0) mean LINEAR / LINEAR_MIPMAP_LINEAR, an
// absent wrap (0) REPEAT. Returns false for a value glTF does not allow.
bool samplerFromGl(int magFilter, int minFilter, int wrapS, int wrapT, TexSampler& out);

// The full chain of levels below `base` down to 1x1, as GL numbers them (level i is max(1, floor(w/2^i)) x
// max(1, floor(h/2^i))). Each texel of level i+1 is the rounded mean of the 2x2 block of level i at
// (2x, 2y)..(2x+1, 2y+1), indices clamped to the level (an odd last row/column is repeated, a 1-wide
// dimension averages a texel with itself): (a + b + c + d + 2) / 4 per channel, in integers.
std::vector<TexLevel> buildMipLevels(TexLevel base);

}  // namespace lampa
