// Reference-specific command-line values shared by `lampa reference` and `lampa compare` (size and colour
// are tools/lampa/cli_common.h), and the provenance text chunks of a reference PNG.
#pragma once

#include <string>

#include "image/image.h"
#include "reference/gl_context.h"
#include "reference/gl_draw.h"
#include "reference/reference_renderer.h"

namespace lampa::reference {

GlBackend parseBackend(const std::string& text);           // osmesa | egl
ClipConvention parseConvention(const std::string& text);   // gl | vulkan

}  // namespace lampa::reference
