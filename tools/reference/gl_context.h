// A legacy-GL context with an offscreen colour + depth target: OSMesa (osmesa_context.cpp) or EGL
// surfaceless with a framebuffer object (egl_context.cpp). The context owns its target; the drawing code
// (gl_draw.cpp) only sees GlApi.
#pragma once

#include <memory>
#include <string>

#include "reference/gl_api.h"

namespace lampa::reference {

enum class GlBackend { OSMesa, Egl };
enum class TargetFormat { Rgba8, Rgba32F };

const char* toString(GlBackend backend);  // "osmesa" / "egl"

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Makes the context current on this thread with a width x height target of `format` (24-bit depth),
    // recreating the target only when size or format change. Throws DeviceError.
    // `stencil`: the depth buffer has an 8-bit stencil buffer (a scene that uses it, scene/draw_rules.h
    // usesStencil); without, a 24-bit depth buffer alone, the framebuffer most programs ask for.
    virtual void bindTarget(int width, int height, TargetFormat format, bool stencil = false) = 0;
    virtual GlBackend backend() const = 0;
    // True when the target is a framebuffer object (see GlDrawSettings::framebufferObject).
    virtual bool framebufferObject() const = 0;

    const GlApi& api() const { return api_; }

protected:
    GlContext() = default;
    GlApi api_;
};

// Both pin GALLIUM_DRIVER=llvmpipe when it is unset (softpipe would change the reference itself).
// Throws DeviceError when no compatibility-profile GL 4.5 context can be created.
std::unique_ptr<GlContext> createOsMesaContext();
std::unique_ptr<GlContext> createEglContext();
std::unique_ptr<GlContext> createGlContext(GlBackend backend);

// Sets GALLIUM_DRIVER=llvmpipe unless the user chose a driver.
void pinGalliumDriver();

}  // namespace lampa::reference
