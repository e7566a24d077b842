// The only code in lampa that speaks GL lighting: a lampa::Scene drawn through OpenGL 1.x fixed-function
// state (glLight, glMaterial, glLightModel, glColorMaterial, ...), so that Mesa generates its own vertex
// program (ffvertex_prog.c) for it. The Vulkan renderer is measured against what this draws.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/scene.h"
#include "reference/gl_api.h"

namespace lampa::reference {

// How clip space maps to the window. Gl: GL's own (lower-left origin). Vulkan: glClipControl(GL_UPPER_LEFT,
// GL_NEGATIVE_ONE_TO_ONE) with projection row 1 negated and every front face reversed; the picture is the
// same, but Mesa's rasterizer then breaks edge ties as Vulkan's top-left rule does (docs/exactness.md).
enum class ClipConvention { Gl, Vulkan };
const char* toString(ClipConvention convention);  // "gl" / "vulkan"

struct GlDrawSettings {
    int width = 0, height = 0;
    glm::vec4 background{0, 0, 0, 1};
    ClipConvention convention = ClipConvention::Gl;
    // The target is a framebuffer object (EGL backend). Mesa orients FBOs opposite to window-system buffers
    // such as OSMesa's, so the window coordinates llvmpipe rasterizes and interpolates in would differ by a
    // y flip (and pixels at float rounding boundaries by 1/255). Drawing into an FBO with the clip origin
    // flipped gives exactly OSMesa's viewport transform, edge rule and facing; the FBO's rows then hold the
    // picture top row first, so the readback is not flipped (docs/reference.md, "Backends").
    bool framebufferObject = false;
};

// The projection loaded as GL_PROJECTION for `convention` (row 1 negated for Vulkan).
glm::mat4 conventionProjection(const glm::mat4& projection, ClipConvention convention);

// Clears the bound target and draws every DrawItem of `scene` seen through `view`.
// Throws DeviceError on a GL error (e.g. a scene value GL refuses, such as shininess > 128).
void drawScene(const GlApi& gl, const Scene& scene, const ViewSetup& view, const GlDrawSettings& settings);

// Per-vertex dump: every vertex of every draw (draw order, then vertex order) is drawn as one flat 1-pixel
// GL_POINT with the draw's full lighting state, at pixel k = y * width + x of a width-wide target (GL window
// coordinates, bottom row 0). The point's position comes from a projection with zero linear part, so the
// lighting (which depends only on the modelview) is untouched. Points are front-facing: front colours only.
// Returns the number of points drawn; the target must hold at least vertexCount(scene) pixels.
size_t drawVertexPoints(const GlApi& gl, const Scene& scene, const ViewSetup& view, int width, int height);
size_t vertexCount(const Scene& scene);

}  // namespace lampa::reference
