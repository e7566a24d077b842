// Mesa 22.3 math/m_matrix.c: _math_matrix_rotate, _translate, _scale, _frustum, _ortho. Same operations, same order.
#include "gl/mesa_matrix_ops.h"

#include <cmath>
#include <cstring>

namespace lampa::mesa {
namespace {

constexpr float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

}  // namespace

void rotate(Matrix& mat, float angle, float x, float y, float z) {
  if (angle == 0.0F) return;  // _mesa_Rotatef: "if (angle != 0.0F)"
  // sinf/cosf of a double argument: C converts it to float first.
  const float s = sinf(float(angle * M_PI / 180.0));
  const float c = cosf(float(angle * M_PI / 180.0));
  float m[16];
  std::memcpy(m, kIdentity, sizeof m);
  bool optimized = false;
  auto M = [&m](int row, int col) -> float& { return m[col * 4 + row]; };
  if (x == 0.0F) {
    if (y == 0.0F) {
      if (z != 0.0F) {  // about the z axis
        optimized = true;
        M(0, 0) = c;
        M(1, 1) = c;
        if (z < 0.0F) {
          M(0, 1) = s;
          M(1, 0) = -s;
        } else {
          M(0, 1) = -s;
          M(1, 0) = s;
        }
      }
    } else if (z == 0.0F) {  // about the y axis
      optimized = true;
      M(0, 0) = c;
      M(2, 2) = c;
      if (y < 0.0F) {
        M(0, 2) = -s;
        M(2, 0) = s;
      } else {
        M(0, 2) = s;
        M(2, 0) = -s;
      }
    }
  } else if (y == 0.0F) {
    if (z == 0.0F) {  // about the x axis
      optimized = true;
      M(1, 1) = c;
      M(2, 2) = c;
      if (x < 0.0F) {
        M(1, 2) = s;
        M(2, 1) = -s;
      } else {
        M(1, 2) = -s;
        M(2, 1) = s;
      }
    }
  }
  if (!optimized) {
    const float mag = sqrtf(x * x + y * y + z * z);
    if (mag <= 1.0e-4F) return;  // no rotation, the matrix is left as it is
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z;
    const float xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s;
    const float one_c = 1.0F - c;
    M(0, 0) = (one_c * xx) + c;
    M(0, 1) = (one_c * xy) - zs;
    M(0, 2) = (one_c * zx) + ys;
    M(1, 0) = (one_c * xy) + zs;
    M(1, 1) = (one_c * yy) + c;
    M(1, 2) = (one_c * yz) - xs;
    M(2, 0) = (one_c * zx) - ys;
    M(2, 1) = (one_c * yz) + xs;
    M(2, 2) = (one_c * zz) + c;
  }
  multf(mat, m, MAT_FLAG_ROTATION);
}

void translate(Matrix& mat, float x, float y, float z) {
  float* m = mat.m;
  m[12] = m[0] * x + m[4] * y + m[8] * z + m[12];
  m[13] = m[1] * x + m[5] * y + m[9] * z + m[13];
  m[14] = m[2] * x + m[6] * y + m[10] * z + m[14];
  m[15] = m[3] * x + m[7] * y + m[11] * z + m[15];
  mat.flags |= MAT_FLAG_TRANSLATION | MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
}

void scale(Matrix& mat, float x, float y, float z) {
  float* m = mat.m;
  m[0] *= x; m[4] *= y; m[8] *= z;
  m[1] *= x; m[5] *= y; m[9] *= z;
  m[2] *= x; m[6] *= y; m[10] *= z;
  m[3] *= x; m[7] *= y; m[11] *= z;
  if (fabsf(x - y) < 1e-8F && fabsf(x - z) < 1e-8F)
    mat.flags |= MAT_FLAG_UNIFORM_SCALE;
  else
    mat.flags |= MAT_FLAG_GENERAL_SCALE;
  mat.flags |= MAT_DIRTY_TYPE | MAT_DIRTY_INVERSE;
}

void frustum(Matrix& mat, float left, float right, float bottom, float top, float nearval, float farval) {
  const float x = (2.0F * nearval) / (right - left);
  const float y = (2.0F * nearval) / (top - bottom);
  const float a = (right + left) / (right - left);
  const float b = (top + bottom) / (top - bottom);
  const float c = -(farval + nearval) / (farval - nearval);
  const float d = -(2.0F * farval * nearval) / (farval - nearval);
  float m[16] = {};
  auto M = [&m](int row, int col) -> float& { return m[col * 4 + row]; };
  M(0, 0) = x; M(0, 2) = a;
  M(1, 1) = y; M(1, 2) = b;
  M(2, 2) = c; M(2, 3) = d;
  M(3, 2) = -1.0F;
  multf(mat, m, MAT_FLAG_PERSPECTIVE);
}

void ortho(Matrix& mat, float left, float right, float bottom, float top, float nearval, float farval) {
  float m[16] = {};
  auto M = [&m](int row, int col) -> float& { return m[col * 4 + row]; };
  M(0, 0) = 2.0F / (right - left);
  M(0, 3) = -(right + left) / (right - left);
  M(1, 1) = 2.0F / (top - bottom);
  M(1, 3) = -(top + bottom) / (top - bottom);
  M(2, 2) = -2.0F / (farval - nearval);
  M(2, 3) = -(farval + nearval) / (farval - nearval);
  M(3, 3) = 1.0F;
  multf(mat, m, MAT_FLAG_GENERAL_SCALE | MAT_FLAG_TRANSLATION);
}

const char* matrixFlagName(unsigned bit) {
    switch (bit) {
        case MAT_FLAG_GENERAL: return "GENERAL";
        case MAT_FLAG_ROTATION: return "ROTATION";
        case MAT_FLAG_TRANSLATION: return "TRANSLATION";
        case MAT_FLAG_UNIFORM_SCALE: return "UNIFORM_SCALE";
        case MAT_FLAG_GENERAL_SCALE: return "GENERAL_SCALE";
        case MAT_FLAG_GENERAL_3D: return "GENERAL_3D";
        case MAT_FLAG_PERSPECTIVE: return "PERSPECTIVE";
        default: return nullptr;
    }
}

// Unit columns, the second not orthogonal to the first, z untouched: analyse_from_scratch's 2D case finds no
// scale (both lengths within 1e-6 of 1) and a non-zero dot product, MAT_FLAG_GENERAL_3D alone.
const float kGeneral3dMatrix[16] = {1, 0, 0, 0, 0.6f, 0.8f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix replay(const ModelviewCalls& chain) {
    if (chain.matrix) return analyse(chain.matrix->data());  // glLoadMatrixf, analysed from scratch at the draw
    Matrix mat = identityMatrix();
    mat.flags = chain.flags & kReplayableFlags;
    setIdentity(mat);
    for (const MatrixCall& c : chain.calls) {
        const auto& a = c.args;
        switch (c.kind) {
            case MatrixCall::Kind::Translate: translate(mat, a[0], a[1], a[2]); break;
            case MatrixCall::Kind::Rotate: rotate(mat, a[0], a[1], a[2], a[3]); break;
            case MatrixCall::Kind::Scale: scale(mat, a[0], a[1], a[2]); break;
        }
    }
    validate(mat);
    return mat;
}

}  // namespace lampa::mesa
