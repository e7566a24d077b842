// `lampa explain` and the viewer's explain panel: why one pixel of a render has its colour.
//
// The GPU says what happened, the CPU says why (docs/explain.md):
//  - the written value is the pixel of the render itself (the same Renderer and Offscreen as `lampa
//    render` and the viewer's screenshots), so it equals `lampa render` bit for bit by construction;
//  - which draw and triangle cover it comes from an ID render of the same geometry (scene/explain_scenes.h):
//    GL's rasterisation, culling, front face and GL_LESS depth test as lavapipe applied them;
//  - each corner's colour as the vertex shader computed it comes from a flat-shaded capture render;
//  - the term-by-term sum (scene/lighting_breakdown.h) is the CPU's, from the same GpuDraw constants, and
//    the barycentric interpolation, texture modulation, colour sum, clamp and 8-bit conversion are redone on
//    the CPU from the GPU's vertex colours and texel, and reported beside the written value with whether
//    they agree (they need not be bit-identical: lavapipe's interpolation and pow are its own code).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/explain_scenes.h"
#include "scene/frame_settings.h"
#include "scene/lighting_breakdown.h"
#include "scene/scene.h"
#include "vk/context.h"
#include "vk/renderer.h"

namespace lampa::explain {

struct CornerExplanation {
    uint32_t index = 0;           // index into the primitive's vertices
    Vertex vertex;
    glm::vec4 clip{0};            // clip-space position (the shader's MVP chain)
    glm::dvec2 window{0};         // framebuffer position, y down like the image rows
    VertexLighting lighting;      // the CPU's sum for the face the pixel sees
    glm::vec4 cpuColour{0};       // clamp(primary + secondary), what the capture shows
    std::optional<glm::vec4> gpuColour;  // the GPU's (flat capture); empty when the capture missed the pixel
    bool agrees() const { return gpuColour && *gpuColour == cpuColour; }
};

// One draw whose fragment reaches the pixel, in the frame's draw order: its own colour there and the
// framebuffer's pixel before and after it. The colours are the GPU's (renders of the frame's draws up to this
// one, by the same renderer as `lampa render`), so the last step's `after` is the written value by
// construction; the state says which per-fragment operations combined them (GL 2.1 section 4.1).
struct FragmentStep {
    int draw = -1;  // Scene::draws index
    std::string nodeName, materialName;
    // The draw's fragment colour at the pixel before the per-fragment operations: the draw alone, with the
    // alpha, stencil and depth tests, blending, logic op and colour mask off (RGBA32F, clamped as GL does).
    glm::vec4 source{0};
    glm::u8vec4 before{0}, after{0};  // the pixel before the draw (and its clear) and after it
    bool clearBefore = false;          // a LAMPA_fixed_function 1.2 node clear runs right before the draw
    // The draw's per-fragment state (scene/draw_rules.h resolveDraw).
    AlphaTestState alphaTest;
    StencilState stencil;
    DepthState depth;
    BlendState blend;
    LogicOpState logicOp;
    ColorMask colorMask = kAllChannels;
    bool changed() const { return before != after; }
};

struct PixelExplanation {
    int x = 0, y = 0, width = 0, height = 0;
    glm::u8vec4 written{0};       // the render's RGBA8 pixel: what `lampa render` writes
    glm::vec4 writtenFloat{0};    // the same pixel of the RGBA32F render (before the 8-bit conversion)
    glm::vec4 background{0};
    TriangleRef triangle;         // invalid: the background
    // The draw (valid triangle only).
    std::string nodeName;
    int primitive = -1, material = -1;
    std::string materialName;
    bool lighting = true, twoSide = false, flat = false, separateSpecular = false;
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;
    bool frontFacing = true;      // the window-space winding against glFrontFace (GL 2.1 3.5.1)
    int texture = -1;             // Scene::textures index modulated with (GL_MODULATE), -1: none
    std::optional<glm::vec4> texel;  // the GPU's filtered texel (texel capture)
    glm::vec2 uv{0};              // the interpolated TEXCOORD_0 (CPU)
    std::array<CornerExplanation, 3> corners;
    glm::dvec3 screenWeights{0};  // barycentric weights in window space (what depth uses)
    glm::vec3 weights{0};         // perspective-correct weights (GL 2.1 eq. 3.6), what colours use; flat: (0,0,1)
    // glPolygonMode GL_POINT (1.2): the triangle is drawn as its vertices' points; the corner whose point covers
    // the pixel (the nearest in the window), whose colour the pixel takes (weights one-hot); -1: filled.
    int pointCorner = -1;
    glm::vec4 primary{0}, secondary{0};  // interpolated from the GPU's corner colours (CPU arithmetic)
    glm::vec4 modulated{0};       // primary x texel
    glm::vec4 sum{0};             // + secondary (GL 2.1 3.9), before the clamp
    // GL_FOG (GL 2.1 section 3.10, the draw's 1.2 fog): the distance |z_eye| interpolated (perspective-correct,
    // never flat), the factor f, and the colour sum blended towards the fog colour (alpha kept).
    std::optional<FogState> fog;
    float fogDistance = 0, fogFactor = 1;
    glm::vec4 fogged{0};          // fogColour x (1 - f) + sum x f: what is clamped
    glm::vec4 clamped{0};
    glm::u8vec4 cpuWritten{0};    // round(clamped x 255)
    // glTF alphaMode MASK / BLEND in the scene (rules A2, A3): explain names the nearest fragment of any draw
    // and breaks down its colour, but models neither the alpha test nor blending, so the CPU's value is not
    // the written one there. Says which; "" when every draw is opaque.
    std::string alphaNote;
    // Every draw that covers the pixel, in draw order (coverage: its draw alone, the tests off), when some draw
    // of the scene alpha-tests, stencils, blends, masks colour or combines bitwise (else empty: the nearest
    // fragment is the written one). At most kMaxFragments; fragmentsLeftOut counts the rest.
    std::vector<FragmentStep> fragments;
    size_t fragmentsLeftOut = 0;
    static constexpr size_t kMaxFragments = 32;
    bool covered() const { return triangle.valid(); }
    bool cpuAgrees() const { return cpuWritten == written; }
};

// Renders the derived scenes on `ctx`. Keeps the ID scene (built once) and the last triangle's capture
// scenes, so that explaining the same pixel again after a state change (the viewer's sliders) compiles
// nothing new. `scene` must outlive it and keep its geometry; its GL state and materials may change.
class PixelExplainer {
public:
    PixelExplainer(const vk::Context& ctx, const Scene& scene);
    ~PixelExplainer();
    PixelExplainer(const PixelExplainer&) = delete;
    PixelExplainer& operator=(const PixelExplainer&) = delete;

    // `sceneRenderer` draws `scene` (the caller's: lampa explain's own, the viewer's); it must be idle.
    // Throws UsageError when (x, y) is outside the frame.
    PixelExplanation explain(vk::Renderer& sceneRenderer, const ViewSetup& view, const FrameSettings& frame, int x,
                             int y);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lampa::explain
