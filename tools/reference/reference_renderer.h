// The reference renderer: a lampa::Scene drawn through real legacy fixed-function GL on Mesa (llvmpipe),
// via OSMesa or EGL surfaceless. Images come back top row first, like Vulkan's and PNG's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/frame_settings.h"
#include "image/image.h"
#include "scene/scene.h"
#include "reference/gl_context.h"
#include "reference/gl_draw.h"

namespace lampa::reference {

struct ReferenceInfo {
    std::string backend;     // "osmesa" / "egl"
    std::string glRenderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string glVersion;   // GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6"
};

// The lit (front) colour GL computed for one vertex, from the per-vertex dump.
struct VertexColor {
    size_t draw = 0;    // index into Scene::draws
    size_t vertex = 0;  // index into that draw's Primitive::vertices
    glm::vec4 color{0};
};

class ReferenceRenderer {
public:
    explicit ReferenceRenderer(GlBackend backend = GlBackend::OSMesa);
    ~ReferenceRenderer();
    ReferenceRenderer(const ReferenceRenderer&) = delete;
    ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

    // RGBA8 target (what PNGs hold), in clip `convention` (reference/gl_draw.h).
    Image render(const Scene& scene, const ViewSetup& view, const FrameSettings& settings,
                 ClipConvention convention = ClipConvention::Gl);
    // The vertex-shader invocations one frame of `render` runs (GL_ARB_pipeline_statistics_query, core in
    // GL 4.6; llvmpipe counts its fixed-function vertex program): lampa bench --vertex-count.
    uint64_t vertexInvocations(const Scene& scene, const ViewSetup& view, const FrameSettings& settings);
    // RGBA32F target (OSMesa GL_FLOAT buffer / RGBA32F renderbuffer): the sensitive drift detector.
    ImageF renderFloat(const Scene& scene, const ViewSetup& view, const FrameSettings& settings,
                       ClipConvention convention = ClipConvention::Gl);
    // Per-vertex front colours (see drawVertexPoints in gl_draw.h), read from an RGBA32F target.
    std::vector<VertexColor> vertexColors(const Scene& scene, const ViewSetup& view);

    ReferenceInfo info() const;
    // The PNG "renderer" text: "lampa reference (osmesa, convention gl)".
    std::string rendererText(ClipConvention convention) const;

private:
    std::unique_ptr<GlContext> context_;
    ReferenceInfo info_;
};

}  // namespace lampa::reference
