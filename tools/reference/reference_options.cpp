#include "reference/reference_options.h"

#include "io/error.h"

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

}  // namespace lampa::reference
