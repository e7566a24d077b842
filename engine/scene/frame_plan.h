// The frame plan: everything one frame draws, built ONCE per frame in engine/scene from the scene, its
// current GL state and the view, as Mesa builds its fixed-function state key once (ffvertex_prog.c,
// make_state_key). Each draw is resolved (scene/draw_rules), keyed (scene/state_key) and given its GPU
// constants (scene/fixed_function_constants) here and nowhere else; a renderer (engine/vk/renderer.h) only
// uploads the constants and records the draws, so a frame flows core -> vk -> output with no way back.
#pragma once

#include <vector>

#include "scene/camera.h"
#include "scene/fixed_function_constants.h"
#include "scene/scene.h"
#include "scene/state_key.h"
#include "gpu_state.h"  // shaders/shared: the GPU struct

namespace lampa {

// One draw as the rasteriser needs it, besides its constants.
struct PlannedDraw {
    int primitive = 0;                     // Scene::primitives index (primitives without indices are left out)
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;  // in object winding terms, already flipped for mirrored nodes
    int texture = -1;                      // Scene::textures index to modulate with, -1: untextured
    bool flat = false;                     // glShadeModel(GL_FLAT) for this draw (a material's 1.1 shadeModel)
    // The per-fragment state (scene/draw_rules.h resolveDraw): glTF BLEND's rule A3 (source-alpha blending, no
    // depth writes; the plan puts those draws last, back to front, drawOrder) or the draw's LAMPA_fixed_function
    // 1.2 state.
    DepthState depth = sceneDepth(false);
    BlendState blend = sceneBlend(false);
    ColorMask colorMask = kAllChannels;
    CompareFunc alphaFunc = CompareFunc::GreaterEqual;  // glAlphaFunc's function (the reference is per draw)
    VertexKey vertex;  // the vertex stage's specialisation (scene/state_key.h): the pipeline this draw binds
    // The primitive's topology and, for lines, glLineWidth (clamped, scene/draw_rules.h) and glLineStipple:
    // the pipeline's input assembly and line rasterisation. (glPointSize is in the draw's constants.)
    Topology topology = Topology::Triangles;
    LineState line;
    std::optional<ClearState> clear;  // a glClear before this draw (LAMPA_fixed_function 1.2 node "clear")
    ScissorState scissor;             // GL_SCISSOR_TEST, glScissor: the draw's dynamic scissor
    PolygonOffsetState polygonOffset;  // GL_POLYGON_OFFSET_FILL: the draw's dynamic depth bias
    StencilState stencil;              // GL_STENCIL_TEST: the pipeline's stencil state
    DepthRange depthRange;             // glDepthRange: the dynamic viewport's depth range
    LogicOpState logicOp;              // GL_COLOR_LOGIC_OP: the pipeline's logic op
    PolygonMode polygonMode = PolygonMode::Fill;  // glPolygonMode: the pipeline's polygon mode (front faces')

    std::optional<FogMode> fog;  // GL_FOG's mode (the pipeline's fog function); unset: no fog
    // A textured draw's glTexEnv mode and its texture's components (gl/texture.h hasColour, hasAlpha: bit 0
    // colour, bit 1 alpha), the pipeline's texture function; GL_MODULATE always with 3 (it multiplies the
    // texels as stored, a missing component being 1).
    TexEnvMode texEnv = TexEnvMode::Modulate;
    uint8_t texFormat = 3;
    CombineState combine;  // GL_COMBINE's (texEnv Combine only; GL's initial otherwise)
    uint8_t texClamp = 0;  // the texture's GL_CLAMP axes (bit 0 s, bit 1 t): the fragment stage clamps them
    // Texture units 1..: each one's function (the pipeline's) and texture (Scene::textures index, -1: off).
    std::array<UnitFunction, kMaxTextureUnits - 1> units{};
    std::array<int, kMaxTextureUnits - 1> unitTextures = {-1, -1, -1, -1, -1, -1, -1};
    // A point draw under GL_POINT_SMOOTH (the pipeline's antialiased points; the radius is in the constants).
    bool smoothPoints = false;
    // glViewport (window pixels from the lower left): the draw's dynamic viewport; unset: the whole target.
    std::optional<glm::ivec4> viewport;
    // The GL primitive a LINE or POINT mode draw's triangles split (DrawItem::primitiveMode): QUADS or POLYGON
    // draw only the primitive's edges (renderer.cpp, unfilledIndices); TRIANGLES otherwise and for filled draws.
    PrimitiveMode primitiveMode = PrimitiveMode::Triangles;
    // The back faces' (ResolvedDraw): where it differs, the renderer draws each run of faces in its mode.
    PolygonMode backPolygonMode = PolygonMode::Fill;
    // glCopyTexSubImage2D calls right before this draw, before its clear (1.2 node "copies"), in order.
    std::vector<TextureCopy> copies;
};

// Where a plan's GPU constants are: block i at base + i * stride. By default the plan's own storage; given
// a renderer's mapped per-draw buffer (vk::Renderer::constantBlocks) the plan writes straight there, so
// the blocks are written once and never copied (measured: the copy cost ~10 us a frame in the viewer).
struct ConstantBlocks {
    void* base = nullptr;
    size_t stride = sizeof(gpu::GpuDraw);
    size_t capacity = 0;  // blocks that fit
    size_t count = 0;     // blocks written: one per planned draw
    size_t size() const { return count; }
    gpu::GpuDraw& operator[](size_t i) const {
        return *reinterpret_cast<gpu::GpuDraw*>(static_cast<unsigned char*>(base) + i * stride);
    }
};

struct FramePlan {
    std::vector<PlannedDraw> draws;
    // Some draw uses the stencil buffer (scene/draw_rules.h usesStencil): the target's depth format has one.
    bool stencil = false;
    // Some draw copies framebuffer pixels into a texture (PlannedDraw::copies): the renderer ends and resumes its
    // rendering there, keeping the depth and stencil buffers.
    bool copies = false;
    ConstantBlocks constants;  // constants[i] is draws[i]'s block
    ShaderVariant shader;      // the one pipeline variant every draw of the frame uses
    std::vector<gpu::GpuDraw> storage;  // the blocks when planFrame is given no destination
    // Per Scene::nodeStates entry: the draw's GL state (scene/draw_rules.h drawGlState) and what glLight and
    // the projection stored for it, built once per frame and reused between frames.
    std::vector<GlState> nodeGl;
    std::vector<FrameConstants> nodeFrames;
};

// Builds the plan for `view` from the scene's GL state and materials as they are now (the viewer edits
// them between frames), in the frame's draw order (scene/draw_rules.h drawOrder: the depth-first node order,
// BLEND draws last, back to front), each draw
// with its node's LAMPA_fixed_function 1.1 state block applied, writing the constants to `destination` (nothing: the plan's
// own storage). A renderer's buffer must not be in use by the device meanwhile (one frame in flight: the
// callers plan after the previous frame's fence). `plan`'s storage is reused from one frame to the next.
void planFrame(FramePlan& plan, const Scene& scene, const ViewSetup& view, ConstantBlocks destination = {});

}  // namespace lampa
