// GL 1.x server state in the groups glPushAttrib names (GL 2.1 section 6.1.14 and the "attribute" column of
// tables 6.5-6.43; Mesa 22.3 main/mtypes.h keeps the same groups: gl_current_attrib, gl_light_attrib,
// gl_polygon_attrib, ...). Each struct holds one group with GL's initial values, written here and only here;
// glPushAttrib copies whole groups and glPopAttrib puts back the groups of its mask (gl_import/attrib_stack.cpp).
// GL_ENABLE_BIT is not a struct of its own: it is the switches of the other groups, listed once in
// capabilities() below, which glEnable, glDisable and glPopAttrib(GL_ENABLE_BIT) all read.
//
// New GL state joins the group GL puts it in; nothing else needs to know the list of fields.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "gl/gl_enums.h"
#include "gl/gl_state.h"

namespace lampa {

inline constexpr int kMaxClipPlanes = 6;  // GL_MAX_CLIP_PLANES (Mesa MAX_CLIP_PLANES)

// GL_CURRENT_BIT (table 6.5): the current vertex attributes.
struct CurrentGroup {
    glm::vec4 color{1, 1, 1, 1};
    glm::vec3 normal{0, 0, 1};
    glm::vec4 texCoord{0, 0, 0, 1};  // s, t, r, q
    float fogCoord = 0;              // glFogCoord (GL 1.4; GL_CURRENT_BIT)
    // The current raster position (GL 2.1 section 2.13): window x, y, z, w (clip w), whether it is valid, its colour
    // (the current colour when glRasterPos / glWindowPos set it, lighting off), whether lighting was on then.
    glm::vec4 rasterPos{0, 0, 0, 1};
    bool rasterValid = true;
    glm::vec4 rasterColor{1, 1, 1, 1};
    bool rasterLit = false;
    // glMultiTexCoord of texture units 1 .. 7 (GL 1.3; unit 0's is texCoord).
    std::array<glm::vec4, kMaxTextureUnits - 1> unitTexCoord = [] {
        std::array<glm::vec4, kMaxTextureUnits - 1> a;
        a.fill(glm::vec4(0, 0, 0, 1));
        return a;
    }();

    bool operator==(const CurrentGroup&) const = default;
};

// glColorMaterial's face and mode, and the GL_COLOR_MATERIAL switch (GL keeps the face and mode while it is
// off).
struct ColorMaterialState {
    bool enabled = false;
    Face face = Face::FrontAndBack;
    ColorMaterialMode mode = ColorMaterialMode::AmbientAndDiffuse;

    bool operator==(const ColorMaterialState&) const = default;
};

// GL_LIGHTING_BIT (tables 6.11-6.13): lighting switch, lights, light model, materials, colour material,
// shade model.
struct LightingGroup {
    bool enabled = false;  // GL_LIGHTING
    std::array<GlLight, kMaxLights> lights = GlState::defaultLights();
    GlLightModel model;  // twoSide unset reads as GL's false
    ShadeModel shadeModel = ShadeModel::Smooth;
    std::array<GlMaterialFace, 2> material;  // [0] front, [1] back
    ColorMaterialState colorMaterial;

    bool operator==(const LightingGroup&) const = default;
};

// GL_POLYGON_BIT (table 6.15).
struct PolygonGroup {
    bool cullEnabled = false;  // GL_CULL_FACE
    Face cullFace = Face::Back;
    FrontFace frontFace = FrontFace::CCW;
    std::array<PolygonMode, 2> mode{PolygonMode::Fill, PolygonMode::Fill};  // [0] front, [1] back
    bool smooth = false, stipple = false;  // GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE
    PolygonOffsetState offset;  // GL_POLYGON_OFFSET_FILL / _LINE / _POINT, glPolygonOffset (gl_state.h)

    bool operator==(const PolygonGroup&) const = default;
};

// GL_TRANSFORM_BIT (table 6.4): matrix mode, normal rescaling, user clip planes (eye space, as glClipPlane
// stored them).
struct TransformGroup {
    MatrixMode matrixMode = MatrixMode::Modelview;
    bool normalize = false, rescaleNormal = false;  // GL_NORMALIZE, GL_RESCALE_NORMAL
    std::array<bool, kMaxClipPlanes> clipPlaneEnabled{};
    std::array<glm::vec4, kMaxClipPlanes> clipPlanes{};  // Mesa's EyeUserPlane (floats)

    bool operator==(const TransformGroup&) const = default;
};

// GL_VIEWPORT_BIT (table 6.3).
struct ViewportGroup {
    glm::ivec4 box{0, 0, 0, 0};  // x, y, width, height; GL's initial box is the window's (set by the first glViewport here)
    DepthRange depthRange;  // glDepthRange (gl_state.h)

    bool operator==(const ViewportGroup&) const = default;
};

// GL_DEPTH_BUFFER_BIT (table 6.19 and 6.21): the per-draw part (gl_state.h DepthState) and the clear value.
struct DepthGroup : DepthState {
    double clear = 1;  // glClearDepth, clamped to [0, 1]

    bool operator==(const DepthGroup&) const = default;
};

// GL_STENCIL_BUFFER_BIT (tables 6.19, 6.21); one set of state for both faces (GL 1.x).
struct StencilGroup : StencilState {
    int32_t clear = 0;  // glClearStencil

    bool operator==(const StencilGroup&) const = default;
};

// GL_COLOR_BUFFER_BIT (tables 6.19-6.21): alpha test, blending, logic op, dithering, masks, clear colour.
struct ColorBufferGroup {
    glm::vec4 clearColor{0, 0, 0, 0};  // clamped to [0, 1] (GL 2.1 section 4.2.3)
    bool alphaTest = false;
    CompareFunc alphaFunc = CompareFunc::Always;
    float alphaRef = 0;  // clamped to [0, 1]
    BlendState blend;  // gl_state.h: the switch, factors, equations, colour
    LogicOpState logic;  // GL_COLOR_LOGIC_OP, glLogicOp (gl_state.h)
    ColorMask colorMask = kAllChannels;
    bool dither = true;  // GL_DITHER: on by default

    bool operator==(const ColorBufferGroup&) const = default;
};

// GL_SCISSOR_BIT (table 6.19).
struct ScissorGroup {
    bool test = false;  // GL_SCISSOR_TEST
    glm::ivec4 box{0, 0, 0, 0};

    bool operator==(const ScissorGroup&) const = default;
};

// GL_FOG_BIT (table 6.10): the per-draw part (gl_state.h FogState, GL_FOG_COORD_SRC included) and
// glFog(GL_FOG_INDEX) (colour-index mode only: no pixel of an RGBA framebuffer).
struct FogGroup : FogState {
    float index = 0;

    bool operator==(const FogGroup&) const = default;
};

// glTexGen of texture unit 0 (GL 2.1 table 6.18, in GL_TEXTURE_BIT; the switches also in GL_ENABLE_BIT): per
// coordinate s, t, r, q the switch, the mode and both planes, the eye plane as glTexGen stored it (times the
// inverse of the modelview current then). GL's initial values.
struct TexGenGroup {
    struct Coord {
        bool enabled = false;  // GL_TEXTURE_GEN_S .. _Q
        TexGenMode mode = TexGenMode::EyeLinear;
        glm::vec4 objectPlane{0, 0, 0, 0}, eyePlane{0, 0, 0, 0};
        bool operator==(const Coord&) const = default;
    };
    std::array<Coord, 4> coord{Coord{false, TexGenMode::EyeLinear, {1, 0, 0, 0}, {1, 0, 0, 0}},
                               Coord{false, TexGenMode::EyeLinear, {0, 1, 0, 0}, {0, 1, 0, 0}}, Coord{}, Coord{}};

    bool operator==(const TexGenGroup&) const = default;
};

// GL_LINE_BIT (table 6.14): the per-draw part, all of it (gl_state.h LineState).
struct LineGroup : LineState {
    bool operator==(const LineGroup&) const = default;
};

// GL_POINT_BIT (table 6.14): the per-draw part, all of it (gl_state.h PointState).
struct PointGroup : PointState {
    bool operator==(const PointGroup&) const = default;
};

// GL_MULTISAMPLE_BIT (table 6.16): the switch only (the traced visuals have no multisample buffers).
struct MultisampleGroup {
    bool enabled = true;  // GL_MULTISAMPLE: on by default

    bool operator==(const MultisampleGroup&) const = default;
};

// GL_EVAL_BIT (table 6.23): of the evaluators' state, the switch GL_AUTO_NORMAL (evaluators themselves, glMap*,
// glEvalCoord*, glEvalMesh*, are refused; the switch alone changes nothing drawn).
struct EvalGroup {
    bool autoNormal = false;  // GL_AUTO_NORMAL

    bool operator==(const EvalGroup&) const = default;
};

// GL_LIST_BIT (table 6.46).
struct ListGroup {
    uint32_t base = 0;  // glListBase

    bool operator==(const ListGroup&) const = default;
};

// The server state lampa's GL machine keeps, group by group. (Texturing, GL_TEXTURE_BIT, is the importer's
// texture objects: gl_import/textures.h.)
struct GlGroups {
    CurrentGroup current;
    LightingGroup lighting;
    PolygonGroup polygon;
    TransformGroup transform;
    ViewportGroup viewport;
    DepthGroup depth;
    StencilGroup stencil;
    ColorBufferGroup color;
    ScissorGroup scissor;
    FogGroup fog;
    TexGenGroup texGen;  // texture unit 0's
    std::array<TexGenGroup, kMaxTextureUnits - 1> unitTexGen;  // texture units 1 .. 7 (GL 1.3), the same state each
    LineGroup line;
    PointGroup point;
    MultisampleGroup multisample;
    EvalGroup eval;
    ListGroup list;

    bool operator==(const GlGroups&) const = default;
};

// One glEnable capability (GL 2.1 table 6.* "Get value"): its GL value, its GL name (the one table of
// capability names: glName and the importer's messages read it), the switch it sets, and how lampa treats it:
//   Drawn     lampa reproduces the state the switch turns on;
//   NoEffect  the switch changes no pixel of what lampa draws (llvmpipe does not dither; the traced visuals
//             have no multisample buffers; GL_AUTO_NORMAL acts on evaluators only, which are refused);
//   Refused   turning it on is refused ("GL_BLEND: not supported"), so it is off at every draw lampa makes.
struct Capability {
    enum class Use : uint8_t { Drawn, NoEffect, Refused };
    uint32_t gl;
    const char* name;  // without "GL_"
    Use use;
    bool& (*field)(GlGroups& g);
};

// Every capability the machine keeps a switch for, by GL value. GL_TEXTURE_2D is not here: it lives with the
// texture objects (gl_import/textures.h).
std::span<const Capability> capabilities();
// The entry of GL value `cap`; nullptr for a capability lampa keeps no switch for.
const Capability* findCapability(uint64_t cap);

}  // namespace lampa
