// The GPU block the fixed-function vertex shader reads: ONE definition, compiled by GLSL (std140 uniform
// block) and by C++ (static_asserts in engine/vk/gpu_layout.cpp check every offset).
// Members are vec4 / ivec4 / mat4 only, so std140 adds no hidden padding.
// The values are filled by engine/scene/fixed_function_constants.cpp exactly as Mesa computes them, once per
// draw per frame, by the frame plan (engine/scene/frame_plan.cpp).
#ifndef LAMPA_GPU_STATE_H
#define LAMPA_GPU_STATE_H

#define LAMPA_MAX_LIGHTS 8

// GpuDraw.flags.x bits: the parts of Mesa's fixed-function state key that do not vary per light, encoded
// from the one key type (engine/scene/state_key.h, StateKey::drawFlags).
#define LAMPA_LIGHTING 1            // GL_LIGHTING
#define LAMPA_EYE_SPACE 2           // Mesa's need_eye_coords: light in eye space (else object space)
#define LAMPA_NORMALIZE 4           // GL_NORMALIZE
#define LAMPA_RESCALE 8             // GL_RESCALE_NORMAL (only acted on in eye space, as Mesa does)
#define LAMPA_TWO_SIDE 16           // GL_LIGHT_MODEL_TWO_SIDE (effective for this draw)
#define LAMPA_SEPARATE_SPECULAR 32  // GL_SEPARATE_SPECULAR_COLOR
#define LAMPA_LOCAL_VIEWER 64       // GL_LIGHT_MODEL_LOCAL_VIEWER
#define LAMPA_SHININESS_ZERO 128    // Mesa's material_shininess_is_zero (degenerate LIT)
#define LAMPA_TEXTURE_MATRIX 256    // Mesa's texmat_enabled: TEXCOORD through GpuDraw.textureMatrix
                                    // (KHR_texture_transform, rule T2); else passed through (MOV)
#define LAMPA_FOG_EYE_POSITION 512  // fog's distance is |z| of the eye position Mesa's program computed for the
                                    // lighting (get_eye_position_z, ffvertex_prog.c), else of a DP4 with the
                                    // modelview's third row; set only for a fogged draw
#define LAMPA_FOG_COORD 1024        // fog's distance is |the vertex's fog coordinate| (GL_FOG_COORD_SRC GL_FOG_COORD,
                                    // build_fog's FDM_FROM_ARRAY); set only for a fogged draw
// GpuDraw.flags.x bits 14-16: the number of user clip planes (GpuDraw.clipPlanes[0 .. n - 1]), 0 to 6.
#define LAMPA_CLIP_SHIFT 14
#define LAMPA_CLIP_BITS (7 << LAMPA_CLIP_SHIFT)
// GpuDraw.flags.x bits 17-28, three per coordinate s, t, r, q (LAMPA_TEXGEN_SHIFT + 3 c): glTexGen's mode of the
// coordinate (key->unit[0].texgen_mode0..3), 0 none (the TEXCOORD as given), or one of these; the planes are
// GpuDraw.texGenPlanes.
#define LAMPA_TEXGEN_SHIFT 17
#define LAMPA_TEXGEN_BITS (4095 << LAMPA_TEXGEN_SHIFT)
#define LAMPA_TEXGEN_OBJECT 1      // GL_OBJECT_LINEAR: DP4(object position, object plane)
#define LAMPA_TEXGEN_EYE 2         // GL_EYE_LINEAR: DP4(eye position, eye plane as glTexGen stored it)
#define LAMPA_TEXGEN_SPHERE 3      // GL_SPHERE_MAP (build_sphere_texgen), s and t
#define LAMPA_TEXGEN_REFLECTION 4  // GL_REFLECTION_MAP (build_reflect_texgen), s, t and r
#define LAMPA_TEXGEN_NORMAL 5      // GL_NORMAL_MAP: the transformed normal, s, t and r
// GpuUnit.flags.x, a texture unit past 0 (GL 1.3 multitexture; the vertex key's units[i]): bits 0-11 glTexGen's mode
// of s, t, r, q (3 bits each, LAMPA_TEXGEN_* values), LAMPA_UNIT_MATRIX, the TEXCOORD_n set in bits 13-15,
// LAMPA_UNIT_ON.
#define LAMPA_MAX_UNITS 8
#define LAMPA_UNIT_MATRIX 4096
#define LAMPA_UNIT_SET_SHIFT 13
#define LAMPA_UNIT_ON 65536
// GpuDraw.flags.y: colour-material mask, 4 bits per face (front: bits 0-3, back: bits 4-7).
#define LAMPA_CM_EMISSION 1
#define LAMPA_CM_AMBIENT 2
#define LAMPA_CM_DIFFUSE 4
#define LAMPA_CM_SPECULAR 8
// GpuLight.flags.x bits (per light part of the state key).
#define LAMPA_LIGHT_ENABLED 1
#define LAMPA_LIGHT_POSITIONAL 2    // !eyepos3_is_zero
#define LAMPA_LIGHT_SPOT 4          // !spotcutoff_is_180
#define LAMPA_LIGHT_ATTENUATED 8    // attenuation != (1,0,0)

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace lampa::gpu {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#define LAMPA_STRUCT(name) struct name
#else
#define LAMPA_STRUCT(name) struct name
#endif

LAMPA_STRUCT(GpuLight) {
    vec4 position;       // positional: Mesa's _Position (eye space, divided by w);
                         // directional: STATE_LIGHT_POSITION_NORMALIZED (eye or object space)
    vec4 halfVector;     // directional, infinite viewer: STATE_LIGHT_HALF_VECTOR
    vec4 spotDirection;  // xyz: STATE_LIGHT_SPOT_DIR_NORMALIZED, w: _CosCutoff
    vec4 attenuation;    // x,y,z: constant, linear, quadratic; w: spot exponent
    vec4 ambient;        // GL_AMBIENT   (light products are formed per vertex: light x material)
    vec4 diffuse;        // GL_DIFFUSE
    vec4 specular;       // GL_SPECULAR
    ivec4 flags;         // x: LAMPA_LIGHT_* bits
};

// A texture unit past unit 0 (GL 1.3 multitexture): what unit 0 keeps in GpuDraw's own members.
LAMPA_STRUCT(GpuUnit) {
    mat4 textureMatrix;   // the unit's STATE_TEXTURE_MATRIX (columns), read under LAMPA_UNIT_MATRIX
    vec4 texGenPlanes[4]; // the unit's STATE_TEXGEN of s, t, r, q
    vec4 texEnvColor;     // the unit's GL_TEXTURE_ENV_COLOR
    ivec4 flags;          // x: the GpuUnit.flags.x bits above (the vertex key's for the generic pipeline)
};

LAMPA_STRUCT(GpuDraw) {
    mat4 mvp;            // STATE_MVP_MATRIX: Mesa's matmul4(projection, modelview); GL clip convention
    mat4 modelview;      // STATE_MODELVIEW_MATRIX (columns, for the eye-space position)
    mat4 normalRows;     // rows 0..2 of STATE_MODELVIEW_MATRIX_INVTRANS in columns 0..2 (xyz)
    vec4 materialAmbient[2];   // [0] front, [1] back
    vec4 materialDiffuse[2];
    vec4 materialSpecular[2];
    vec4 materialEmission[2];
    vec4 lightModelAmbient;    // GL_LIGHT_MODEL_AMBIENT
    vec4 params;               // x: front shininess, y: back shininess, z: STATE_NORMAL_SCALE (eye space),
                               // w: the alpha-test reference (glAlphaFunc(GL_GEQUAL, ref), glTF MASK's
                               // alphaCutoff), < 0 for a draw without the alpha test
    ivec4 flags;               // x: LAMPA_* bits, y: colour-material mask, z: number of lights to loop over,
                               // w: a point draw's width in pixels (glPointSize as llvmpipe rounds it)
    GpuLight lights[LAMPA_MAX_LIGHTS];
    mat4 textureMatrix;        // STATE_TEXTURE_MATRIX of unit 0 (columns), read under LAMPA_TEXTURE_MATRIX
    vec4 fogParams;            // STATE_FOG_PARAMS_OPTIMIZED: -1/(end-start), end/(end-start), density/ln 2,
                               // density/sqrt(ln 2) (fixed_function_constants.cpp), read by the fragment stage
    vec4 fogColor;             // STATE_FOG_COLOR (GL_FOG_COLOR, clamped when specified)
    vec4 texGenPlanes[4];      // STATE_TEXGEN of s, t, r, q: the object or eye plane their mode uses
    vec4 texEnvColor;          // GL_TEXTURE_ENV_COLOR (GL_BLEND's Cc), read by the fragment stage
    vec4 clipPlanes[6];        // the user clip planes in clip space (Mesa's _ClipUserPlane), GpuDraw.flags order
    vec4 smoothPoint;          // GL_POINT_SMOOTH: x the radius r, y draw_pipe_aapoint.c's k = (1 - 1/r)^2
    GpuUnit units[LAMPA_MAX_UNITS - 1];  // texture units 1 .. 7
};

#ifdef __cplusplus
static_assert(sizeof(GpuLight) == 8 * 16);
static_assert(sizeof(GpuUnit) == 64 + 6 * 16);
static_assert(sizeof(GpuDraw) == 3 * 64 + 11 * 16 + LAMPA_MAX_LIGHTS * 128 + 64 + 2 * 16 + 4 * 16 + 16 + 6 * 16 + 16 +
                                     (LAMPA_MAX_UNITS - 1) * sizeof(GpuUnit));
}  // namespace lampa::gpu
#endif

#undef LAMPA_STRUCT
#endif
