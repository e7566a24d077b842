// The values the fixed-function vertex shader reads (shaders/shared/gpu_state.h), computed on the CPU
// exactly as Mesa 22.3 computes its program constants (engine/core/mesa_math.h), so lampa and the
// OSMesa reference light every vertex with the same float inputs.
#pragma once

#include <array>

#include "core/camera.h"
#include "core/draw_rules.h"
#include "core/mesa_math.h"
#include "core/scene.h"
#include "gpu_state.h"  // shaders/shared: the GPU struct

namespace lampa {

// What glLightfv stored for each light, with the view matrix as the modelview (as a GL program
// specifies light positions after loading its camera), and the projection as Mesa holds it.
struct FrameConstants {
    std::array<mesa::LightSource, kMaxLights> lights{};
    mesa::Matrix view{};
    mesa::Matrix projection{};
    mesa::LightingKey key{};
    int lightLoopCount = 0;  // 1 + the highest enabled light index
};

FrameConstants prepareFrame(const GlState& gl, const ViewSetup& view);

// Fills one draw's block: matrices (Mesa's matmul4, analysis and inverse), the state-key bits, the
// material and the lights as Mesa's state variables hold them for this modelview.
void fillDraw(gpu::GpuDraw& out, const Scene& scene, const DrawItem& draw, const FrameConstants& frame);

}  // namespace lampa
