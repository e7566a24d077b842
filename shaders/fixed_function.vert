#version 450
// GL fixed-function vertex stage: transform, eye-space (or object-space) normal, per-vertex lighting for
// front and back faces, colours clamped to [0,1] per vertex (Gouraud).
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_state.h"
#include "lighting.glsl"
#include "mesa_fma.glsl"

// The per-draw block: a uniform block read for values only. Every branch is decided by the specialisation
// constants below (the draw's vertex key, engine/scene/state_key.h VertexKey), so after specialisation the
// shader is straight-line code for one key, as Mesa generates one program per key (ffvertex_prog.c), and
// every load has a constant offset (llvmpipe loads it once for all lanes; a storage-buffer load runs a loop
// over the lanes). Mesa 22.3's lavapipe "inlines" uniform-block values that decide branches and compiles a
// new shader per vkCmdBindDescriptorSets (update_inline_shader_state, lvp_execute.c; issue 11): nothing
// here may branch on `d`. GpuDraw has only vec4-aligned members (std140, tests/test_gpu_layout.cpp).
layout(std140, set = 0, binding = 0) uniform DrawBlock { GpuDraw d; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inUV;
layout(location = 4) in float inFogCoord;  // _LAMPA_FOG_COORD (glFogCoord), 0 where a primitive has none
#if LAMPA_VARIANT_UNITS
// GL 1.3 multitexture: each vertex's TEXCOORD_0 .. 7 sets (binding 1, engine/vk/renderer.cpp), which texture units
// 1 .. 7 read as their vertex key says (LAMPA_UNIT_SET_SHIFT).
layout(location = 5) in vec2 inSet0;
layout(location = 6) in vec2 inSet1;
layout(location = 7) in vec2 inSet2;
layout(location = 8) in vec2 inSet3;
layout(location = 9) in vec2 inSet4;
layout(location = 10) in vec2 inSet5;
layout(location = 11) in vec2 inSet6;
layout(location = 12) in vec2 inSet7;
#endif

#ifdef LAMPA_FLAT
#define SHADE flat
#else
#define SHADE
#endif
// The frame's variant is compiled in (shaders/CMakeLists.txt: LAMPA_VARIANT_TWO_SIDED, LAMPA_VARIANT_TEXTURED,
// LAMPA_VARIANT_SEPARATE_SPECULAR, LAMPA_VARIANT_ALPHA_TEST, as for the fragment stage): this stage declares as outputs
// exactly the inputs the variant's fragment stage declares (fixed_function.frag says why). What a variant
// does not pass on is a private variable here: written, never read, removed by the compiler.
const bool TWO_SIDED = LAMPA_VARIANT_TWO_SIDED != 0;  // a one-sided frame never computes the back colours
const bool TEXTURED = LAMPA_VARIANT_TEXTURED != 0;    // an untextured one writes no texture coordinate
const bool ALPHA_TEST = LAMPA_VARIANT_ALPHA_TEST != 0;  // some draw of the frame alpha-tests (glTF MASK)
const bool FOG = LAMPA_VARIANT_FOG != 0;                // some draw of the frame is fogged (GL_FOG)
// User clip planes (GL 2.1 section 2.12): some draw of the frame has them. llvmpipe's draw module clips a GL
// program's triangles by each plane in clip space, the distance dot4(clip position, _ClipUserPlane) summed
// x, y, z, w in C (draw_pipe_clip.c getclipdist); lavapipe's clips by gl_ClipDistance with the same clipper, so
// the distances written here are that sum. Planes past the draw's count are never clipped by (1).
#if LAMPA_VARIANT_CLIP
out float gl_ClipDistance[6];
#endif

layout(location = 0) SHADE out vec4 frontPrimary;
#if LAMPA_VARIANT_SEPARATE_SPECULAR
layout(location = 1) SHADE out vec4 frontSecondary;
#else
vec4 frontSecondary;
#endif
#if LAMPA_VARIANT_TWO_SIDED
layout(location = 2) SHADE out vec4 backPrimary;
#else
vec4 backPrimary;
#endif
#if LAMPA_VARIANT_TWO_SIDED && LAMPA_VARIANT_SEPARATE_SPECULAR
layout(location = 3) SHADE out vec4 backSecondary;
#else
vec4 backSecondary;
#endif
// The material's TEXCOORD_n as GL's (s, t, 0, 1): passed through (Mesa MOVes it) with an identity texture
// matrix, else through GpuDraw.textureMatrix (KHR_texture_transform). Always smooth: glShadeModel(GL_FLAT)
// flattens colours only.
#if LAMPA_VARIANT_TEXTURED
layout(location = 4) out vec4 texCoord;
#else
vec4 texCoord;
#endif
// glAlphaFunc(GL_GEQUAL, ref)'s reference for the fragment stage (glTF MASK's alphaCutoff; < 0: no test).
#if LAMPA_VARIANT_ALPHA_TEST
layout(location = 5) flat out float alphaRef;
#else
float alphaRef;
#endif
// GL_FOG's distance (Mesa's VARYING_SLOT_FOGC, build_fog with GL_EYE_PLANE_ABSOLUTE_NV, GL's GL_FRAGMENT_DEPTH):
// |z| of the vertex in eye space, interpolated as every varying (never flat: glShadeModel flattens colours).
#if LAMPA_VARIANT_FOG
layout(location = 6) out float fogCoord;
#else
float fogCoord;
#endif
// GL_POINT_SMOOTH: the point's window position (xy) and 1 / w (z, the draw module's), written by smooth point draws
// only (glSmoothPoint). The fragment stage declares it in every variant and reads it only there (one flat
// input; lampa bench of the room unchanged, 0.89-1.08x the reference).
layout(location = 7) flat out vec4 pointWindow;
// Texture units 1 .. 7 (LAMPA_VARIANT_UNITS): each one's coordinates, as unit 0's texCoord.
#if LAMPA_VARIANT_UNITS
layout(location = 8) out vec4 unitCoord[LAMPA_MAX_UNITS - 1];
#endif

// The draw's vertex key (VertexKey): GpuDraw.flags x, y and z and each light's GpuLight.flags.x, the same
// bits (the block keeps them for the CPU's mirror, scene/lighting_breakdown). The light loop's bound is a
// constant, so the loop unrolls and lightFlags(i) folds to each light's bits.
layout(constant_id = 5) const int DRAW_FLAGS = 0;
layout(constant_id = 6) const int COLOR_MATERIAL = 0;
layout(constant_id = 7) const int LIGHT_COUNT = 0;
layout(constant_id = 8) const int LIGHT0 = 0;
layout(constant_id = 9) const int LIGHT1 = 0;
layout(constant_id = 10) const int LIGHT2 = 0;
layout(constant_id = 11) const int LIGHT3 = 0;
layout(constant_id = 12) const int LIGHT4 = 0;
layout(constant_id = 13) const int LIGHT5 = 0;
layout(constant_id = 14) const int LIGHT6 = 0;
layout(constant_id = 15) const int LIGHT7 = 0;

// The generic pipeline (GENERIC_KEY, constant id 16) runs the same code with the key decided per vertex, for
// the draws beyond the renderer's budget of specialised keys (vk::kMaxVertexKeys: every key is a pipeline, and
// a file can name thousands): it reads the key's bits from the block's flags through a storage-buffer view of
// the same memory (binding 1). lavapipe never inlines storage-buffer loads (issue 11); the values still come
// from the uniform block. Slower per vertex, the same arithmetic, so the same pixels.
layout(constant_id = 16) const bool GENERIC_KEY = false;
// Texture units 1 .. 7: the vertex key's GpuUnit.flags.x of each (0: off).
layout(constant_id = 51) const int UNIT1 = 0;
layout(constant_id = 52) const int UNIT2 = 0;
layout(constant_id = 53) const int UNIT3 = 0;
layout(constant_id = 54) const int UNIT4 = 0;
layout(constant_id = 55) const int UNIT5 = 0;
layout(constant_id = 56) const int UNIT6 = 0;
layout(constant_id = 57) const int UNIT7 = 0;
// A point draw (the pipeline's topology): GL 2.1 section 3.3.1's aliased points as llvmpipe rasterises them
// (below, glPoint).
layout(constant_id = 18) const bool POINTS = false;
// A point draw under GL_POINT_SMOOTH (below, glSmoothPoint; the fragment stage's smoothPoint).
layout(constant_id = 22) const bool SMOOTH_POINTS = false;

// The draw's viewport transform as lavapipe computes it from the VkViewport (renderer.cpp): window = ndc * scale
// + translate, in the target's rows from the top (scale.y is negative: GL's y-up window).
// From backFrom on (vertex indices: engine/vk/renderer.cpp), the vertices are the copies of a quads or polygon
// draw in glPolygonMode GL_LINE / GL_POINT that a back face's edges or points use: they take the back colours,
// as GL's draw module gives a back face's edges (draw_pipe_twoside.c, before draw_pipe_unfilled.c).
layout(push_constant) uniform Raster { vec2 scale, translate; layout(offset = 32) int backFrom; } raster;
layout(std430, set = 0, binding = 1) readonly buffer DrawKeyBlock { GpuDraw dk; };

int drawFlags() { return GENERIC_KEY ? dk.flags.x : DRAW_FLAGS; }
int colorMaterial() { return GENERIC_KEY ? dk.flags.y : COLOR_MATERIAL; }
int lightCount() { return GENERIC_KEY ? dk.flags.z : LIGHT_COUNT; }

int lightFlags(int i) {
    if (GENERIC_KEY) return dk.lights[i].flags.x;
    switch (i) {
        case 0: return LIGHT0;
        case 1: return LIGHT1;
        case 2: return LIGHT2;
        case 3: return LIGHT3;
        case 4: return LIGHT4;
        case 5: return LIGHT5;
        case 6: return LIGHT6;
        default: return LIGHT7;
    }
}

// Unit u + 1's bits (u 0 .. 6).
int unitFlags(int u) {
#if LAMPA_VARIANT_UNITS
    if (GENERIC_KEY) return dk.units[u].flags.x;
    switch (u) {
        case 0: return UNIT1;
        case 1: return UNIT2;
        case 2: return UNIT3;
        case 3: return UNIT4;
        case 4: return UNIT5;
        case 5: return UNIT6;
        default: return UNIT7;
    }
#else
    return 0;
#endif
}

bool has(int bits, int bit) { return (bits & bit) != 0; }

// The material colour for one face, or the vertex colour when glColorMaterial tracks it.
vec4 materialColour(vec4 value, int face, int bit) {
    return has(colorMaterial() >> (4 * face), bit) ? inColor : value;
}

// Lights one face. `side` is +1 for the front and -1 for the back (Mesa negates N.L and N.H for the back).
void lightFace(int face, float side, vec3 n, vec3 eyePos, vec3 eyeHat,
               out vec4 primary, out vec4 secondary) {
    const int f = drawFlags();
    const bool separate = has(f, LAMPA_SEPARATE_SPECULAR);
    const bool shin0 = has(f, LAMPA_SHININESS_ZERO);
    vec4 ambientMat = materialColour(d.materialAmbient[face], face, LAMPA_CM_AMBIENT);
    vec4 diffuseMat = materialColour(d.materialDiffuse[face], face, LAMPA_CM_DIFFUSE);
    vec4 specularMat = materialColour(d.materialSpecular[face], face, LAMPA_CM_SPECULAR);
    vec4 emissionMat = materialColour(d.materialEmission[face], face, LAMPA_CM_EMISSION);
    float shininess = face == 0 ? d.params.x : d.params.y;

    // Scene colour: emission + light-model ambient x material ambient; alpha is the diffuse alpha.
    precise vec3 c0 = d.lightModelAmbient.xyz * ambientMat.xyz + emissionMat.xyz;
    precise vec3 c1 = vec3(0.0);

    for (int i = 0; i < lightCount(); ++i) {
        const GpuLight l = d.lights[i];
        const int lf = lightFlags(i);
        if (!has(lf, LAMPA_LIGHT_ENABLED)) continue;
        vec3 vp;           // direction to the light (unit)
        vec3 halfVec = vec3(0.0);
        float att = 1.0;
        bool attenuated = false;
        if (!has(lf, LAMPA_LIGHT_POSITIONAL)) {
            vp = l.position.xyz;  // normalised on the CPU (STATE_LIGHT_POSITION_NORMALIZED)
            if (!shin0)
                halfVec = has(f, LAMPA_LOCAL_VIEWER) ? normalize3(vp - eyeHat) : l.halfVector.xyz;
        } else {
            precise vec3 v = l.position.xyz - eyePos;
            float d2 = dp3(v, v);
            float rsq = inversesqrt(d2);
            vp = v * rsq;
            if (has(lf, LAMPA_LIGHT_ATTENUATED)) {
                // 1 / (k0 + k1*d + k2*d^2), as the program forms it: d = sqrt(d2), k0 scaled by rsq*d.
                float dist = sqrt(d2);
                precise float da = l.attenuation.z * d2 + l.attenuation.y * dist;
                da = da + l.attenuation.x * (rsq * dist);
                att = 1.0 / da;
                attenuated = true;
            }
            if (!shin0) {
                precise vec3 h = has(f, LAMPA_LOCAL_VIEWER) ? vp - eyeHat : vec3(vp.xy, vp.z + 1.0);
                halfVec = normalize3(h);
            }
        }
        if (has(lf, LAMPA_LIGHT_SPOT)) {
            // Spot factor (also for directional lights): (cosCutoff < -VP.dir) ? pow(|-VP.dir|, e) : 0.
            precise float sc = -(vp.z * l.spotDirection.z) + -(vp.y * l.spotDirection.y);
            sc = sc + -(vp.x * l.spotDirection.x);
            float inside = (l.spotDirection.w < sc) ? 1.0 : 0.0;
            float spot = inside * pow(abs(sc), l.attenuation.w);
            att = attenuated ? att * spot : spot;
            attenuated = true;
        }

        float nDotL = side * dp3(n, vp);
        vec2 factors;
        if (shin0) {
            // Mesa: all dots are N.L; LIT only runs for attenuated lights (pow(max(N.L,0), N.L)).
            factors = attenuated ? lit(nDotL, nDotL, nDotL) : degenerateLit(nDotL);
        } else {
            factors = lit(nDotL, side * dp3(n, halfVec), shininess);
        }

        precise vec3 ambientProduct = l.ambient.xyz * ambientMat.xyz;
        precise vec3 diffuseProduct = l.diffuse.xyz * diffuseMat.xyz;
        precise vec3 specularProduct = l.specular.xyz * specularMat.xyz;
        if (attenuated) {
            precise vec2 fa = factors * att;
            c0 = att * ambientProduct + c0;
            factors = fa;
        } else {
            c0 = ambientProduct + c0;
        }
        c0 = factors.x * diffuseProduct + c0;
        if (separate)
            c1 = factors.y * specularProduct + c1;
        else
            c0 = factors.y * specularProduct + c0;
    }
    primary = clamp(vec4(c0, diffuseMat.w), 0.0, 1.0);
    secondary = clamp(vec4(c1, 1.0), 0.0, 1.0);
}

// GL 2.1 section 3.3.1, aliased points, as Mesa 22.3's llvmpipe rasterises them for GL (lp_setup_point.c,
// "legacy" points): the width is glPointSize rounded to a whole number (halves down, at least 1, the draw's
// d.flags.w, scene/fixed_function_constants.cpp) and the square of that width sits on the pixel grid by the
// position's 1/256-pixel framebuffer coordinate: odd widths around the pixel holding it, even widths around the
// nearest pixel corner. lavapipe draws a point as a square around its exact position (quad rasterisation), so
// this moves the position to the centre of GL's square; the square's edges then lie half-way between pixel
// centres and cover exactly GL's pixels. Branch-free on `d` (see DrawBlock).
// GL 2.1 section 2.17: a point is clipped by its vertex alone, where lavapipe clips a wide point by its square
// (drawing the part of a point whose centre lies off the viewport, and points behind the eye). A vertex
// outside the view volume (Mesa's draw_cliptest: w - x < 0 or x + w < 0, the same for y and for z, which
// depth clip control keeps in GL's [-w, w]) goes 50 viewports away instead: nothing drawn, as GL draws
// nothing (measured: xscreensaver cubicgrid's 2.5-pixel points at the edges and behind the eye).
bool clipPoint() {
    const vec4 c = gl_Position;
    if (c.w - c.x < 0.0 || c.x + c.w < 0.0 || c.w - c.y < 0.0 || c.y + c.w < 0.0 || c.w - c.z < 0.0 || c.z + c.w < 0.0) {
        gl_Position = vec4(100.0, 100.0, 0.5, 1.0);
        return true;
    }
    return false;
}

// The point's window position as the draw module computes it (draw_llvm.c generate_viewport: 1 / w kept as the
// position's w, x times it, then a fused multiply-add with the viewport's scale and translation: mesa_fma), in
// the target's rows from the top (y flipped: the negative viewport height, engine/vk/renderer.cpp). Separately
// rounded, one of xscreensaver cubicgrid's 2.5-pixel points landed a pixel off at a 1/256 tie.
vec2 pointWindowPosition(float invW) {
    precise vec2 ndc = gl_Position.xy * invW;
    return vec2(mesa_fma(ndc.x, raster.scale.x, raster.translate.x), mesa_fma(ndc.y, raster.scale.y, raster.translate.y));
}

// GL_POINT_SMOOTH (GL 2.1 section 3.3.2) as llvmpipe draws it for GL: its draw module's aapoint stage turns the
// point into a square 2r wide around the point's window position (r = d.smoothPoint.x), two triangles the
// fragment stage rebuilds from that position (fixed_function.frag smoothPoint). lavapipe's point is a square
// one pixel wider on each side, every fragment of which the fragment stage decides.
void glSmoothPoint() {
    if (clipPoint()) return;
    const float invW = 1.0 / gl_Position.w;
    pointWindow = vec4(pointWindowPosition(invW), invW, 0.0);
    gl_PointSize = 2.0 * d.smoothPoint.x + 2.0;
}

void glPoint(int width) {
    gl_PointSize = float(width);
    if (clipPoint()) return;
    const float invW = 1.0 / gl_Position.w;
    const vec2 window = pointWindowPosition(invW);
    // No 1/256 y adjustment: with lavapipe's fixed top-left triangle rule lampa breaks every edge tie as Mesa
    // does for an upper-left origin (the vulkan-convention reference, docs/exactness.md); a GL window's
    // bottom-left rule moves a point whose framebuffer y is a whole (even widths: half) pixel one row (a
    // tie-rule pixel against the program, measured: docs/trace-import.md "Lines and points").
    const ivec2 fixedPos = ivec2(roundEven(window * 256.0));
    const int even = 1 - (width & 1);
    const ivec2 first = ((fixedPos + 128 * even) >> 8) - (width - 1 + even) / 2;  // GL's lowest pixel
    const vec2 centre = vec2(first) + 0.5 * float(width);
    gl_Position.xy = (centre - raster.translate) / raster.scale * gl_Position.w;
}

// build_fog's distance without the lighting's eye position (get_eye_position_z): a DP4 of the position with
// the modelview's third row, summed as Mesa's program sums a DP4, last channel first.
float eyeZ(vec4 pos) {
    const mat4 m = d.modelview;
    precise float z = pos.w * m[3].z + pos.z * m[2].z;
    z = z + pos.y * m[1].z;
    z = z + pos.x * m[0].z;
    return z;
}

// A DP4 as Mesa's program sums it, last channel first (OBJECT_LINEAR and EYE_LINEAR texgen).
float dp4(vec4 a, vec4 b) {
    precise float r = a.w * b.w + a.z * b.z;
    r = r + a.y * b.y;
    r = r + a.x * b.x;
    return r;
}

int texGenMode(int f, int c) { return (f >> (LAMPA_TEXGEN_SHIFT + 3 * c)) & 7; }

// build_sphere_texgen (ffvertex_prog.c) for s and t, as Mesa 22.3's NIR computes it (ST_DEBUG=nir): u the
// normalised eye position, r = u - 2 (n.u) n, m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), (s, t) = r / m + 1/2 --
// with rz + 1 summed (-2 (n.u) nz + 1) + uz, as NIR's algebraic pass reassociated it.
vec2 sphereMap(vec3 n, vec3 u) {
    precise float t = dp3(n, u);
    t = t + t;
    precise float rx = -(t * n.x) + u.x;
    precise float ry = -(t * n.y) + u.y;
    precise float rz1 = -(t * n.z) + 1.0;
    rz1 = rz1 + u.z;
    precise float m2 = rz1 * rz1 + ry * ry;
    m2 = m2 + rx * rx;
    const float invM = inversesqrt(m2) * 0.5;
    precise vec2 st = vec2(rx, ry) * invM + 0.5;
    return st;
}

// build_reflect_texgen (ffvertex_prog.c): r = u - 2 (n.u) n, as MAD(-(2 n.u), n, u) unfused.
vec3 reflectionMap(vec3 n, vec3 u) {
    precise float t = dp3(n, u);
    t = t + t;
    precise vec3 r = -(t * n) + u;
    return r;
}

// One coordinate of build_texture_transform's texgen: `c` 0..3 (s, t, r, q), `mode` a LAMPA_TEXGEN_* value, `plane`
// the unit's plane of the coordinate.
float generated(int c, int mode, vec4 pos, vec4 eye, vec2 sm, vec3 refl, vec3 n, float given, vec4 plane) {
    if (mode == LAMPA_TEXGEN_OBJECT) return dp4(pos, plane);
    if (mode == LAMPA_TEXGEN_EYE) return dp4(eye, plane);
    if (mode == LAMPA_TEXGEN_SPHERE) return sm[min(c, 1)];
    if (mode == LAMPA_TEXGEN_REFLECTION) return refl[min(c, 2)];
    if (mode == LAMPA_TEXGEN_NORMAL) return n[min(c, 2)];
    return given;
}

void main() {
    const vec4 pos = vec4(inPosition, 1.0);
    gl_Position = transform4(d.mvp, pos);
    gl_PointSize = 1.0;
    const int f = drawFlags();
#if LAMPA_VARIANT_CLIP
    const int clipCount = (f >> LAMPA_CLIP_SHIFT) & 7;
    for (int i = 0; i < 6; ++i) {
        const vec4 q = d.clipPlanes[i], c = gl_Position;
        precise float dist = c.x * q.x + c.y * q.y;
        dist = dist + c.z * q.z;
        dist = dist + c.w * q.w;
        gl_ClipDistance[i] = i < clipCount ? dist : 1.0;
    }
#endif
    if (SMOOTH_POINTS) glSmoothPoint();
    else if (POINTS) glPoint(d.flags.w);
    if (ALPHA_TEST) alphaRef = d.params.w;
    const bool lit = has(f, LAMPA_LIGHTING);
    ivec4 gen = ivec4(0);
    if (TEXTURED)
        for (int c = 0; c < 4; ++c) gen[c] = texGenMode(f, c);
    bool sphere = any(equal(gen, ivec4(LAMPA_TEXGEN_SPHERE)));
    bool reflection = any(equal(gen, ivec4(LAMPA_TEXGEN_REFLECTION)));
    bool needsNormal = sphere || reflection || any(equal(gen, ivec4(LAMPA_TEXGEN_NORMAL)));
    // The units' modes share the eye normal and position (Mesa's program computes each once).
    for (int u = 0; u < LAMPA_MAX_UNITS - 1; ++u)
        for (int c = 0; c < 4; ++c) {
            const int mode = (unitFlags(u) >> (3 * c)) & 7;
            sphere = sphere || mode == LAMPA_TEXGEN_SPHERE;
            reflection = reflection || mode == LAMPA_TEXGEN_REFLECTION;
            needsNormal = needsNormal || sphere || reflection || mode == LAMPA_TEXGEN_NORMAL;
        }
    if (FOG && has(f, LAMPA_FOG_COORD)) fogCoord = abs(inFogCoord);  // build_fog: ABS of VERT_ATTRIB_FOG
    else if (FOG && !has(f, LAMPA_FOG_EYE_POSITION)) fogCoord = abs(eyeZ(pos));
    // The transformed normal and the eye position, shared by the lighting and texgen as in Mesa's program
    // (get_transformed_normal, get_eye_position, get_eye_position_normalized).
    vec3 n = vec3(0.0);
    vec4 eye = vec4(0.0);
    vec3 eyeHat = vec3(0.0);
    if (has(f, LAMPA_EYE_SPACE)) {
        if (lit || needsNormal) {
            // Eye space: N' = rows of the inverse transpose . N (three DP3s), then normalize or rescale.
            n = vec3(dp3(inNormal, d.normalRows[0].xyz), dp3(inNormal, d.normalRows[1].xyz),
                     dp3(inNormal, d.normalRows[2].xyz));
            if (has(f, LAMPA_NORMALIZE))
                n = normalize3(n);
            else if (has(f, LAMPA_RESCALE))
                n = n * d.params.z;
        }
        eye = transform4(d.modelview, pos);
        if (FOG && has(f, LAMPA_FOG_EYE_POSITION)) fogCoord = abs(eye.z);
        if ((lit && has(f, LAMPA_LOCAL_VIEWER)) || sphere || reflection) eyeHat = normalize3(eye.xyz);
    } else if (lit) {
        // Object space (Mesa's branch when no eye coordinates are needed): the raw normal.
        n = has(f, LAMPA_NORMALIZE) ? normalize3(inNormal) : inNormal;
    }
    if (TEXTURED) {
        // build_texture_transform: the material's TEXCOORD as GL's (s, t, 0, 1), each coordinate generated where
        // glTexGen is on; then Mesa's texmat_enabled: the texture matrix's columns times the result, MUL then
        // three MADs, the same chain as the position (transform4).
        const vec4 given = vec4(inUV, 0.0, 1.0);
        const vec2 sm = sphere ? sphereMap(n, eyeHat) : vec2(0.0);
        const vec3 refl = reflection ? reflectionMap(n, eyeHat) : vec3(0.0);
        for (int c = 0; c < 4; ++c) texCoord[c] = generated(c, gen[c], pos, eye, sm, refl, n, given[c], d.texGenPlanes[c]);
        if (has(f, LAMPA_TEXTURE_MATRIX)) texCoord = transform4(d.textureMatrix, texCoord);
#if LAMPA_VARIANT_UNITS
        // Units 1 .. 7, the same steps with each unit's TEXCOORD set, modes, planes and matrix (build_texture_transform
        // per unit).
        const vec2 sets[8] = vec2[8](inSet0, inSet1, inSet2, inSet3, inSet4, inSet5, inSet6, inSet7);
        for (int u = 0; u < LAMPA_MAX_UNITS - 1; ++u) {
            const int uf = unitFlags(u);
            if (!has(uf, LAMPA_UNIT_ON)) {
                unitCoord[u] = vec4(0.0, 0.0, 0.0, 1.0);
                continue;
            }
            const vec4 unitGiven = vec4(sets[(uf >> LAMPA_UNIT_SET_SHIFT) & 7], 0.0, 1.0);
            vec4 tc;
            for (int c = 0; c < 4; ++c)
                tc[c] = generated(c, (uf >> (3 * c)) & 7, pos, eye, sm, refl, n, unitGiven[c], d.units[u].texGenPlanes[c]);
            if (has(uf, LAMPA_UNIT_MATRIX)) tc = transform4(d.units[u].textureMatrix, tc);
            unitCoord[u] = tc;
        }
#endif
    }
    if (!lit) {
        // Lighting off: the vertex colour as is (clamped, as the pipeline clamps vertex colours).
        frontPrimary = clamp(inColor, 0.0, 1.0);
        frontSecondary = vec4(0.0, 0.0, 0.0, 1.0);
        if (TWO_SIDED) {
            backPrimary = frontPrimary;
            backSecondary = frontSecondary;
        }
        return;
    }
    const vec3 eyePos = eye.xyz;
    lightFace(0, 1.0, n, eyePos, eyeHat, frontPrimary, frontSecondary);
    if (!TWO_SIDED) return;
    if (has(f, LAMPA_TWO_SIDE)) {
        lightFace(1, -1.0, n, eyePos, eyeHat, backPrimary, backSecondary);
    } else {
        backPrimary = frontPrimary;
        backSecondary = frontSecondary;
    }
    if (gl_VertexIndex >= raster.backFrom) {  // a back face's vertex drawn as a line or point (both slots)
        frontPrimary = backPrimary;
        frontSecondary = backSecondary;
    }
}
