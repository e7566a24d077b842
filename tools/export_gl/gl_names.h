// GL enum values -> their names in <GL/gl.h>, for the calls `lampa export-gl` writes: gl_enums' table
// (engine/gl/gl_enums.h glName) with "GL_" in front. No GL calls.
#pragma once

#include <string>

#include "reference/gl_api.h"

namespace lampa::export_gl {

// "GL_LIGHTING", "GL_LIGHT3", ...; an enum outside the table as "0x%04X" (the value, still valid C).
std::string enumName(GLenum value);
// "GL_TRUE" / "GL_FALSE" (glDepthMask, GL_LIGHT_MODEL_LOCAL_VIEWER / TWO_SIDE).
std::string booleanName(GLint value);
// glClear's mask: "GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT".
std::string clearMaskText(GLbitfield mask);

}  // namespace lampa::export_gl
