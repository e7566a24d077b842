// Bit-exact checks of engine/gl/mesa_math against the real OSMesa (Mesa 22.3, llvmpipe).
// GL returns some of Mesa's CPU-side values directly (glGetFloatv / glGetLightfv); the others
// (inverse, MVP, cos cutoff, normal scale, STATE_LIGHT_HALF_VECTOR, the normalised spot direction)
// are read back exactly by shaders that copy the uniform into an RGBA32F OSMesa buffer.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "gl/mesa_math.h"

namespace mesa = lampa::mesa;

namespace {

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

::testing::AssertionResult sameBits(const float* a, const float* b, int n) {
  for (int i = 0; i < n; i++)
    if (bits(a[i]) != bits(b[i]))
      return ::testing::AssertionFailure() << "element " << i << ": " << a[i] << " (0x" << std::hex << bits(a[i])
                                           << ") vs " << b[i] << " (0x" << bits(b[i]) << std::dec << ")";
  return ::testing::AssertionSuccess();
}

// ---- test matrices ----------------------------------------------------------------------------
void lookAt(float out[16], const float eye[3], const float center[3], const float up[3]) {
  // gluLookAt-style rigid view, in float (any float construction will do: it is only an input).
  float f[3] = {center[0] - eye[0], center[1] - eye[1], center[2] - eye[2]};
  mesa::normalize3(f);
  float s[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  mesa::normalize3(s);
  float u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
  const float m[16] = {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, 0, 0, 0, 1};
  std::memcpy(out, m, sizeof m);
  out[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
  out[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
  out[14] = (f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
}

struct NamedMatrix {
  std::string name;
  float m[16];
};

std::vector<NamedMatrix> modelviews() {
  std::vector<NamedMatrix> v;
  auto add = [&](const std::string& n, const float* m) {
    NamedMatrix x;
    x.name = n;
    std::memcpy(x.m, m, sizeof x.m);
    v.push_back(x);
  };
  const float ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  add("identity", ident);
  const float trans[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.3f, -1.7f, -5.25f, 1};
  add("translation", trans);
  float view[16], view2[16];
  const float eye[3] = {3.1f, 2.3f, 5.7f}, ctr[3] = {0.2f, -0.1f, 0.05f}, up[3] = {0, 1, 0};
  lookAt(view, eye, ctr, up);
  add("lookat", view);
  const float eye2[3] = {-4.0f, 6.5f, -2.25f}, ctr2[3] = {0.7f, 0.3f, 0.1f};
  lookAt(view2, eye2, ctr2, up);
  add("lookat2", view2);
  const float level[3] = {0, 1.5f, 6}, levelc[3] = {0, 1.5f, 0};
  float viewLevel[16];
  lookAt(viewLevel, level, levelc, up);
  add("lookat_level", viewLevel);
  // model matrices: rotation about an axis + translation, optionally scaled
  const float c = std::cos(0.7f), s = std::sin(0.7f);
  const float rot[16] = {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0.5f, 0.25f, -1.0f, 1};
  float tmp[16];
  mesa::matmul4(tmp, view, rot);
  add("lookat*rigid_model", tmp);
  const float uni[16] = {2.5f * c, 0, -2.5f * s, 0, 0, 2.5f, 0, 0, 2.5f * s, 0, 2.5f * c, 0, 0.5f, 0.25f, -1.0f, 1};
  mesa::matmul4(tmp, view, uni);
  add("lookat*uniform_scale_model", tmp);
  const float nonuni[16] = {2 * c, 0, -2 * s, 0, 0, 0.5f, 0, 0, 3 * s, 0, 3 * c, 0, 0.5f, 0.25f, -1.0f, 1};
  mesa::matmul4(tmp, view, nonuni);
  add("lookat*nonuniform_scale_model", tmp);
  const float mirror[16] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  mesa::matmul4(tmp, view, mirror);
  add("lookat*mirror", tmp);
  const float scaleOnly[16] = {0.5f, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 1, 2, 3, 1};
  add("scale_translate", scaleOnly);
  const float uscale[16] = {1.5f, 0, 0, 0, 0, 1.5f, 0, 0, 0, 0, 1.5f, 0, 0, 0, -4, 1};
  add("uniform_scale_translate", uscale);
  const float rot2d[16] = {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0.1f, 0.2f, 0, 1};
  add("rotation_2d", rot2d);
  const float shear[16] = {1, 0.3f, 0.1f, 0, 0.2f, 1, 0, 0, 0, 0.4f, 1, 0, 1, 2, -3, 1};
  add("shear", shear);
  const float general[16] = {0.9f, 0.1f, 0.2f, 0.01f, -0.3f, 1.1f, 0.05f, 0.02f, 0.2f, -0.1f, 0.8f, 0.03f,
                             0.4f, 0.5f, -2.0f, 1.1f};
  add("general", general);
  return v;
}

// ---- OSMesa fixture ----------------------------------------------------------------------------
class MesaMath : public ::testing::Test {
 protected:
  static constexpr int W = 4, H = 1;
  OSMesaContext ctx_ = nullptr;
  std::vector<float> buf_;

  void SetUp() override {
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 2, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    ASSERT_NE(ctx_, nullptr);
    buf_.assign(W * H * 4, 0.0f);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buf_.data(), GL_FLOAT, W, H));
    glViewport(0, 0, W, H);
  }
  void TearDown() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

  // Draw a full-viewport quad; pixel x (0..3) of the result lands in out[x*4 .. x*4+3].
  void drawQuad(float out[16]) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glFinish();
    std::memcpy(out, buf_.data(), 16 * sizeof(float));
  }

  GLuint glslProgram(const char* fsBody) {
    const char* vs = "#version 120\nvoid main() { gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0); }\n";
    std::string fs = std::string("#version 120\nvoid main() {\n int x = int(gl_FragCoord.x);\n") + fsBody + "}\n";
    const char* fss = fs.c_str();
    GLuint v = glCreateShader(GL_VERTEX_SHADER), f = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(v, 1, &vs, nullptr);
    glShaderSource(f, 1, &fss, nullptr);
    glCompileShader(v);
    glCompileShader(f);
    GLint ok = 0;
    glGetShaderiv(f, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2000];
      glGetShaderInfoLog(f, sizeof log, nullptr, log);
      ADD_FAILURE() << log;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    EXPECT_TRUE(ok);
    return p;
  }

  // ARB vertex program that passes 4 state vectors through texcoords/colors is overkill: an ARB
  // fragment program writes PARAM `param` to every pixel.
  bool arbFragmentProgram(const std::string& param) {
    std::string src = "!!ARBfp1.0\nPARAM p = " + param + ";\nMOV result.color, p;\nEND\n";
    GLuint id;
    glGenProgramsARB(1, &id);
    glBindProgramARB(GL_FRAGMENT_PROGRAM_ARB, id);
    glProgramStringARB(GL_FRAGMENT_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, (GLsizei)src.size(), src.c_str());
    if (glGetError() != GL_NO_ERROR) {
      ADD_FAILURE() << "ARB program error: " << (const char*)glGetString(GL_PROGRAM_ERROR_STRING_ARB);
      return false;
    }
    glEnable(GL_FRAGMENT_PROGRAM_ARB);
    return true;
  }
};

TEST(MesaMathPure, AnalysisTypes) {
  for (const auto& nm : modelviews()) {
    mesa::Matrix m = mesa::analyse(nm.m);
    SCOPED_TRACE(nm.name);
    printf("%-32s type %d flags 0x%03x inverse %s\n", nm.name.c_str(), m.type, m.flags, mesa::inverseKind(m));
    const std::string kind = mesa::inverseKind(m);
    if (nm.name == "identity") {
      EXPECT_EQ(m.type, mesa::MATRIX_IDENTITY);
    } else if (nm.name == "translation" || nm.name == "lookat_level") {
      EXPECT_EQ(kind, "3d_no_rot");  // axis-aligned: no rotation entries at all
      EXPECT_TRUE(mesa::isLengthPreserving(m));
    } else if (nm.name == "lookat" || nm.name == "lookat2" || nm.name == "lookat*rigid_model") {
      EXPECT_EQ(kind, "3d_rotation");  // exact transpose
      EXPECT_TRUE(mesa::isLengthPreserving(m));
    } else if (nm.name == "lookat*nonuniform_scale_model" || nm.name == "lookat*mirror" || nm.name == "shear") {
      EXPECT_EQ(kind, "3d_general");  // cofactors; a mirror fails cross(c0,c1) == c2
      EXPECT_FALSE(mesa::isLengthPreserving(m));
    } else if (nm.name == "general") {
      EXPECT_EQ(kind, "general");
    }
  }
  EXPECT_EQ(mesa::cosCutoff(180.0f), 0.0f);
  EXPECT_EQ(mesa::cosCutoff(0.0f), 1.0f);
}

TEST_F(MesaMath, MultMatrixAndGetModelview) {
  const auto mvs = modelviews();
  for (const auto& a : mvs)
    for (const auto& b : mvs) {
      glMatrixMode(GL_MODELVIEW);
      glLoadMatrixf(a.m);
      glMultMatrixf(b.m);
      float got[16], want[16];
      glGetFloatv(GL_MODELVIEW_MATRIX, got);
      mesa::Matrix mat = mesa::analyse(a.m);
      mesa::glMultMatrixf(mat, b.m);
      std::memcpy(want, mat.m, sizeof want);
      EXPECT_TRUE(sameBits(got, want, 16)) << a.name << " * " << b.name;
    }
}

TEST_F(MesaMath, LightPositionAndSpotDirection) {
  const float positions[][4] = {{1, 2, 3, 1}, {-0.3f, 0.8f, 0.52f, 0}, {4.5f, 7.25f, -1.5f, 1}, {0, 0, 1, 0},
                                {2, -1, 0.5f, 2}};
  const float dirs[][3] = {{0, -1, 0}, {-0.3f, -0.9f, 0.1f}, {1, 2, -3}};
  for (const auto& nm : modelviews()) {
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(nm.m);
    mesa::Matrix mv = mesa::analyse(nm.m);
    for (const auto& p : positions) {
      glLightfv(GL_LIGHT0, GL_POSITION, p);
      float got[4];
      glGetLightfv(GL_LIGHT0, GL_POSITION, got);
      mesa::LightSource l = mesa::defaultLight();
      mesa::setPosition(l, mv, p);
      EXPECT_TRUE(sameBits(got, l.eyePosition, 4)) << nm.name;
    }
    for (const auto& d : dirs) {
      glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
      float got[3];
      glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, got);
      mesa::LightSource l = mesa::defaultLight();
      mesa::setSpotDirection(l, mv, d);
      EXPECT_TRUE(sameBits(got, l.spotDirection, 3)) << nm.name;
    }
  }
}

// Inverse (state.matrix.modelview.inverse), MVP, cos cutoff, GLSL half vector, normal scale.
TEST_F(MesaMath, GlslBuiltinUniforms) {
  GLuint inv = glslProgram(" gl_FragColor = gl_ModelViewMatrixInverse[x];\n");
  GLuint mvp = glslProgram(" gl_FragColor = gl_ModelViewProjectionMatrix[x];\n");
  GLuint misc = glslProgram(
      " if (x == 0) gl_FragColor = gl_LightSource[0].halfVector;\n"
      " else if (x == 1) gl_FragColor = vec4(gl_LightSource[0].spotCosCutoff, gl_NormalScale, 0.0, 0.0);\n"
      " else gl_FragColor = gl_LightSource[0].position;\n");
  const float cutoffs[] = {0.0f, 12.5f, 30.0f, 45.0f, 60.0f, 89.9f, 90.0f, 180.0f};
  const float proj[16] = {1.2f, 0, 0, 0, 0, 1.6f, 0, 0, 0, 0, -1.002f, -1, 0, 0, -0.2002f, 0};
  for (const auto& nm : modelviews()) {
    SCOPED_TRACE(nm.name);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(nm.m);
    mesa::Matrix mv = mesa::analyse(nm.m);
    mesa::Matrix p = mesa::analyse(proj);
    float got[16];
    glUseProgram(inv);
    drawQuad(got);
    EXPECT_TRUE(sameBits(got, mv.inv, 16)) << "inverse, kind " << mesa::inverseKind(mv);
    glUseProgram(mvp);
    drawQuad(got);
    mesa::Matrix mvpm = mesa::modelProject(p, mv);
    EXPECT_TRUE(sameBits(got, mvpm.m, 16)) << "mvp";

    glUseProgram(misc);
    const float pos[4] = {-0.3f, 0.8f, 0.52f, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    mesa::LightSource l = mesa::defaultLight();
    mesa::setPosition(l, mv, pos);
    for (float c : cutoffs) {
      glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c);
      mesa::setSpotCutoff(l, c);
      drawQuad(got);
      EXPECT_TRUE(sameBits(got + 0, l.glslHalfVector, 4)) << "halfVector";
      EXPECT_EQ(bits(got[4]), bits(l.cosCutoff)) << "cutoff " << c;
      EXPECT_TRUE(sameBits(got + 8, l.eyePosition, 4));
      // gl_NormalScale is STATE_NORMAL_SCALE_EYESPACE; lighting is off, so no eye-coord needs.
      mesa::LightingKey key;
      key.lightingEnabled = false;
      EXPECT_EQ(bits(got[5]), bits(mesa::computeSpace(key, mv).normalScaleEyespace)) << "normal scale";
    }
  }
  glUseProgram(0);
}

// End to end through the fixed-function program: one directional light, diffuse 1, no ambient,
// no emission, so the lit colour's red channel is exactly N.L = (n.z*l.z + n.y*l.y) + n.x*l.x with
// l = STATE_LIGHT_POSITION_NORMALIZED and n the raw normal (object space: rigid modelview) or the
// normal through the inverse-transpose rows (eye space: a modelview that does not preserve lengths).
// Optionally with a spot light (cutoff 90, exponent 0: forces eye space, factor 1 inside the cone).
TEST_F(MesaMath, FixedFunctionDiffuseMatchesDerivedConstants) {
  const float zero[4] = {0, 0, 0, 1}, one[4] = {1, 1, 1, 1};
  const float normals[][3] = {{0.2f, 0.9f, 0.3f}, {-0.35f, 0.55f, 0.75f}, {0.6f, 0.1f, 0.7f}};
  const float lightPos[][4] = {{-0.3f, 0.8f, 0.52f, 0}, {0.41f, 0.33f, 0.85f, 0}};
  int checked = 0;
  for (const auto& nm : modelviews()) {
    for (int spot = 0; spot < 2; spot++)
      for (const auto& lp : lightPos)
        for (const auto& n : normals) {
          SCOPED_TRACE(nm.name + (spot ? " spot" : ""));
          glMatrixMode(GL_PROJECTION);
          glLoadIdentity();
          glMatrixMode(GL_MODELVIEW);
          glLoadMatrixf(nm.m);
          mesa::Matrix mv = mesa::analyse(nm.m);
          mesa::LightSource l = mesa::defaultLight();
          glLightfv(GL_LIGHT0, GL_POSITION, lp);
          mesa::setPosition(l, mv, lp);
          if (l.positional()) continue;  // a projective modelview turns w=0 into a positional light
          // spot direction opposite the light direction so the surface is inside the cone
          const float sd[3] = {-lp[0], -lp[1], -lp[2]};
          glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, sd);
          mesa::setSpotDirection(l, mv, sd);
          glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, spot ? 90.0f : 180.0f);
          mesa::setSpotCutoff(l, spot ? 90.0f : 180.0f);
          glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
          glLightfv(GL_LIGHT0, GL_DIFFUSE, one);
          glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
          glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
          glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
          glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, one);
          glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
          glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
          glEnable(GL_LIGHTING);
          glEnable(GL_LIGHT0);
          glPointSize(8);

          mesa::LightingKey key;
          key.anySpot = spot != 0;
          const mesa::Space sp = mesa::computeSpace(key, mv);
          const mesa::LightDerived d = mesa::deriveLight(l, mv, sp, false);
          float ne[3];
          if (sp.needEyeCoords) {  // DP3 with rows of the inverse transpose (= columns of inv), z first
            for (int r = 0; r < 3; r++) {
              const float* row = mv.inv + 4 * r;
              ne[r] = n[2] * row[2] + n[1] * row[1] + n[0] * row[0];
            }
          } else {
            ne[0] = n[0], ne[1] = n[1], ne[2] = n[2];
          }
          const float* L = d.positionNormalized;
          const float ndotl = ne[2] * L[2] + ne[1] * L[1] + ne[0] * L[0];
          if (!(ndotl > 0.01f && ndotl < 0.99f)) continue;

          // a point whose eye position is (0,0,-0.5): inside the identity-projection clip volume
          const float eyeP[4] = {0, 0, -0.5f, 1};
          float objP[4];
          mesa::transformPoint(objP, mv.inv, eyeP);
          glClear(GL_COLOR_BUFFER_BIT);
          glBegin(GL_POINTS);
          glNormal3fv(n);
          glVertex4fv(objP);
          glEnd();
          glFinish();
          glDisable(GL_LIGHTING);
          EXPECT_EQ(bits(buf_[1 * 4 + 0]), bits(ndotl))
              << "got " << buf_[4] << " want " << ndotl << " eye coords " << sp.needEyeCoords;
          checked++;
        }
  }
  EXPECT_GT(checked, 40);
}

}  // namespace

// ---- A modelview built by calls (LAMPA_fixed_function node "modelview", mesa_matrix_ops.h replay) ----------

#include "gl/mesa_matrix_ops.h"
#include "reference/gl_draw_sequence.h"

namespace {

// Mesa's inverse of the current modelview, read through glClipPlane (it transforms the plane by that inverse:
// _mesa_ClipPlane, which also runs the analysis a draw would): plane e_j comes back as row j of inv^T... as
// Mesa's _mesa_transform_vector writes it, compared entry by entry with mesa::Matrix::inv the same way.
void readInverse(float out[16]) {
  for (int j = 0; j < 4; ++j) {
    GLdouble e[4] = {0, 0, 0, 0}, got[4];
    e[j] = 1;
    glClipPlane(GL_CLIP_PLANE0, e);
    glGetClipPlane(GL_CLIP_PLANE0, got);
    for (int i = 0; i < 4; ++i) out[j * 4 + i] = float(got[i]);
  }
}
// The same read of a replica matrix: _mesa_transform_vector(u, v, m): u[i] = v0 m[4i] + v1 m[4i+1] + ...
void inverseRows(float out[16], const mesa::Matrix& m) {
  for (int j = 0; j < 4; ++j) {
    const float v[4] = {j == 0 ? 1.0f : 0.0f, j == 1 ? 1.0f : 0.0f, j == 2 ? 1.0f : 0.0f, j == 3 ? 1.0f : 0.0f};
    for (int i = 0; i < 4; ++i)  // the additions of _mesa_transform_vector (so that -0 reads as Mesa's)
      out[j * 4 + i] = v[0] * m.inv[4 * i] + v[1] * m.inv[4 * i + 1] + v[2] * m.inv[4 * i + 2] + v[3] * m.inv[4 * i + 3];
  }
}

struct RealGl {  // the entry points gl_draw_sequence.h's modelviewFlags calls, on this OSMesa context
  void LoadMatrixf(const GLfloat* m) { glLoadMatrixf(m); }
  void ClipPlane(GLenum p, const GLdouble* e) { glClipPlane(p, e); }
  void Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { glRotatef(a, x, y, z); }
  void Translatef(GLfloat x, GLfloat y, GLfloat z) { glTranslatef(x, y, z); }
  void Scalef(GLfloat x, GLfloat y, GLfloat z) { glScalef(x, y, z); }
  void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { glFrustum(l, r, b, t, n, f); }
  void MultMatrixf(const GLfloat* m) { glMultMatrixf(m); }
};

// A program's glLoadIdentity keeps the flags of the matrix before it; then glTranslate/glRotate/glScale. Real
// Mesa (this context) builds the program's matrix; the reference's sequence (modelviewFlags: the kept flags
// recreated, glLoadIdentity, the calls) and the replica's replay must hold the very same inverse, bit for bit.
// For a uniform scale and a rotation the inverse routine is not the one a glLoadMatrixf of the same values gets
// (the reason the calls are carried; beats' ball: invert_matrix_3d's uniform-scale path against its general one).
TEST_F(MesaMath, ModelviewCallsReplayTheProgramsInverse) {
  using Call = mesa::MatrixCall;
  // xscreensaver beats' modelview of one ball (frame 1, call 10233), and a chain with an oblique rotation.
  const std::vector<std::vector<Call>> chains = {
      {{Call::Kind::Translate, {-0.0f, -0.0f, -30, 0}}, {Call::Kind::Scale, {0.71f, 0.71f, 0.71f, 0}},
       {Call::Kind::Scale, {1, 1, 1, 0}}, {Call::Kind::Scale, {1.1f, 1.1f, 1.1f, 0}},
       {Call::Kind::Rotate, {-3578.628f, 0, 0, 1}}, {Call::Kind::Translate, {0, 5, 0, 0}},
       {Call::Kind::Translate, {0, 0, -5.517242f, 0}}},
      {{Call::Kind::Translate, {30, 60, -5, 0}}, {Call::Kind::Scale, {1.1f, 1.1f, 1.1f, 0}},
       {Call::Kind::Rotate, {-137.979f, 0, 0, 1}}, {Call::Kind::Translate, {0, 5, 0, 0}},
       {Call::Kind::Rotate, {33.3f, 0.2f, 0.3f, 1.0f}}}};
  struct History {
    const char* name;
    void (*before)();  // what the program did before its glLoadIdentity
  };
  const History histories[] = {
      {"none (a new context's)", [] {}},
      {"a loaded matrix", [] { glLoadMatrixf(std::array<float, 16>{2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}.data()); glLoadIdentity(); }},
      {"rotation and general scale", [] { glLoadIdentity(); glRotatef(20, 0.3f, 0.5f, 1); glScalef(1, 1.3f, 0.9f); }},
      {"a loaded shear, analysed", [] { glLoadMatrixf(mesa::kGeneral3dMatrix); GLdouble z[4] = {0, 0, 0, 0}; glClipPlane(GL_CLIP_PLANE1, z); glTranslatef(1, 2, 3); }},
      {"a multiplied matrix", [] { glLoadIdentity(); glMultMatrixf(std::array<float, 16>{1, 0.1f, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}.data()); }},
      {"a frustum", [] { glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10); }},
  };
  // The replica follows the same history to know the flags glLoadIdentity keeps (as the importer does).
  const auto replicaFlags = [](int h) {
    mesa::Matrix m = mesa::identityMatrix();
    switch (h) {
      case 0: break;
      case 1: mesa::loadf(m, std::array<float, 16>{2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}.data()); break;
      case 2: mesa::setIdentity(m); mesa::rotate(m, 20, 0.3f, 0.5f, 1); mesa::scale(m, 1, 1.3f, 0.9f); break;
      case 3: mesa::loadf(m, mesa::kGeneral3dMatrix); mesa::validate(m); mesa::translate(m, 1, 2, 3); break;
      case 4: mesa::setIdentity(m); mesa::glMultMatrixf(m, std::array<float, 16>{1, 0.1f, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}.data()); break;
      case 5: mesa::setIdentity(m); mesa::frustum(m, -1, 1, -1, 1, 1, 10); break;
    }
    mesa::setIdentity(m);
    return m.flags;
  };
  int loadDiffers = 0;
  for (const std::vector<Call>& calls : chains)
  for (int h = 0; h < 6; ++h) {
    SCOPED_TRACE(histories[h].name);
    glMatrixMode(GL_MODELVIEW);
    RealGl gl;
    lampa::reference::sequence::modelviewFlags(gl, 0);  // an identity without flags: the history's start
    glLoadIdentity();
    histories[h].before();
    glLoadIdentity();
    lampa::reference::sequence::matrixCalls(gl, calls);
    float program[16], programM[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, programM);
    readInverse(program);
    const mesa::ModelviewCalls chain{replicaFlags(h), calls};
    EXPECT_EQ(chain.flags & ~mesa::kReplayableFlags, 0u);
    const mesa::Matrix replayed = mesa::replay(chain);
    float replica[16];
    inverseRows(replica, replayed);
    EXPECT_TRUE(sameBits(programM, replayed.m, 16));
    EXPECT_TRUE(sameBits(program, replica, 16)) << "the replica's replay";
    if (getenv("LAMPA_DEBUG_FLAGS"))
      for (unsigned f = 0; f < 0x80; ++f) {
        if ((f & mesa::kReplayableFlags) != f) continue;
        float r2[16];
        inverseRows(r2, mesa::replay(mesa::ModelviewCalls{f, calls}));
        if (sameBits(program, r2, 16)) printf("history %d: flags 0x%x reproduce (replica thought 0x%x)\n", h, f, chain.flags);
      }
    // The reference's sequence on real Mesa, after some unrelated matrix of its own.
    glLoadMatrixf(std::array<float, 16>{1, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1}.data());
    lampa::reference::sequence::modelviewFlags(gl, chain.flags);
    glLoadIdentity();
    lampa::reference::sequence::matrixCalls(gl, calls);
    float reference[16];
    readInverse(reference);
    EXPECT_TRUE(sameBits(program, reference, 16)) << "the reference's sequence";
    // What a glLoadMatrixf of the program's values gets: another inverse routine (the bits may agree where the
    // routines' arithmetic happens to) -- which the node's matrix alone would give.
    const mesa::Matrix loaded = mesa::analyse(programM);
    loadDiffers += std::string(mesa::inverseKind(loaded)) != mesa::inverseKind(replayed) ||
                   std::memcmp(loaded.inv, replayed.inv, sizeof loaded.inv) != 0;
  }
  EXPECT_GT(loadDiffers, 0) << "no history where the calls matter: the test proves nothing";
}

}  // namespace
