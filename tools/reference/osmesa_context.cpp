// OSMesa backend: a compatibility-profile 4.5 context (4.5 for glClipControl) drawing into a client
// buffer of RGBA unsigned bytes or RGBA floats.
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "io/error.h"
#include "reference/gl_context.h"

namespace lampa::reference {
namespace {

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsMesaContext final : public GlContext {
public:
    OsMesaContext() {
        pinGalliumDriver();
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               24,
                               OSMESA_STENCIL_BITS,
                               8,  // GL_STENCIL_TEST (LAMPA_fixed_function 1.2 "stencil"): 8 bits, as lampa's
                               OSMESA_ACCUM_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_COMPAT_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               4,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               5,
                               0};
        context_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!context_)
            throw DeviceError("osmesa: cannot create a GL 4.5 compatibility-profile context (libosmesa6)");
        try {
            bindTarget(1, 1, TargetFormat::Rgba8);
            api_.load(osmesaProc, "osmesa");
        } catch (...) {
            OSMesaDestroyContext(context_);
            throw;
        }
    }
    ~OsMesaContext() override {
        if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(context_);
    }

    void bindTarget(int width, int height, TargetFormat format) override {
        if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
            throw DeviceError("osmesa: unsupported target size " + std::to_string(width) + "x" +
                              std::to_string(height));
        const size_t bytesPerPixel = format == TargetFormat::Rgba8 ? 4 : 16;
        const size_t bytes = size_t(width) * size_t(height) * bytesPerPixel;
        if (buffer_.size() != bytes) buffer_.assign(bytes, 0);
        const GLenum type = format == TargetFormat::Rgba8 ? GL_UNSIGNED_BYTE : GL_FLOAT;
        if (OSMesaGetCurrentContext() == context_ && bound_ == Binding{buffer_.data(), type, width, height}) return;
        // operator new aligns the buffer for floats as well.
        if (!OSMesaMakeCurrent(context_, buffer_.data(), type, width, height))
            throw DeviceError("osmesa: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                              std::to_string(height) + (type == GL_FLOAT ? " GL_FLOAT" : " GL_UNSIGNED_BYTE") +
                              " buffer");
        // Row 0 of the client buffer is the bottom row, as glReadPixels reports it (OSMesa's default).
        OSMesaPixelStore(OSMESA_Y_UP, 1);
        bound_ = {buffer_.data(), type, width, height};
    }
    GlBackend backend() const override { return GlBackend::OSMesa; }
    bool framebufferObject() const override { return false; }

private:
    struct Binding {
        void* buffer = nullptr;
        GLenum type = 0;
        int width = 0, height = 0;
        bool operator==(const Binding&) const = default;
    };
    OSMesaContext context_ = nullptr;
    std::vector<uint8_t> buffer_;
    Binding bound_;  // what the context was last made current with
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace lampa::reference
