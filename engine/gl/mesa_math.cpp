// Numerical replica of Mesa 22.3's CPU-side fixed-function math; see mesa_math.h.
// Each function notes the Mesa function it mirrors; the float expression trees are the same.
#include "gl/mesa_math.h"

#include <cmath>
#include <cstring>

namespace lampa::mesa {
namespace {

constexpr float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

constexpr unsigned MAT_FLAGS_ANGLE_PRESERVING = MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE;
constexpr unsigned MAT_FLAGS_GEOMETRY = MAT_FLAG_GENERAL | MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION |
                                        MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D |
                                        MAT_FLAG_PERSPECTIVE | MAT_FLAG_SINGULAR;
constexpr unsigned MAT_FLAGS_LENGTH_PRESERVING = MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION;
constexpr unsigned MAT_FLAGS_3D = MAT_FLAG_ROTATION | MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE |
                                  MAT_FLAG_GENERAL_SCALE | MAT_FLAG_GENERAL_3D;

// TEST_MAT_FLAGS: all geometry flags of mat lie within mask a.
inline bool testMatFlags(unsigned flags, unsigned a) { return (MAT_FLAGS_GEOMETRY & ~a & flags) == 0; }

// MAT(m, r, c)
inline float& MAT(float* m, int r, int c) { return m[c * 4 + r]; }
inline float MAT(const float* m, int r, int c) { return m[c * 4 + r]; }

inline float SQ(float x) { return x * x; }
inline float dot2(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1]; }

// invert_matrix_3d_general(): cofactors of the upper 3x3 over a sign-split determinant.
bool invert3dGeneral(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  float pos = 0.0f, neg = 0.0f, t;
  t = MAT(in, 0, 0) * MAT(in, 1, 1) * MAT(in, 2, 2);
  if (t >= 0.0F) pos += t; else neg += t;
  t = MAT(in, 1, 0) * MAT(in, 2, 1) * MAT(in, 0, 2);
  if (t >= 0.0F) pos += t; else neg += t;
  t = MAT(in, 2, 0) * MAT(in, 0, 1) * MAT(in, 1, 2);
  if (t >= 0.0F) pos += t; else neg += t;
  t = -MAT(in, 2, 0) * MAT(in, 1, 1) * MAT(in, 0, 2);
  if (t >= 0.0F) pos += t; else neg += t;
  t = -MAT(in, 1, 0) * MAT(in, 0, 1) * MAT(in, 2, 2);
  if (t >= 0.0F) pos += t; else neg += t;
  t = -MAT(in, 0, 0) * MAT(in, 2, 1) * MAT(in, 1, 2);
  if (t >= 0.0F) pos += t; else neg += t;
  float det = pos + neg;
  if (std::fabs(det) < 1e-25F) return false;
  det = 1.0F / det;
  MAT(out, 0, 0) = ((MAT(in, 1, 1) * MAT(in, 2, 2) - MAT(in, 2, 1) * MAT(in, 1, 2)) * det);
  MAT(out, 0, 1) = (-(MAT(in, 0, 1) * MAT(in, 2, 2) - MAT(in, 2, 1) * MAT(in, 0, 2)) * det);
  MAT(out, 0, 2) = ((MAT(in, 0, 1) * MAT(in, 1, 2) - MAT(in, 1, 1) * MAT(in, 0, 2)) * det);
  MAT(out, 1, 0) = (-(MAT(in, 1, 0) * MAT(in, 2, 2) - MAT(in, 2, 0) * MAT(in, 1, 2)) * det);
  MAT(out, 1, 1) = ((MAT(in, 0, 0) * MAT(in, 2, 2) - MAT(in, 2, 0) * MAT(in, 0, 2)) * det);
  MAT(out, 1, 2) = (-(MAT(in, 0, 0) * MAT(in, 1, 2) - MAT(in, 1, 0) * MAT(in, 0, 2)) * det);
  MAT(out, 2, 0) = ((MAT(in, 1, 0) * MAT(in, 2, 1) - MAT(in, 2, 0) * MAT(in, 1, 1)) * det);
  MAT(out, 2, 1) = (-(MAT(in, 0, 0) * MAT(in, 2, 1) - MAT(in, 2, 0) * MAT(in, 0, 1)) * det);
  MAT(out, 2, 2) = ((MAT(in, 0, 0) * MAT(in, 1, 1) - MAT(in, 1, 0) * MAT(in, 0, 1)) * det);
  // Translation part. Row 3 of inv is left as it was (identity from _math_matrix_ctr in practice).
  MAT(out, 0, 3) = -(MAT(in, 0, 3) * MAT(out, 0, 0) + MAT(in, 1, 3) * MAT(out, 0, 1) + MAT(in, 2, 3) * MAT(out, 0, 2));
  MAT(out, 1, 3) = -(MAT(in, 0, 3) * MAT(out, 1, 0) + MAT(in, 1, 3) * MAT(out, 1, 1) + MAT(in, 2, 3) * MAT(out, 1, 2));
  MAT(out, 2, 3) = -(MAT(in, 0, 3) * MAT(out, 2, 0) + MAT(in, 1, 3) * MAT(out, 2, 1) + MAT(in, 2, 3) * MAT(out, 2, 2));
  return true;
}

// invert_matrix_3d(): angle-preserving matrices by transpose (times 1/scale^2), else 3d_general.
bool invert3d(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  if (!testMatFlags(mat.flags, MAT_FLAGS_ANGLE_PRESERVING)) return invert3dGeneral(mat);
  if (mat.flags & MAT_FLAG_UNIFORM_SCALE) {
    float scale = (MAT(in, 0, 0) * MAT(in, 0, 0) + MAT(in, 0, 1) * MAT(in, 0, 1) + MAT(in, 0, 2) * MAT(in, 0, 2));
    if (scale == 0.0F) return false;
    scale = 1.0F / scale;
    MAT(out, 0, 0) = scale * MAT(in, 0, 0);
    MAT(out, 1, 0) = scale * MAT(in, 0, 1);
    MAT(out, 2, 0) = scale * MAT(in, 0, 2);
    MAT(out, 0, 1) = scale * MAT(in, 1, 0);
    MAT(out, 1, 1) = scale * MAT(in, 1, 1);
    MAT(out, 2, 1) = scale * MAT(in, 1, 2);
    MAT(out, 0, 2) = scale * MAT(in, 2, 0);
    MAT(out, 1, 2) = scale * MAT(in, 2, 1);
    MAT(out, 2, 2) = scale * MAT(in, 2, 2);
  } else if (mat.flags & MAT_FLAG_ROTATION) {
    MAT(out, 0, 0) = MAT(in, 0, 0);
    MAT(out, 1, 0) = MAT(in, 0, 1);
    MAT(out, 2, 0) = MAT(in, 0, 2);
    MAT(out, 0, 1) = MAT(in, 1, 0);
    MAT(out, 1, 1) = MAT(in, 1, 1);
    MAT(out, 2, 1) = MAT(in, 1, 2);
    MAT(out, 0, 2) = MAT(in, 2, 0);
    MAT(out, 1, 2) = MAT(in, 2, 1);
    MAT(out, 2, 2) = MAT(in, 2, 2);
  } else {  // pure translation
    std::memcpy(out, kIdentity, sizeof kIdentity);
    MAT(out, 0, 3) = -MAT(in, 0, 3);
    MAT(out, 1, 3) = -MAT(in, 1, 3);
    MAT(out, 2, 3) = -MAT(in, 2, 3);
    return true;
  }
  if (mat.flags & MAT_FLAG_TRANSLATION) {
    MAT(out, 0, 3) = -(MAT(in, 0, 3) * MAT(out, 0, 0) + MAT(in, 1, 3) * MAT(out, 0, 1) + MAT(in, 2, 3) * MAT(out, 0, 2));
    MAT(out, 1, 3) = -(MAT(in, 0, 3) * MAT(out, 1, 0) + MAT(in, 1, 3) * MAT(out, 1, 1) + MAT(in, 2, 3) * MAT(out, 1, 2));
    MAT(out, 2, 3) = -(MAT(in, 0, 3) * MAT(out, 2, 0) + MAT(in, 1, 3) * MAT(out, 2, 1) + MAT(in, 2, 3) * MAT(out, 2, 2));
  } else {
    MAT(out, 0, 3) = MAT(out, 1, 3) = MAT(out, 2, 3) = 0.0f;
  }
  return true;
}

// invert_matrix_identity()
bool invertIdentity(Matrix& mat) {
  std::memcpy(mat.inv, kIdentity, sizeof kIdentity);
  return true;
}

// invert_matrix_3d_no_rot()
bool invert3dNoRot(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  if (MAT(in, 0, 0) == 0 || MAT(in, 1, 1) == 0 || MAT(in, 2, 2) == 0) return false;
  std::memcpy(out, kIdentity, sizeof kIdentity);
  MAT(out, 0, 0) = 1.0F / MAT(in, 0, 0);
  MAT(out, 1, 1) = 1.0F / MAT(in, 1, 1);
  MAT(out, 2, 2) = 1.0F / MAT(in, 2, 2);
  if (mat.flags & MAT_FLAG_TRANSLATION) {
    MAT(out, 0, 3) = -(MAT(in, 0, 3) * MAT(out, 0, 0));
    MAT(out, 1, 3) = -(MAT(in, 1, 3) * MAT(out, 1, 1));
    MAT(out, 2, 3) = -(MAT(in, 2, 3) * MAT(out, 2, 2));
  }
  return true;
}

// invert_matrix_2d_no_rot()
bool invert2dNoRot(Matrix& mat) {
  const float* in = mat.m;
  float* out = mat.inv;
  if (MAT(in, 0, 0) == 0 || MAT(in, 1, 1) == 0) return false;
  std::memcpy(out, kIdentity, sizeof kIdentity);
  MAT(out, 0, 0) = 1.0F / MAT(in, 0, 0);
  MAT(out, 1, 1) = 1.0F / MAT(in, 1, 1);
  if (mat.flags & MAT_FLAG_TRANSLATION) {
    MAT(out, 0, 3) = -(MAT(in, 0, 3) * MAT(out, 0, 0));
    MAT(out, 1, 3) = -(MAT(in, 1, 3) * MAT(out, 1, 1));
  }
  return true;
}

bool invertGeneralMat(Matrix& mat) { return invertGeneral(mat.inv, mat.m); }

// inv_mat_tab[] of Mesa 22.3: the perspective slot uses the general inverse
// (invert_matrix_perspective was disabled long ago, then removed); 2D uses invert_matrix_3d ("lazy!").
using InvFn = bool (*)(Matrix&);
constexpr InvFn kInvMatTab[7] = {invertGeneralMat, invertIdentity, invert3dNoRot, invertGeneralMat,
                                 invert3d,         invert2dNoRot,  invert3d};

// matrix_invert()
void matrixInvert(Matrix& mat) {
  if (kInvMatTab[mat.type](mat)) {
    mat.flags &= ~MAT_FLAG_SINGULAR;
  } else {
    mat.flags |= MAT_FLAG_SINGULAR;
    std::memcpy(mat.inv, kIdentity, sizeof kIdentity);
  }
}

constexpr unsigned ZERO(int x) { return 1u << x; }
constexpr unsigned ONE(int x) { return 1u << (x + 16); }
constexpr unsigned MASK_NO_TRX = ZERO(12) | ZERO(13) | ZERO(14);
constexpr unsigned MASK_NO_2D_SCALE = ONE(0) | ONE(5);
constexpr unsigned MASK_IDENTITY = ONE(0) | ZERO(4) | ZERO(8) | ZERO(12) | ZERO(1) | ONE(5) | ZERO(9) | ZERO(13) |
                                   ZERO(2) | ZERO(6) | ONE(10) | ZERO(14) | ZERO(3) | ZERO(7) | ZERO(11) | ONE(15);
constexpr unsigned MASK_2D_NO_ROT = ZERO(4) | ZERO(8) | ZERO(1) | ZERO(9) | ZERO(2) | ZERO(6) | ONE(10) | ZERO(14) |
                                    ZERO(3) | ZERO(7) | ZERO(11) | ONE(15);
constexpr unsigned MASK_2D = ZERO(8) | ZERO(9) | ZERO(2) | ZERO(6) | ONE(10) | ZERO(14) | ZERO(3) | ZERO(7) |
                             ZERO(11) | ONE(15);
constexpr unsigned MASK_3D_NO_ROT = ZERO(4) | ZERO(8) | ZERO(1) | ZERO(9) | ZERO(2) | ZERO(6) | ZERO(3) | ZERO(7) |
                                    ZERO(11) | ONE(15);
constexpr unsigned MASK_3D = ZERO(3) | ZERO(7) | ZERO(11) | ONE(15);
constexpr unsigned MASK_PERSPECTIVE = ZERO(4) | ZERO(12) | ZERO(1) | ZERO(13) | ZERO(2) | ZERO(6) | ZERO(3) |
                                      ZERO(7) | ZERO(15);

// analyse_from_scratch(): classify by exact zero/one entries, then the 1e-6 tests (squared).
void analyseFromScratch(Matrix& mat) {
  const float* m = mat.m;
  unsigned mask = 0;
  for (int i = 0; i < 16; i++)
    if (m[i] == 0.0F) mask |= (1u << i);
  if (m[0] == 1.0F) mask |= (1u << 16);
  if (m[5] == 1.0F) mask |= (1u << 21);
  if (m[10] == 1.0F) mask |= (1u << 26);
  if (m[15] == 1.0F) mask |= (1u << 31);

  mat.flags &= ~MAT_FLAGS_GEOMETRY;
  if ((mask & MASK_NO_TRX) != MASK_NO_TRX) mat.flags |= MAT_FLAG_TRANSLATION;

  if (mask == MASK_IDENTITY) {
    mat.type = MATRIX_IDENTITY;
  } else if ((mask & MASK_2D_NO_ROT) == MASK_2D_NO_ROT) {
    mat.type = MATRIX_2D_NO_ROT;
    if ((mask & MASK_NO_2D_SCALE) != MASK_NO_2D_SCALE) mat.flags |= MAT_FLAG_GENERAL_SCALE;
  } else if ((mask & MASK_2D) == MASK_2D) {
    float mm = dot2(m, m);
    float m4m4 = dot2(m + 4, m + 4);
    float mm4 = dot2(m, m + 4);
    mat.type = MATRIX_2D;
    if (SQ(mm - 1) > SQ(1e-6F) || SQ(m4m4 - 1) > SQ(1e-6F)) mat.flags |= MAT_FLAG_GENERAL_SCALE;
    if (SQ(mm4) > SQ(1e-6F))
      mat.flags |= MAT_FLAG_GENERAL_3D;
    else
      mat.flags |= MAT_FLAG_ROTATION;
  } else if ((mask & MASK_3D_NO_ROT) == MASK_3D_NO_ROT) {
    mat.type = MATRIX_3D_NO_ROT;
    if (SQ(m[0] - m[5]) < SQ(1e-6F) && SQ(m[0] - m[10]) < SQ(1e-6F)) {
      if (SQ(m[0] - 1.0F) > SQ(1e-6F)) mat.flags |= MAT_FLAG_UNIFORM_SCALE;
    } else {
      mat.flags |= MAT_FLAG_GENERAL_SCALE;
    }
  } else if ((mask & MASK_3D) == MASK_3D) {
    float c1 = dot3(m, m);
    float c2 = dot3(m + 4, m + 4);
    float c3 = dot3(m + 8, m + 8);
    float d1 = dot3(m, m + 4);
    mat.type = MATRIX_3D;
    if (SQ(c1 - c2) < SQ(1e-6F) && SQ(c1 - c3) < SQ(1e-6F)) {
      if (SQ(c1 - 1.0F) > SQ(1e-6F)) mat.flags |= MAT_FLAG_UNIFORM_SCALE;
    } else {
      mat.flags |= MAT_FLAG_GENERAL_SCALE;
    }
    if (SQ(d1) < SQ(1e-6F)) {
      // CROSS3(cp, m, m+4); SUB_3V(cp, cp, m+8); LEN_SQUARED_3FV(cp)
      float cp[3];
      cp[0] = m[1] * m[4 + 2] - m[2] * m[4 + 1];
      cp[1] = m[2] * m[4 + 0] - m[0] * m[4 + 2];
      cp[2] = m[0] * m[4 + 1] - m[1] * m[4 + 0];
      cp[0] = cp[0] - m[8];
      cp[1] = cp[1] - m[9];
      cp[2] = cp[2] - m[10];
      if (lenSquared3(cp) < SQ(1e-6F))
        mat.flags |= MAT_FLAG_ROTATION;
      else
        mat.flags |= MAT_FLAG_GENERAL_3D;
    } else {
      mat.flags |= MAT_FLAG_GENERAL_3D;  // shear, etc.
    }
  } else if ((mask & MASK_PERSPECTIVE) == MASK_PERSPECTIVE && m[11] == -1.0F) {
    mat.type = MATRIX_PERSPECTIVE;
    mat.flags |= MAT_FLAG_GENERAL;
  } else {
    mat.type = MATRIX_GENERAL;
    mat.flags |= MAT_FLAG_GENERAL;
  }
}

// analyse_from_flags(): type from trusted flags (glRotate/glScale/glTranslate/glFrustum/glOrtho paths).
void analyseFromFlags(Matrix& mat) {
  const float* m = mat.m;
  if (testMatFlags(mat.flags, 0)) {
    mat.type = MATRIX_IDENTITY;
  } else if (testMatFlags(mat.flags, MAT_FLAG_TRANSLATION | MAT_FLAG_UNIFORM_SCALE | MAT_FLAG_GENERAL_SCALE)) {
    mat.type = (m[10] == 1.0F && m[14] == 0.0F) ? MATRIX_2D_NO_ROT : MATRIX_3D_NO_ROT;
  } else if (testMatFlags(mat.flags, MAT_FLAGS_3D)) {
    if (m[8] == 0.0F && m[9] == 0.0F && m[2] == 0.0F && m[6] == 0.0F && m[10] == 1.0F && m[14] == 0.0F)
      mat.type = MATRIX_2D;
    else
      mat.type = MATRIX_3D;
  } else if (m[4] == 0.0F && m[12] == 0.0F && m[1] == 0.0F && m[13] == 0.0F && m[2] == 0.0F && m[6] == 0.0F &&
             m[3] == 0.0F && m[7] == 0.0F && m[11] == -1.0F && m[15] == 0.0F) {
    mat.type = MATRIX_PERSPECTIVE;
  } else {
    mat.type = MATRIX_GENERAL;
  }
}

}  // namespace

void matmul4(float product[16], const float a[16], const float b[16]) {
#define A(row, col) a[((col) << 2) + (row)]
#define B(row, col) b[((col) << 2) + (row)]
#define P(row, col) product[((col) << 2) + (row)]
  for (int i = 0; i < 4; i++) {
    const float ai0 = A(i, 0), ai1 = A(i, 1), ai2 = A(i, 2), ai3 = A(i, 3);
    P(i, 0) = ai0 * B(0, 0) + ai1 * B(1, 0) + ai2 * B(2, 0) + ai3 * B(3, 0);
    P(i, 1) = ai0 * B(0, 1) + ai1 * B(1, 1) + ai2 * B(2, 1) + ai3 * B(3, 1);
    P(i, 2) = ai0 * B(0, 2) + ai1 * B(1, 2) + ai2 * B(2, 2) + ai3 * B(3, 2);
    P(i, 3) = ai0 * B(0, 3) + ai1 * B(1, 3) + ai2 * B(2, 3) + ai3 * B(3, 3);
  }
}

void matmul34(float product[16], const float a[16], const float b[16]) {
  for (int i = 0; i < 3; i++) {
    const float ai0 = A(i, 0), ai1 = A(i, 1), ai2 = A(i, 2), ai3 = A(i, 3);
    P(i, 0) = ai0 * B(0, 0) + ai1 * B(1, 0) + ai2 * B(2, 0);
    P(i, 1) = ai0 * B(0, 1) + ai1 * B(1, 1) + ai2 * B(2, 1);
    P(i, 2) = ai0 * B(0, 2) + ai1 * B(1, 2) + ai2 * B(2, 2);
    P(i, 3) = ai0 * B(0, 3) + ai1 * B(1, 3) + ai2 * B(2, 3) + ai3;
  }
  P(3, 0) = 0;
  P(3, 1) = 0;
  P(3, 2) = 0;
  P(3, 3) = 1;
#undef A
#undef B
#undef P
}

bool invertGeneral(float out[16], const float m[16]) {
  float wtmp[4][8];
  float m0, m1, m2, m3, s;
  float *r0 = wtmp[0], *r1 = wtmp[1], *r2 = wtmp[2], *r3 = wtmp[3];
  auto swapRows = [](float*& x, float*& y) { float* t = x; x = y; y = t; };

  r0[0] = MAT(m, 0, 0), r0[1] = MAT(m, 0, 1), r0[2] = MAT(m, 0, 2), r0[3] = MAT(m, 0, 3);
  r0[4] = 1.0f, r0[5] = r0[6] = r0[7] = 0.0f;
  r1[0] = MAT(m, 1, 0), r1[1] = MAT(m, 1, 1), r1[2] = MAT(m, 1, 2), r1[3] = MAT(m, 1, 3);
  r1[5] = 1.0f, r1[4] = r1[6] = r1[7] = 0.0f;
  r2[0] = MAT(m, 2, 0), r2[1] = MAT(m, 2, 1), r2[2] = MAT(m, 2, 2), r2[3] = MAT(m, 2, 3);
  r2[6] = 1.0f, r2[4] = r2[5] = r2[7] = 0.0f;
  r3[0] = MAT(m, 3, 0), r3[1] = MAT(m, 3, 1), r3[2] = MAT(m, 3, 2), r3[3] = MAT(m, 3, 3);
  r3[7] = 1.0f, r3[4] = r3[5] = r3[6] = 0.0f;

  // choose pivot - or die
  if (std::fabs(r3[0]) > std::fabs(r2[0])) swapRows(r3, r2);
  if (std::fabs(r2[0]) > std::fabs(r1[0])) swapRows(r2, r1);
  if (std::fabs(r1[0]) > std::fabs(r0[0])) swapRows(r1, r0);
  if (0.0F == r0[0]) return false;

  // eliminate first variable
  m1 = r1[0] / r0[0];
  m2 = r2[0] / r0[0];
  m3 = r3[0] / r0[0];
  for (int k = 1; k <= 3; k++) {
    s = r0[k];
    r1[k] -= m1 * s;
    r2[k] -= m2 * s;
    r3[k] -= m3 * s;
  }
  for (int k = 4; k <= 7; k++) {
    s = r0[k];
    if (s != 0.0F) {
      r1[k] -= m1 * s;
      r2[k] -= m2 * s;
      r3[k] -= m3 * s;
    }
  }

  // choose pivot - or die
  if (std::fabs(r3[1]) > std::fabs(r2[1])) swapRows(r3, r2);
  if (std::fabs(r2[1]) > std::fabs(r1[1])) swapRows(r2, r1);
  if (0.0F == r1[1]) return false;

  // eliminate second variable
  m2 = r2[1] / r1[1];
  m3 = r3[1] / r1[1];
  r2[2] -= m2 * r1[2];
  r3[2] -= m3 * r1[2];
  r2[3] -= m2 * r1[3];
  r3[3] -= m3 * r1[3];
  for (int k = 4; k <= 7; k++) {
    s = r1[k];
    if (0.0F != s) {
      r2[k] -= m2 * s;
      r3[k] -= m3 * s;
    }
  }

  // choose pivot - or die
  if (std::fabs(r3[2]) > std::fabs(r2[2])) swapRows(r3, r2);
  if (0.0F == r2[2]) return false;

  // eliminate third variable
  m3 = r3[2] / r2[2];
  r3[3] -= m3 * r2[3], r3[4] -= m3 * r2[4], r3[5] -= m3 * r2[5], r3[6] -= m3 * r2[6], r3[7] -= m3 * r2[7];

  // last check
  if (0.0F == r3[3]) return false;

  s = 1.0F / r3[3];  // back substitute row 3
  r3[4] *= s;
  r3[5] *= s;
  r3[6] *= s;
  r3[7] *= s;

  m2 = r2[3];  // back substitute row 2
  s = 1.0F / r2[2];
  r2[4] = s * (r2[4] - r3[4] * m2), r2[5] = s * (r2[5] - r3[5] * m2);
  r2[6] = s * (r2[6] - r3[6] * m2), r2[7] = s * (r2[7] - r3[7] * m2);
  m1 = r1[3];
  r1[4] -= r3[4] * m1, r1[5] -= r3[5] * m1, r1[6] -= r3[6] * m1, r1[7] -= r3[7] * m1;
  m0 = r0[3];
  r0[4] -= r3[4] * m0, r0[5] -= r3[5] * m0, r0[6] -= r3[6] * m0, r0[7] -= r3[7] * m0;

  m1 = r1[2];  // back substitute row 1
  s = 1.0F / r1[1];
  r1[4] = s * (r1[4] - r2[4] * m1), r1[5] = s * (r1[5] - r2[5] * m1);
  r1[6] = s * (r1[6] - r2[6] * m1), r1[7] = s * (r1[7] - r2[7] * m1);
  m0 = r0[2];
  r0[4] -= r2[4] * m0, r0[5] -= r2[5] * m0, r0[6] -= r2[6] * m0, r0[7] -= r2[7] * m0;

  m0 = r0[1];  // back substitute row 0
  s = 1.0F / r0[0];
  r0[4] = s * (r0[4] - r1[4] * m0), r0[5] = s * (r0[5] - r1[5] * m0);
  r0[6] = s * (r0[6] - r1[6] * m0), r0[7] = s * (r0[7] - r1[7] * m0);

  MAT(out, 0, 0) = r0[4], MAT(out, 0, 1) = r0[5], MAT(out, 0, 2) = r0[6], MAT(out, 0, 3) = r0[7];
  MAT(out, 1, 0) = r1[4], MAT(out, 1, 1) = r1[5], MAT(out, 1, 2) = r1[6], MAT(out, 1, 3) = r1[7];
  MAT(out, 2, 0) = r2[4], MAT(out, 2, 1) = r2[5], MAT(out, 2, 2) = r2[6], MAT(out, 2, 3) = r2[7];
  MAT(out, 3, 0) = r3[4], MAT(out, 3, 1) = r3[5], MAT(out, 3, 2) = r3[6], MAT(out, 3, 3) = r3[7];
  return true;
}

Matrix identityMatrix() {
  Matrix mat{};
  std::memcpy(mat.m, kIdentity, sizeof kIdentity);
  std::memcpy(mat.inv, kIdentity, sizeof kIdentity);
  mat.type = MATRIX_IDENTITY;
  mat.flags = 0;
  return mat;
}

void loadf(Matrix& mat, const float m[16]) {
  std::memcpy(mat.m, m, 16 * sizeof(float));
  mat.flags = MAT_FLAG_GENERAL | MAT_DIRTY;
}

void mulFloats(Matrix& mat, const float m[16]) {
  mat.flags |= MAT_FLAG_GENERAL | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE | MAT_DIRTY_FLAGS;
  matmul4(mat.m, mat.m, m);
}

bool glMultMatrixf(Matrix& mat, const float m[16]) {
  bool ident = true;  // matrix_mult() compares each entry with == (so -0 is 0)
  for (int i = 0; i < 16; i++) ident = ident && (m[i] == kIdentity[i]);
  if (ident) return false;
  mulFloats(mat, m);
  return true;
}

void multf(Matrix& mat, const float m[16], unsigned flags) {
  mat.flags |= flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
  if (testMatFlags(mat.flags, MAT_FLAGS_3D))
    matmul34(mat.m, mat.m, m);
  else
    matmul4(mat.m, mat.m, m);
}

void setIdentity(Matrix& mat) {
  std::memcpy(mat.m, kIdentity, sizeof kIdentity);
  std::memcpy(mat.inv, kIdentity, sizeof kIdentity);
  mat.type = MATRIX_IDENTITY;
  mat.flags &= ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE);
}

void mulMatrix(Matrix& dest, const Matrix& a, const Matrix& b) {
  const unsigned flags = a.flags | b.flags | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
  if (testMatFlags(flags, MAT_FLAGS_3D))
    matmul34(dest.m, a.m, b.m);
  else
    matmul4(dest.m, a.m, b.m);
  dest.flags = flags;
}

void validate(Matrix& mat) {
  if (mat.flags & MAT_DIRTY_TYPE) {
    if (mat.flags & MAT_DIRTY_FLAGS)
      analyseFromScratch(mat);
    else
      analyseFromFlags(mat);
  }
  if (mat.flags & MAT_DIRTY_INVERSE) {
    matrixInvert(mat);
    mat.flags &= ~MAT_DIRTY_INVERSE;
  }
  mat.flags &= ~(MAT_DIRTY_FLAGS | MAT_DIRTY_TYPE);
}

Matrix analyse(const float m[16]) {
  Matrix mat = identityMatrix();  // inv starts as identity (_math_matrix_ctr), matters for 3d_general's row 3
  loadf(mat, m);
  validate(mat);
  return mat;
}

bool isLengthPreserving(const Matrix& mat) { return testMatFlags(mat.flags, MAT_FLAGS_LENGTH_PRESERVING); }
bool isGeneralScale(const Matrix& mat) { return (mat.flags & MAT_FLAG_GENERAL_SCALE) != 0; }
bool hasRotation(const Matrix& mat) {
  return (mat.flags & (MAT_FLAG_GENERAL | MAT_FLAG_ROTATION | MAT_FLAG_GENERAL_3D | MAT_FLAG_PERSPECTIVE)) != 0;
}

const char* inverseKind(const Matrix& mat) {
  switch (mat.type) {
    case MATRIX_GENERAL:
    case MATRIX_PERSPECTIVE: return "general";
    case MATRIX_IDENTITY: return "identity";
    case MATRIX_3D_NO_ROT: return "3d_no_rot";
    case MATRIX_2D_NO_ROT: return "2d_no_rot";
    default: break;
  }
  if (!testMatFlags(mat.flags, MAT_FLAGS_ANGLE_PRESERVING)) return "3d_general";
  if (mat.flags & MAT_FLAG_UNIFORM_SCALE) return "3d_uniform_scale";
  if (mat.flags & MAT_FLAG_ROTATION) return "3d_rotation";
  return "3d_translation";
}

void matrixRows(float out[16], const float m[16]) {
  for (int row = 0, i = 0; row < 4; row++) {
    out[i++] = m[row + 0];
    out[i++] = m[row + 4];
    out[i++] = m[row + 8];
    out[i++] = m[row + 12];
  }
}

void matrixRowsTransposed(float out[16], const float m[16]) { std::memcpy(out, m, 16 * sizeof(float)); }

void normalize3(float v[3]) {
  float len = lenSquared3(v);
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    v[0] *= len;
    v[1] *= len;
    v[2] *= len;
  }
}

void transformPoint(float q[4], const float m[16], const float p[4]) {
  const float p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3];  // q may alias p in callers
  q[0] = m[0] * p0 + m[4] * p1 + m[8] * p2 + m[12] * p3;
  q[1] = m[1] * p0 + m[5] * p1 + m[9] * p2 + m[13] * p3;
  q[2] = m[2] * p0 + m[6] * p1 + m[10] * p2 + m[14] * p3;
  q[3] = m[3] * p0 + m[7] * p1 + m[11] * p2 + m[15] * p3;
}

void transformNormal(float to[3], const float n[3], const float m[16]) {
  const float n0 = n[0], n1 = n[1], n2 = n[2];
  to[0] = n0 * m[0] + n1 * m[1] + n2 * m[2];
  to[1] = n0 * m[4] + n1 * m[5] + n2 * m[6];
  to[2] = n0 * m[8] + n1 * m[9] + n2 * m[10];
}

void transformDirection(float to[3], const float d[3], const float m[16]) {
  const float d0 = d[0], d1 = d[1], d2 = d[2];
  to[0] = d0 * m[0] + d1 * m[4] + d2 * m[8];
  to[1] = d0 * m[1] + d1 * m[5] + d2 * m[9];
  to[2] = d0 * m[2] + d1 * m[6] + d2 * m[10];
}

float cosCutoff(float degrees) {
  float c = std::cos(static_cast<float>(static_cast<double>(degrees) * M_PI / 180.0));  // cosf(float)
  if (c < 0) c = 0;
  return c;
}

LightSource defaultLight() {
  // init_light sets GL's defaults (gl/gl_state.h's GlLight, the one home of them) as glLight would
  // under the identity modelview: the position and direction as they are, _CosCutoff from the cutoff.
  const GlLight gl;
  LightSource l{};
  for (int i = 0; i < 4; ++i) l.eyePosition[i] = gl.position[i];
  for (int i = 0; i < 3; ++i) l.spotDirection[i] = gl.spotDirection[i];
  setSpotCutoff(l, gl.spotCutoff);
  l.spotExponent = gl.spotExponent;
  // _HalfVector is only computed by glLight(GL_POSITION); fill it as that would for the default.
  float p[3] = {l.eyePosition[0], l.eyePosition[1], l.eyePosition[2]};
  normalize3(p);
  p[2] += 1;
  normalize3(p);
  l.glslHalfVector[0] = p[0], l.glslHalfVector[1] = p[1], l.glslHalfVector[2] = p[2], l.glslHalfVector[3] = 1;
  return l;
}

// _mesa_Lightfv(GL_POSITION) + do_light(): TRANSFORM_POINT with the modelview, then _HalfVector.
void setPosition(LightSource& l, const Matrix& modelview, const float p[4]) {
  transformPoint(l.eyePosition, modelview.m, p);
  const float eyeZ[3] = {0, 0, 1};
  float h[3] = {l.eyePosition[0], l.eyePosition[1], l.eyePosition[2]};
  normalize3(h);
  h[0] = h[0] + eyeZ[0], h[1] = h[1] + eyeZ[1], h[2] = h[2] + eyeZ[2];  // ADD_3V
  normalize3(h);
  l.glslHalfVector[0] = h[0], l.glslHalfVector[1] = h[1], l.glslHalfVector[2] = h[2], l.glslHalfVector[3] = 1.0f;
}

// _mesa_Lightfv(GL_SPOT_DIRECTION): TRANSFORM_DIRECTION with the modelview's m (not its inverse).
void setSpotDirection(LightSource& l, const Matrix& modelview, const float d[3]) {
  transformDirection(l.spotDirection, d, modelview.m);
}

void setSpotCutoff(LightSource& l, float degrees) {
  l.spotCutoff = degrees;
  l.cosCutoff = cosCutoff(degrees);
}

// _mesa_update_lighting() + _mesa_update_tnl_spaces().
bool needEyeCoords(const LightingKey& key, const Matrix& modelview) {
  bool lightNeed = false;
  if (key.lightingEnabled) {
    const bool needVertices = key.anyPositional || key.anySpot || key.separateSpecular || key.localViewer;
    lightNeed = key.anyPositional || key.localViewer || needVertices;
  }
  bool need = key.otherEyeCoordNeeds || lightNeed;
  if (key.lightingEnabled && !isLengthPreserving(modelview)) need = true;
  return need;
}

// compute_light_positions()'s _EyeZDir and update_modelview_scale().
Space computeSpace(const LightingKey& key, const Matrix& modelview) {
  Space s{};
  s.needEyeCoords = needEyeCoords(key, modelview);
  const float eyeZ[3] = {0, 0, 1};
  if (s.needEyeCoords) {
    s.eyeZDir[0] = eyeZ[0], s.eyeZDir[1] = eyeZ[1], s.eyeZDir[2] = eyeZ[2];
  } else {
    transformNormal(s.eyeZDir, eyeZ, modelview.m);
  }
  s.normalScale = 1.0F;
  s.normalScaleEyespace = 1.0F;
  if (!isLengthPreserving(modelview)) {
    const float* m = modelview.inv;
    float f = m[2] * m[2] + m[6] * m[6] + m[10] * m[10];
    if (f < 1e-12f) f = 1.0f;
    if (s.needEyeCoords)
      s.normalScale = 1.0f / std::sqrt(f);
    else
      s.normalScale = std::sqrt(f);
    s.normalScaleEyespace = 1.0f / std::sqrt(f);
  }
  return s;
}

LightDerived deriveLight(const LightSource& l, const Matrix& modelview, const Space& space, bool localViewer) {
  LightDerived d{};
  // --- compute_light_positions() ---
  if (space.needEyeCoords) {
    for (int i = 0; i < 4; i++) d.position[i] = l.eyePosition[i];  // eye space
  } else {
    transformPoint(d.position, modelview.inv, l.eyePosition);  // object space
  }
  if (!l.positional()) {
    d.vpInfNorm[0] = d.position[0], d.vpInfNorm[1] = d.position[1], d.vpInfNorm[2] = d.position[2];
    normalize3(d.vpInfNorm);
    if (!localViewer) {
      d.hInfNorm[0] = d.vpInfNorm[0] + space.eyeZDir[0];
      d.hInfNorm[1] = d.vpInfNorm[1] + space.eyeZDir[1];
      d.hInfNorm[2] = d.vpInfNorm[2] + space.eyeZDir[2];
      normalize3(d.hInfNorm);
    }
    d.vpInfSpotAttenuation = 1.0f;
  } else {
    const float wInv = 1.0F / d.position[3];  // homogeneous divide
    d.position[0] *= wInv;
    d.position[1] *= wInv;
    d.position[2] *= wInv;
  }
  float normSpot[3] = {0, 0, 0};  // _NormSpotDirection is only updated for spot lights
  if (l.spot()) {
    if (space.needEyeCoords) {
      normSpot[0] = l.spotDirection[0], normSpot[1] = l.spotDirection[1], normSpot[2] = l.spotDirection[2];
      normalize3(normSpot);
    } else {
      float spotDir[3] = {l.spotDirection[0], l.spotDirection[1], l.spotDirection[2]};
      normalize3(spotDir);
      transformNormal(normSpot, spotDir, modelview.m);
    }
    normalize3(normSpot);  // second normalisation, in both branches
    if (!l.positional()) {
      const float pvDotDir = -dot3(d.vpInfNorm, normSpot);
      d.vpInfSpotAttenuation = (pvDotDir > l.cosCutoff) ? std::pow(pvDotDir, l.spotExponent) : 0.0f;
    }
  }
  // --- prog_statevars.c ---
  float p[4] = {d.position[0], d.position[1], d.position[2], d.position[3]};
  normalize3(p);
  for (int i = 0; i < 4; i++) d.positionNormalized[i] = p[i];
  float h[3] = {d.position[0], d.position[1], d.position[2]};
  normalize3(h);
  h[0] = h[0] + space.eyeZDir[0], h[1] = h[1] + space.eyeZDir[1], h[2] = h[2] + space.eyeZDir[2];
  normalize3(h);
  d.halfVector[0] = h[0], d.halfVector[1] = h[1], d.halfVector[2] = h[2], d.halfVector[3] = 1.0f;
  d.spotDirNormalized[0] = normSpot[0], d.spotDirNormalized[1] = normSpot[1], d.spotDirNormalized[2] = normSpot[2];
  d.spotDirNormalized[3] = l.cosCutoff;
  return d;
}

Matrix modelProject(Matrix& projection, Matrix& modelview) {
  validate(modelview);
  validate(projection);
  Matrix mvp = identityMatrix();
  mulMatrix(mvp, projection, modelview);
  return mvp;
}

}  // namespace lampa::mesa
