#include "scene/draw_rules.h"

#include <algorithm>

#include "gl/gl_limits.h"

namespace lampa {

const Material& materialOf(const Scene& scene, const Primitive& primitive) {
    static const Material kDefault = defaultMaterial();  // immutable constant, not state
    if (primitive.material >= 0 && size_t(primitive.material) < scene.materials.size())
        return scene.materials[size_t(primitive.material)];
    return kDefault;
}

// LAMPA_fixed_function 1.1 "Extending nodes": a GL program's glEnable / glLight / glLightModel / glCullFace /
// glFrontFace between draws. The block's fields replace the scene's; its lights take GL_LIGHT0.. in order.
GlState drawGlState(const Scene& scene, const NodeState& b) {
    GlState gl = scene.gl;
    if (b.lights) {
        for (int i = 0; i < kMaxLights; ++i) gl.lights[size_t(i)] = GlState::defaultLight(i);  // disabled
        for (size_t k = 0; k < b.lights->size() && k < size_t(kMaxLights); ++k)
            gl.lights[k] = scene.lightPool.at(size_t((*b.lights)[k]));  // the loader checked the indices
    }
    if (b.lighting) gl.lighting = *b.lighting;
    if (b.lightModelAmbient) gl.lightModel.ambient = *b.lightModelAmbient;
    if (b.localViewer) gl.lightModel.localViewer = *b.localViewer;
    if (b.twoSide) gl.lightModel.twoSide = *b.twoSide;
    if (b.colorControl) gl.lightModel.colorControl = *b.colorControl;
    if (b.normalize) gl.normalize = *b.normalize;
    if (b.rescaleNormal) gl.rescaleNormal = *b.rescaleNormal;
    if (b.frontFace) gl.frontFace = *b.frontFace;
    if (b.cullFace) gl.cullFace = *b.cullFace;
    if (b.depth) gl.depth = *b.depth;
    if (b.blend) gl.blend = *b.blend;
    if (b.colorMask) gl.colorMask = *b.colorMask;
    if (b.alphaTest) gl.alphaTest = *b.alphaTest;
    if (b.line) gl.line = *b.line;
    if (b.point) gl.point = *b.point;
    if (b.scissor) gl.scissor = *b.scissor;
    if (b.viewport) gl.viewport = *b.viewport;
    if (b.polygonOffset) gl.polygonOffset = *b.polygonOffset;
    if (b.stencil) gl.stencil = *b.stencil;
    if (b.depthRange) gl.depthRange = *b.depthRange;
    if (b.logicOp) gl.logicOp = *b.logicOp;
    if (b.polygonMode) gl.polygonMode = *b.polygonMode;
    if (b.backPolygonMode) gl.backPolygonMode = *b.backPolygonMode;
    if (b.fog) gl.fog = *b.fog;
    if (b.texGen) gl.texGen = *b.texGen;
    if (b.texEnv) gl.texEnv = *b.texEnv;
    if (b.clipPlanes) gl.clipPlanes = *b.clipPlanes;
    if (b.textureMatrix) gl.textureMatrix = *b.textureMatrix;
    if (b.textureUnits) gl.textureUnits = *b.textureUnits;
    return gl;
}

bool usesStencil(const Scene& scene) {
    for (const DrawItem& d : scene.draws)
        if ((d.clear && d.clear->stencil) || drawGlState(scene, d).stencil.test) return true;
    return false;
}

GlState drawGlState(const Scene& scene, const DrawItem& draw) {
    if (draw.state < 0) return scene.gl;
    return drawGlState(scene, scene.nodeStates.at(size_t(draw.state)));
}

const glm::mat4* drawProjection(const Scene& scene, const DrawItem& draw) {
    if (draw.state < 0) return nullptr;
    const NodeState& b = scene.nodeStates.at(size_t(draw.state));
    return b.projection ? &*b.projection : nullptr;
}

ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw) {
    return resolveDraw(scene, draw, drawGlState(scene, draw));
}

ResolvedDraw resolveDraw(const Scene& scene, const DrawItem& draw, const GlState& gl) {
    ResolvedDraw r;
    r.material = &materialOf(scene, scene.primitives.at(size_t(draw.primitive)));
    // glTF 2.0 "doubleSided": false culls back faces and lights one side; true culls nothing and lights
    // both. A set GlState value (scene extension, state file, viewer, imported program) wins.
    r.cull = gl.cullFace.value_or(r.material->doubleSided ? CullMode::None : CullMode::Back);
    r.twoSide = gl.lightModel.twoSide.value_or(r.material->doubleSided);
    const int t = r.material->texture;
    r.texture = scene.texturing && t >= 0 && size_t(t) < scene.textures.size() ? t : -1;
    FrontFace ff = gl.frontFace;
    if (draw.mirrored) ff = (ff == FrontFace::CCW) ? FrontFace::CW : FrontFace::CCW;
    r.frontFace = ff;
    r.shadeModel = r.material->shadeModel.value_or(gl.shadeModel);
    // U1: KHR_materials_unlit is GL_LIGHTING off for the draw, as a GL program would glDisable(GL_LIGHTING)
    // around an unlit object (the same lighting-off path as a node block's `lighting: false`).
    r.lighting = gl.lighting && !r.material->unlit;
    r.oneColour = !r.lighting && !scene.primitives.at(size_t(draw.primitive)).hasColors;
    r.alphaMode = r.material->alphaMode;
    r.alphaCutoff = r.material->alphaCutoff;
    // A3 and LAMPA_fixed_function 1.2: the draw's depth and blend state when its GL state gives one, else
    // lampa's scene rule for its material (glTF BLEND: source-alpha blending without depth writes).
    const bool gltfBlend = r.alphaMode == AlphaMode::Blend;
    r.depth = gl.depth.value_or(sceneDepth(gltfBlend));
    r.blend = gl.blend.value_or(sceneBlend(gltfBlend));
    r.colorMask = gl.colorMask.value_or(kAllChannels);
    // The alpha test: the draw's GL_ALPHA_TEST when its GL state gives one (LAMPA_fixed_function 1.2), else
    // glTF's rule A2 (MASK: glAlphaFunc(GL_GEQUAL, alphaCutoff)).
    if (gl.alphaTest) r.alphaTest = *gl.alphaTest;
    else if (r.alphaMode == AlphaMode::Mask) r.alphaTest = {true, CompareFunc::GreaterEqual, r.alphaCutoff};
    // The texture matrix and texgen act on a textured draw's coordinates only (Mesa builds them for a unit the
    // fragment program reads): the draw's GL_TEXTURE matrix (1.2) when set, else the material's
    // KHR_texture_transform (rule T2).
    if (r.texture >= 0) {
        r.textureMatrix = gl.textureMatrix ? gl.textureMatrix : r.material->textureMatrix;
        r.texGen = gl.texGen;
        r.texEnv = gl.texEnv;
    }
    // GL 1.3 multitexture: the units past 0 whose texture is valid and GL_TEXTURE_2D on (Scene::texturing); a unit
    // whose texture is not is off (section 3.8.16: as if disabled). Trailing units that are off are left out.
    for (const TextureUnit& u : gl.textureUnits) {
        TextureUnit unit = u;
        if (!scene.texturing || u.texture < 0 || size_t(u.texture) >= scene.textures.size()) unit = TextureUnit{};
        r.units.push_back(unit);
    }
    while (!r.units.empty() && r.units.back().texture < 0) r.units.pop_back();
    // GL 2.1 sections 3.3, 3.4: an aliased line's width and point's size are clamped to the implementation's
    // range (llvmpipe's: gl/gl_limits.h), the value both renderers rasterise.
    r.topology = scene.primitives.at(size_t(draw.primitive)).topology;
    r.line = gl.line;
    r.line.width = std::clamp(r.line.width, gl_limits::kMinLineWidth, gl_limits::kMaxLineWidth);
    r.point = gl.point;
    r.point.size = std::clamp(r.point.size, gl_limits::kMinPointSize, gl_limits::kMaxPointSize);
    r.scissor = gl.scissor;
    r.viewport = gl.viewport;
    // GL 2.1 section 4.1.5 with an 8-bit stencil buffer: ref clamped to [0, 255], the masks' low 8 bits.
    r.stencil = gl.stencil;
    if (r.stencil.test) {
        r.stencil.ref = std::clamp(r.stencil.ref, 0, 255);
        r.stencil.valueMask &= 0xFFu;
        r.stencil.writeMask &= 0xFFu;
    } else {
        r.stencil = StencilState{};  // off: nothing tested or written
    }
    r.depthRange = gl.depthRange;
    r.logicOp = gl.logicOp.enabled ? gl.logicOp : LogicOpState{};
    r.fog = gl.fog.enabled ? gl.fog : FogState{};  // off: GL's defaults, nothing blended
    r.clipPlanes = gl.clipPlanes;
    // GL 2.1 section 3.5.4: a polygon in GL_LINE mode is its edges, rasterised as lines with the line state,
    // in GL_POINT mode its vertices, rasterised as points with the point state, each face in its own mode;
    // where culling leaves one face, the draw is in that face's mode.
    if (r.topology == Topology::Triangles) {
        r.polygonMode = gl.polygonMode;
        r.backPolygonMode = gl.backPolygonMode;
        if (r.cull == CullMode::Back) r.backPolygonMode = r.polygonMode;
        if (r.cull == CullMode::Front) r.polygonMode = r.backPolygonMode;
        if (r.cull == CullMode::FrontAndBack) r.polygonMode = r.backPolygonMode = PolygonMode::Fill;  // nothing drawn
    }
    // GL 2.1 section 3.5.5: the offset acts on polygons, in the mode they are drawn in when that mode's switch
    // is on (GL_POLYGON_OFFSET_FILL, _LINE, _POINT), never on lines and points drawn as such. The resolved
    // draw keeps the switches as GL has them (the reference sets all three) and is offset by enabledFor (a
    // draw of two modes: each face by its own, engine/vk/renderer.cpp).
    if (r.topology == Topology::Triangles && (gl.polygonOffset.enabledFor(r.polygonMode) || gl.polygonOffset.enabledFor(r.backPolygonMode)))
        r.polygonOffset = gl.polygonOffset;
    return r;
}

std::vector<size_t> drawOrder(const Scene& scene, const glm::mat4& view) {
    std::vector<size_t> order;
    order.reserve(scene.draws.size());
    struct Blended {
        double z;
        size_t index;
    };
    std::vector<Blended> blended;
    for (size_t i = 0; i < scene.draws.size(); ++i) {
        const DrawItem& d = scene.draws[i];
        const Primitive& p = scene.primitives.at(size_t(d.primitive));
        if (p.indices.empty()) continue;  // nothing to rasterise
        if (materialOf(scene, p).alphaMode != AlphaMode::Blend) {
            order.push_back(i);
            continue;
        }
        // A3: the key is the eye-space z of the centre of the object-space bounding box.
        glm::dvec3 lo(p.vertices.front().position), hi = lo;
        for (const Vertex& v : p.vertices) {
            lo = glm::min(lo, glm::dvec3(v.position));
            hi = glm::max(hi, glm::dvec3(v.position));
        }
        const glm::dvec4 eye = glm::dmat4(view) * glm::dmat4(d.world) * glm::dvec4(0.5 * (lo + hi), 1.0);
        blended.push_back({eye.z, i});
    }
    // Back to front: eye space looks down -z, so the most negative z is the farthest; ties in scene order.
    std::stable_sort(blended.begin(), blended.end(), [](const Blended& a, const Blended& b) { return a.z < b.z; });
    for (const Blended& b : blended) order.push_back(b.index);
    return order;
}

}  // namespace lampa
