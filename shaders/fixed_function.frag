#version 450
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_state.h"
// GL fixed-function fragment stage with one GL_MODULATE texture unit: the interpolated colour of the face GL picks by
// window-space winding (gl_FrontFacing), plus the secondary colour (GL_SEPARATE_SPECULAR_COLOR) added
// after interpolation, then clamped to [0,1]. RGBA8 targets clamp on store the same way; for float
// targets the clamp is what OSMesa's GL_FLOAT buffer shows (measured, docs/exactness.md).
#ifdef LAMPA_FLAT
#define SHADE flat
#else
#define SHADE
#endif
// The fragment variant (engine/scene/state_key.h ShaderVariant) is fixed at build time: shaders/CMakeLists.txt
// compiles all 32 (x smooth/flat), LAMPA_VARIANT_TWO_SIDED, LAMPA_VARIANT_TEXTURED, LAMPA_VARIANT_SEPARATE_SPECULAR,
// LAMPA_VARIANT_ALPHA_TEST and LAMPA_VARIANT_FOG each 0 or 1. A variant DECLARES only the inputs it reads: llvmpipe sets up the
// interpolation of every declared input on every triangle, read or not (measured: on a million triangles
// that was a third of lampa's frame, docs/performance.md), and lavapipe then drops the vertex outputs
// nobody declares. A one-sided scene reads only the front colours, an untextured one samples nothing
// (p * 1.0 is exact, so skipping it changes no bit), and the secondary colour is read only under
// GL_SEPARATE_SPECULAR_COLOR; the arithmetic that remains is the same.
layout(location = 0) SHADE in vec4 frontPrimary;
#if LAMPA_VARIANT_SEPARATE_SPECULAR
layout(location = 1) SHADE in vec4 frontSecondary;
#endif
#if LAMPA_VARIANT_TWO_SIDED
layout(location = 2) SHADE in vec4 backPrimary;
#if LAMPA_VARIANT_SEPARATE_SPECULAR
layout(location = 3) SHADE in vec4 backSecondary;
#endif
#endif

#if LAMPA_VARIANT_TEXTURED
layout(location = 4) in vec4 texCoord;
// The texture (untextured draws bind a 1x1 white texture: GL_MODULATE's x * 1.0 is exact).
layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;
// glTexEnv's mode (specialisation constant 20, TexEnvMode's order: 0 MODULATE, 1 DECAL, 2 BLEND, 3 REPLACE,
// 4 ADD) and the texture's components (21: bit 0 colour, bit 1 alpha; its base format, GL 2.1 table 3.15).
layout(constant_id = 20) const uint TEX_ENV = 0u;
layout(constant_id = 21) const uint TEX_FORMAT = 3u;
#endif
#if LAMPA_VARIANT_FOG || LAMPA_VARIANT_TEXTURED
// The draw's block (the vertex stage's), read for values only: the fog's constants, GL_TEXTURE_ENV_COLOR.
layout(std140, set = 0, binding = 0) uniform DrawBlock { GpuDraw d; };
#endif

// glTF MASK (rule A2): glEnable(GL_ALPHA_TEST), glAlphaFunc(GL_GEQUAL, alphaRef). Vulkan has no alpha test,
// so the fragment is discarded here. OSMesa's llvmpipe compares in the colour buffer's precision: for an
// RGBA8 buffer both the alpha and the reference are first converted to 8 bits (lp_build_alpha_test,
// lp_bld_alpha.c; both clamped to [0, 1] first), for a float buffer it compares floats, the reference
// unclamped (st_atom_depth.c hands over Color.AlphaRefUnclamped). ALPHA_TEST_UNORM8 (specialisation
// constant 4) follows the target's format.
layout(constant_id = 4) const bool ALPHA_TEST_UNORM8 = true;
// glAlphaFunc's function (specialisation constant 17): GL's value minus GL_NEVER, 0 NEVER .. 7 ALWAYS; glTF
// MASK's GL_GEQUAL (6) by default.
layout(constant_id = 17) const uint ALPHA_FUNC = 6u;
#if LAMPA_VARIANT_ALPHA_TEST
layout(location = 5) flat in float alphaRef;
#endif

#if LAMPA_VARIANT_FOG
// GL_FOG (GL 2.1 section 3.10): the interpolated distance, the draw's fog constants (the vertex stage's block,
// read for values only) and the function (specialisation constant 19): 0 no fog (a draw without GL_FOG in a
// frame with some), 1 LINEAR, 2 EXP, 3 EXP2.
layout(location = 6) in float fogCoord;
layout(constant_id = 19) const uint FOG_MODE = 0u;

// The fog Mesa 22.3 appends to the fixed-function fragment program (its NIR, ST_DEBUG=nir): the factor f from
// STATE_FOG_PARAMS_OPTIMIZED, LINEAR z * p.x + p.y, EXP 2^-(z * p.z), EXP2 2^-((z * p.w)^2), clamped to
// [0, 1]; then red, green and blue as fogColour * (1 - f) + c * f, each product rounded, alpha kept.
vec4 fogged(vec4 c) {
    precise float f;
    if (FOG_MODE == 1u) {
        f = fogCoord * d.fogParams.x + d.fogParams.y;
    } else if (FOG_MODE == 2u) {
        precise float t = fogCoord * d.fogParams.z;
        f = exp2(-t);
    } else {
        precise float t = fogCoord * d.fogParams.w;
        t = t * t;
        f = exp2(-t);
    }
    f = min(max(f, 0.0), 1.0);
    precise float g = 1.0 - f;
    precise vec3 rgb = d.fogColor.rgb * g + c.rgb * f;
    return vec4(rgb, c.a);
}
#endif

#if LAMPA_VARIANT_ALPHA_TEST
// GL 2.1 section 4.1.4: the fragment passes when (alpha FUNC ref) holds.
bool alphaPasses(float a, float r) {
    switch (ALPHA_FUNC) {
        case 0u: return false;
        case 1u: return a < r;
        case 2u: return a == r;
        case 3u: return a <= r;
        case 4u: return a > r;
        case 5u: return a != r;
        case 6u: return a >= r;
        default: return true;
    }
}
#endif

// llvmpipe's float -> 8-bit conversion of a value in [0, 1] (lp_build_clamped_float_to_unsigned_norm):
// x * (255/256) + 2^15 rounds x * 255 to nearest in the float's last 8 mantissa bits.
uint unorm8(float x) {
    precise float y = clamp(x, 0.0, 1.0) * (255.0 / 256.0) + 32768.0;
    return floatBitsToUint(y) & 255u;
}

layout(location = 0) out vec4 outColor;

void main() {
#if LAMPA_VARIANT_TWO_SIDED
    vec4 p = !gl_FrontFacing ? backPrimary : frontPrimary;
#else
    vec4 p = frontPrimary;
#endif
#if LAMPA_VARIANT_TEXTURED
    // The texture environment (GL 2.1 section 3.8.13, tables 3.22-3.23) before the colour sum, as Mesa 22.3's
    // fixed-function fragment program computes it (ST_DEBUG=nir). The lookup is projective (s/q, t/q) as Mesa's
    // program does it (q interpolates 1 without a texture matrix).
    const vec4 t = textureProj(baseColorTexture, texCoord);
    const bool hasC = (TEX_FORMAT & 1u) != 0u, hasA = (TEX_FORMAT & 2u) != 0u;
    if (TEX_ENV == 0u) {
        p = p * t;  // MODULATE: Cf Ct, Af At (a component the texture lacks is stored as 1)
    } else if (TEX_ENV == 3u) {
        p = vec4(hasC ? t.rgb : p.rgb, hasA ? t.a : p.a);  // REPLACE: Ct, At where the texture has them
    } else if (TEX_ENV == 1u) {
        // DECAL (RGB, RGBA): Cf (1 - At) + Ct At, Af; for RGB, Ct.
        precise vec3 c = t.rgb * t.a + p.rgb * (1.0 - t.a);
        p = vec4(hasA ? c : t.rgb, p.a);
    } else if (TEX_ENV == 4u) {
        // ADD: Cf + Ct clamped to [0, 1], Af At.
        const vec3 c = clamp(t.rgb + p.rgb, 0.0, 1.0);
        p = vec4(hasC ? c : p.rgb, hasA ? t.a * p.a : p.a);
    } else {
        // BLEND: Cf (1 - Ct) + Cc Ct, Af At.
        precise vec3 c = d.texEnvColor.rgb * t.rgb + p.rgb * (1.0 - t.rgb);
        p = vec4(hasC ? c : p.rgb, hasA ? t.a * p.a : p.a);
    }
#endif
#if LAMPA_VARIANT_SEPARATE_SPECULAR
#if LAMPA_VARIANT_TWO_SIDED
    const vec4 s = !gl_FrontFacing ? backSecondary : frontSecondary;
#else
    const vec4 s = frontSecondary;
#endif
    p = vec4(p.rgb + s.rgb, p.a);
#endif
#if LAMPA_VARIANT_FOG
    // Fog acts on the colour sum, before any clamp (the program's last step; GL 2.1 section 3.10).
    if (FOG_MODE != 0u) p = fogged(p);
#endif
    // The fragment colour is clamped to [0,1] (GL 2.1 section 3.9; Mesa clamps fixed-function fragment
    // colours for OSMesa's float buffer too): interpolated clamped vertex colours can still come out a few
    // ULP below 0 at triangle edges, and the separate-specular sum can exceed 1.
    outColor = clamp(p, 0.0, 1.0);
#if LAMPA_VARIANT_ALPHA_TEST
    // The alpha test (GL 2.1 section 4.1.4) runs on the final fragment colour, after the colour sum.
    if (alphaRef >= 0.0) {
        const bool pass = ALPHA_TEST_UNORM8 ? alphaPasses(float(unorm8(outColor.a)), float(unorm8(alphaRef)))
                                            : alphaPasses(outColor.a, alphaRef);
        if (!pass) discard;
    }
#endif
}
