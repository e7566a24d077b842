// The reference's GL calls as C statements (`lampa export-gl`): CallWriter has GlApi's entry points with GL's
// signatures, so tools/reference/gl_draw_sequence.h runs over it unchanged and each call becomes one line of
// C, in the reference's order. The sequence's marks (reference/gl_marks.h) become the program's functions:
// each block one `static void name(void)`, called where the block began; a block whose body equals an
// earlier one's calls that function again. Pointers are written as the program's static arrays (vertex,
// index and texel data of the scene, the view, world and projection matrices); other values as literals that
// read back exactly (c_text.h). No GL is called.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scene/camera.h"
#include "scene/scene.h"
#include "reference/gl_api.h"
#include "reference/gl_marks.h"

namespace lampa::export_gl {

struct CFunction {
    std::string name;
    std::string comment;  // what the function sets, one or more lines without comment markers
    std::string body;     // statements, each line indented by 4 and ending in '\n'
};

// The program's names of a primitive's arrays ("primitiveK", then _vertices, _indices) and of a texture level's
// ("textureT_levelL"): the calls, the data and load_data name them alike.
std::string primitiveArrayName(int primitive);
// A primitive's TEXCOORD_n set read by a texture unit past 0 (Primitive::texCoordSets): "primitiveK_texcoordN".
std::string texCoordSetName(int primitive, int set);
// The array of a draw's GL primitive order (DrawItem::glIndices: quads or a polygon): "draw3_gl_indices".
std::string drawIndicesName(int draw);
std::string textureLevelArrayName(int texture, int level);

class CallWriter {
public:
    // `scene` and `view` must be the objects the sequence draws (pointers into them are recognised).
    CallWriter(const Scene& scene, const ViewSetup& view, int width, int height);

    // --- GL entry points (GL's signatures), as used by the reference's sequence.
    void Viewport(GLint x, GLint y, GLsizei width, GLsizei height);
    void ClipControl(GLenum origin, GLenum depth);
    void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
    void Clear(GLbitfield mask);
    void ClearDepth(GLclampd depth);
    void Enable(GLenum cap);
    void Disable(GLenum cap);
    void EnableClientState(GLenum array);
    void DisableClientState(GLenum array);
    void DepthFunc(GLenum func);
    void DepthMask(GLboolean flag);
    void AlphaFunc(GLenum func, GLclampf ref);
    void BlendFunc(GLenum sfactor, GLenum dfactor);
    void ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a);
    void LineWidth(GLfloat width);
    void LineStipple(GLint factor, GLushort pattern);
    void Scissor(GLint x, GLint y, GLsizei width, GLsizei height);
    void PolygonOffset(GLfloat factor, GLfloat units);
    void StencilFunc(GLenum func, GLint ref, GLuint mask);
    void StencilOp(GLenum fail, GLenum zfail, GLenum zpass);
    void StencilMask(GLuint mask);
    void ClearStencil(GLint s);
    void DepthRange(GLclampd nearVal, GLclampd farVal);
    void LogicOp(GLenum op);
    void PolygonMode(GLenum face, GLenum mode);
    void Fogi(GLenum pname, GLint param);
    void Fogf(GLenum pname, GLfloat param);
    void Fogfv(GLenum pname, const GLfloat* params);
    void Color4fv(const GLfloat* v);
    void TexGeni(GLenum coord, GLenum pname, GLint param);
    void TexEnvfv(GLenum target, GLenum pname, const GLfloat* params);
    void TexGenfv(GLenum coord, GLenum pname, const GLfloat* params);
    void PointSize(GLfloat size);
    // GL 1.4/2.0 entry points (declared by glext.h under GL_GLEXT_PROTOTYPES, which the program defines;
    // the reference calls them only for LAMPA_fixed_function 1.2 blend states that need them).
    void BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha);
    void BlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha);
    void BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
    void LoadIdentity();
    void MatrixMode(GLenum mode);
    void LoadMatrixf(const GLfloat* m);
    void MultMatrixf(const GLfloat* m);
    void Translatef(GLfloat x, GLfloat y, GLfloat z);
    void Rotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
    void Scalef(GLfloat x, GLfloat y, GLfloat z);
    void Frustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble nearVal, GLdouble farVal);
    void ClipPlane(GLenum plane, const GLdouble* equation);
    void Lightfv(GLenum light, GLenum pname, const GLfloat* params);
    void Lightf(GLenum light, GLenum pname, GLfloat param);
    void LightModelfv(GLenum pname, const GLfloat* params);
    void LightModeli(GLenum pname, GLint param);
    void Materialfv(GLenum face, GLenum pname, const GLfloat* params);
    void Materialf(GLenum face, GLenum pname, GLfloat param);
    void ColorMaterial(GLenum face, GLenum mode);
    void FrontFace(GLenum mode);
    void CullFace(GLenum mode);
    void ShadeModel(GLenum mode);
    void ActiveTexture(GLenum unit);        // GL 1.3 multitexture: GL_TEXTURE0 + n
    void ClientActiveTexture(GLenum unit);
    void MultiTexCoord4f(GLenum unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
    void PushMatrix();
    void PopMatrix();
    void VertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer);
    void NormalPointer(GLenum type, GLsizei stride, const void* pointer);
    void ColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer);
    void TexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer);
    void FogCoordPointer(GLenum type, GLsizei stride, const void* pointer);  // GL 1.4
    void FogCoordf(GLfloat coord);                                          // GL 1.4
    void DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices);
    void Finish();
    void GenTextures(GLsizei n, GLuint* textures);
    void DeleteTextures(GLsizei n, const GLuint* textures);
    void PixelStorei(GLenum pname, GLint param);
    void BindTexture(GLenum target, GLuint texture);
    void CopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width,
                           GLsizei height);
    void TexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height, GLint border,
                    GLenum format, GLenum type, const void* pixels);
    void TexParameteri(GLenum target, GLenum pname, GLint param);
    void TexParameterf(GLenum target, GLenum pname, GLfloat param);
    void TexEnvi(GLenum target, GLenum pname, GLint param);
    // checkGl (reference/gl_api.h): the program's check_gl("what").
    void check(const char* what);

    // --- marks (reference/gl_marks.h)
    void begin(reference::Block block, int index, const std::string& label);
    void end();

    // --- what was written
    const std::vector<CFunction>& functions() const { return functions_; }  // in order of first use
    const std::string& mainBody() const { return main_; }  // function calls and statements outside blocks
    const std::set<int>& primitivesUsed() const { return primitives_; }
    const Scene& scene() const { return scene_; }
    const std::set<int>& drawIndicesUsed() const { return drawIndices_; }  // draws drawn by their glIndices
    const std::set<std::pair<int, int>>& textureLevelsUsed() const { return levels_; }  // (texture, level)
    // Named matrices the statements refer to: (name, comment, the 16 floats, column-major).
    struct NamedMatrix {
        std::string name, comment;
        const float* values = nullptr;
    };
    const std::vector<NamedMatrix>& matricesUsed() const { return matricesUsed_; }
    int textureNameCount() const { return textureNames_; }

private:
    struct Open {
        std::string name, comment, body;
    };
    void line(const std::string& statement);
    std::string floats(const GLfloat* v, int n) const;    // "(const GLfloat[n]){a, b, ...}"
    std::string num(GLfloat v) const;
    std::string matrix(const GLfloat* m);                  // a named array, else a literal
    std::string arrayPointer(const void* p, const char* what, GLsizei stride);
    std::string textureName(GLuint name) const;
    std::string blockName(reference::Block block, int index, const std::string& label) const;
    std::string blockComment(reference::Block block, int index, const std::string& label) const;
    std::string where() const;                             // the innermost open block, for messages

    const Scene& scene_;
    const ViewSetup& view_;
    int width_, height_;
    std::vector<Open> open_;
    std::vector<CFunction> functions_;
    std::set<std::string> names_;
    std::string main_;
    std::set<int> primitives_;
    std::set<int> drawIndices_;
    std::set<std::pair<int, int>> levels_;
    std::vector<NamedMatrix> matrices_;      // every matrix that may be named
    std::vector<NamedMatrix> matricesUsed_;  // those used, in order of first use
    int textureNames_ = 0;
};

// reference::checkGl and the marks, found by argument-dependent lookup from the sequence's templates.
inline void checkGl(CallWriter& gl, const char* what) { gl.check(what); }
inline void beginBlock(CallWriter& gl, reference::Block block, int index, const std::string& label) {
    gl.begin(block, index, label);
}
inline void endBlock(CallWriter& gl) { gl.end(); }

}  // namespace lampa::export_gl
