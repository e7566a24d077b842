// The derived scenes `lampa explain` draws with the ordinary renderer so that the GPU itself says what a
// pixel is made of (tools/explain/pixel_explainer.h, docs/explain.md). Each is the explained scene with the
// same positions, matrices, draw order, culling and front face (scene/draw_rules.h resolveDraw), so it is
// rasterised and depth-tested exactly as the render is; only what the fragments carry changes:
//  - the ID scene: every triangle its own three vertices, lighting off, flat shading, no texture; the
//    vertex colour encodes (draw, triangle) + 1 in RGBA8 (k/255 is exact through clamp and UNORM storage),
//    so the RGBA8 pixel is the ID of the nearest fragment that passed GL_LESS, 0 for the background;
//  - a vertex capture: the covering triangle alone, its vertices rotated so that corner k is GL's provoking
//    (last) vertex, flat shading, no texture: the float pixel is the colour the vertex shader computed for
//    corner k, for the face the pixel sees (clamp(primary + secondary));
//  - a texel capture: the covering triangle alone, lighting off, white vertex colours, flat shading: the
//    float pixel is the filtered texel GL_MODULATE multiplies by (1.0 x texel is exact).
// A rotation keeps every edge and its direction, so the capture covers the same pixels as the draw.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace lampa {

struct TriangleRef {
    int draw = -1;      // Scene::draws index
    int triangle = -1;  // triangle of the draw's primitive (indices 3t, 3t+1, 3t+2)
    bool valid() const { return draw >= 0; }
};

struct IdScene {
    Scene scene;
    std::vector<uint32_t> firstId;  // per Scene::draws entry: the ID of its triangle 0 (IDs start at 1)
};

// Builds the ID scene's geometry once; syncIdScene copies the explained scene's current GL state and
// materials into it (the viewer edits them between frames). The explained scene must keep its draws.
IdScene makeIdScene(const Scene& scene);
void syncIdScene(IdScene& ids, const Scene& live);
// The triangle an ID pixel names; invalid for the background (0) or an ID no triangle has.
TriangleRef decodeId(const IdScene& ids, const uint8_t rgba[4]);

enum class CaptureKind { Vertex, Texel };
// One-triangle capture scenes (corner 0..2 for a vertex capture; ignored for a texel capture), synced
// from `live` by syncCaptureScene, as for the ID scene.
// Texel: `corner` is the texture unit whose texel is captured (0: the material's; u > 0: unit u, drawn as unit 0
// with its texture, TEXCOORD set, texgen and matrix, GL_MODULATE of white; the other units off).
Scene makeCaptureScene(const Scene& live, TriangleRef t, CaptureKind kind, int corner);
void syncCaptureScene(Scene& capture, const Scene& live, TriangleRef t, CaptureKind kind, int corner = 0);

// The three vertices of a triangle, in its primitive's index order.
std::array<Vertex, 3> triangleVertices(const Scene& scene, TriangleRef t);

}  // namespace lampa
