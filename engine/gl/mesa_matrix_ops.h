// The matrix calls of GL 1.x (glRotatef, glTranslatef, glScalef, glFrustum, glOrtho) as Mesa 22.3 performs
// them on the current matrix (math/m_matrix.c and main/matrix.c), float op for float op, so that a program's
// modelview and projection, rebuilt from its trace, are bit-identical to what Mesa held.
// Double entry points (glRotated, glFrustum's GLdouble arguments) are converted to float first, as Mesa does.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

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

// One glTranslatef / glRotatef / glScalef with its float arguments (rotate: angle, x, y, z; the others x, y, z).
struct MatrixCall {
    enum class Kind : uint8_t { Translate, Rotate, Scale };
    Kind kind = Kind::Translate;
    std::array<float, 4> args{0, 0, 0, 0};

    bool operator==(const MatrixCall&) const = default;
};
// The most calls a replayed chain holds (LAMPA_fixed_function node "modelview"); a longer chain is not kept.
inline constexpr size_t kMaxMatrixCalls = 64;

// A modelview as a program built it: glLoadIdentity, then glTranslatef / glRotatef / glScalef calls. Mesa's
// glLoadIdentity (_math_matrix_set_identity) clears only the dirty bits, so the matrix keeps the flags it had
// before -- `flags`, part of what decides the inverse.
struct ModelviewCalls {
    unsigned flags = 0;  // MAT_FLAG_* kept at glLoadIdentity (kReplayableFlags only)
    std::vector<MatrixCall> calls;
    // Instead of flags and calls: a projective modelview (its last row not (0, 0, 0, 1), which no glTF node matrix
    // can hold), as Mesa held it, column-major: glLoadMatrixf of it.
    std::optional<std::array<float, 16>> matrix;

    bool operator==(const ModelviewCalls&) const = default;
};
// The flags a replay can start from: those a GL program can give an identity matrix (GENERAL_3D by an
// analysis from scratch, the rest by calls), not SINGULAR.
inline constexpr unsigned kReplayableFlags = MAT_FLAG_GENERAL | MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION |
                                             MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D |
                                             MAT_FLAG_PERSPECTIVE;
// The flag names of LAMPA_fixed_function's "modelview.flags", in bit order ("GENERAL", "ROTATION", ...).
const char* matrixFlagName(unsigned bit);

// `matrix` loaded (glLoadMatrixf) where it is given; else the identity with `flags` (the glLoadIdentity of such a
// matrix), then `calls` in order as Mesa performs them,
// then the validation Mesa runs before a draw (_math_matrix_analyse): the matrix, its inverse and flags as the
// program held them. Mesa picks the inverse (and whether lighting needs eye coordinates) from the flags the
// calls set (analyse_from_flags), not from the values: glLoadMatrixf of the same values analyses them from
// scratch and can pick another inverse routine, a last-bit different normal matrix.
Matrix replay(const ModelviewCalls& m);

// A matrix whose analysis from scratch is MAT_FLAG_GENERAL_3D alone (a shear): what the GL side loads to give
// an identity GENERAL_3D (tools/reference/gl_draw_sequence.h modelviewFlags).
extern const float kGeneral3dMatrix[16];

}  // namespace lampa::mesa
