// EGL surfaceless backend (EGL_MESA_platform_surfaceless): a compatibility-profile 4.5 context with no
// surface, drawing into a framebuffer object with RGBA8 or RGBA32F colour and 24-bit depth renderbuffers.
// OSMesa was removed in Mesa 25.1; this is the reference's way forward.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>

#include "io/error.h"
#include "reference/gl_context.h"

namespace lampa::reference {
namespace {

void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

std::string eglErrorText(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
    return std::string("egl: ") + what + " failed (EGL error " + code + ")";
}

class EglContext final : public GlContext {
public:
    EglContext() {
        pinGalliumDriver();
        auto getPlatformDisplay =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!getPlatformDisplay) throw DeviceError("egl: eglGetPlatformDisplayEXT is not available");
        display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display_ == EGL_NO_DISPLAY) throw DeviceError(eglErrorText("surfaceless display"));
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display_, &major, &minor)) throw DeviceError(eglErrorText("eglInitialize"));
        if (!eglBindAPI(EGL_OPENGL_API)) throw DeviceError(eglErrorText("eglBindAPI(EGL_OPENGL_API)"));
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                  EGL_NONE};
        // EGL_KHR_no_config_context: the context never renders to an EGL surface.
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT)
            throw DeviceError(eglErrorText("eglCreateContext (GL 4.5 compatibility profile)"));
        try {
            makeCurrent();
            api_.load(eglProc, "egl");
        } catch (...) {
            release();
            throw;
        }
    }
    ~EglContext() override { release(); }

    void bindTarget(int width, int height, TargetFormat format, bool stencil) override {
        if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
            throw DeviceError("egl: unsupported target size " + std::to_string(width) + "x" +
                              std::to_string(height));
        makeCurrent();
        const GlApi& gl = api_;
        if (fbo_ && width == width_ && height == height_ && format == format_ && stencil == stencil_) {
            gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
            return;
        }
        deleteTarget();
        gl.GenFramebuffers(1, &fbo_);
        gl.GenRenderbuffers(2, renderbuffers_);
        gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
        gl.RenderbufferStorage(GL_RENDERBUFFER, format == TargetFormat::Rgba8 ? GL_RGBA8 : GL_RGBA32F, width,
                               height);
        gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
        gl.RenderbufferStorage(GL_RENDERBUFFER, stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24, width, height);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                   GL_RENDERBUFFER, renderbuffers_[1]);
        const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        checkGl(gl, "creating the framebuffer object");
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw DeviceError("egl: framebuffer object incomplete (status " + std::to_string(status) + ")");
        width_ = width;
        height_ = height;
        format_ = format;
        stencil_ = stencil;
    }
    GlBackend backend() const override { return GlBackend::Egl; }
    bool framebufferObject() const override { return true; }

private:
    void makeCurrent() {
        if (eglGetCurrentContext() == context_) return;
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw DeviceError(eglErrorText("eglMakeCurrent (surfaceless)"));
    }
    void deleteTarget() {
        if (!fbo_) return;
        api_.BindFramebuffer(GL_FRAMEBUFFER, 0);
        api_.DeleteFramebuffers(1, &fbo_);
        api_.DeleteRenderbuffers(2, renderbuffers_);
        fbo_ = 0;
        renderbuffers_[0] = renderbuffers_[1] = 0;
    }
    void release() {
        if (context_ == EGL_NO_CONTEXT) return;
        if (fbo_ && eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) deleteTarget();
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        context_ = EGL_NO_CONTEXT;
        // No eglTerminate: the surfaceless display is one per process and other contexts may still use it.
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint fbo_ = 0;
    GLuint renderbuffers_[2] = {0, 0};
    int width_ = 0, height_ = 0;
    TargetFormat format_ = TargetFormat::Rgba8;
    bool stencil_ = false;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext() { return std::make_unique<EglContext>(); }

}  // namespace lampa::reference
