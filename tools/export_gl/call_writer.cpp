#include "export_gl/call_writer.h"

#include <cstddef>
#include <cstdio>
#include <optional>
#include <cstring>
#include <stdexcept>

#include "io/error.h"
#include "export_gl/c_text.h"
#include "export_gl/gl_names.h"
#include "gl/gl_enums.h"

namespace lampa::export_gl {

using reference::Block;

CallWriter::CallWriter(const Scene& scene, const ViewSetup& view, int width, int height)
    : scene_(scene), view_(view), width_(width), height_(height) {
    // Matrices with a name in the program: the view, the camera's projection, each node block's projection
    // (recognised by value, since the sequence passes copies), and each draw's world matrix (by address).
    matrices_.push_back({"view_matrix", "the camera's view matrix (world -> eye)", &view.view[0][0]});
    matrices_.push_back({"projection_matrix", "the camera's projection (GL clip convention)", &view.projection[0][0]});
    for (size_t k = 0; k < scene.nodeStates.size(); ++k)
        if (scene.nodeStates[k].projection)
            matrices_.push_back({"node_state" + std::to_string(k) + "_projection",
                                 "node state block " + std::to_string(k) + "'s projection (LAMPA_fixed_function 1.1)",
                                 &(*scene.nodeStates[k].projection)[0][0]});
    for (size_t d = 0; d < scene.draws.size(); ++d)
        matrices_.push_back({"draw" + std::to_string(d) + "_world",
                             "draw " + std::to_string(d) + "'s world matrix (node \"" +
                                 commentText(scene.draws[d].nodeName, 60) + "\")",
                             &scene.draws[d].world[0][0]});
}

// ---- text helpers

void CallWriter::line(const std::string& statement) {
    std::string& body = open_.empty() ? main_ : open_.back().body;
    body += "    " + statement + "\n";
}

std::string CallWriter::where() const {
    for (auto it = open_.rbegin(); it != open_.rend(); ++it)
        if (!it->comment.empty()) return scene_.sourcePath + ": " + it->comment.substr(0, it->comment.find('\n'));
    return scene_.sourcePath;
}

std::string CallWriter::num(GLfloat v) const { return floatLiteral(v, where()); }

std::string CallWriter::floats(const GLfloat* v, int n) const {
    std::string s = "(const GLfloat[" + std::to_string(n) + "]){";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + num(v[i]);
    return s + "}";
}

std::string CallWriter::matrix(const GLfloat* m) {
    const NamedMatrix* found = nullptr;
    for (const NamedMatrix& named : matrices_)  // by address first (a draw's world matrix) ...
        if (named.values == m) found = &named;
    if (!found)
        for (const NamedMatrix& named : matrices_)  // ... then by value (copies of the projections)
            if (std::memcmp(named.values, m, 16 * sizeof(float)) == 0) {
                found = &named;
                break;
            }
    if (!found) return floats(m, 16);
    bool listed = false;
    for (const NamedMatrix& used : matricesUsed_) listed = listed || used.name == found->name;
    if (!listed) {
        for (int i = 0; i < 16; ++i) num(found->values[i]);  // refuses a non-finite value here, naming the block
        matricesUsed_.push_back(*found);
    }
    return found->name;
}

std::string CallWriter::arrayPointer(const void* p, const char* what, GLsizei stride) {
    if (stride != GLsizei(sizeof(Vertex)))
        throw std::logic_error(std::string("export-gl: ") + what + " with stride " + std::to_string(stride));
    const auto* byte = static_cast<const unsigned char*>(p);
    for (size_t k = 0; k < scene_.primitives.size(); ++k) {
        const auto& v = scene_.primitives[k].vertices;
        if (v.empty()) continue;
        const auto* first = reinterpret_cast<const unsigned char*>(v.data());
        if (byte < first || byte >= first + sizeof(Vertex)) continue;
        primitives_.insert(int(k));
        const size_t offset = size_t(byte - first);
        const char* field = offset == offsetof(Vertex, position) ? "position"
                            : offset == offsetof(Vertex, normal) ? "normal"
                            : offset == offsetof(Vertex, color)  ? "color"
                            : offset == offsetof(Vertex, uv)     ? "uv"
                            : offset == offsetof(Vertex, fogCoord) ? "fog_coord"
                                                                 : nullptr;
        if (!field) break;
        return primitiveArrayName(int(k)) + "_vertices[0]." + field;
    }
    throw std::logic_error(std::string("export-gl: ") + what + " points into no primitive's vertices");
}

std::string primitiveArrayName(int primitive) { return "primitive" + std::to_string(primitive); }
std::string texCoordSetName(int primitive, int set) { return primitiveArrayName(primitive) + "_texcoord" + std::to_string(set); }
std::string drawIndicesName(int draw) { return "draw" + std::to_string(draw) + "_gl_indices"; }

std::string textureLevelArrayName(int texture, int level) {
    return "texture" + std::to_string(texture) + "_level" + std::to_string(level);
}

std::string CallWriter::textureName(GLuint name) const {
    if (name == 0) return "0";
    if (int(name) > textureNames_) throw std::logic_error("export-gl: texture name " + std::to_string(name));
    return "texture_names[" + std::to_string(name - 1) + "]";
}

// ---- marks

std::string CallWriter::blockName(Block block, int index, const std::string& label) const {
    const std::string i = std::to_string(index);
    const std::string part = identifierPart(label);
    const std::string suffix = part.empty() ? "" : "_" + part;
    switch (block) {
        case Block::Frame: return "begin_frame";
        case Block::LightingState: return index < 0 ? "set_scene_lighting" : "set_node_state" + i + "_lighting";
        case Block::Light: {  // set_scene_light3, set_node_state2_light0
            std::string parent = open_.empty() ? std::string("set") : open_.back().name;
            if (parent.ends_with("_lighting")) parent.resize(parent.size() - 9);
            return parent + "_light" + i;
        }
        case Block::Textures: return "create_textures";
        case Block::Texture: return "create_texture" + i;
        case Block::Draw: return "draw" + i + suffix;
        case Block::Material: return index < 0 ? "set_default_material" : "set_material" + i + suffix;
        case Block::Finish: return "finish_frame";
    }
    return "block";
}

std::string CallWriter::blockComment(Block block, int index, const std::string& label) const {
    const std::string i = std::to_string(index);
    const std::string name = commentText(label);
    switch (block) {
        case Block::Frame:
            return "The frame: viewport, clear, and the state that holds for every draw (no dithering, no\n"
                   "multisampling, no blending, depth test GL_LESS, the vertex, normal and colour arrays).";
        case Block::LightingState:
            return (index < 0 ? std::string("The scene's lighting state")
                              : "Node state block " + i + "'s lighting state (LAMPA_fixed_function 1.1)") +
                   ": projection, the 8 lights\n(positions and spot directions given under the view matrix, so GL "
                   "stores them in eye space),\nthe light model and the lighting switches.";
        case Block::Light: {
            std::string c = "GL_LIGHT" + i;
            const bool sceneState = !open_.empty() && open_.back().name == "set_scene_lighting";
            if (sceneState && size_t(index) < scene_.lightNames.size())
                c += ": light \"" + commentText(scene_.lightNames[size_t(index)]) + "\"";
            return c + ".";
        }
        case Block::Textures:
            return "Every texture object: each mip level lampa builds, given with glTexImage2D (GL generates none).";
        case Block::Texture: {
            std::string c = "Texture " + i;
            if (size_t(index) < scene_.textures.size()) {
                const Texture& t = scene_.textures[size_t(index)];
                c += " " + commentText(t.name) + ": " + std::to_string(t.levels.size()) + " level(s)";
                if (!t.levels.empty())
                    c += ", " + std::to_string(t.levels[0].width) + "x" + std::to_string(t.levels[0].height);
            }
            return c + ".";
        }
        case Block::Draw: {
            std::string c = "Draw " + i + ": node \"" + name + "\"";
            if (size_t(index) < scene_.draws.size()) {
                const DrawItem& d = scene_.draws[size_t(index)];
                if (size_t(d.primitive) < scene_.primitives.size()) {
                    const Primitive& p = scene_.primitives[size_t(d.primitive)];
                    c += ", primitive " + std::to_string(d.primitive) + " (" + std::to_string(p.vertices.size()) +
                         " vertices, " + std::to_string(p.indices.size() / 3) + " triangles)";
                }
                if (d.state >= 0) c += ", node state block " + std::to_string(d.state);
                if (d.mirrored) c += ", mirrored (negative determinant: winding reversed)";
            }
            return c + ":\ncull and front face, two-side, shade model, material, modelview = view * world, texture,\n"
                       "vertex arrays, glDrawElements.";
        }
        case Block::Material:
            return (index < 0 ? std::string("The default material") : "Material " + i + " \"" + name + "\"") +
                   ": front and back, with GL_COLOR_MATERIAL off while it is set\n(glMaterial ignores tracked "
                   "components while it is on), then colour material if the material uses it.";
        case Block::Finish: return "After the last draw: texturing off, glFinish.";
    }
    return "";
}

void CallWriter::begin(Block block, int index, const std::string& label) {
    open_.push_back({blockName(block, index, label), blockComment(block, index, label), std::string()});
}

void CallWriter::end() {
    if (open_.empty()) throw std::logic_error("export-gl: endBlock without beginBlock");
    Open block = std::move(open_.back());
    open_.pop_back();
    std::string name;
    for (const CFunction& f : functions_)  // the same statements as an earlier block: call that function
        if (f.body == block.body) name = f.name;
    if (name.empty()) {
        name = block.name;
        for (int n = 2; names_.count(name); ++n) name = block.name + "_" + std::to_string(n);
        names_.insert(name);
        functions_.push_back({name, block.comment, block.body});
    }
    line(name + "();");
}

// ---- GL entry points

void CallWriter::Viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    line("glViewport(" + std::to_string(x) + ", " + std::to_string(y) + ", " +
         (width == width_ ? std::string("WIDTH") : std::to_string(width)) + ", " +
         (height == height_ ? std::string("HEIGHT") : std::to_string(height)) + ");");
}
void CallWriter::ClipControl(GLenum origin, GLenum depth) {
    // The exported program is a plain GL 1.x program: only GL's default clip control can be written (the
    // reference's gl convention on OSMesa); the reference calls glClipControl with these defaults.
    if (origin != GL_LOWER_LEFT || depth != GL_NEGATIVE_ONE_TO_ONE)
        throw std::logic_error("export-gl: only the gl clip convention can be exported");
    line("/* Clip control: GL's default (lower-left origin, depth -1..1); lampa reference sets the same. */");
}
void CallWriter::ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
    line("glClearColor(" + num(r) + ", " + num(g) + ", " + num(b) + ", " + num(a) + ");");
}
void CallWriter::Clear(GLbitfield mask) { line("glClear(" + clearMaskText(mask) + ");"); }
void CallWriter::ClearDepth(GLclampd depth) { line("glClearDepth(" + num(GLfloat(depth)) + ");"); }
void CallWriter::Enable(GLenum cap) { line("glEnable(" + enumName(cap) + ");"); }
void CallWriter::Disable(GLenum cap) { line("glDisable(" + enumName(cap) + ");"); }
void CallWriter::EnableClientState(GLenum array) { line("glEnableClientState(" + enumName(array) + ");"); }
void CallWriter::DisableClientState(GLenum array) { line("glDisableClientState(" + enumName(array) + ");"); }
void CallWriter::DepthFunc(GLenum func) { line("glDepthFunc(" + enumName(func) + ");"); }
void CallWriter::DepthMask(GLboolean flag) { line("glDepthMask(" + booleanName(flag) + ");"); }
void CallWriter::AlphaFunc(GLenum func, GLclampf ref) {
    line("glAlphaFunc(" + enumName(func) + ", " + num(ref) + ");");
}
void CallWriter::BlendFunc(GLenum sfactor, GLenum dfactor) {
    line("glBlendFunc(" + enumName(sfactor) + ", " + enumName(dfactor) + ");");
}
void CallWriter::ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
    line("glColorMask(" + booleanName(r) + ", " + booleanName(g) + ", " + booleanName(b) + ", " + booleanName(a) + ");");
}
void CallWriter::LineWidth(GLfloat width) { line("glLineWidth(" + num(width) + ");"); }
void CallWriter::LineStipple(GLint factor, GLushort pattern) {
    char pat[8];
    std::snprintf(pat, sizeof pat, "0x%04X", unsigned(pattern));
    line("glLineStipple(" + std::to_string(factor) + ", " + pat + ");");
}
void CallWriter::Scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
    line("glScissor(" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(width) + ", " +
         std::to_string(height) + ");");
}
void CallWriter::PolygonOffset(GLfloat factor, GLfloat units) {
    line("glPolygonOffset(" + num(factor) + ", " + num(units) + ");");
}
void CallWriter::StencilFunc(GLenum func, GLint ref, GLuint mask) {
    line("glStencilFunc(" + enumName(func) + ", " + std::to_string(ref) + ", " + std::to_string(mask) + "u);");
}
void CallWriter::StencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
    line("glStencilOp(" + enumName(fail) + ", " + enumName(zfail) + ", " + enumName(zpass) + ");");
}
void CallWriter::StencilMask(GLuint mask) { line("glStencilMask(" + std::to_string(mask) + "u);"); }
void CallWriter::ClearStencil(GLint s) { line("glClearStencil(" + std::to_string(s) + ");"); }
void CallWriter::DepthRange(GLclampd n, GLclampd f) {
    line("glDepthRange(" + num(GLfloat(n)) + ", " + num(GLfloat(f)) + ");");
}
void CallWriter::LogicOp(GLenum op) { line("glLogicOp(" + enumName(op) + ");"); }
void CallWriter::Fogi(GLenum pname, GLint param) { line("glFogi(" + enumName(pname) + ", " + enumName(GLenum(param)) + ");"); }
void CallWriter::Fogf(GLenum pname, GLfloat param) { line("glFogf(" + enumName(pname) + ", " + num(param) + ");"); }
void CallWriter::TexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
    line("glTexEnvfv(" + enumName(target) + ", " + enumName(pname) + ", " + floats(params, 4) + ");");
}
void CallWriter::TexGeni(GLenum coord, GLenum pname, GLint param) {
    line("glTexGeni(" + enumName(coord) + ", " + enumName(pname) + ", " + enumName(GLenum(param)) + ");");
}
void CallWriter::TexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
    line("glTexGenfv(" + enumName(coord) + ", " + enumName(pname) + ", " + floats(params, 4) + ");");
}
void CallWriter::Color4fv(const GLfloat* v) { line("glColor4fv(" + floats(v, 4) + ");"); }

void CallWriter::Fogfv(GLenum pname, const GLfloat* params) {
    line("glFogfv(" + enumName(pname) + ", " + floats(params, 4) + ");");
}
void CallWriter::PolygonMode(GLenum face, GLenum mode) {
    line("glPolygonMode(" + enumName(face) + ", " + enumName(mode) + ");");
}
void CallWriter::PointSize(GLfloat size) { line("glPointSize(" + num(size) + ");"); }
// GL 1.4 / 2.0 entry points: exported by libOSMesa and libGL, declared by glext.h (the program defines
// GL_GLEXT_PROTOTYPES before gl.h).
void CallWriter::BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) {
    line("glBlendFuncSeparate(" + enumName(srcRGB) + ", " + enumName(dstRGB) + ", " + enumName(srcAlpha) + ", " +
         enumName(dstAlpha) + ");");
}
void CallWriter::BlendEquationSeparate(GLenum rgb, GLenum alpha) {
    line("glBlendEquationSeparate(" + enumName(rgb) + ", " + enumName(alpha) + ");");
}
void CallWriter::BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
    line("glBlendColor(" + num(r) + ", " + num(g) + ", " + num(b) + ", " + num(a) + ");");
}
void CallWriter::LoadIdentity() { line("glLoadIdentity();"); }
void CallWriter::MatrixMode(GLenum mode) { line("glMatrixMode(" + enumName(mode) + ");"); }
void CallWriter::LoadMatrixf(const GLfloat* m) { line("glLoadMatrixf(" + matrix(m) + ");"); }
void CallWriter::MultMatrixf(const GLfloat* m) { line("glMultMatrixf(" + matrix(m) + ");"); }
void CallWriter::Translatef(GLfloat x, GLfloat y, GLfloat z) {
    line("glTranslatef(" + num(x) + ", " + num(y) + ", " + num(z) + ");");
}
void CallWriter::Rotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
    line("glRotatef(" + num(angle) + ", " + num(x) + ", " + num(y) + ", " + num(z) + ");");
}
void CallWriter::Scalef(GLfloat x, GLfloat y, GLfloat z) { line("glScalef(" + num(x) + ", " + num(y) + ", " + num(z) + ");"); }
// Only the reference's fixed arguments reach these (gl_draw_sequence.h modelviewFlags): small whole numbers.
void CallWriter::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    line("glFrustum(" + num(GLfloat(l)) + ", " + num(GLfloat(r)) + ", " + num(GLfloat(b)) + ", " + num(GLfloat(t)) +
         ", " + num(GLfloat(n)) + ", " + num(GLfloat(f)) + ");");
}
void CallWriter::ClipPlane(GLenum plane, const GLdouble* e) {
    line("{ static const GLdouble plane[4] = {" + num(GLfloat(e[0])) + ", " + num(GLfloat(e[1])) + ", " + num(GLfloat(e[2])) +
         ", " + num(GLfloat(e[3])) + "}; glClipPlane(" + enumName(plane) + ", plane); }");
}
void CallWriter::Lightfv(GLenum light, GLenum pname, const GLfloat* params) {
    const int n = pname == GL_SPOT_DIRECTION ? 3 : 4;  // GL 2.1 table 2.10
    line("glLightfv(" + enumName(light) + ", " + enumName(pname) + ", " + floats(params, n) + ");");
}
void CallWriter::Lightf(GLenum light, GLenum pname, GLfloat param) {
    line("glLightf(" + enumName(light) + ", " + enumName(pname) + ", " + num(param) + ");");
}
void CallWriter::LightModelfv(GLenum pname, const GLfloat* params) {
    line("glLightModelfv(" + enumName(pname) + ", " + floats(params, 4) + ");");
}
void CallWriter::LightModeli(GLenum pname, GLint param) {
    const std::string value = pname == GL_LIGHT_MODEL_COLOR_CONTROL ? enumName(GLenum(param)) : booleanName(param);
    line("glLightModeli(" + enumName(pname) + ", " + value + ");");
}
void CallWriter::Materialfv(GLenum face, GLenum pname, const GLfloat* params) {
    line("glMaterialfv(" + enumName(face) + ", " + enumName(pname) + ", " + floats(params, 4) + ");");
}
void CallWriter::Materialf(GLenum face, GLenum pname, GLfloat param) {
    line("glMaterialf(" + enumName(face) + ", " + enumName(pname) + ", " + num(param) + ");");
}
void CallWriter::ColorMaterial(GLenum face, GLenum mode) {
    line("glColorMaterial(" + enumName(face) + ", " + enumName(mode) + ");");
}
void CallWriter::FrontFace(GLenum mode) { line("glFrontFace(" + enumName(mode) + ");"); }
void CallWriter::CullFace(GLenum mode) { line("glCullFace(" + enumName(mode) + ");"); }
void CallWriter::ShadeModel(GLenum mode) { line("glShadeModel(" + enumName(mode) + ");"); }
void CallWriter::VertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    line("glVertexPointer(" + std::to_string(size) + ", " + enumName(type) + ", sizeof(struct vertex), " +
         arrayPointer(pointer, "glVertexPointer", stride) + ");");
}
void CallWriter::NormalPointer(GLenum type, GLsizei stride, const void* pointer) {
    line("glNormalPointer(" + enumName(type) + ", sizeof(struct vertex), " +
         arrayPointer(pointer, "glNormalPointer", stride) + ");");
}
void CallWriter::ColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    line("glColorPointer(" + std::to_string(size) + ", " + enumName(type) + ", sizeof(struct vertex), " +
         arrayPointer(pointer, "glColorPointer", stride) + ");");
}
void CallWriter::FogCoordPointer(GLenum type, GLsizei stride, const void* pointer) {
    line("glFogCoordPointer(" + enumName(type) + ", sizeof(struct vertex), &" + arrayPointer(pointer, "glFogCoordPointer", stride) + ");");
}
void CallWriter::FogCoordf(GLfloat coord) { line("glFogCoordf(" + num(coord) + ");"); }
void CallWriter::ActiveTexture(GLenum unit) { line("glActiveTexture(GL_TEXTURE0 + " + std::to_string(unit - GL_TEXTURE0) + ");"); }
void CallWriter::ClientActiveTexture(GLenum unit) {
    line("glClientActiveTexture(GL_TEXTURE0 + " + std::to_string(unit - GL_TEXTURE0) + ");");
}
void CallWriter::MultiTexCoord4f(GLenum unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
    line("glMultiTexCoord4f(GL_TEXTURE0 + " + std::to_string(unit - GL_TEXTURE0) + ", " + num(s) + ", " + num(t) + ", " + num(r) +
         ", " + num(q) + ");");
}
void CallWriter::PushMatrix() { line("glPushMatrix();"); }
void CallWriter::PopMatrix() { line("glPopMatrix();"); }
void CallWriter::TexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    // A texture unit's TEXCOORD set past the vertex struct (Primitive::texCoordSets, tightly packed): its own array.
    for (size_t k = 0; stride == 0 && k < scene_.primitives.size(); ++k)
        for (size_t n = 0; n < scene_.primitives[k].texCoordSets.size(); ++n)
            if (!scene_.primitives[k].texCoordSets[n].empty() && scene_.primitives[k].texCoordSets[n].data() == pointer) {
                primitives_.insert(int(k));
                line("glTexCoordPointer(" + std::to_string(size) + ", " + enumName(type) + ", 0, " +
                     texCoordSetName(int(k), int(n)) + ");");
                return;
            }
    line("glTexCoordPointer(" + std::to_string(size) + ", " + enumName(type) + ", sizeof(struct vertex), " +
         arrayPointer(pointer, "glTexCoordPointer", stride) + ");");
}
void CallWriter::DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
    for (size_t k = 0; k < scene_.primitives.size(); ++k)
        if (!scene_.primitives[k].indices.empty() && scene_.primitives[k].indices.data() == indices) {
            primitives_.insert(int(k));
            // The mode by the primitive-mode table: GL_POINTS and GL_LINES share 0 and 1 with GL_ZERO, GL_ONE.
            const std::optional<PrimitiveMode> m = enumFromGl<PrimitiveMode>(mode);
            line("glDrawElements(" + (m ? std::string("GL_") + toString(*m) : enumName(mode)) + ", " + std::to_string(count) + ", " + enumName(type) +
                 ", " + primitiveArrayName(int(k)) + "_indices);");
            return;
        }
    for (size_t k = 0; k < scene_.draws.size(); ++k)
        if (!scene_.draws[k].glIndices.empty() && scene_.draws[k].glIndices.data() == indices) {
            drawIndices_.insert(int(k));  // a node's quads or polygon (1.2 "primitiveMode")
            const std::optional<PrimitiveMode> m = enumFromGl<PrimitiveMode>(mode);
            line("glDrawElements(" + (m ? std::string("GL_") + toString(*m) : enumName(mode)) + ", " + std::to_string(count) + ", " +
                 enumName(type) + ", " + drawIndicesName(int(k)) + ");");
            return;
        }
    throw std::logic_error("export-gl: glDrawElements of indices of no primitive");
}
void CallWriter::Finish() { line("glFinish();"); }
void CallWriter::GenTextures(GLsizei n, GLuint* textures) {
    // The program's names are its texture_names array: name k + 1 here stands for texture_names[k].
    for (GLsizei i = 0; i < n; ++i) textures[i] = GLuint(textureNames_ + i + 1);
    if (textureNames_ != 0) throw std::logic_error("export-gl: glGenTextures called twice");
    textureNames_ = n;
    line("glGenTextures(" + std::to_string(n) + ", texture_names);");
}
void CallWriter::DeleteTextures(GLsizei n, const GLuint* textures) {
    if (n != textureNames_ || (n > 0 && textures[0] != 1))
        throw std::logic_error("export-gl: glDeleteTextures of other names than glGenTextures gave");
    line("glDeleteTextures(" + std::to_string(n) + ", texture_names);");
}
void CallWriter::PixelStorei(GLenum pname, GLint param) {
    line("glPixelStorei(" + enumName(pname) + ", " + std::to_string(param) + ");");
}
void CallWriter::BindTexture(GLenum target, GLuint texture) {
    line("glBindTexture(" + enumName(target) + ", " + textureName(texture) + ");");
}
void CallWriter::CopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                   GLsizei width, GLsizei height) {
    line("glCopyTexSubImage2D(" + enumName(target) + ", " + std::to_string(level) + ", " + std::to_string(xoffset) + ", " +
         std::to_string(yoffset) + ", " + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(width) + ", " +
         std::to_string(height) + ");");
}
void CallWriter::TexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                            GLint border, GLenum format, GLenum type, const void* pixels) {
    for (size_t t = 0; t < scene_.textures.size(); ++t)
        for (size_t l = 0; l < scene_.textures[t].levels.size(); ++l)
            if (scene_.textures[t].levels[l].pixels.data() == pixels) {
                levels_.insert({int(t), int(l)});
                line("glTexImage2D(" + enumName(target) + ", " + std::to_string(level) + ", " +
                     enumName(GLenum(internalFormat)) + ", " + std::to_string(width) + ", " + std::to_string(height) +
                     ", " + std::to_string(border) + ", " + enumName(format) + ", " + enumName(type) + ", " +
                     textureLevelArrayName(int(t), int(l)) + ");");
                return;
            }
    throw std::logic_error("export-gl: glTexImage2D of pixels of no texture level");
}
void CallWriter::TexParameteri(GLenum target, GLenum pname, GLint param) {
    const bool isEnum = pname != GL_TEXTURE_BASE_LEVEL && pname != GL_TEXTURE_MAX_LEVEL;
    line("glTexParameteri(" + enumName(target) + ", " + enumName(pname) + ", " +
         (isEnum ? enumName(GLenum(param)) : std::to_string(param)) + ");");
}
void CallWriter::TexParameterf(GLenum target, GLenum pname, GLfloat param) {
    line("glTexParameterf(" + enumName(target) + ", " + enumName(pname) + ", " + num(param) + ");");
}
void CallWriter::TexEnvi(GLenum target, GLenum pname, GLint param) {
    const bool number = pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE;  // 1, 2 or 4, not enums
    line("glTexEnvi(" + enumName(target) + ", " + enumName(pname) + ", " + (number ? std::to_string(param) : enumName(GLenum(param))) + ");");
}
void CallWriter::check(const char* what) { line("check_gl(\"" + stringLiteralText(what) + "\");"); }

}  // namespace lampa::export_gl
