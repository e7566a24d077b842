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
// - cullFace: scene.gl.cullFace when set; unset, glTF's: doubleSided ? NONE : BACK.
// - twoSide: scene.gl.lightModel.twoSide when set; unset, glTF's doubleSided.
// - frontFace: the scene's glFrontFace, reversed when the node's world matrix has a negative determinant
//   (glTF 2.0, "the winding order is flipped").
// - shadeModel: the material's (LAMPA_fixed_function 1.1) when present, else the scene's glShadeModel.
// - texture: the material's base colour texture when Scene::texturing is on and the index is valid.
ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw);

// The material a primitive uses (the default material when it has none).
const Material& materialOf(const Scene& scene, const Primitive& primitive);

}  // namespace lampa
