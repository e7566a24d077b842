// Numerical replica of the CPU-side float math Mesa 22.3 (Debian 12's OSMesa) uses to build the
// constants of its fixed-function vertex program: matrix analysis and inverses (math/m_matrix.c,
// util_invert_mat4x4), the vector macros (main/macros.h, math/m_matrix.h), light state
// (main/light.c) and the program state variables (program/prog_statevars.c).
//
// Every function performs the same float operations in the same order as the Mesa code it names,
// so the results are bit-identical to what OSMesa holds. The project compiles with
// -ffp-contract=off; do not compile this file with FMA contraction or -ffast-math.
//
// Conventions: matrices are column-major float[16] (element (row r, col c) at m[c*4 + r]), like GL.
#pragma once

#include <cstdint>

#include "gl/gl_state.h"  // isSpotlight, kSpotCutoffOff: the one "is a spotlight" rule

namespace lampa::mesa {

// GLmatrixtype (m_matrix.h), in Mesa's order: it indexes the inverse dispatch table.
enum MatrixType : int {
  MATRIX_GENERAL = 0,
  MATRIX_IDENTITY = 1,
  MATRIX_3D_NO_ROT = 2,
  MATRIX_PERSPECTIVE = 3,
  MATRIX_2D = 4,
  MATRIX_2D_NO_ROT = 5,
  MATRIX_3D = 6,
};

// MAT_FLAG_* / MAT_DIRTY_* (m_matrix.c).
enum : unsigned {
  MAT_FLAG_IDENTITY = 0u,
  MAT_FLAG_GENERAL = 0x1u,
  MAT_FLAG_ROTATION = 0x2u,
  MAT_FLAG_TRANSLATION = 0x4u,
  MAT_FLAG_UNIFORM_SCALE = 0x8u,
  MAT_FLAG_GENERAL_SCALE = 0x10u,
  MAT_FLAG_GENERAL_3D = 0x20u,
  MAT_FLAG_PERSPECTIVE = 0x40u,
  MAT_FLAG_SINGULAR = 0x80u,
  MAT_DIRTY_TYPE = 0x100u,
  MAT_DIRTY_FLAGS = 0x200u,
  MAT_DIRTY_INVERSE = 0x400u,
  MAT_DIRTY = MAT_DIRTY_TYPE | MAT_DIRTY_FLAGS | MAT_DIRTY_INVERSE,
};

// Mesa's GLmatrix: the matrix, its inverse, its type and flags.
struct Matrix {
  float m[16];
  float inv[16];
  int type;
  unsigned flags;
};

// ---- m_matrix.c ---------------------------------------------------------------------------------

// matmul4(): product = a * b, full 4x4. product may alias a, not b.
void matmul4(float product[16], const float a[16], const float b[16]);
// matmul34(): product = a * b for matrices whose bottom row is (0,0,0,1). product may alias a.
void matmul34(float product[16], const float a[16], const float b[16]);
// util_invert_mat4x4() (22.3's invert_matrix_general): Gaussian elimination with partial pivoting.
// Returns false if singular (out is then partially written, as in Mesa).
bool invertGeneral(float out[16], const float m[16]);

// _math_matrix_ctr(): identity, type IDENTITY, flags 0.
Matrix identityMatrix();
// _math_matrix_loadf() (glLoadMatrixf): copies m, flags = GENERAL | DIRTY. Not yet analysed.
void loadf(Matrix& mat, const float m[16]);
// _math_matrix_mul_floats() (the work of glMultMatrixf): mat.m = mat.m * m with matmul4,
// flags |= GENERAL | DIRTY.
void mulFloats(Matrix& mat, const float m[16]);
// _mesa_MultMatrixf's wrapper (matrix_mult in main/matrix.c): an exact identity is skipped, else mulFloats.
// Returns whether it multiplied (a skipped identity leaves the matrix and its flags as they were).
bool glMultMatrixf(Matrix& mat, const float m[16]);
// matrix_multf() (m_matrix.c): mat.flags |= flags | DIRTY_TYPE | DIRTY_INVERSE, then mat.m = mat.m * m with
// matmul34 when the flags stay within MAT_FLAGS_3D, else matmul4. What glRotate/glFrustum/glOrtho end in.
void multf(Matrix& mat, const float m[16], unsigned flags);
// _math_matrix_set_identity() (glLoadIdentity): m and inv identity, type IDENTITY, dirty bits cleared.
void setIdentity(Matrix& mat);
// _math_matrix_mul_matrix(): dest = a * b; flags = a|b|DIRTY_TYPE|DIRTY_INVERSE; matmul34 when both
// flag sets are within MAT_FLAGS_3D, else matmul4. dest may alias a.
void mulMatrix(Matrix& dest, const Matrix& a, const Matrix& b);
// _math_matrix_analyse(): recompute type/flags (analyse_from_scratch when MAT_DIRTY_FLAGS, else
// analyse_from_flags), then the inverse through inv_mat_tab, then clear the dirty bits.
void validate(Matrix& mat);
// glLoadMatrixf(m) followed by validation at draw time: m, inv, type and flags as Mesa holds them.
Matrix analyse(const float m[16]);

// _math_matrix_is_length_preserving(): only rotation/translation flags.
bool isLengthPreserving(const Matrix& mat);
// _math_matrix_is_general_scale().
bool isGeneralScale(const Matrix& mat);
// _math_matrix_has_rotation(): any of GENERAL | ROTATION | GENERAL_3D | PERSPECTIVE.
bool hasRotation(const Matrix& mat);

// Which inverse function inv_mat_tab (and invert_matrix_3d's own dispatch) runs for this validated
// matrix: "general", "identity", "3d_no_rot", "2d_no_rot", "3d_general", "3d_uniform_scale",
// "3d_rotation", "3d_translation". For tests and reports.
const char* inverseKind(const Matrix& mat);

// copy_matrix() as used by STATE_*_MATRIX: the 4 rows of m, row-major (out[r*4+c] = m[c*4+r]).
void matrixRows(float out[16], const float m[16]);
// copy_matrix_transposed() as used by STATE_*_MATRIX_INVTRANS / _TRANSPOSE: rows of m^T, i.e. a plain copy.
void matrixRowsTransposed(float out[16], const float m[16]);

// ---- macros.h / m_matrix.h ----------------------------------------------------------------------

// DOT3: a0*b0 + a1*b1 + a2*b2, left to right.
inline float dot3(const float a[3], const float b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
// LEN_SQUARED_3FV = DOT3(v, v).
inline float lenSquared3(const float v[3]) { return dot3(v, v); }
// NORMALIZE_3FV: len = DOT3(v,v); if (len != 0) { len = 1.0f / sqrtf(len); v *= len; }.
// (INV_SQRTF of older Mesa was the same 1.0F / sqrt; 22.3's macros.h writes 1.0f / sqrtf.)
void normalize3(float v[3]);
// TRANSFORM_POINT: q[i] = m[i]*p0 + m[4+i]*p1 + m[8+i]*p2 + m[12+i]*p3 (column vector, M * p).
void transformPoint(float q[4], const float m[16], const float p[4]);
// TRANSFORM_NORMAL: row vector times matrix, to[i] = n0*m[4i] + n1*m[4i+1] + n2*m[4i+2].
void transformNormal(float to[3], const float n[3], const float m[16]);
// TRANSFORM_DIRECTION: upper 3x3 times column vector, to[i] = d0*m[i] + d1*m[4+i] + d2*m[8+i].
void transformDirection(float to[3], const float d[3], const float m[16]);

// ---- light.c ------------------------------------------------------------------------------------

// do_light(GL_SPOT_CUTOFF): _CosCutoff = cosf((float)(cutoff * M_PI / 180.0)), clamped at 0
// (so 180 gives 0, not -1). The product and division are in double.
float cosCutoff(float degrees);

// What glLightfv stores (gl_light_uniforms), given the modelview current at the glLight* call.
struct LightSource {
  float eyePosition[4];       // GL_POSITION: TRANSFORM_POINT(modelview.m, p) (glGetLightfv returns it)
  float spotDirection[3];     // GL_SPOT_DIRECTION: TRANSFORM_DIRECTION(dir, modelview.m) (eye space)
  float spotCutoff = kSpotCutoffOff;  // degrees, as given
  float cosCutoff = 0.0f;     // _CosCutoff
  float spotExponent = 0.0f;
  float glslHalfVector[4];    // _HalfVector (GLSL gl_LightSource[].halfVector): normalize(normalize(EyePos)+(0,0,1))
  bool positional() const { return eyePosition[3] != 0.0f; }  // LIGHT_POSITIONAL
  bool spot() const { return isSpotlight(spotCutoff); }        // LIGHT_SPOT
};
// Mesa's defaults (init_light): GlLight's position (0,0,1,0), direction (0,0,-1), cutoff 180, exponent 0.
LightSource defaultLight();
// glLightfv(GL_POSITION, p) with the given modelview (only .m is used).
void setPosition(LightSource& l, const Matrix& modelview, const float p[4]);
// glLightfv(GL_SPOT_DIRECTION, d) with the given modelview (only .m is used).
void setSpotDirection(LightSource& l, const Matrix& modelview, const float d[3]);
// glLightf(GL_SPOT_CUTOFF, c).
void setSpotCutoff(LightSource& l, float degrees);

// Inputs of _mesa_update_lighting() / _mesa_update_tnl_spaces().
struct LightingKey {
  bool lightingEnabled = true;
  bool anyPositional = false;      // some enabled light has EyePosition.w != 0
  bool anySpot = false;            // some enabled light has cutoff != 180
  bool separateSpecular = false;   // GL_SEPARATE_SPECULAR_COLOR
  bool localViewer = false;
  bool otherEyeCoordNeeds = false; // eye-linear/sphere-map texgen or point attenuation
};
// ctx->_NeedEyeCoords for the current (validated) modelview.
bool needEyeCoords(const LightingKey& key, const Matrix& modelview);

// State derived per modelview: _EyeZDir and update_modelview_scale().
struct Space {
  bool needEyeCoords;
  float eyeZDir[3];          // (0,0,1) in eye space, else TRANSFORM_NORMAL((0,0,1), mv.m) = (m[2], m[6], m[10])
  float normalScale;         // _ModelViewInvScale (STATE_NORMAL_SCALE .xyz)
  float normalScaleEyespace; // _ModelViewInvScaleEyespace (STATE_NORMAL_SCALE_EYESPACE .x)
};
Space computeSpace(const LightingKey& key, const Matrix& modelview);

// compute_light_positions() for one light, plus the state vars the program reads.
struct LightDerived {
  float position[4];           // _Position = STATE_LIGHT_POSITION (eye or object space; xyz/w if positional)
  float positionNormalized[4]; // STATE_LIGHT_POSITION_NORMALIZED: NORMALIZE_3FV(_Position.xyz), w kept
  float halfVector[4];         // STATE_LIGHT_HALF_VECTOR: normalize(normalize(_Position) + _EyeZDir), w = 1
  float spotDirNormalized[4];  // STATE_LIGHT_SPOT_DIR_NORMALIZED: _NormSpotDirection, w = _CosCutoff
  float vpInfNorm[3];          // _VP_inf_norm (directional lights only; else zero)
  float hInfNorm[3];           // _h_inf_norm (directional, non-local viewer; else zero)
  float vpInfSpotAttenuation;  // _VP_inf_spot_attenuation (directional lights)
};
LightDerived deriveLight(const LightSource& l, const Matrix& modelview, const Space& space, bool localViewer);

// _ModelProjectMatrix as _mesa_update_modelview_project() computes it: both inputs validated first,
// then _math_matrix_mul_matrix(P, MV). STATE_MVP_MATRIX reads its .m (rows via matrixRows).
Matrix modelProject(Matrix& projection, Matrix& modelview);

}  // namespace lampa::mesa
