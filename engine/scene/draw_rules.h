// Per-draw GL state, resolved from the scene's global switches and the glTF material, the same way for
// both renderers (so they can disagree only in how they draw, never in what they draw).
#pragma once

#include <vector>

#include "scene/scene.h"

namespace lampa {

struct ResolvedDraw {
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;  // in object winding terms, already flipped for mirrored nodes
    bool twoSide = false;
    const Material* material = nullptr;
    int texture = -1;  // Scene::textures index to modulate with (GL_MODULATE), -1: untextured
    ShadeModel shadeModel = ShadeModel::Smooth;
    bool lighting = true;  // GL_LIGHTING for this draw: the draw's GL state's, off for KHR_materials_unlit
    // Lighting off and no COLOR_0: the primitive's one colour reaches every fragment as it is (GL's current
    // colour: Mesa's fragment program reads it, nothing interpolates it), so lampa draws it flat.
    bool oneColour = false;
    AlphaMode alphaMode = AlphaMode::Opaque;  // MASK: glAlphaFunc(GL_GEQUAL, alphaCutoff); BLEND: blended
    float alphaCutoff = 0.5f;
    DepthState depth = sceneDepth(false);  // glEnable(GL_DEPTH_TEST), glDepthFunc, glDepthMask
    BlendState blend = sceneBlend(false);  // glEnable(GL_BLEND), glBlendFuncSeparate, glBlendEquationSeparate, glBlendColor
    ColorMask colorMask = kAllChannels;    // glColorMask
    AlphaTestState alphaTest;              // GL_ALPHA_TEST, glAlphaFunc (rule A2 for MASK)
    std::optional<glm::mat4> textureMatrix;  // GL_TEXTURE matrix (1.2, or KHR_texture_transform); unset: identity
    TexGenState texGen;  // glTexGen of s, t, r and q (1.2; textured draws only, else GL's defaults: off)
    TexEnvState texEnv;  // glTexEnv (1.2; textured draws only, else GL's default MODULATE)
    // Texture units 1.. (1.2 textureUnits): units[i] is unit i + 1; an off unit has texture -1; none after the last
    // one on.
    std::vector<TextureUnit> units;
    bool multitextured() const { return !units.empty(); }
    ClipPlanes clipPlanes;  // the enabled user clip planes in eye space (1.2)
    Topology topology = Topology::Triangles;   // the primitive's: cull mode and two-sidedness act on triangles only
    LineState line;    // glLineWidth (clamped to GL's range), glLineStipple
    PointState point;  // glPointSize (clamped to GL's range)
    ScissorState scissor;  // GL_SCISSOR_TEST, glScissor (1.2; GL's default: off)
    std::optional<glm::ivec4> viewport;  // glViewport (1.2 node "viewport"); unset: the whole framebuffer
    PolygonOffsetState polygonOffset;  // a triangle draw offset in its polygon mode (1.2; else all zero)
    StencilState stencil;  // GL_STENCIL_TEST (1.2; ref clamped and masks cut to the 8-bit buffer; off: GL's defaults)
    DepthRange depthRange;  // glDepthRange (1.2; [0, 1] unless set)
    LogicOpState logicOp;   // GL_COLOR_LOGIC_OP (1.2; off: GL's defaults): blending is not done while it is on
    // A triangle draw's glPolygonMode (1.2) of its front and its back faces, each FILL, LINE or POINT; the
    // same where culling leaves one face (that face's).
    PolygonMode polygonMode = PolygonMode::Fill;
    PolygonMode backPolygonMode = PolygonMode::Fill;
    bool mixedPolygonModes() const { return polygonMode != backPolygonMode; }
    // Whether the draw rasterises lines (a line primitive, or a face in GL_LINE mode) or points (the same), so
    // that its line or point state applies.
    bool drawsLines() const {
        return topology == Topology::Lines || topology == Topology::LineStrip || polygonMode == PolygonMode::Line ||
               backPolygonMode == PolygonMode::Line;
    }
    bool drawsPoints() const {
        return topology == Topology::Points || polygonMode == PolygonMode::Point || backPolygonMode == PolygonMode::Point;
    }
    FogState fog;  // GL_FOG, glFog (1.2; off: GL's defaults)
};

// Rules (docs/LAMPA_fixed_function.md):
// - cullFace: the draw's GL state's cullFace (the node block's, else the scene's) when set; unset, glTF's: doubleSided ? NONE : BACK.
// - twoSide: the draw's lightModel.twoSide (node block, else scene) when set; unset, glTF's doubleSided.
// - frontFace: the draw's glFrontFace (node block, else scene), reversed when the node's world matrix has a negative determinant
//   (glTF 2.0, "the winding order is flipped").
// - shadeModel: the material's (LAMPA_fixed_function 1.1) when present, else the scene's glShadeModel.
// - texture: the material's base colour texture when Scene::texturing is on and the index is valid; its
//   texture matrix (KHR_texture_transform, rule T2) only for a textured draw.
// - lighting: the draw's GL state's GL_LIGHTING, turned off when the material is KHR_materials_unlit (rule U1:
//   the vertex colour, COLOR_0 x baseColorFactor, times the texture, as glTF's unlit model says).
// - alphaMode, alphaCutoff: the material's glTF alphaMode (rules A1-A3).
// - depth, blend: the draw's GL state's (LAMPA_fixed_function 1.2, node block or scene) when set; unset,
//   lampa's rule (gl_state.h sceneDepth / sceneBlend): GL_LESS with writes, blending only for glTF BLEND.
// - line, point: the draw's GL state's (1.2; GL's defaults unless set), width and size clamped to llvmpipe's
//   range (gl/gl_limits.h), as GL clamps them at rasterisation.
// - scissor: the draw's GL state's (1.2; off unless set).
// - polygonOffset: the draw's GL state's (1.2) for triangles whose polygon mode's switch is on; lines and
//   points drawn as such are never offset.
// - stencil: the draw's GL state's (1.2), for lampa's 8-bit stencil buffer.
// - alphaTest: the draw's GL state's (1.2) when set; unset, rule A2: glAlphaFunc(GL_GEQUAL, alphaCutoff) for
//   MASK, off otherwise.
// `gl` is the draw's GL state (drawGlState); the two-argument form computes it.
ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw, const GlState& gl);
ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw);

// The GL state a draw is drawn with (LAMPA_fixed_function 1.1 node block, docs/LAMPA_fixed_function.md
// "Extending nodes"): the scene's, with each field the node's block gives replacing it; the block's
// `lights` replace the scene's whole set, the k-th listed light becoming GL_LIGHTk (GL sums lights in index
// order, so the order is part of the state). The only place this rule lives.
GlState drawGlState(const Scene& scene, const NodeState& block);
// Whether any draw uses the stencil buffer (its test, or a clear of it): both renderers then draw with an 8-bit
// stencil buffer, cleared at the frame's start; otherwise with a 24-bit depth buffer alone, the framebuffer
// most programs ask for. (Measured: a stencil buffer on every scene changes no pixel of the agreement suite,
// the goldens or the razzledazzle, hydrostat, voronoi and gears captures; the rule keeps each scene's
// framebuffer what the program had, and costs no stencil memory where none is used.)
bool usesStencil(const Scene& scene);
GlState drawGlState(const Scene& scene, const DrawItem& draw);
// The node block's projection, or nullptr: the camera's applies.
const glm::mat4* drawProjection(const Scene& scene, const DrawItem& draw);

// The order the frame's draws are drawn in (rule A3, docs/LAMPA_fixed_function.md "Draw order"): indices
// into scene.draws. First every OPAQUE and MASK draw in scene order (the depth-first node order); then the
// BLEND draws back to front: by the eye-space z of the centre of the draw's object-space bounding box
// (view x world applied, in double), the most negative (farthest) first, ties in scene order. Draws whose
// primitive has no indices are left out. Both renderers draw in this order.
std::vector<size_t> drawOrder(const Scene& scene, const glm::mat4& view);

// The material a primitive uses (the default material when it has none).
const Material& materialOf(const Scene& scene, const Primitive& primitive);

}  // namespace lampa
