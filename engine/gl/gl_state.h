// The OpenGL 1.x fixed-function lighting state, as plain values. No Vulkan, no GL calls.
// GL's defaults live here and only here (the glGet tables of the GL 2.1 spec, section 6.2).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>
#include <glm/glm.hpp>

#include "gl/gl_enums.h"

namespace lampa {

inline constexpr int kMaxLights = 8;  // GL_MAX_LIGHTS is at least 8; lampa has exactly 8.
// User clip planes lampa draws at once: 5 of GL's 6 (GL_MAX_CLIP_PLANES; the reference renderer keeps plane 5 for
// its modelview analysis, tools/reference/gl_draw_sequence.h modelviewFlags).
inline constexpr int kMaxClipPlanesDrawn = 5;

// GL 2.1 §2.14.1: GL_SPOT_CUTOFF is in [0, 90] or the special 180, its default, which means "no cone" (Mesa
// sets LIGHT_SPOT exactly when the cutoff is not 180). The one home of that rule: every "is a spotlight" asks
// isSpotlight().
inline constexpr float kSpotCutoffOff = 180;
inline constexpr bool isSpotlight(float spotCutoff) { return spotCutoff != kSpotCutoffOff; }

// glLight*. Position and spot direction are given in the light's own space (for lampa: world space);
// GL transforms them by the modelview current at glLight time, which the renderers set to the view matrix.
struct GlLight {
    bool enabled = false;
    glm::vec4 ambient{0, 0, 0, 1};
    glm::vec4 diffuse{0, 0, 0, 1};   // GL_LIGHT0: (1,1,1,1), see defaultLight()
    glm::vec4 specular{0, 0, 0, 1};  // GL_LIGHT0: (1,1,1,1)
    glm::vec4 position{0, 0, 1, 0};  // w == 0: directional
    glm::vec3 spotDirection{0, 0, -1};
    float spotExponent = 0;          // ranges: gl/gl_limits.h
    float spotCutoff = kSpotCutoffOff;
    float constantAttenuation = 1;
    float linearAttenuation = 0;     // the lecture notes say 1: erratum, GL says 0
    float quadraticAttenuation = 0;  // the lecture notes say 1: erratum, GL says 0

    bool operator==(const GlLight&) const = default;
};

// glMaterial* for one face.
struct GlMaterialFace {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
    glm::vec4 specular{0, 0, 0, 1};
    glm::vec4 emission{0, 0, 0, 1};
    float shininess = 0;  // range: gl/gl_limits.h

    bool operator==(const GlMaterialFace&) const = default;
};

// GL 2.1 §2.14.3 (ColorMaterial): while GL_COLOR_MATERIAL is on, glColorMaterial(face, mode) makes the
// material channel(s) `mode` names of face `face` follow the current colour: GL_AMBIENT_AND_DIFFUSE names two,
// the others one; GL_FRONT_AND_BACK both faces. Whether `channel` (Emission, Ambient, Diffuse or Specular) of
// face `of` (Front or Back) is tracked; None (disabled) tracks nothing. The one home of that rule: the state
// key's mask (scene/state_key.cpp) and the trace importer's glMaterial/glColor (gl_import) ask it.
inline constexpr bool colorMaterialTracks(ColorMaterialMode mode, Face face, Face of, ColorMaterialMode channel) {
    const bool faceTracked = face == Face::FrontAndBack || face == of;
    const bool channelTracked =
        mode == channel || (mode == ColorMaterialMode::AmbientAndDiffuse &&
                            (channel == ColorMaterialMode::Ambient || channel == ColorMaterialMode::Diffuse));
    return mode != ColorMaterialMode::None && faceTracked && channelTracked;
}

// Both faces plus glColorMaterial (which tracks the vertex colour, COLOR_0).
struct GlMaterial {
    GlMaterialFace front;
    GlMaterialFace back;
    Face colorMaterialFace = Face::FrontAndBack;                    // GL default when enabled
    ColorMaterialMode colorMaterialMode = ColorMaterialMode::None;  // None: GL_COLOR_MATERIAL disabled

    bool operator==(const GlMaterial&) const = default;
};

// glLightModel*.
struct GlLightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    bool localViewer = false;
    // GL_LIGHT_MODEL_TWO_SIDE. Unset: glTF's rule, per material (doubleSided; scene/draw_rules.cpp). Set
    // (by the scene extension, a state file, the viewer or an imported program): every draw. GL's own
    // default when set is false.
    std::optional<bool> twoSide;
    ColorControl colorControl = ColorControl::SingleColor;

    bool operator==(const GlLightModel&) const = default;
};

// GL_DEPTH_BUFFER_BIT's per-draw part (GL 2.1 section 4.1.6): the test switch, its function, the write mask.
// GL's initial values; the glPushAttrib group (gl_groups.h DepthGroup) adds the clear value.
struct DepthState {
    bool test = false;  // GL_DEPTH_TEST
    CompareFunc func = CompareFunc::Less;
    bool mask = true;  // glDepthMask

    bool operator==(const DepthState&) const = default;
};

// GL_COLOR_BUFFER_BIT's blending (GL 2.1 section 4.1.8): the switch, glBlendFuncSeparate's factors,
// glBlendEquationSeparate's equations, glBlendColor. GL's initial values; part of gl_groups.h ColorBufferGroup.
struct BlendState {
    bool enabled = false;  // GL_BLEND
    BlendFactor srcRGB = BlendFactor::One, dstRGB = BlendFactor::Zero;
    BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
    BlendEquation equationRGB = BlendEquation::Add, equationAlpha = BlendEquation::Add;
    glm::vec4 color{0, 0, 0, 0};  // clamped to [0, 1]

    bool operator==(const BlendState&) const = default;
};

// GL_ALPHA_TEST and glAlphaFunc (GL 2.1 section 4.1.4): the switch, the function, the reference value as
// glAlphaFunc clamps it to [0, 1]. GL's initial values; part of gl_groups.h ColorBufferGroup.
struct AlphaTestState {
    bool enabled = false;  // GL_ALPHA_TEST
    CompareFunc func = CompareFunc::Always;
    float ref = 0;

    bool operator==(const AlphaTestState&) const = default;
};

// The rasterisation of lines (GL 2.1 section 3.4): glLineWidth (a positive width; GL_INVALID_VALUE otherwise),
// GL_LINE_STIPPLE with glLineStipple's factor (clamped to [1, 256]) and pattern (bit 0 first); GL_LINE_SMOOTH
// (GL 2.1 section 3.4.2: antialiased, the coverage in the fragment's alpha). GL's initial values.
struct LineState {
    float width = 1;
    bool stipple = false;  // GL_LINE_STIPPLE
    int32_t stippleFactor = 1;
    uint16_t stipplePattern = 0xFFFF;
    bool smooth = false;  // GL_LINE_SMOOTH

    bool operator==(const LineState&) const = default;
};

// The rasterisation of points (GL 2.1 section 3.3): glPointSize (positive); GL_POINT_SMOOTH (section 3.3.2,
// antialiased points: the pixels whose centres lie in the point's circle, the alpha as llvmpipe's draw module
// computes it, shaders/fixed_function.frag smoothPoint). GL's initial values.
struct PointState {
    float size = 1;
    bool smooth = false;  // GL_POINT_SMOOTH

    bool operator==(const PointState&) const = default;
};

// GL_SCISSOR_TEST with glScissor's box (GL 2.1 section 4.1.2): a fragment at window pixel (xw, yw) passes when
// x <= xw < x + width and y <= yw < y + height, window pixels counted from the lower left as GL does; width
// and height >= 0. GL's initial value: off (the box then matters not and is kept at 0).
struct ScissorState {
    bool enabled = false;
    glm::ivec4 box{0, 0, 0, 0};  // x, y, width, height

    bool operator==(const ScissorState&) const = default;
};

// GL_POLYGON_OFFSET_FILL / _LINE / _POINT with glPolygonOffset(factor, units) (GL 2.1 section 3.5.5): a
// polygon's window z moved by factor x its maximum depth slope + units x the depth buffer's smallest
// resolvable difference, when the switch of the mode it is drawn in (glPolygonMode) is on; the offset is the
// polygon's, so its edges or vertices drawn as lines or points carry it, lines and points drawn as such never.
// GL's initial value: all off, 0, 0.
struct PolygonOffsetState {
    bool fill = false;   // GL_POLYGON_OFFSET_FILL
    bool line = false;   // GL_POLYGON_OFFSET_LINE
    bool point = false;  // GL_POLYGON_OFFSET_POINT
    float factor = 0, units = 0;

    // Whether a polygon drawn in `mode` is offset.
    bool enabledFor(PolygonMode mode) const {
        return mode == PolygonMode::Fill ? fill : mode == PolygonMode::Line ? line : point;
    }
    bool any() const { return fill || line || point; }

    bool operator==(const PolygonOffsetState&) const = default;
};

// The stencil test (GL 2.1 section 4.1.5): GL_STENCIL_TEST, glStencilFunc(func, ref, valueMask),
// glStencilOp(fail, depthFail, depthPass), glStencilMask(writeMask); one set for both faces (GL 1.x). The
// stencil buffer has 8 bits: GL clamps ref to [0, 255] and uses the masks' low 8 bits. GL's initial values.
struct StencilState {
    bool test = false;
    CompareFunc func = CompareFunc::Always;
    int32_t ref = 0;
    uint32_t valueMask = ~0u, writeMask = ~0u;
    StencilOp fail = StencilOp::Keep, depthFail = StencilOp::Keep, depthPass = StencilOp::Keep;

    bool operator==(const StencilState&) const = default;
};

// glDepthRange(near, far) (GL 2.1 section 2.11.1): window z = (far - near) / 2 x z_ndc + (near + far) / 2, each
// clamped to [0, 1] and stored as a float (Mesa's gl_viewport_attrib); near > far is allowed (reversed).
struct DepthRange {
    float near = 0, far = 1;

    bool operator==(const DepthRange&) const = default;
};

// GL_COLOR_LOGIC_OP with glLogicOp (GL 2.1 section 4.1.10): the fragment's colour and the framebuffer's
// combined bitwise, in place of blending (which it disables in RGBA mode). GL's initial value: off, COPY.
struct LogicOpState {
    bool enabled = false;
    LogicOp op = LogicOp::Copy;

    bool operator==(const LogicOpState&) const = default;
};

// GL_FOG with glFog (GL 2.1 section 3.10): the fragment's colour blended towards `color` by the factor f of the
// fragment's distance from the eye, f = (end - z) / (end - start) (LINEAR), e^(-density z) (EXP) or
// e^(-(density z)^2) (EXP2), clamped to [0, 1]; C = f Cr + (1 - f) Cf for red, green and blue, alpha kept.
// The distance is |z_eye| of the vertex, interpolated (GL_FRAGMENT_DEPTH, Mesa's GL_EYE_PLANE_ABSOLUTE_NV), or,
// under GL_FOG_COORD_SRC GL_FOG_COORD (GL 1.4), |the vertex's glFogCoord| (Mesa's FDM_FROM_ARRAY: ABS of the
// attribute; the scene's _LAMPA_FOG_COORD, 0 where a primitive has none). glFog stores density >= 0 (a negative
// one is GL_INVALID_VALUE) and the colour clamped to [0, 1] when specified. GL's initial values; the glPushAttrib
// group (gl_groups.h FogGroup) adds the index.
struct FogState {
    bool enabled = false;  // GL_FOG
    FogMode mode = FogMode::Exp;
    float density = 1, start = 0, end = 1;
    glm::vec4 color{0, 0, 0, 0};
    bool fromCoord = false;  // GL_FOG_COORD_SRC GL_FOG_COORD (GL's default: GL_FRAGMENT_DEPTH)

    bool operator==(const FogState&) const = default;
};

// glTexGen for the s, t, r and q coordinates of texture unit 0 (GL 2.1 section 2.12.4): GL_TEXTURE_GEN_S .. _Q,
// each coordinate's mode and plane -- OBJECT_LINEAR's object plane (p . (x_o, y_o, z_o, w_o)) or EYE_LINEAR's eye
// plane as glTexGen stored it (the given plane times the inverse of the modelview current then; the generated
// coordinate is that plane . the eye position); SPHERE_MAP (s and t only), REFLECTION_MAP and NORMAL_MAP (s, t
// and r only; GL 1.3) use no plane. GL's initial values: off, EYE_LINEAR, planes (1, 0, 0, 0) for s,
// (0, 1, 0, 0) for t and zero for r and q.
struct TexGenCoord {
    bool enabled = false;
    TexGenMode mode = TexGenMode::EyeLinear;
    glm::vec4 plane{0, 0, 0, 0};

    bool operator==(const TexGenCoord&) const = default;
};
struct TexGenState {
    std::array<TexGenCoord, 4> coord{TexGenCoord{false, TexGenMode::EyeLinear, {1, 0, 0, 0}},
                                     TexGenCoord{false, TexGenMode::EyeLinear, {0, 1, 0, 0}}, TexGenCoord{},
                                     TexGenCoord{}};  // s, t, r, q
    bool any() const {
        for (const TexGenCoord& c : coord)
            if (c.enabled) return true;
        return false;
    }

    bool operator==(const TexGenState&) const = default;
};

// GL 1.3 GL_COMBINE's state of a unit (GL 2.1 section 3.8.13, tables 3.24-3.25), GL's initial values: MODULATE
// of (TEXTURE, PREVIOUS, CONSTANT) with operands (SRC_COLOR, SRC_COLOR, SRC_ALPHA) for RGB and SRC_ALPHA for alpha,
// scales 1. Only the first GL_COMBINE_* arguments a function reads matter (table 3.24).
struct CombineState {
    CombineFunc rgb = CombineFunc::Modulate, alpha = CombineFunc::Modulate;
    std::array<CombineSource, 3> rgbSource{CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    std::array<CombineSource, 3> alphaSource{CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    std::array<CombineOperand, 3> rgbOperand{CombineOperand::SrcColor, CombineOperand::SrcColor, CombineOperand::SrcAlpha};
    std::array<CombineOperand, 3> alphaOperand{CombineOperand::SrcAlpha, CombineOperand::SrcAlpha, CombineOperand::SrcAlpha};
    float rgbScale = 1, alphaScale = 1;  // GL_RGB_SCALE, GL_ALPHA_SCALE: 1, 2 or 4

    bool operator==(const CombineState&) const = default;
};

// glTexEnv of texture unit 0 (GL 2.1 section 3.8.13): GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR (clamped to
// [0, 1], read by GL_BLEND and GL_COMBINE's CONSTANT) and the combiner. GL's initial values: GL_MODULATE, transparent
// black.
struct TexEnvState {
    TexEnvMode mode = TexEnvMode::Modulate;
    glm::vec4 color{0, 0, 0, 0};
    CombineState combine;  // GL_COMBINE's (read when mode is Combine)

    bool operator==(const TexEnvState&) const = default;
};

// GL 1.3 multitexture (GL 2.1 sections 2.7, 3.8.13, 3.8.16): texture units past unit 0, in order (unit 1 first).
// Unit 0 is the draw's own texture (the material's base colour texture) with GlState's texEnv, texGen and
// textureMatrix; a unit here has its own texture (a Scene::textures index; -1: the unit is off, GL_TEXTURE_2D
// disabled there), the TEXCOORD_n set its coordinates come from, its glTexEnv, glTexGen and GL_TEXTURE matrix.
// GL applies the units in order, each environment's PREVIOUS the unit before's result (section 3.8.13). lampa
// draws as many units as llvmpipe offers a GL 1.x program (Mesa's MAX_TEXTURE_COORD_UNITS, 8).
inline constexpr int kMaxTextureUnits = 8;
struct TextureUnit {
    int texture = -1;   // Scene::textures index; -1: off
    int texCoord = 0;   // TEXCOORD_n (0..kMaxTextureUnits - 1)
    TexEnvState env;
    TexGenState texGen;
    std::optional<glm::mat4> matrix;  // unset: the identity

    bool operator==(const TextureUnit&) const = default;
};

// User clip planes (GL 2.1 section 2.12): GL_CLIP_PLANEi on with glClipPlane's plane as GL stored it, in eye space
// (the given plane times the inverse of the modelview current then); a vertex is kept where plane . its eye
// position >= 0. Only the enabled planes, in GL's index order (the clipper takes them in that order). Empty: GL's
// default, none.
struct ClipPlanes {
    std::vector<glm::vec4> eyePlanes;  // at most kMaxClipPlanesDrawn

    bool operator==(const ClipPlanes&) const = default;
};

// glColorMask (GL 2.1 section 4.2.2): red, green, blue, alpha written; GL's initial value writes all four.
using ColorMask = std::array<bool, 4>;
inline constexpr ColorMask kAllChannels{true, true, true, true};

// A glClear between the draws of a frame (GL 2.1 section 4.2.3): the colour buffer to `color`, the depth buffer
// to `depth` (glClearDepth, in [0, 1]) and/or the stencil buffer to `stencil`, within the scissor box `scissor`
// (x, y, width, height as ScissorState's, GL_SCISSOR_TEST on) or the whole framebuffer. glClear honours the
// write masks: the colour channels `colorMask` (glColorMask) and the stencil bits `stencilMask` (glStencilMask)
// are written, the others keep their values (the depth buffer under glDepthMask(GL_FALSE) is not named at all).
struct ClearState {
    std::optional<glm::vec4> color;
    std::optional<float> depth;
    std::optional<int32_t> stencil;  // the stencil buffer to this value (glClearStencil, 0..255)
    std::optional<glm::ivec4> scissor;
    ColorMask colorMask = kAllChannels;  // with `color`: the channels written
    uint32_t stencilMask = 0xFFu;        // with `stencil`: the bits written (8-bit buffer)

    // Whether a channel or bit keeps its value: such a clear is not one of the whole buffer.
    bool masked() const { return (color && colorMask != kAllChannels) || (stencil && stencilMask != 0xFFu); }
    bool operator==(const ClearState&) const = default;
};

// glCopyTexSubImage2D(GL_TEXTURE_2D, 0, offset.x, offset.y, box.x, box.y, box.z, box.w) (GL 2.1 section 3.8.2):
// the colour buffer's box (window pixels from the lower left: x, y, width, height) written into level 0 of
// `texture` (a Scene::textures index) from texel `offset`, each pixel converted to the texture's base format as
// glTexImage2D converts RGBA (table 3.15: L and I take R). LAMPA_fixed_function 1.2 node "copies".
struct TextureCopy {
    int texture = -1;
    glm::ivec2 offset{0};
    glm::ivec4 box{0};
    bool operator==(const TextureCopy&) const = default;
};


// lampa's scene rule where a file gives no depth or blend state (docs/LAMPA_fixed_function.md rules A1-A3):
// the depth test on with GL_LESS, depth writes except for glTF BLEND materials, which blend SRC_ALPHA /
// ONE_MINUS_SRC_ALPHA. The one home of these values (scene/draw_rules.cpp resolveDraw applies them).
inline constexpr DepthState sceneDepth(bool gltfBlend) { return {true, CompareFunc::Less, !gltfBlend}; }
inline constexpr BlendState sceneBlend(bool gltfBlend) {
    return {gltfBlend, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::SrcAlpha,
            BlendFactor::OneMinusSrcAlpha, BlendEquation::Add, BlendEquation::Add, glm::vec4(0)};
}

// Everything glEnable/glLight/glLightModel/... sets that lampa reproduces, except the per-object material.
struct GlState {
    bool lighting = false;  // glEnable(GL_LIGHTING); scene files default it to on (docs/LAMPA_fixed_function.md)
    std::array<GlLight, kMaxLights> lights = defaultLights();
    GlLightModel lightModel;
    bool normalize = false;      // GL_NORMALIZE
    bool rescaleNormal = false;  // GL_RESCALE_NORMAL
    FrontFace frontFace = FrontFace::CCW;
    // glEnable(GL_CULL_FACE) + glCullFace, None meaning disabled. Unset: glTF's rule, per material
    // (doubleSided ? NONE : BACK; scene/draw_rules.cpp). GL's own default is None (and glCullFace GL_BACK).
    std::optional<CullMode> cullFace;
    ShadeModel shadeModel = ShadeModel::Smooth;
    // The per-fragment state (LAMPA_fixed_function 1.2 "depth", "blend"). Unset: lampa's scene rule per
    // material (sceneDepth, sceneBlend above).
    std::optional<DepthState> depth;
    std::optional<BlendState> blend;
    std::optional<ColorMask> colorMask;  // glColorMask; unset: every channel written
    // GL_ALPHA_TEST (LAMPA_fixed_function 1.2 "alphaTest"); unset: glTF's rule A2 (MASK: GL_GEQUAL alphaCutoff).
    std::optional<AlphaTestState> alphaTest;
    // glLineWidth / glLineStipple and glPointSize for line and point primitives (LAMPA_fixed_function 1.2
    // "line", "point"); GL's defaults, which glTF's line and point meshes get.
    LineState line;
    PointState point;
    ScissorState scissor;  // GL_SCISSOR_TEST, glScissor (LAMPA_fixed_function 1.2 "scissor"); GL's default: off
    // glViewport(x, y, width, height) of the draws, window pixels from the lower left (1.2 node "viewport");
    // unset: (0, 0) and the framebuffer's size (the scene's "viewport").
    std::optional<glm::ivec4> viewport;
    PolygonOffsetState polygonOffset;  // GL_POLYGON_OFFSET_FILL, glPolygonOffset (1.2 "polygonOffset"); off
    StencilState stencil;  // GL_STENCIL_TEST and its functions (1.2 "stencil"); GL's default: off
    DepthRange depthRange;  // glDepthRange (1.2 "depthRange"); GL's default [0, 1]
    LogicOpState logicOp;   // GL_COLOR_LOGIC_OP, glLogicOp (1.2 "logicOp"); GL's default: off
    // glPolygonMode (1.2 "polygonMode") of front faces and of back faces: FILL, LINE (each triangle's edges
    // drawn as lines with the line state) or POINT (its vertices as points; GL 2.1 section 3.5.4). GL's
    // default FILL for both.
    PolygonMode polygonMode = PolygonMode::Fill;
    PolygonMode backPolygonMode = PolygonMode::Fill;
    FogState fog;  // GL_FOG and glFog (1.2 "fog"); GL's default: off
    TexGenState texGen;  // GL_TEXTURE_GEN_S .. _Q and glTexGen of unit 0 (1.2 "texGen"), textured draws only
    TexEnvState texEnv;  // glTexEnv of unit 0 (1.2 "texEnv"), textured draws only; GL's default GL_MODULATE
    ClipPlanes clipPlanes;  // GL_CLIP_PLANE0..5 and glClipPlane (1.2 "clipPlanes"); GL's default: none
    // The GL_TEXTURE matrix of unit 0 (1.2 "textureMatrix", columns); unset: the identity, or the material's
    // KHR_texture_transform (rule T2).
    std::optional<glm::mat4> textureMatrix;
    // Texture units 1 .. kMaxTextureUnits - 1 (1.2 "textureUnits"); empty: GL's default, only unit 0.
    std::vector<TextureUnit> textureUnits;

    bool operator==(const GlState&) const = default;

    // GL_LIGHT0 differs from lights 1..7: its diffuse and specular default to white.
    static GlLight defaultLight(int index) {
        GlLight l;
        if (index == 0) {
            l.diffuse = {1, 1, 1, 1};
            l.specular = {1, 1, 1, 1};
        }
        return l;
    }
    static std::array<GlLight, kMaxLights> defaultLights() {
        std::array<GlLight, kMaxLights> ls;
        for (int i = 0; i < kMaxLights; ++i) ls[i] = defaultLight(i);
        return ls;
    }
};

}  // namespace lampa
