#version 450
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_state.h"
#include "mesa_fma.glsl"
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
// GL_COMBINE (TEX_ENV 5; GL 1.3, GL 2.1 section 3.8.13 tables 3.24-3.25): 23 the functions and scales, 24 the
// sources and operands, packed as engine/vk/pipeline.cpp combineFunctions / combineArguments say.
layout(constant_id = 23) const uint COMBINE_FUNCS = 0u;
layout(constant_id = 24) const uint COMBINE_ARGS = 0u;
// GL_CLAMP (GL 2.1 section 3.8.7) of the texture's s (bit 0) and t (bit 1): the coordinate clamped to [0, 1], then
// sampled with a border (the sampler's CLAMP_TO_BORDER), which at 0 and 1 blends the border in as GL's does.
layout(constant_id = 25) const uint TEX_CLAMP = 0u;
#endif
// The draw's block (the vertex stage's), read for values only: the fog's constants, GL_TEXTURE_ENV_COLOR,
// GL_POINT_SMOOTH's k.
layout(std140, set = 0, binding = 0) uniform DrawBlock { GpuDraw d; };

// GL_POINT_SMOOTH (specialisation constant 22, a point draw) as Mesa 22.3 draws it for llvmpipe: the draw
// module's aapoint stage (draw_pipe_aapoint.c) makes each point a square 2r wide around its window position,
// two triangles (v0 v1 v2) and (v0 v2 v3) from the corner (x - r, y - r) round, with a coordinate (s, t) from
// -1 to 1 across it, and adds to the fragment shader (nir_lower_aapoint_fs): dist = s^2 + t^2; a fragment
// with 1 < dist is discarded; the alpha is multiplied by (1 - dist) / (1 - k) where k >= dist, else by 1 --
// the selection the other way round from the comment above it in Mesa, so the inner circle's alpha rises
// (clamped to 1 by the colour buffer) and no alpha falls. Reproduced here bit for bit, measured on 898,000
// pixels of random points against OSMesa (tools/mesa_probes/smooth_points.c): which triangle holds the pixel;
// llvmpipe's coverage of the square from its corners snapped to 1/256 pixel (left and bottom edges in, as for
// a GL window); each triangle's plane of s and t as llvmpipe's setup computes it (lp_state_setup.c, the
// clockwise triangles with their first two vertices swapped) and evaluated at the pixel with fused
// multiply-adds (lp_bld_interp.c). The point's window position comes from the vertex stage (pointWindow), in
// the rows of a GL window from the top; lavapipe's point is one pixel wider on each side (glSmoothPoint).
layout(constant_id = 22) const bool SMOOTH_POINTS = false;
layout(location = 7) flat in vec4 pointWindow;

#if LAMPA_VARIANT_TEXTURED
// GL_COMBINE as Mesa 22.3's fixed-function fragment program builds it (ff_fragment_shader.cpp emit_texenv,
// emit_combine, emit_combine_source), operation for operation. An argument: its source (0 the texel, 1 the unit's
// GL_TEXTURE_ENV_COLOR, 2 PRIMARY_COLOR, the fragment's colour, 3 PREVIOUS, the unit before's result -- the primary
// colour for unit 0) under its operand (0 the colour, 1 one minus it, 2 its alpha, 3 one minus its alpha).
vec4 combineArgument(uint source, uint operand, vec4 t, vec4 k, vec4 primary, vec4 previous) {
    const vec4 s = source == 0u ? t : source == 1u ? k : source == 2u ? primary : previous;
    precise vec4 r = s;
    if (operand == 1u) r = 1.0 - s;
    else if (operand == 2u) r = vec4(s.a);
    else if (operand == 3u) r = vec4(1.0 - s.a);
    return r;
}
// One function of the three arguments (CombineFunc's order): REPLACE a0, MODULATE a0 a1, ADD a0 + a1, ADD_SIGNED
// (a0 + -0.5) + a1, INTERPOLATE a0 a2 + a1 (1 - a2), SUBTRACT a0 - a1, DOT3_RGB(A) x . y of x = a0 2 + -1, y = a1 2
// + -1 summed (x.b y.b + x.g y.g) + x.r y.r -- the order Mesa's program has once NIR has reassociated Mesa's
// (a0 + a1) + -0.5 and lowered its dot product (read with ST_DEBUG=nir; the other orders are 1 off in 8 pixels of
// trace_texenv combine).
vec4 combineFunction(uint f, vec4 a0, vec4 a1, vec4 a2) {
    precise vec4 r = a0;
    if (f == 1u) r = a0 * a1;
    else if (f == 2u) r = a0 + a1;
    else if (f == 3u) r = (a0 + -0.5) + a1;
    else if (f == 4u) r = a0 * a2 + a1 * (1.0 - a2);
    else if (f == 5u) r = a0 - a1;
    else if (f >= 6u) {
        precise vec3 x = a0.rgb * 2.0 + -1.0, y = a1.rgb * 2.0 + -1.0;
        precise float dp = (x.b * y.b + x.g * y.g) + x.r * y.r;
        r = vec4(dp);
    }
    return r;
}
// ADD, ADD_SIGNED, SUBTRACT and the dot products are clamped (Mesa's need_saturate) unless a scale follows, which
// clamps after it.
bool combineClamps(uint f) { return f == 2u || f == 3u || f == 5u || f >= 6u; }
// `funcs` as specialisation constant 23 packs them; a[0 .. 2] the RGB arguments, a[3 .. 5] the alpha ones.
vec4 combineOf(uint funcs, vec4 a[6]) {
    const uint rgbFunc = funcs & 7u, alphaFunc = (funcs >> 3) & 7u;
    const uint rgbShift = (funcs >> 6) & 3u, alphaShift = (funcs >> 8) & 3u;
    vec4 c = combineFunction(rgbFunc, a[0], a[1], a[2]);
    if (rgbShift == 0u && combineClamps(rgbFunc)) c = clamp(c, 0.0, 1.0);
    if (rgbFunc != 7u) {  // DOT3_RGBA: the alpha is the dot product too
        float alpha = combineFunction(alphaFunc, a[3], a[4], a[5]).a;
        if (alphaShift == 0u && combineClamps(alphaFunc)) alpha = clamp(alpha, 0.0, 1.0);
        c.a = alpha;
    }
    if (rgbShift != 0u || alphaShift != 0u) {
        precise vec4 scaled = c * vec4(vec3(float(1u << rgbShift)), float(1u << alphaShift));
        c = clamp(scaled, 0.0, 1.0);
    }
    return c;
}
// Unit 0's GL_COMBINE (constants 23, 24: two bits per source and operand), PREVIOUS and PRIMARY_COLOR both p.
vec4 combine(vec4 t, vec4 p) {
    vec4 a[6];
    for (uint i = 0u; i < 3u; ++i) {
        a[i] = combineArgument((COMBINE_ARGS >> (2u * i)) & 3u, (COMBINE_ARGS >> (6u + 2u * i)) & 3u, t, d.texEnvColor, p, p);
        a[3u + i] = combineArgument((COMBINE_ARGS >> (12u + 2u * i)) & 3u, (COMBINE_ARGS >> (18u + 2u * i)) & 3u, t,
                                    d.texEnvColor, p, p);
    }
    return combineOf(COMBINE_FUNCS, a);
}

// The environments but GL_COMBINE (GL 2.1 tables 3.22-3.23) of a unit whose texel is t, previous colour p, texture
// components `format` (bit 0 colour, bit 1 alpha) and GL_TEXTURE_ENV_COLOR k; env in TexEnvMode's order.
vec4 environment(uint env, uint format, vec4 t, vec4 p, vec4 k) {
    const bool hasC = (format & 1u) != 0u, hasA = (format & 2u) != 0u;
    if (env == 0u) return p * t;  // MODULATE: Cf Ct, Af At (a component the texture lacks is stored as 1)
    if (env == 3u) return vec4(hasC ? t.rgb : p.rgb, hasA ? t.a : p.a);  // REPLACE: Ct, At where the texture has them
    if (env == 1u) {
        // DECAL (RGB, RGBA): Cf (1 - At) + Ct At, Af; for RGB, Ct.
        precise vec3 c = t.rgb * t.a + p.rgb * (1.0 - t.a);
        return vec4(hasA ? c : t.rgb, p.a);
    }
    if (env == 4u) {
        // ADD: Cf + Ct clamped to [0, 1], Af At.
        const vec3 c = clamp(t.rgb + p.rgb, 0.0, 1.0);
        return vec4(hasC ? c : p.rgb, hasA ? t.a * p.a : p.a);
    }
    // BLEND: Cf (1 - Ct) + Cc Ct, Af At.
    precise vec3 c = k.rgb * t.rgb + p.rgb * (1.0 - t.rgb);
    return vec4(hasC ? c : p.rgb, hasA ? t.a * p.a : p.a);
}

// A texel of a texture sampled at (s, t, q) projectively; under GL_CLAMP (bit 0 s, bit 1 t) Mesa's division, the
// clamp, the lookup without a projector (unit 0's below says why).
vec4 texel(sampler2D tex, vec4 coord, uint clampAxes) {
    if (clampAxes == 0u) return textureProj(tex, coord);
    precise vec2 st = coord.xy * (1.0 / coord.w);
    if ((clampAxes & 1u) != 0u) st.x = clamp(st.x, 0.0, 1.0);
    if ((clampAxes & 2u) != 0u) st.y = clamp(st.y, 0.0, 1.0);
    return texture(tex, st);
}
#endif

#if LAMPA_VARIANT_UNITS
// GL 1.3 multitexture: texture units 1 .. 7 after unit 0, in order (GL 2.1 section 3.8.13: each unit's PREVIOUS the
// unit before's result, PRIMARY_COLOR the fragment's colour), as Mesa's program chains them (emit_texenv per unit).
// Each unit's coordinates, its texture (set 2) and three specialisation constants from 30 on (engine/vk/pipeline.cpp
// unitConstants): bit 0 on, 1-3 the environment, 4-5 the components, 6-7 GL_CLAMP's axes, 8-17 GL_COMBINE's
// functions; the RGB and the alpha arguments, 4 bits per source (0 .. 2) then per operand.
layout(location = 8) in vec4 unitCoord[LAMPA_MAX_UNITS - 1];
layout(set = 2, binding = 0) uniform sampler2D unitTextures[LAMPA_MAX_UNITS - 1];
layout(constant_id = 30) const uint UNIT1_MODE = 0u;
layout(constant_id = 31) const uint UNIT1_RGB = 0u;
layout(constant_id = 32) const uint UNIT1_ALPHA = 0u;
layout(constant_id = 33) const uint UNIT2_MODE = 0u;
layout(constant_id = 34) const uint UNIT2_RGB = 0u;
layout(constant_id = 35) const uint UNIT2_ALPHA = 0u;
layout(constant_id = 36) const uint UNIT3_MODE = 0u;
layout(constant_id = 37) const uint UNIT3_RGB = 0u;
layout(constant_id = 38) const uint UNIT3_ALPHA = 0u;
layout(constant_id = 39) const uint UNIT4_MODE = 0u;
layout(constant_id = 40) const uint UNIT4_RGB = 0u;
layout(constant_id = 41) const uint UNIT4_ALPHA = 0u;
layout(constant_id = 42) const uint UNIT5_MODE = 0u;
layout(constant_id = 43) const uint UNIT5_RGB = 0u;
layout(constant_id = 44) const uint UNIT5_ALPHA = 0u;
layout(constant_id = 45) const uint UNIT6_MODE = 0u;
layout(constant_id = 46) const uint UNIT6_RGB = 0u;
layout(constant_id = 47) const uint UNIT6_ALPHA = 0u;
layout(constant_id = 48) const uint UNIT7_MODE = 0u;
layout(constant_id = 49) const uint UNIT7_RGB = 0u;
layout(constant_id = 50) const uint UNIT7_ALPHA = 0u;

uvec3 unitConstants(int u) {
    switch (u) {
        case 0: return uvec3(UNIT1_MODE, UNIT1_RGB, UNIT1_ALPHA);
        case 1: return uvec3(UNIT2_MODE, UNIT2_RGB, UNIT2_ALPHA);
        case 2: return uvec3(UNIT3_MODE, UNIT3_RGB, UNIT3_ALPHA);
        case 3: return uvec3(UNIT4_MODE, UNIT4_RGB, UNIT4_ALPHA);
        case 4: return uvec3(UNIT5_MODE, UNIT5_RGB, UNIT5_ALPHA);
        case 5: return uvec3(UNIT6_MODE, UNIT6_RGB, UNIT6_ALPHA);
        default: return uvec3(UNIT7_MODE, UNIT7_RGB, UNIT7_ALPHA);
    }
}

// Unit u + 1 applied to `previous`; `primary` the fragment's colour.
vec4 applyUnit(int u, vec4 previous, vec4 primary) {
    const uvec3 c = unitConstants(u);
    if ((c.x & 1u) == 0u) return previous;  // off: the colour passes on
    const uint env = (c.x >> 1) & 7u, format = (c.x >> 4) & 3u;
    const vec4 t = texel(unitTextures[u], unitCoord[u], (c.x >> 6) & 3u);
    const vec4 k = d.units[u].texEnvColor;
    if (env != 5u) return environment(env, format, t, previous, k);
    const bool hasC = (format & 1u) != 0u, hasA = (format & 2u) != 0u;
    const vec4 tt = vec4(hasC ? t.rgb : vec3(0.0), hasA ? t.a : 1.0);
    vec4 a[6];
    for (uint i = 0u; i < 3u; ++i) {
        a[i] = combineArgument((c.y >> (4u * i)) & 15u, (c.y >> (12u + 4u * i)) & 15u, tt, k, primary, previous);
        a[3u + i] = combineArgument((c.z >> (4u * i)) & 15u, (c.z >> (12u + 4u * i)) & 15u, tt, k, primary, previous);
    }
    return combineOf(c.x >> 8, a);
}
#endif

// One attribute's plane over triangle (a, b, c) (positions xy, values z) as llvmpipe's setup computes it:
// (dadx, dady, a0) with a0 the value at pixel (0, 0) -- the pixel centre offset taken from a's position.
vec3 setupPlane(vec3 a, vec3 b, vec3 c) {
    precise float dx01 = a.x - b.x, dy01 = a.y - b.y, dx20 = c.x - a.x, dy20 = c.y - a.y;
    precise float ooa = 1.0 / (dx01 * dy20 - dx20 * dy01);
    precise float dy20o = dy20 * ooa, dy01o = dy01 * ooa, dx20o = dx20 * ooa, dx01o = dx01 * ooa;
    precise float da01 = a.z - b.z, da20 = c.z - a.z;
    precise float dadx = da01 * dy20o - da20 * dy01o;
    precise float dady = da20 * dx01o - da01 * dx20o;
    precise float a0 = a.z - (dadx * (a.x - 0.5) + dady * (a.y - 0.5));
    return vec3(dadx, dady, a0);
}

float interpolate(vec3 plane, vec2 pixel) {
    return mesa_fma(plane.y, pixel.y, mesa_fma(plane.x, pixel.x, plane.z));
}

// The alpha factor of this fragment of a smooth point (discarding the fragments GL does not draw).
float smoothPoint() {
    const float r = d.smoothPoint.x, k = d.smoothPoint.y;
    const vec2 centre = pointWindow.xy;
    const vec2 pixel = gl_FragCoord.xy - 0.5;  // the pixel's column and row from the top
    precise vec2 lo = centre - r, hi = centre + r;
    // The square's coverage: llvmpipe snaps the corners, less the pixel centre, to 1/256 pixel (rounding to
    // nearest even) and takes a pixel on the left or bottom edge in (GL's lower-left window).
    precise vec2 loOff = lo - 0.5, hiOff = hi - 0.5;
    const ivec2 fixedLo = ivec2(roundEven(loOff * 256.0)), fixedHi = ivec2(roundEven(hiOff * 256.0));
    const ivec2 at = ivec2(pixel) * 256;
    if (at.x < fixedLo.x || at.x >= fixedHi.x || at.y <= fixedLo.y || at.y > fixedHi.y) discard;
    // (v0 v1 v2) holds the pixels right of the diagonal v0 v2, (v0 v2 v3) the others.
    precise vec2 rel = (pixel + 0.5) - lo;
    const bool first = rel.x > rel.y;
    const vec2 v0 = lo, v1 = vec2(hi.x, lo.y), v2 = hi, v3 = vec2(lo.x, hi.y);
    const float oow = pointWindow.z;  // the vertices' 1 / w, the same at all four
    const float p = oow, m = -oow;     // s and t of 1 and -1, perspective-corrected (below)
    vec3 ps, pt;
    if (first) {
        ps = setupPlane(vec3(v1, p), vec3(v0, m), vec3(v2, p));
        pt = setupPlane(vec3(v1, m), vec3(v0, m), vec3(v2, p));
    } else {
        ps = setupPlane(vec3(v2, p), vec3(v0, m), vec3(v3, m));
        pt = setupPlane(vec3(v2, p), vec3(v0, m), vec3(v3, p));
    }
    // Perspective-correct, as every attribute of llvmpipe's (lp_state_setup.c apply_perspective_corr): the
    // values times the vertices' 1 / w (the same at all four), the interpolated value times 1 / (1 / w); the
    // constant k and 1 of the aapoint coordinate's third and fourth components go the same way.
    const float w = 1.0 / oow;
    precise float kw = k * oow, kk = kw * w, one = oow * w;
    const float s = interpolate(ps, pixel) * w, t = interpolate(pt, pixel) * w;
    precise float dist = s * s + t * t;
    if (one < dist) discard;
    precise float coverage = (1.0 / (one - kk)) * (one - dist);
    return kk >= dist ? coverage : one;
}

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
    // Under GL_CLAMP: Mesa's division (a reciprocal and a product), the clamp llvmpipe's GL_CLAMP applies (scaling
    // the clamped coordinate by the size equals clamping the scaled one), the lookup without a projector.
    const vec4 t = texel(baseColorTexture, texCoord, TEX_CLAMP);
    const vec4 primary = p;
    if (TEX_ENV == 5u) {
        // COMBINE: the texel as GL's sampler returns it for the base format (GL 2.1 table 3.21: a missing colour
        // is 0, a missing alpha 1), the primary colour as PREVIOUS and PRIMARY_COLOR.
        const bool hasC = (TEX_FORMAT & 1u) != 0u, hasA = (TEX_FORMAT & 2u) != 0u;
        p = combine(vec4(hasC ? t.rgb : vec3(0.0), hasA ? t.a : 1.0), p);
    } else {
        p = environment(TEX_ENV, TEX_FORMAT, t, p, d.texEnvColor);
    }
#if LAMPA_VARIANT_UNITS
    for (int u = 0; u < LAMPA_MAX_UNITS - 1; ++u) p = applyUnit(u, p, primary);
#endif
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
    // The aapoint stage's factor multiplies the program's clamped alpha (Mesa applies it to the shader llvmpipe
    // gets, after the colour clamp); the alpha test and the colour buffer see the product.
    if (SMOOTH_POINTS) outColor.a = outColor.a * smoothPoint();
#if LAMPA_VARIANT_ALPHA_TEST
    // The alpha test (GL 2.1 section 4.1.4) runs on the final fragment colour, after the colour sum.
    if (alphaRef >= 0.0) {
        const bool pass = ALPHA_TEST_UNORM8 ? alphaPasses(float(unorm8(outColor.a)), float(unorm8(alphaRef)))
                                            : alphaPasses(outColor.a, alphaRef);
        if (!pass) discard;
    }
#endif
}
