// OSMesa backend: a compatibility-profile 4.5 context (4.5 for glClipControl) drawing into a client
// buffer of RGBA unsigned bytes or RGBA floats.
#include <cstdint>
#include <vector>

#include "io/error.h"
#include "reference/gl_context.h"
#include "reference/osmesa_library.h"

namespace lampa::reference {
namespace {

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(osMesa().getProcAddress(name)); }

class OsMesaContext final : public GlContext {
public:
    OsMesaContext() {
        pinGalliumDriver();
        contexts_[0] = create(0);
        try {
            bindTarget(1, 1, TargetFormat::Rgba8, false);
            api_.load(osmesaProc, "osmesa");
        } catch (...) {
            osMesa().destroyContext(contexts_[0]);
            throw;
        }
    }
    ~OsMesaContext() override {
        osMesa().makeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        for (OSMesaContext c : contexts_)
            if (c) osMesa().destroyContext(c);
    }

    void bindTarget(int width, int height, TargetFormat format, bool stencil) override {
        if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
            throw DeviceError("osmesa: unsupported target size " + std::to_string(width) + "x" +
                              std::to_string(height));
        const size_t bytesPerPixel = format == TargetFormat::Rgba8 ? 4 : 16;
        const size_t bytes = size_t(width) * size_t(height) * bytesPerPixel;
        if (buffer_.size() != bytes) buffer_.assign(bytes, 0);
        const GLenum type = format == TargetFormat::Rgba8 ? GL_UNSIGNED_BYTE : GL_FLOAT;
        // The stencil one made on first use (OSMesa's depth and stencil bits are the context's).
        if (!contexts_[stencil]) contexts_[stencil] = create(8);
        const OSMesaContext context = contexts_[stencil];
        if (osMesa().getCurrentContext() == context && bound_ == Binding{buffer_.data(), type, width, height}) return;
        // operator new aligns the buffer for floats as well.
        if (!osMesa().makeCurrent(context, buffer_.data(), type, width, height))
            throw DeviceError("osmesa: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                              std::to_string(height) + (type == GL_FLOAT ? " GL_FLOAT" : " GL_UNSIGNED_BYTE") +
                              " buffer");
        // Row 0 of the client buffer is the bottom row, as glReadPixels reports it (OSMesa's default).
        osMesa().pixelStore(OSMESA_Y_UP, 1);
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
    // A compatibility-profile 4.5 context with a 24-bit depth buffer and `stencilBits` of stencil.
    static OSMesaContext create(int stencilBits) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, stencilBits,
                               OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
        OSMesaContext c = osMesa().createContextAttribs(attribs, nullptr);
        if (!c) throw DeviceError("osmesa: cannot create a GL 4.5 compatibility-profile context (libosmesa6)");
        return c;
    }
    OSMesaContext contexts_[2] = {nullptr, nullptr};  // [0] no stencil, [1] 8 stencil bits
    std::vector<uint8_t> buffer_;
    Binding bound_;  // what the context was last made current with
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace lampa::reference
