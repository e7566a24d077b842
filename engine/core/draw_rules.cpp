#include "core/draw_rules.h"

namespace lampa {

const Material& materialOf(const Scene& scene, const Primitive& primitive) {
    static const Material kDefault = defaultMaterial();  // immutable constant, not state
    if (primitive.material >= 0 && size_t(primitive.material) < scene.materials.size())
        return scene.materials[size_t(primitive.material)];
    return kDefault;
}

ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw) {
    ResolvedDraw r;
    r.material = &materialOf(scene, scene.primitives.at(size_t(draw.primitive)));
    // glTF 2.0 "doubleSided": false culls back faces and lights one side; true culls nothing and lights
    // both. A set GlState value (scene extension, state file, viewer, imported program) wins.
    r.cull = scene.gl.cullFace.value_or(r.material->doubleSided ? CullMode::None : CullMode::Back);
    r.twoSide = scene.gl.lightModel.twoSide.value_or(r.material->doubleSided);
    const int t = r.material->texture;
    r.texture = scene.texturing && t >= 0 && size_t(t) < scene.textures.size() ? t : -1;
    FrontFace ff = scene.gl.frontFace;
    if (draw.mirrored) ff = (ff == FrontFace::CCW) ? FrontFace::CW : FrontFace::CCW;
    r.frontFace = ff;
    r.shadeModel = r.material->shadeModel.value_or(scene.gl.shadeModel);
    return r;
}

}  // namespace lampa
