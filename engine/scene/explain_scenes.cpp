#include "scene/explain_scenes.h"

#include <algorithm>

#include "io/error.h"
#include "scene/draw_rules.h"

namespace lampa {
namespace {

// What every derived scene turns off: no lighting (the vertex colour, clamped: GL 2.1 2.14.6), flat
// shading (the provoking vertex's colour, not interpolated), no texture. Culling, front face, draw order
// and matrices are left as they are, so coverage and the depth test are the render's.
void lightingOffFlat(Scene& s) {
    s.gl.lighting = false;
    s.gl.shadeModel = ShadeModel::Flat;
    for (Material& m : s.materials) m.shadeModel = ShadeModel::Flat;
    for (NodeState& b : s.nodeStates)
        if (b.lighting) b.lighting = false;
}

// The fields of the explained scene the viewer edits between frames. Every derived scene is opaque (rule A1):
// an ID or a captured colour must be written as drawn, never alpha-tested away (A2, a 1.2 alphaTest), blended (A3 or a
// LAMPA_fixed_function 1.2 blend), masked (a 1.2 colorMask), combined bitwise (a 1.2 logicOp) or fogged (a 1.2 fog:
// the captures read the colours before it, explain adds the fog itself); so the ID render
// names the nearest fragment of any draw, a blended one included. The 1.2 depth, stencil, scissor and polygon
// mode state stays: it decides which fragment is nearest, and where there are fragments.
void copyState(Scene& to, const Scene& from) {
    to.gl = from.gl;
    to.gl.blend.reset();
    to.gl.colorMask.reset();
    to.gl.alphaTest.reset();
    to.gl.logicOp = LogicOpState{};
    to.gl.fog = FogState{};
    to.materials = from.materials;
    for (Material& m : to.materials) m.alphaMode = AlphaMode::Opaque;
    to.nodeStates = from.nodeStates;
    for (NodeState& b : to.nodeStates) {
        b.blend.reset();
        b.colorMask.reset();
        b.alphaTest.reset();
        b.logicOp.reset();
        b.fog.reset();
    }
    to.lightPool = from.lightPool;
}

glm::vec4 idColour(uint32_t id) {
    return glm::vec4(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u), float(id >> 24)) / 255.0f;
}

const Primitive& primitiveOf(const Scene& s, int draw) {
    return s.primitives.at(size_t(s.draws.at(size_t(draw)).primitive));
}

}  // namespace

IdScene makeIdScene(const Scene& live) {
    IdScene ids;
    Scene& s = ids.scene;
    s.name = live.name;
    s.sourcePath = live.sourcePath;
    s.cameras = live.cameras;
    s.boundsMin = live.boundsMin;
    s.boundsMax = live.boundsMax;
    copyState(s, live);
    uint32_t next = 1;
    for (size_t d = 0; d < live.draws.size(); ++d) {
        const DrawItem& item = live.draws[d];
        const Primitive& src = live.primitives.at(size_t(item.primitive));
        ids.firstId.push_back(next);
        // Line and point draws get no IDs (explain names the triangle a pixel shows; docs/explain.md).
        const size_t triangles = src.topology == Topology::Triangles ? src.indices.size() / 3 : 0;
        if (uint64_t(next) + triangles >= (uint64_t(1) << 32))
            throw InputError(live.sourcePath + ": more than 2^32 triangles: explain cannot number them");
        Primitive p;
        p.material = src.material;
        p.vertices.reserve(triangles * 3);
        p.indices.reserve(triangles * 3);
        for (size_t t = 0; t < triangles; ++t, ++next) {
            const glm::vec4 c = idColour(next);
            for (int k = 0; k < 3; ++k) {
                Vertex v = src.vertices.at(src.indices[3 * t + size_t(k)]);
                v.color = c;
                p.indices.push_back(uint32_t(p.vertices.size()));
                p.vertices.push_back(v);
            }
        }
        DrawItem di = item;
        di.primitive = int(s.primitives.size());
        if (di.clear && di.clear->color) di.clear->color = glm::vec4(0);  // a clear between draws: background ID 0
        di.copies.clear();  // the ID render samples no texture
        s.primitives.push_back(std::move(p));
        s.draws.push_back(std::move(di));
    }
    syncIdScene(ids, live);
    return ids;
}

void syncIdScene(IdScene& ids, const Scene& live) {
    copyState(ids.scene, live);
    // The viewer gives a draw a node block when its per-fragment state is edited: the ID draws follow.
    for (size_t d = 0; d < ids.scene.draws.size() && d < live.draws.size(); ++d) ids.scene.draws[d].state = live.draws[d].state;
    ids.scene.texturing = false;
    lightingOffFlat(ids.scene);
}

TriangleRef decodeId(const IdScene& ids, const uint8_t rgba[4]) {
    const uint32_t id = uint32_t(rgba[0]) | (uint32_t(rgba[1]) << 8) | (uint32_t(rgba[2]) << 16) | (uint32_t(rgba[3]) << 24);
    if (id == 0) return {};
    // The last draw whose first ID is <= id (draws without triangles share their successor's first ID).
    const auto it = std::upper_bound(ids.firstId.begin(), ids.firstId.end(), id);
    if (it == ids.firstId.begin()) return {};
    int draw = int(it - ids.firstId.begin()) - 1;
    const uint32_t triangle = id - ids.firstId[size_t(draw)];
    if (triangle >= ids.scene.primitives.at(size_t(ids.scene.draws[size_t(draw)].primitive)).indices.size() / 3) return {};
    return {draw, int(triangle)};
}

std::array<Vertex, 3> triangleVertices(const Scene& s, TriangleRef t) {
    const Primitive& p = primitiveOf(s, t.draw);
    std::array<Vertex, 3> v;
    for (int k = 0; k < 3; ++k) v[size_t(k)] = p.vertices.at(p.indices.at(3 * size_t(t.triangle) + size_t(k)));
    return v;
}

Scene makeCaptureScene(const Scene& live, TriangleRef t, CaptureKind kind, int corner) {
    Scene s;
    s.name = live.name;
    s.sourcePath = live.sourcePath;
    s.cameras = live.cameras;
    if (kind == CaptureKind::Texel) s.textures = live.textures;
    const std::array<Vertex, 3> v = triangleVertices(live, t);
    Primitive p;
    p.material = primitiveOf(live, t.draw).material;
    p.hasColors = primitiveOf(live, t.draw).hasColors;
    for (int k = 0; k < 3; ++k) {
        // Vertex capture: a cyclic rotation that ends in `corner` (GL's provoking vertex is the last one).
        Vertex x = kind == CaptureKind::Vertex ? v[size_t((corner + 1 + k) % 3)] : v[size_t(k)];
        if (kind == CaptureKind::Texel) x.color = glm::vec4(1.0f);
        if (kind == CaptureKind::Texel && corner > 0) {
            // Unit `corner`'s coordinates as unit 0's: its TEXCOORD set ((0, 0) where the primitive has none).
            const Primitive& src = primitiveOf(live, t.draw);
            const GlState gl = drawGlState(live, live.draws.at(size_t(t.draw)));
            const size_t set = size_t(corner) <= gl.textureUnits.size() ? size_t(gl.textureUnits[size_t(corner) - 1].texCoord) : 0;
            const uint32_t index = src.indices.at(3 * size_t(t.triangle) + size_t(k));
            x.uv = set < src.texCoordSets.size() && index < src.texCoordSets[set].size() ? src.texCoordSets[set][index]
                                                                                          : glm::vec2(0.0f);
        }
        p.vertices.push_back(x);
        p.indices.push_back(uint32_t(k));
    }
    s.primitives.push_back(std::move(p));
    DrawItem d = live.draws.at(size_t(t.draw));
    d.primitive = 0;
    // Drawn alone: a colour clear before it changes nothing the capture reads; a depth clear is kept (the
    // depth test it passed in the render).
    if (d.clear) d.clear->color.reset();
    if (d.clear) d.clear->stencil.reset();
    if (d.clear && !d.clear->depth) d.clear.reset();
    d.copies.clear();  // drawn alone there are no pixels to copy (explain captures no texel of a copy target)
    s.draws.push_back(std::move(d));
    syncCaptureScene(s, live, t, kind, corner);
    return s;
}

void syncCaptureScene(Scene& s, const Scene& live, TriangleRef t, CaptureKind kind, int corner) {
    copyState(s, live);
    if (kind == CaptureKind::Texel) {
        // One unit's texel alone: GL_MODULATE of a white colour is the texel as stored, the other units off.
        const GlState gl = drawGlState(live, live.draws.at(size_t(t.draw)));
        std::optional<TextureUnit> unit;
        if (corner > 0 && size_t(corner) <= gl.textureUnits.size()) unit = gl.textureUnits[size_t(corner) - 1];
        auto only = [&](auto& state) {
            state.texEnv = TexEnvState{};
            state.textureUnits = std::vector<TextureUnit>{};
            if (!unit) return;
            state.texGen = unit->texGen;
            state.textureMatrix = unit->matrix ? unit->matrix : std::optional<glm::mat4>(glm::mat4(1.0f));
        };
        only(s.gl);
        for (NodeState& b : s.nodeStates) only(b);
        if (unit && !s.primitives.empty()) {
            int& m = s.primitives[0].material;
            if (m < 0 || size_t(m) >= s.materials.size()) {  // the default material, textured here
                s.materials.push_back(defaultMaterial());
                m = int(s.materials.size()) - 1;
            }
            s.materials[size_t(m)].texture = unit->texture;
            s.materials[size_t(m)].textureMatrix.reset();
        }
    }
    // Drawn alone, the triangle finds none of the stencil values the render's earlier draws wrote; the ID
    // render (stencil kept) already chose the fragment, so the capture draws it without the test.
    s.gl.stencil = StencilState{};
    for (NodeState& b : s.nodeStates) b.stencil.reset();
    s.texturing = kind == CaptureKind::Texel && live.texturing;
    if (kind == CaptureKind::Texel) {
        lightingOffFlat(s);
    } else {
        // Lit as in the render, but flat: the pixel shows the provoking vertex's colour as computed.
        s.gl.shadeModel = ShadeModel::Flat;
        for (Material& m : s.materials) m.shadeModel = ShadeModel::Flat;
    }
}

}  // namespace lampa
