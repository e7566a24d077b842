#include "reference/reference_options.h"

#include "core/error.h"

namespace lampa::reference {

GlBackend parseBackend(const std::string& text) {
    if (text == "osmesa") return GlBackend::OSMesa;
    if (text == "egl") return GlBackend::Egl;
    throw UsageError("--backend " + text + ": expected osmesa or egl");
}

ClipConvention parseConvention(const std::string& text) {
    if (text == "gl") return ClipConvention::Gl;
    if (text == "vulkan") return ClipConvention::Vulkan;
    throw UsageError("--convention " + text + ": expected gl or vulkan");
}

TextChunks provenanceText(const ReferenceRenderer& renderer, ClipConvention convention, const std::string& scene,
                          const std::string& camera) {
    const ReferenceInfo info = renderer.info();
    return {{"renderer", renderer.rendererText(convention)},
            {"GL_RENDERER", info.glRenderer},
            {"GL_VERSION", info.glVersion},
            {"scene", scene},
            {"camera", camera}};
}

}  // namespace lampa::reference
