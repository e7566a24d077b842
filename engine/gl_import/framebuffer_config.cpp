#include "gl_import/framebuffer_config.h"

#include <variant>
#include <vector>

namespace lampa::gl_import {
namespace {

// GLX 1.4 (glx.h) and EGL 1.5 attribute names.
constexpr int64_t kGlxUseGl = 1, kGlxRgba = 4, kGlxDoubleBuffer = 5, kGlxStereo = 6;
constexpr int64_t kGlxAlphaSize = 11, kGlxDepthSize = 12, kGlxStencilSize = 13;
constexpr int64_t kEglAlphaSize = 0x3021, kEglDepthSize = 0x3025, kEglStencilSize = 0x3026, kEglNone = 0x3038;

struct Chooser {
    const char* name;
    size_t listArg;
    int64_t alphaSize, depthSize, stencilSize, end;
    bool booleansWithoutValue;  // glXChooseVisual: GLX_USE_GL, GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STEREO stand alone
};
constexpr Chooser kChoosers[] = {
    {"glXChooseVisual", 2, kGlxAlphaSize, kGlxDepthSize, kGlxStencilSize, 0, true},
    {"glXChooseFBConfig", 2, kGlxAlphaSize, kGlxDepthSize, kGlxStencilSize, 0, false},
    {"eglChooseConfig", 1, kEglAlphaSize, kEglDepthSize, kEglStencilSize, kEglNone, false},
};

}  // namespace

std::optional<FramebufferConfig> chosenConfig(const trace::Call& call) {
    const Chooser* chooser = nullptr;
    for (const Chooser& c : kChoosers)
        if (call.name() == c.name) chooser = &c;
    if (!chooser) return std::nullopt;
    FramebufferConfig f;
    f.chosenBy = "call " + std::to_string(call.no) + " " + call.name();
    if (chooser->listArg >= call.args.size()) return f;
    const trace::Value& list = call.args[chooser->listArg];
    const bool visual = chooser == &kChoosers[0];
    if (list.kind() == trace::ValueKind::Null) {  // no list: every attribute at its default, sizes 0
        f.depth = f.stencil = false;
        if (visual) f.alpha = false;
        return f;
    }
    if (list.kind() != trace::ValueKind::Array) return f;
    std::vector<int64_t> a;
    try {
        for (const trace::Value& v : list.asArray()) a.push_back(v.toSInt());
    } catch (const std::bad_variant_access&) {
        return f;  // not numbers: unread, both buffers kept
    }
    int64_t depth = 0, stencil = 0, alpha = 0;
    for (size_t i = 0; i < a.size() && a[i] != chooser->end; ++i) {
        const int64_t name = a[i];
        if (chooser->booleansWithoutValue &&
            (name == kGlxUseGl || name == kGlxRgba || name == kGlxDoubleBuffer || name == kGlxStereo))
            continue;
        if (i + 1 >= a.size()) break;
        const int64_t value = a[++i];
        if (name == chooser->depthSize) depth = value;
        if (name == chooser->stencilSize) stencil = value;
        if (name == chooser->alphaSize) alpha = value;
    }
    // GLX_DONT_CARE (-1 as a 32-bit int) and other negative sizes select nothing: taken as a buffer.
    f.depth = depth != 0;
    f.stencil = stencil != 0;
    // glXChooseVisual: 0 or absent is none (measured); glXChooseFBConfig and eglChooseConfig take the size as a
    // minimum that every configuration they return meets (GLX 1.4 section 3.3.3, EGL 1.5 section 3.4.1), so a
    // positive one has alpha bits and 0 says nothing (the sort ignores alpha then).
    if (visual) f.alpha = alpha != 0;
    else if (alpha > 0) f.alpha = true;
    return f;
}

}  // namespace lampa::gl_import
