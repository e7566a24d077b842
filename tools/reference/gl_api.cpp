#include "reference/gl_api.h"

#include <cstdio>
#include <string>

#include "io/error.h"

namespace lampa::reference {

void GlApi::load(ProcLoader loader, const char* backendName) {
#define LAMPA_GL_LOAD(name)                                                                         \
    name = reinterpret_cast<decltype(name)>(loader("gl" #name));                                    \
    if (!name) throw DeviceError(std::string(backendName) + ": GL entry point gl" #name " is missing");
#define LAMPA_GL_EXT_LOAD(name, type) LAMPA_GL_LOAD(name)
    LAMPA_GL_FUNCTIONS(LAMPA_GL_LOAD, LAMPA_GL_EXT_LOAD)
#undef LAMPA_GL_EXT_LOAD
#undef LAMPA_GL_LOAD
}

void checkGl(const GlApi& gl, const char* what) {
    const GLenum err = gl.GetError();
    if (err == GL_NO_ERROR) return;
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(err));
    throw DeviceError(std::string("reference GL: ") + what + ": GL error " + code);
}

}  // namespace lampa::reference
