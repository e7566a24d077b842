// Mesa's fixed-function vertex state key (src/mesa/main/ffvertex_prog.c: struct state_key, make_state_key),
// the parts lampa reproduces: ONE type, built by ONE function, once per draw per frame (engine/scene/
// frame_plan.cpp). The GpuDraw flag bits (shaders/shared/gpu_state.h) and the pipeline's shader variant
// are encodings of this key, never separate decisions.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "scene/draw_rules.h"
#include "gl/mesa_math.h"

namespace lampa {

// The variant of shaders/fixed_function.* one frame needs: which of the 2 x 32 module pairs compiled by
// shaders/CMakeLists.txt (LAMPA_FLAT, LAMPA_VARIANT_*) its pipelines use.
// All true except `flat` is always correct; fewer lets one-sided, untextured scenes use a cheaper shader.
struct ShaderVariant {
    bool flat = false;              // glShadeModel(GL_FLAT): the flat vertex/fragment pair (the scene's;
                                    // PlannedDraw::flat says it per draw)
    bool twoSided = true;           // some draw lights both faces
    bool textured = true;           // some draw modulates a texture
    bool separateSpecular = true;   // some draw has GL_SEPARATE_SPECULAR_COLOR with GL_LIGHTING on (the
                                    // scene, or a node block)
    bool alphaTest = true;          // some draw has GL_ALPHA_TEST (glTF MASK, a 1.2 alphaTest): LAMPA_VARIANT_ALPHA_TEST, the discard
    bool fog = true;                // some draw has GL_FOG (a 1.2 fog): LAMPA_VARIANT_FOG, the fog coordinate and blend
    bool clip = true;               // some draw has user clip planes (1.2 clipPlanes): LAMPA_VARIANT_CLIP, gl_ClipDistance
    // some draw samples a texture unit past 0 (1.2 textureUnits): LAMPA_VARIANT_UNITS, the units' coordinates and
    // textures; always with `textured`
    bool units = true;
    bool operator==(const ShaderVariant&) const = default;
};

// The vertex stage's specialisation constants 5..15 (shaders/fixed_function.vert): the per-draw part of the
// key, so that every branch of the vertex shader is decided when its pipeline is created, as Mesa generates
// one straight-line program per key (ffvertex_prog.c). Nothing the shader branches on comes from its
// uniform block: lavapipe 22.3 would otherwise "inline" those values and compile a shader per bind (issue
// 11), and an uber-shader deciding per vertex costs ~10x Mesa's program per invocation (docs/performance.md).
// An encoding of StateKey (StateKey::vertexKey), never a separate decision.
struct VertexKey {
    int flags = 0;          // GpuDraw.flags.x: the LAMPA_* bits
    int colorMaterial = 0;  // GpuDraw.flags.y
    int lightCount = 0;     // GpuDraw.flags.z: the lights to loop over
    std::array<int, kMaxLights> light{};  // GpuLight.flags.x: the LAMPA_LIGHT_* bits, 0 when disabled
    // Texture units 1.. (GpuUnit.flags.x: texgen modes, texture matrix, TEXCOORD set, on), 0 when off.
    std::array<int, kMaxTextureUnits - 1> units{};
    // The renderer's fallback past its budget of specialised keys (vk::kMaxVertexKeys): the shader reads the
    // bits above from the block at run time; the other fields are then zero. Never made by vertexKey.
    bool generic = false;
    bool operator==(const VertexKey&) const = default;
};

// A texture unit past 0 as the fragment stage's pipeline takes it (vk::PipelineKey::units; shaders/fixed_function.frag
// applyUnit): on, its glTexEnv mode, its texture's components (bit 0 colour, bit 1 alpha), GL_COMBINE's state
// (Combine only) and its texture's GL_CLAMP axes. Built by frame_plan.cpp planUnits, the only place.
struct UnitFunction {
    bool on = false;
    TexEnvMode env = TexEnvMode::Modulate;
    uint8_t format = 3;
    CombineState combine;
    uint8_t clamp = 0;
    bool operator==(const UnitFunction&) const = default;
};

struct StateKey {
    // Inputs of _mesa_update_lighting() / _mesa_update_tnl_spaces() (the draw's GL state: the scene's, or its
    // node block's, scene/draw_rules.h drawGlState).
    mesa::LightingKey lighting;
    bool needEyeCoords = false;  // ctx->_NeedEyeCoords for this draw's modelview (key->need_eye_coords)
    bool normalize = false;      // GL_NORMALIZE (key->normalize)
    bool rescaleNormal = false;  // GL_RESCALE_NORMAL (key->rescale_normals; acted on in eye space only)
    bool flat = false;           // glShadeModel(GL_FLAT) as it applies to this draw (scene/draw_rules.h)
    bool twoSide = false;        // GL_LIGHT_MODEL_TWO_SIDE as it applies to this draw (scene/draw_rules.h)
    bool shininessZero = false;  // key->material_shininess_is_zero
    bool textured = false;       // key->unit[0].texunit_really_enabled (GL_MODULATE with the base colour)
    bool textureMatrix = false;  // key->unit[0].texmat_enabled (a non-identity GL_TEXTURE matrix)
    std::array<int, 4> texGen{};  // key->unit[0].texgen_mode0..3 of s, t, r, q: 0 or LAMPA_TEXGEN_* (textured draws)
    int clipPlanes = 0;           // the enabled user clip planes (the draw module clips by them)
    bool alphaTest = false;      // GL_ALPHA_TEST (a fragment-stage state, not ffvertex's: here for the variant)
    bool fog = false;            // GL_FOG: fragprog_inputs_read has VARYING_BIT_FOGC (build_fog)
    // build_fog's distance (get_eye_position_z): the eye position when build_lighting computed one before it
    // (an enabled positional light, or a directional one's eye vector under GL_LIGHT_MODEL_LOCAL_VIEWER with
    // a shininess other than 0), else its own DP4.
    bool fogEyePosition = false;
    bool fogFromCoord = false;   // GL_FOG_COORD_SRC GL_FOG_COORD: build_fog's FDM_FROM_ARRAY, ABS of the attribute
    int colorMaterial = 0;       // key->light_color_material_mask: LAMPA_CM_* bits, front 0-3, back 4-7
    int lightCount = 0;          // 1 + the highest enabled light: the shader's loop bound
    std::array<int, kMaxLights> light{};  // key->unit / light[i]: LAMPA_LIGHT_* bits, 0 when disabled
    // key->unit[1..]: per texture unit past 0, its GpuUnit.flags.x bits (texgen_mode0..3, texmat_enabled, the
    // TEXCOORD set, texunit_really_enabled), 0 when off.
    std::array<int, kMaxTextureUnits - 1> units{};

    // Some texgen coordinate needs eye coordinates (EYE_LINEAR, SPHERE_MAP).
    bool otherEyeCoords() const { return lighting.otherEyeCoordNeeds; }
    // GpuDraw.flags: x the LAMPA_* bits, y the colour-material mask, z the lights to loop over.
    glm::ivec4 drawFlags() const;
    // The vertex stage's specialisation: drawFlags and the lights' bits. With GL_LIGHTING off only the
    // texture matrix bit is read, so all unlit draws share one variant.
    VertexKey vertexKey() const;
    // The frame's shader variant folds its draws' keys with this.
    void addTo(ShaderVariant& variant) const;
};

// make_state_key: the GL state, the lights as glLightfv stored them (under the view matrix), the draw as
// scene/draw_rules resolved it, and its validated modelview (Mesa's _NeedEyeCoords depends on it).
StateKey makeStateKey(const GlState& gl, const std::array<mesa::LightSource, kMaxLights>& lights,
                      const ResolvedDraw& draw, const mesa::Matrix& modelview);

// The variant before any draw is folded in: the scene's bits set (node blocks fold theirs in per draw),
// the per-draw ones cleared.
ShaderVariant emptyVariant(const GlState& gl);

}  // namespace lampa
