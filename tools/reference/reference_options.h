// Command-line values shared by `lampa reference` and `lampa compare`, parsed with errors that name the
// option, and the provenance text chunks of a reference PNG.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "core/image.h"
#include "reference/gl_context.h"
#include "reference/gl_draw.h"
#include "reference/reference_renderer.h"

namespace lampa::reference {

// "WxH", 1..16384 each. Throws UsageError naming `option`.
glm::ivec2 parseSize(const std::string& text, const std::string& option = "--size");
// "R,G,B" or "R,G,B,A", each in [0,1] (alpha defaults to 1).
glm::vec4 parseColor(const std::string& text, const std::string& option = "--background");
GlBackend parseBackend(const std::string& text);           // osmesa | egl
ClipConvention parseConvention(const std::string& text);   // gl | vulkan

// renderer, GL_RENDERER, GL_VERSION, scene, camera (PNG tEXt chunks).
TextChunks provenanceText(const ReferenceRenderer& renderer, ClipConvention convention, const std::string& scene,
                          const std::string& camera);

}  // namespace lampa::reference
