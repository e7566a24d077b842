// The matrix calls of GL 1.x (glRotatef, glTranslatef, glScalef, glFrustum, glOrtho) as Mesa 22.3 performs
// them on the current matrix (math/m_matrix.c and main/matrix.c), float op for float op, so that a program's
// modelview and projection, rebuilt from its trace, are bit-identical to what Mesa held.
// Double entry points (glRotated, glFrustum's GLdouble arguments) are converted to float first, as Mesa does.
#pragma once

#include "gl/mesa_math.h"

namespace lampa::mesa {

// _mesa_Rotatef -> _math_matrix_rotate (skipped when angle == 0, as matrix.c does).
void rotate(Matrix& mat, float angle, float x, float y, float z);
// _math_matrix_translate: column 3 updated in place, MAT_FLAG_TRANSLATION.
void translate(Matrix& mat, float x, float y, float z);
// _math_matrix_scale: columns 0..2 scaled in place, UNIFORM_SCALE when |x-y| and |x-z| < 1e-8, else GENERAL_SCALE.
void scale(Matrix& mat, float x, float y, float z);
// _math_matrix_frustum (glFrustum's doubles cast to float by _mesa_Frustum), MAT_FLAG_PERSPECTIVE.
void frustum(Matrix& mat, float left, float right, float bottom, float top, float nearval, float farval);
// _math_matrix_ortho (_math_float_ortho), GENERAL_SCALE | TRANSLATION.
void ortho(Matrix& mat, float left, float right, float bottom, float top, float nearval, float farval);

}  // namespace lampa::mesa
