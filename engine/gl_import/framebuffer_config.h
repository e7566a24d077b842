// The framebuffer a traced program's context has: whether it has a depth buffer and a stencil buffer (Mesa's
// gl_config depthBits, stencilBits), read from the attribute list of the call that chose it (glXChooseVisual,
// glXChooseFBConfig, eglChooseConfig). The trace records the list, not the configuration the driver returned.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "trace/trace_value.h"

namespace lampa::gl_import {

struct FramebufferConfig {
    bool depth = true;    // a depth buffer
    bool stencil = true;  // a stencil buffer
    // Whether the colour buffer has alpha bits (Mesa's alphaBits); unset: not known from the trace. From
    // glXChooseVisual (measured: Mesa 22.3 under Xvfb, without GLX_ALPHA_SIZE, or 0, the visual is 24-bit with
    // GL_ALPHA_BITS 0; glretrace's own window has alpha bits), and from a positive alpha size asked of
    // glXChooseFBConfig or eglChooseConfig (a minimum every configuration they return meets).
    std::optional<bool> alpha;
    // The call that chose it; empty: none in the trace, taken to have both (as glretrace's window does).
    std::string chosenBy;  // "call 0 glXChooseVisual"
};

// The configuration a chooser call asks for, or nullopt when `call` is not one. A size attribute of 0 or
// absent (GLX and EGL default it to 0) is no buffer; measured on Mesa 22.3 under Xvfb: GL_DEPTH_BITS and
// GL_STENCIL_BITS are 0 then with all three choosers, >= 1 with a size of 1. A list lampa cannot read (not an
// array) keeps both buffers.
std::optional<FramebufferConfig> chosenConfig(const trace::Call& call);

}  // namespace lampa::gl_import
