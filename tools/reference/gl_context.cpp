#include "reference/gl_context.h"

#include <cstdlib>

namespace lampa::reference {

const char* toString(GlBackend backend) { return backend == GlBackend::OSMesa ? "osmesa" : "egl"; }

void pinGalliumDriver() {
    // The reference is defined as llvmpipe's output; softpipe rasterizes and rounds differently.
    // setenv with overwrite = 0 keeps a driver the user chose on purpose.
    ::setenv("GALLIUM_DRIVER", "llvmpipe", 0);
}

std::unique_ptr<GlContext> createGlContext(GlBackend backend) {
    return backend == GlBackend::OSMesa ? createOsMesaContext() : createEglContext();
}

}  // namespace lampa::reference
