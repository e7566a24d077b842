#include "export_gl/gl_names.h"

#include <cstdio>

#include "gl/gl_enums.h"

namespace lampa::export_gl {

std::string enumName(GLenum value) {
    // gl_enums' one table of names (without "GL_"): the C program spells each enum as <GL/gl.h> does.
    if (const char* name = glName(uint32_t(value))) return std::string("GL_") + name;
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", unsigned(value));
    return buf;
}

std::string booleanName(GLint value) { return value ? "GL_TRUE" : "GL_FALSE"; }

std::string clearMaskText(GLbitfield mask) {
    std::string out;
    const auto add = [&](GLbitfield bit, const char* name) {
        if (!(mask & bit)) return;
        if (!out.empty()) out += " | ";
        out += name;
        mask &= ~bit;
    };
    add(GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT");
    add(GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT");
    add(GL_STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT");
    if (mask || out.empty()) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%X", unsigned(mask));
        out += out.empty() ? buf : std::string(" | ") + buf;
    }
    return out;
}

}  // namespace lampa::export_gl
