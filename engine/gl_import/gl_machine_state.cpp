// The state-setting calls of GlMachine: matrices, switches, lights, light model, materials, vertex attributes,
// and glEnd, which turns the glBegin vertices into a draw. Each block names the GL (or Mesa) rule it follows.
#include <GL/gl.h>

#include "io/error.h"
#include "gl/gl_limits.h"
#include "gl/mesa_matrix_ops.h"
#include "gl_import/gl_machine.h"

namespace lampa::gl_import {
namespace {

constexpr size_t kMaxMatrixDepth = 32;         // Mesa MAX_MODELVIEW/PROJECTION_STACK_DEPTH
constexpr size_t kMaxTextureMatrixDepth = 10;  // Mesa MAX_TEXTURE_STACK_DEPTH

std::vector<double> values(const trace::Call& c, size_t i, size_t n, bool array) {
    std::vector<double> out;
    if (array) {
        if (i >= c.args.size()) throw std::bad_variant_access();
        for (const trace::Value& v : c.args[i].asArray()) out.push_back(v.toDouble());
    } else {
        for (size_t k = 0; k < n && i + k < c.args.size(); ++k) out.push_back(c.args[i + k].toDouble());
    }
    if (out.size() < n) throw std::bad_variant_access();
    return out;
}

glm::vec4 vec4Of(const std::vector<double>& v) { return glm::vec4(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }

std::string capName(uint64_t cap) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04llx", static_cast<unsigned long long>(cap));
    return buf;
}

}  // namespace

void GlMachine::matrixCall(const trace::Call& call, const std::string& n) {
    std::vector<mesa::Matrix>& stack =
        matrixMode_ == GL_PROJECTION ? projection_ : matrixMode_ == GL_TEXTURE ? texture_ : modelview_;
    const size_t maxDepth = matrixMode_ == GL_TEXTURE ? kMaxTextureMatrixDepth : kMaxMatrixDepth;
    if (n == "glMatrixMode") {
        const uint64_t m = call.args.at(0).toUInt();
        if (m != GL_MODELVIEW && m != GL_PROJECTION && m != GL_TEXTURE) fail(call, "not a matrix mode lampa models");
        matrixMode_ = m;
    } else if (n == "glPushMatrix") {
        if (stack.size() >= maxDepth)
            fail(call, "matrix stack overflow (depth " + std::to_string(maxDepth) + ", GL_STACK_OVERFLOW)");
        stack.push_back(stack.back());
    } else if (n == "glPopMatrix") {
        if (stack.size() <= 1) fail(call, "matrix stack underflow (GL_STACK_UNDERFLOW)");
        stack.pop_back();
    } else if (n == "glLoadIdentity") {
        mesa::setIdentity(top());
    } else if (n.starts_with("glLoadMatrix") || n.starts_with("glMultMatrix")) {
        // The d forms convert each element to float first (_mesa_LoadMatrixd / _mesa_MultMatrixd).
        const std::vector<double> v = values(call, 0, 16, true);
        float m[16];
        for (int i = 0; i < 16; ++i) m[i] = float(v[size_t(i)]);
        if (n.starts_with("glLoadMatrix")) mesa::loadf(top(), m);
        else mesa::glMultMatrixf(top(), m);
    } else if (n.starts_with("glTranslate") || n.starts_with("glScale")) {
        const std::vector<double> v = values(call, 0, 3, false);
        if (n.starts_with("glTranslate")) mesa::translate(top(), float(v[0]), float(v[1]), float(v[2]));
        else mesa::scale(top(), float(v[0]), float(v[1]), float(v[2]));
    } else if (n.starts_with("glRotate")) {
        const std::vector<double> v = values(call, 0, 4, false);
        mesa::rotate(top(), float(v[0]), float(v[1]), float(v[2]), float(v[3]));
    } else {  // glFrustum, glOrtho: GLdouble arguments, cast to float by _mesa_Frustum / _mesa_Ortho
        const std::vector<double> v = values(call, 0, 6, false);
        const bool persp = n == "glFrustum";
        // _mesa_Frustum / _mesa_Ortho refuse these with GL_INVALID_VALUE (and change nothing).
        if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5] || (persp && (v[4] <= 0 || v[5] <= 0)))
            fail(call, "invalid planes (GL_INVALID_VALUE)");
        const float f[6] = {float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5])};
        if (persp) mesa::frustum(top(), f[0], f[1], f[2], f[3], f[4], f[5]);
        else mesa::ortho(top(), f[0], f[1], f[2], f[3], f[4], f[5]);
    }
}

void GlMachine::enable(const trace::Call& call, uint64_t cap, bool on) {
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
        gl_.lights[size_t(cap - GL_LIGHT0)].enabled = on;
        return;
    }
    switch (cap) {
        case GL_LIGHTING: gl_.lighting = on; return;
        case GL_NORMALIZE: gl_.normalize = on; return;
        case GL_RESCALE_NORMAL: gl_.rescaleNormal = on; return;
        case GL_CULL_FACE: cullEnabled_ = on; return;
        case GL_DEPTH_TEST: depthTest_ = on; return;
        case GL_SCISSOR_TEST: scissorTest_ = on; return;
        case GL_TEXTURE_2D: textures_.enable(on); return;
        case GL_COLOR_MATERIAL:
            colorMaterialOn_ = on;
            colorMaterialTrack();  // glEnable(GL_COLOR_MATERIAL) copies the current colour at once (Mesa)
            return;
        // No effect on these frames: llvmpipe does not dither; the GLX visuals traced have no multisampling.
        case GL_DITHER:
        case GL_MULTISAMPLE: return;
        // Switches of line and point rasterisation only (GL 2.1 sections 3.3, 3.4): every point and line draw
        // is refused (glEnd / the array draw names it), so on or off they change no pixel lampa draws.
        case GL_POINT_SMOOTH:
        case GL_LINE_SMOOTH:
        case GL_LINE_STIPPLE: return;
        default: break;
    }
    // Every other capability is off by default and refused when enabled, so disabling it changes nothing.
    if (!on) return;
    std::string name;
    if (call.args.at(0).kind() == trace::ValueKind::Enum) name = std::string(call.args[0].asEnum().sig->nameOf(int64_t(cap)));
    fail(call, (name.empty() ? capName(cap) : name) + ": not supported");
}

void GlMachine::light(const trace::Call& call, const std::string& n) {
    const uint64_t id = call.args.at(0).toUInt();
    if (id < GL_LIGHT0 || id >= GL_LIGHT0 + kMaxLights) fail(call, "not GL_LIGHT0..7 (GL_INVALID_ENUM)");
    GlLight& l = gl_.lights[size_t(id - GL_LIGHT0)];
    const uint64_t pname = call.args.at(1).toUInt();
    const bool vec = n.ends_with("v");
    if (n.ends_with("i") || n.ends_with("iv")) {
        if (pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR)
            fail(call, "integer light colours: not supported");
    }
    auto scalar = [&] { return float(values(call, 2, 1, vec)[0]); };
    switch (pname) {
        case GL_AMBIENT: l.ambient = vec4Of(values(call, 2, 4, true)); return;
        case GL_DIFFUSE: l.diffuse = vec4Of(values(call, 2, 4, true)); return;
        case GL_SPECULAR: l.specular = vec4Of(values(call, 2, 4, true)); return;
        case GL_POSITION: {
            // _mesa_Lightfv: TRANSFORM_POINT by the current modelview; Mesa stores the eye-space position.
            const glm::vec4 p = vec4Of(values(call, 2, 4, true));
            float q[4];
            mesa::transformPoint(q, modelview_.back().m, &p[0]);
            l.position = glm::vec4(q[0], q[1], q[2], q[3]);
            return;
        }
        case GL_SPOT_DIRECTION: {
            // TRANSFORM_DIRECTION by the modelview's upper 3x3, stored unnormalised (Mesa normalises later).
            const std::vector<double> d = values(call, 2, 3, true);
            const float in[3] = {float(d[0]), float(d[1]), float(d[2])};
            float out[3];
            mesa::transformDirection(out, in, modelview_.back().m);
            l.spotDirection = glm::vec3(out[0], out[1], out[2]);
            return;
        }
        case GL_SPOT_EXPONENT: {
            const float e = scalar();
            if (auto p = spotExponentProblem(e)) fail(call, "spot exponent " + *p + " (GL_INVALID_VALUE)");
            l.spotExponent = e;
            return;
        }
        case GL_SPOT_CUTOFF: {
            const float c = scalar();
            if (auto p = spotCutoffProblem(c)) fail(call, "spot cutoff " + *p + " (GL_INVALID_VALUE)");
            l.spotCutoff = c;
            return;
        }
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION: {
            const float a = scalar();
            if (auto p = attenuationProblem(a)) fail(call, "attenuation " + *p + " (GL_INVALID_VALUE)");
            (pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
             : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                              : l.quadraticAttenuation) = a;
            return;
        }
        default: fail(call, "not a light parameter (GL_INVALID_ENUM)");
    }
}

void GlMachine::lightModel(const trace::Call& call, const std::string& n) {
    const uint64_t pname = call.args.at(0).toUInt();
    const bool vec = n.ends_with("v");
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT:
            if (!n.ends_with("fv")) fail(call, "integer light-model ambient: not supported");
            gl_.lightModel.ambient = vec4Of(values(call, 1, 4, true));
            return;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: gl_.lightModel.localViewer = values(call, 1, 1, vec)[0] != 0; return;
        case GL_LIGHT_MODEL_TWO_SIDE: gl_.lightModel.twoSide = values(call, 1, 1, vec)[0] != 0; return;
        case GL_LIGHT_MODEL_COLOR_CONTROL: {
            const double v = values(call, 1, 1, vec)[0];
            if (v == GL_SEPARATE_SPECULAR_COLOR) gl_.lightModel.colorControl = ColorControl::SeparateSpecular;
            else if (v == GL_SINGLE_COLOR) gl_.lightModel.colorControl = ColorControl::SingleColor;
            else fail(call, "not a colour control (GL_INVALID_ENUM)");
            return;
        }
        default: fail(call, "not a light-model parameter (GL_INVALID_ENUM)");
    }
}

void GlMachine::material(const trace::Call& call, const std::string& n) {
    const uint64_t face = call.args.at(0).toUInt(), pname = call.args.at(1).toUInt();
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) fail(call, "not a face (GL_INVALID_ENUM)");
    if ((n.ends_with("i") || n.ends_with("iv")) && pname != GL_SHININESS) fail(call, "integer material colours: not supported");
    const bool vec = n.ends_with("v");
    // _mesa_Materialfv: while GL_COLOR_MATERIAL is on, the components it tracks are not set by glMaterial.
    auto tracked = [&](ColorMaterialMode channel, Face f) {
        return colorMaterialOn_ && colorMaterialTracks(colorMaterialMode_, colorMaterialFace_, f, channel);
    };
    for (Face f : {Face::Front, Face::Back}) {
        if ((f == Face::Front && face == GL_BACK) || (f == Face::Back && face == GL_FRONT)) continue;
        GlMaterialFace& m = f == Face::Front ? material_.front : material_.back;
        switch (pname) {
            case GL_AMBIENT:
                if (!tracked(ColorMaterialMode::Ambient, f)) m.ambient = vec4Of(values(call, 2, 4, true));
                break;
            case GL_DIFFUSE:
                if (!tracked(ColorMaterialMode::Diffuse, f)) m.diffuse = vec4Of(values(call, 2, 4, true));
                break;
            case GL_AMBIENT_AND_DIFFUSE:
                if (!tracked(ColorMaterialMode::Ambient, f)) m.ambient = vec4Of(values(call, 2, 4, true));
                if (!tracked(ColorMaterialMode::Diffuse, f)) m.diffuse = vec4Of(values(call, 2, 4, true));
                break;
            case GL_SPECULAR:
                if (!tracked(ColorMaterialMode::Specular, f)) m.specular = vec4Of(values(call, 2, 4, true));
                break;
            case GL_EMISSION:
                if (!tracked(ColorMaterialMode::Emission, f)) m.emission = vec4Of(values(call, 2, 4, true));
                break;
            case GL_SHININESS: {
                const float s = float(values(call, 2, 1, vec)[0]);
                if (auto p = shininessProblem(s)) fail(call, "shininess " + *p + " (GL_INVALID_VALUE)");
                m.shininess = s;
                break;
            }
            default: fail(call, "not a material parameter lampa models");
        }
    }
    // Inside glBegin/glEnd glMaterial is a per-vertex attribute (GL 2.1 section 2.14.2; Mesa's vbo keeps it
    // per vertex): the vertices after it carry the new state. A later state that no vertex took yet is
    // replaced (no triangle can use it), so that the states held are at most the vertices + 2 (bounded by the
    // vertex budget); [0], the state at glBegin, stays.
    if (begun_) {
        const bool lastTaken = beginMaterials_.size() == 1 ||
                               (!vertexMaterial_.empty() && vertexMaterial_.back() + 1 == beginMaterials_.size());
        if (lastTaken) beginMaterials_.push_back(material_);
        else beginMaterials_.back() = material_;
    }
}

void GlMachine::colorMaterialTrack() {
    // GL 2.1 section 2.14.3: while GL_COLOR_MATERIAL is on, the tracked material components follow the
    // current colour, and keep the last one when it is turned off.
    if (!colorMaterialOn_) return;
    for (Face f : {Face::Front, Face::Back}) {
        GlMaterialFace& m = f == Face::Front ? material_.front : material_.back;
        auto follow = [&](ColorMaterialMode channel, glm::vec4& value) {
            if (colorMaterialTracks(colorMaterialMode_, colorMaterialFace_, f, channel)) value = current_.color;
        };
        follow(ColorMaterialMode::Emission, m.emission);
        follow(ColorMaterialMode::Ambient, m.ambient);
        follow(ColorMaterialMode::Diffuse, m.diffuse);
        follow(ColorMaterialMode::Specular, m.specular);
    }
}

// Mesa 22.3 main/macros.h: the integer-to-float conversions vbo_attrib_tmp.h applies to glColor and
// glNormal arguments (float arithmetic, as C evaluates it on x86-64).
static float convertComponent(const std::string& type, double v) {
    if (type == "f" || type == "d") return float(v);
    if (type == "b") return (2.0f * float(v) + 1.0f) * (1.0f / 255.0f);         // BYTE_TO_FLOAT
    if (type == "s") return (2.0f * float(v) + 1.0f) * (1.0f / 65535.0f);       // SHORT_TO_FLOAT
    if (type == "i") return float((2.0f * float(v) + 1.0f) * (1.0f / 4294967294.0f));  // INT_TO_FLOAT
    if (type == "ub") return float(v) / 255.0f;                                  // UBYTE_TO_FLOAT's table
    if (type == "us") return float(v) * (1.0f / 65535.0f);                      // USHORT_TO_FLOAT
    return float(v * (1.0f / 4294967295.0));                                     // UINT_TO_FLOAT ("ui")
}

void GlMachine::vertexAttribute(const trace::Call& call, const std::string& n) {
    // glVertex{2,3,4}{s,i,f,d}[v], glNormal3{b,s,i,f,d}[v], glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]; the digit
    // is the component count.
    if (n.starts_with("glTexCoord")) return texCoord(call, n);
    const size_t base = n.starts_with("glVertex") ? 8 : n.starts_with("glNormal") ? 8 : 7;
    if (n.size() < base + 2 || n[base] < '2' || n[base] > '4') fail(call, "not supported");
    const size_t count = size_t(n[base] - '0');
    const bool vec = n.ends_with("v");
    const std::string type = n.substr(base + 1, n.size() - base - 1 - (vec ? 1 : 0));
    const std::vector<double> v = values(call, 0, count, vec);
    if (n.starts_with("glVertex")) {
        // Vertex coordinates are not normalised: each is converted to float as is (GL 2.1 section 2.7).
        if (type != "f" && type != "d" && type != "i" && type != "s") fail(call, "not supported");
        if (count == 4 && float(v[3]) != 1.0f) fail(call, "a vertex w other than 1: not supported");
        if (!begun_) return;  // outside glBegin/glEnd a glVertex draws nothing (undefined; Mesa ignores it)
        if (vertices_.size() >= limits_.maxFrameVertices)
            overBudget(call, std::to_string(vertices_.size() + 1) + " vertices in one glBegin (call " +
                                 std::to_string(beginCall_) + ")", &ImportLimits::maxFrameVertices);
        current_.position = glm::vec3(float(v[0]), float(v[1]), count >= 3 ? float(v[2]) : 0.0f);
        vertices_.push_back(current_);
        vertexMaterial_.push_back(uint32_t(beginMaterials_.size() - 1));
        return;
    }
    const bool known = type == "f" || type == "d" || type == "b" || type == "s" || type == "i" ||
                       (n.starts_with("glColor") && (type == "ub" || type == "us" || type == "ui"));
    if (!known) fail(call, "not supported");
    if (n.starts_with("glNormal")) {
        if (count != 3) fail(call, "not supported");
        current_.normal = glm::vec3(convertComponent(type, v[0]), convertComponent(type, v[1]), convertComponent(type, v[2]));
    } else {
        if (count < 3) fail(call, "not supported");
        glm::vec4 c(1.0f);  // glColor3*: alpha 1
        for (size_t i = 0; i < count; ++i) c[int(i)] = convertComponent(type, v[i]);
        // lampa's COLOR_0 is [0, 1] (the loader refuses others); GL keeps the unclamped current colour.
        for (int i = 0; i < 4; ++i)
            if (!(c[i] >= 0.0f && c[i] <= 1.0f)) fail(call, "a colour component outside [0, 1]: not supported");
        current_.color = c;
        colorMaterialTrack();
    }
}

void GlMachine::texCoord(const trace::Call& call, const std::string& n) {
    // glTexCoord{1,2,3,4}{s,i,f,d}[v]: the current (s, t, r, q), missing t and r 0 and q 1; integers are not
    // normalised, each value is converted to float as is (GL 2.1 section 2.7). A 2D texture with the identity
    // texture matrix reads s/q and t/q; r is unused. lampa's TEXCOORD_0 has q = 1.
    const size_t base = 10;
    if (n.size() < base + 2 || n[base] < '1' || n[base] > '4') fail(call, "not supported");
    const size_t count = size_t(n[base] - '0');
    const bool vec = n.ends_with("v");
    const std::string type = n.substr(base + 1, n.size() - base - 1 - (vec ? 1 : 0));
    if (type != "f" && type != "d" && type != "i" && type != "s") fail(call, "not supported");
    const std::vector<double> v = values(call, 0, count, vec);
    if (count == 4 && float(v[3]) != 1.0f) fail(call, "a texture coordinate q other than 1: not supported");
    current_.texCoord = glm::vec2(float(v[0]), count >= 2 ? float(v[1]) : 0.0f);
}

void GlMachine::end(const trace::Call& call, bool indexed) {
    if (!begun_) fail(call, "glEnd without glBegin (GL_INVALID_OPERATION)");
    const PrimitiveMode mode = *begun_;
    begun_.reset();
    if (beginMaterials_.size() > 1) material_ = beginMaterials_.back();
    ImportedDraw d;
    // Immediate: neither run from a display list nor compiled into one (GL_COMPILE_AND_EXECUTE's own draws
    // count as list draws: not measured apart).
    const bool immediate = executingLists_.empty() && !defining_;
    d.indices = triangleIndices(mode, uint32_t(vertices_.size()),
                                immediate && !indexed && gl_.shadeModel == ShadeModel::Smooth);
    if (d.indices.empty()) return;  // nothing drawn
    if (!collecting_) {  // a draw of an earlier frame (collect()): its pixels are not the imported frame's
        vertices_.clear();
        return;
    }
    if (!depthTest_) fail(call, "drawing with GL_DEPTH_TEST off: not supported");
    if (depthFunc_ != GL_LESS) fail(call, "a depth function other than GL_LESS: not supported");
    if (!depthMask_) fail(call, "drawing with glDepthMask(GL_FALSE): not supported");
    if (!cleared_) fail(call, "drawing before the frame cleared its colour and depth buffers: not supported");
    if (viewport_.x != 0 || viewport_.y != 0 || viewport_.z < 1 || viewport_.w < 1)
        fail(call, "a viewport not at (0, 0): not supported");
    if (scissorTest_) fail(call, "drawing with GL_SCISSOR_TEST on: not supported");
    if (polygonMode_[0] != GL_FILL || polygonMode_[1] != GL_FILL)
        fail(call, std::string("drawing with glPolygonMode ") + (polygonMode_[0] != GL_FILL ? "front " : "back ") +
                       ((polygonMode_[0] != GL_FILL ? polygonMode_[0] : polygonMode_[1]) == GL_LINE ? "GL_LINE" : "GL_POINT") +
                       ": not supported");

    // The state of this draw (lights as glLight stored them, switches, light model); the exporter writes the
    // first draw's as the scene's and a node block where a later draw's differs (LAMPA_fixed_function 1.1).
    GlState s = gl_;
    s.cullFace = cullEnabled_ ? cullMode_ : CullMode::None;
    s.lightModel.twoSide = gl_.lightModel.twoSide.value_or(false);  // GL's default when never set
    s.shadeModel = ShadeModel::Smooth;  // per draw (the draw's material)
    // lampa's rules over GL's (gl/gl_limits.h: attenuation (0, 0, 0), zero spot direction), checked when
    // a draw uses the lights: GL sets the factors one call at a time.
    for (size_t i = 0; i < s.lights.size(); ++i)
        if (auto p = firstProblem(s.lights[i]))
            fail(call, "GL_LIGHT" + std::to_string(i) + " " + p->field + " " + p->problem + ": not supported");
    if (!frameState_) {
        frameState_ = s;
        frame_.gl = s;
        frame_.projection = projection_.back();
        frame_.viewport = glm::ivec2(viewport_.z, viewport_.w);
    } else if (frame_.viewport != glm::ivec2(viewport_.z, viewport_.w)) {
        fail(call, "the viewport changed between draws of one frame: not supported yet");
    }
    d.gl = s;
    d.projection = projection_.back();
    d.call = call.no;
    d.mode = mode;
    d.vertices = std::move(vertices_);
    vertices_.clear();
    d.modelview = modelview_.back();
    d.material = material_;
    d.material.colorMaterialMode = colorMaterialOn_ ? colorMaterialMode_ : ColorMaterialMode::None;
    d.material.colorMaterialFace = colorMaterialFace_;
    d.shadeModel = gl_.shadeModel;
    d.colorsMatter = !gl_.lighting || colorMaterialOn_;
    if (beginMaterials_.size() == 1) {
        countDraw(call);
        countVertices(call, d.vertices.size());
        d.texture = textures_.forDraw(call, texture_.back());
        frame_.draws.push_back(std::move(d));
        return;
    }
    // glMaterial inside glBegin: each triangle's three vertices must carry one material state (a change at a
    // primitive boundary); runs of triangles with the same state become one draw each, in GL's order, which
    // is what GL rasterises (triangles are independent once assembled). Each draw holds the vertices its
    // triangles use, in order of first use (a triangle keeps its vertex order, so its provoking vertex).
    d.texture = textures_.forDraw(call, texture_.back());
    const std::vector<uint32_t> all = std::move(d.indices);
    const std::vector<ImportVertex> vertices = std::move(d.vertices);
    d.indices.clear();
    d.vertices.clear();
    std::vector<uint32_t> owner(vertices.size(), UINT32_MAX), local(vertices.size(), 0);  // per vertex: its draw
    uint32_t part = UINT32_MAX;
    for (size_t t = 0; t < all.size(); t += 3) {
        const uint32_t version = vertexMaterial_[all[t]];
        if (vertexMaterial_[all[t + 1]] != version || vertexMaterial_[all[t + 2]] != version)
            fail(call, "glMaterial between the vertices of one primitive: not supported (glBegin was call " +
                           std::to_string(beginCall_) + ")");
        if (t == 0 || vertexMaterial_[all[t - 3]] != version) {
            countDraw(call);
            ImportedDraw next = d;
            const GlMaterial& m = beginMaterials_[version];
            next.material.front = m.front;
            next.material.back = m.back;
            frame_.draws.push_back(std::move(next));
            ++part;
        }
        ImportedDraw& draw = frame_.draws.back();
        for (size_t k = 0; k < 3; ++k) {
            const uint32_t i = all[t + k];
            if (owner[i] != part) {
                countVertices(call, 1);
                owner[i] = part;
                local[i] = uint32_t(draw.vertices.size());
                draw.vertices.push_back(vertices[i]);
            }
            draw.indices.push_back(local[i]);
        }
    }
}

}  // namespace lampa::gl_import
