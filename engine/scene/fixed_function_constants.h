// The values the fixed-function vertex shader reads (shaders/shared/gpu_state.h), computed on the CPU
// exactly as Mesa 22.3 computes its program constants (engine/gl/mesa_math.h), so lampa and the
// OSMesa reference light every vertex with the same float inputs. Called by the frame plan
// (engine/scene/frame_plan.h), once per draw per frame.
#pragma once

#include <array>

#include "scene/camera.h"
#include "gl/mesa_math.h"
#include "scene/scene.h"
#include "scene/state_key.h"
#include "gpu_state.h"  // shaders/shared: the GPU struct

namespace lampa {

// What glLightfv stored for each light, with the view matrix as the modelview (as a GL program
// specifies light positions after loading its camera), and the projection as Mesa holds it.
struct FrameConstants {
    std::array<mesa::LightSource, kMaxLights> lights{};
    mesa::Matrix view{};
    mesa::Matrix projection{};
};

FrameConstants prepareFrame(const GlState& gl, const ViewSetup& view);
// The same with another projection (a LAMPA_fixed_function 1.1 node block's projectionMatrix).
FrameConstants prepareFrame(const GlState& gl, const ViewSetup& view, const glm::mat4& projection);

// glPushMatrix(); glMultMatrixf(world): Mesa's matmul4 onto the view, analysed and inverted as at draw time.
mesa::Matrix drawModelview(const FrameConstants& frame, const glm::mat4& world);

// Fills one draw's block: matrices (Mesa's matmul4, analysis and inverse), the state key's bits, the
// draw's material and the lights as Mesa's state variables hold them for this modelview, the texture
// matrix and the alpha-test reference.
void fillDraw(gpu::GpuDraw& out, const GlState& gl, const ResolvedDraw& draw, const mesa::Matrix& modelview,
              const FrameConstants& frame, const StateKey& key);

}  // namespace lampa
