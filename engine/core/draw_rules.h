// Per-draw GL state, resolved from the scene's global switches and the glTF material, the same way for
// both renderers (so they can disagree only in how they draw, never in what they draw).
#pragma once

#include "core/scene.h"

namespace lampa {

struct ResolvedDraw {
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;  // in object winding terms, already flipped for mirrored nodes
    bool twoSide = false;
    const Material* material = nullptr;
    int texture = -1;  // Scene::textures index to modulate with (GL_MODULATE), -1: untextured
    ShadeModel shadeModel = ShadeModel::Smooth;
};

// Rules (docs/LAMPA_fixed_function.md):
// - cullFace: the draw's GL state's cullFace (the node block's, else the scene's) when set; unset, glTF's: doubleSided ? NONE : BACK.
// - twoSide: the draw's lightModel.twoSide (node block, else scene) when set; unset, glTF's doubleSided.
// - frontFace: the draw's glFrontFace (node block, else scene), reversed when the node's world matrix has a negative determinant
//   (glTF 2.0, "the winding order is flipped").
// - shadeModel: the material's (LAMPA_fixed_function 1.1) when present, else the scene's glShadeModel.
// - texture: the material's base colour texture when Scene::texturing is on and the index is valid.
// `gl` is the draw's GL state (drawGlState); the two-argument form computes it.
ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw, const GlState& gl);
ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw);

// The GL state a draw is drawn with (LAMPA_fixed_function 1.1 node block, docs/LAMPA_fixed_function.md
// "Extending nodes"): the scene's, with each field the node's block gives replacing it; the block's
// `lights` replace the scene's whole set, the k-th listed light becoming GL_LIGHTk (GL sums lights in index
// order, so the order is part of the state). The only place this rule lives.
GlState drawGlState(const Scene& scene, const NodeState& block);
GlState drawGlState(const Scene& scene, const DrawItem& draw);
// The node block's projection, or nullptr: the camera's applies.
const glm::mat4* drawProjection(const Scene& scene, const DrawItem& draw);

// The material a primitive uses (the default material when it has none).
const Material& materialOf(const Scene& scene, const Primitive& primitive);

}  // namespace lampa
