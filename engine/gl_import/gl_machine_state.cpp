// The state-setting handlers of GlMachine's call table (gl_calls.cpp): matrices, switches, lights, light model,
// materials, polygon, depth and per-fragment state, vertex attributes, and glEnd, which turns the glBegin
// vertices into a draw. Every value lands in its group of state_ (gl/gl_groups.h). Each block names the GL
// (or Mesa) rule it follows.
#include <GL/gl.h>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <array>
#include <utility>

#include "io/error.h"
#include "gl/gl_limits.h"
#include "gl/mesa_matrix_ops.h"
#include "gl_import/call_args.h"
#include "gl_import/gl_machine.h"
#include "gl_import/refusal.h"

namespace lampa::gl_import {
namespace {

constexpr size_t kMaxMatrixDepth = 32;         // Mesa MAX_MODELVIEW/PROJECTION_STACK_DEPTH
constexpr size_t kMaxTextureMatrixDepth = 10;  // Mesa MAX_TEXTURE_STACK_DEPTH

glm::vec4 vec4Of(const std::vector<double>& v) { return glm::vec4(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }

std::string hexName(uint64_t cap) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04llx", static_cast<unsigned long long>(cap));
    return buf;
}

}  // namespace

std::vector<mesa::Matrix>& GlMachine::stack() {
    switch (state_.transform.matrixMode) {
        case MatrixMode::Projection: return projection_;
        case MatrixMode::Texture: return texture_[textures_.active()];
        default: return modelview_;
    }
}

void GlMachine::onMatrixMode(const Context& c) {
    const auto m = enumFromGl<MatrixMode>(c.call.args.at(0).toUInt());
    if (!m) fail(c.call, "not a matrix mode lampa models");
    state_.transform.matrixMode = *m;
}

void GlMachine::recordMatrixCall(std::optional<mesa::MatrixCall> call) {
    if (state_.transform.matrixMode != MatrixMode::Modelview) return;
    auto& chain = modelviewCalls_.back();
    if (!call || (chain && chain->calls.size() >= mesa::kMaxMatrixCalls)) chain.reset();
    else if (chain) chain->calls.push_back(*call);
}

void GlMachine::onPushMatrix(const Context& c) {
    const size_t maxDepth = state_.transform.matrixMode == MatrixMode::Texture ? kMaxTextureMatrixDepth : kMaxMatrixDepth;
    if (stack().size() >= maxDepth)
        fail(c.call, "matrix stack overflow (depth " + std::to_string(maxDepth) + ", GL_STACK_OVERFLOW)");
    stack().push_back(stack().back());
    if (state_.transform.matrixMode == MatrixMode::Modelview) modelviewCalls_.push_back(modelviewCalls_.back());
}

void GlMachine::onPopMatrix(const Context& c) {
    if (stack().size() <= 1) fail(c.call, "matrix stack underflow (GL_STACK_UNDERFLOW)");
    stack().pop_back();
    if (state_.transform.matrixMode == MatrixMode::Modelview) modelviewCalls_.pop_back();
}

void GlMachine::onLoadIdentity(const Context&) {
    mesa::setIdentity(top());
    // The flags glLoadIdentity keeps (it clears only the dirty bits) start the chain.
    if (state_.transform.matrixMode == MatrixMode::Modelview) modelviewCalls_.back() = mesa::ModelviewCalls{top().flags, {}};
}

// The d forms convert each element to float first (_mesa_LoadMatrixd / _mesa_MultMatrixd).
static std::array<float, 16> matrixArg(const trace::Call& call) {
    const std::vector<double> v = argValues(call, 0, 16, true);
    std::array<float, 16> m;
    for (size_t i = 0; i < 16; ++i) m[i] = float(v[i]);
    return m;
}

void GlMachine::onLoadMatrix(const Context& c) {
    mesa::loadf(top(), matrixArg(c.call).data());
    recordMatrixCall(std::nullopt);
}
void GlMachine::onMultMatrix(const Context& c) {
    // gluLookAt's identity rotation (xscreensaver's, with -0 entries) is skipped by Mesa: the chain goes on.
    if (mesa::glMultMatrixf(top(), matrixArg(c.call).data())) recordMatrixCall(std::nullopt);
}

void GlMachine::onTranslate(const Context& c) {
    const std::vector<double> v = argValues(c.call, 0, 3, false);
    const float x = float(v[0]), y = float(v[1]), z = float(v[2]);
    mesa::translate(top(), x, y, z);
    recordMatrixCall(mesa::MatrixCall{mesa::MatrixCall::Kind::Translate, {x, y, z, 0}});
}

void GlMachine::onScale(const Context& c) {
    const std::vector<double> v = argValues(c.call, 0, 3, false);
    const float x = float(v[0]), y = float(v[1]), z = float(v[2]);
    mesa::scale(top(), x, y, z);
    recordMatrixCall(mesa::MatrixCall{mesa::MatrixCall::Kind::Scale, {x, y, z, 0}});
}

void GlMachine::onRotate(const Context& c) {
    const std::vector<double> v = argValues(c.call, 0, 4, false);
    const float a = float(v[0]), x = float(v[1]), y = float(v[2]), z = float(v[3]);
    mesa::rotate(top(), a, x, y, z);
    recordMatrixCall(mesa::MatrixCall{mesa::MatrixCall::Kind::Rotate, {a, x, y, z}});
}

// glFrustum, glOrtho: GLdouble arguments, cast to float by _mesa_Frustum / _mesa_Ortho, which refuse bad
// planes with GL_INVALID_VALUE (and change nothing).
void GlMachine::onFrustum(const Context& c) {
    const std::vector<double> v = argValues(c.call, 0, 6, false);
    if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5] || v[4] <= 0 || v[5] <= 0) fail(c.call, "invalid planes (GL_INVALID_VALUE)");
    mesa::frustum(top(), float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5]));
    recordMatrixCall(std::nullopt);
}

void GlMachine::onOrtho(const Context& c) {
    const std::vector<double> v = argValues(c.call, 0, 6, false);
    if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5]) fail(c.call, "invalid planes (GL_INVALID_VALUE)");
    mesa::ortho(top(), float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5]));
    recordMatrixCall(std::nullopt);
}

void GlMachine::onEnable(const Context& c) { setSwitch(c.call, c.call.args.at(0).toUInt(), true); }
void GlMachine::onDisable(const Context& c) { setSwitch(c.call, c.call.args.at(0).toUInt(), false); }

void GlMachine::setSwitch(const trace::Call& call, uint64_t cap, bool on) {
    if (cap == GL_TEXTURE_2D) return textures_.enable(on);  // with the texture objects (textures.h)
    if (cap == GL_TEXTURE_1D) return textures_.enable1D(on);
    // GL_TEXTURE_GEN_S .. _Q are the active unit's (GL 1.3): unit 0's through the capability table, the others here.
    if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q && textures_.active() != 0) {
        texGenGroup().coord[size_t(cap - GL_TEXTURE_GEN_S)].enabled = on;
        return;
    }
    const Capability* entry = findCapability(cap);
    // A capability the machine keeps no switch for, or one whose use lampa refuses, is off by default and
    // refused when enabled, so disabling it changes nothing.
    if (on && (!entry || entry->use == Capability::Use::Refused)) {
        std::string name;
        if (entry) name = std::string("GL_") + entry->name;
        else if (call.args.at(0).kind() == trace::ValueKind::Enum) name = std::string(call.args[0].asEnum().sig->nameOf(int64_t(cap)));
        if (name.empty() && cap <= UINT32_MAX && glName(uint32_t(cap))) name = std::string("GL_") + glName(uint32_t(cap));
        fail(call, (name.empty() ? hexName(cap) : name) + ": not supported");
    }
    if (!entry) return;
    entry->field(state_) = on;
    // glEnable(GL_COLOR_MATERIAL) copies the current colour at once (Mesa).
    if (cap == GL_COLOR_MATERIAL) colorMaterialTrack();
}

void GlMachine::onLight(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t id = call.args.at(0).toUInt();
    if (id < GL_LIGHT0 || id >= GL_LIGHT0 + kMaxLights) fail(call, "not GL_LIGHT0..7 (GL_INVALID_ENUM)");
    GlLight& l = state_.lighting.lights[size_t(id - GL_LIGHT0)];
    const uint64_t pname = call.args.at(1).toUInt();
    const bool vec = c.entry.form.vector;
    if (c.entry.form.type == ArgType::Int) {
        if (pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR)
            fail(call, "integer light colours: not supported");
    }
    auto scalar = [&] { return float(argValues(call, 2, 1, vec)[0]); };
    switch (pname) {
        case GL_AMBIENT: l.ambient = vec4Of(argValues(call, 2, 4, true)); return;
        case GL_DIFFUSE: l.diffuse = vec4Of(argValues(call, 2, 4, true)); return;
        case GL_SPECULAR: l.specular = vec4Of(argValues(call, 2, 4, true)); return;
        case GL_POSITION: {
            // _mesa_Lightfv: TRANSFORM_POINT by the current modelview; Mesa stores the eye-space position.
            const glm::vec4 p = vec4Of(argValues(call, 2, 4, true));
            float q[4];
            mesa::transformPoint(q, modelview_.back().m, &p[0]);
            l.position = glm::vec4(q[0], q[1], q[2], q[3]);
            return;
        }
        case GL_SPOT_DIRECTION: {
            // TRANSFORM_DIRECTION by the modelview's upper 3x3, stored unnormalised (Mesa normalises later).
            const std::vector<double> d = argValues(call, 2, 3, true);
            const float in[3] = {float(d[0]), float(d[1]), float(d[2])};
            float out[3];
            mesa::transformDirection(out, in, modelview_.back().m);
            l.spotDirection = glm::vec3(out[0], out[1], out[2]);
            return;
        }
        case GL_SPOT_EXPONENT: {
            const float e = scalar();
            if (auto p = spotExponentProblem(e)) return rejected(call, ("spot exponent " + *p + ": GL_INVALID_VALUE").c_str());
            l.spotExponent = e;
            return;
        }
        case GL_SPOT_CUTOFF: {
            const float c = scalar();
            if (auto p = spotCutoffProblem(c)) return rejected(call, ("spot cutoff " + *p + ": GL_INVALID_VALUE").c_str());
            l.spotCutoff = c;
            return;
        }
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION: {
            const float a = scalar();
            if (auto p = attenuationProblem(a)) return rejected(call, ("attenuation " + *p + ": GL_INVALID_VALUE").c_str());
            (pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
             : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                              : l.quadraticAttenuation) = a;
            return;
        }
        default: fail(call, "not a light parameter (GL_INVALID_ENUM)");
    }
}

void GlMachine::onLightModel(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t pname = call.args.at(0).toUInt();
    const bool vec = c.entry.form.vector;
    GlLightModel& model = state_.lighting.model;
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT:
            if (c.entry.form.type != ArgType::Float || !vec) fail(call, "integer light-model ambient: not supported");
            model.ambient = vec4Of(argValues(call, 1, 4, true));
            return;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: model.localViewer = argValues(call, 1, 1, vec)[0] != 0; return;
        case GL_LIGHT_MODEL_TWO_SIDE: model.twoSide = argValues(call, 1, 1, vec)[0] != 0; return;
        case GL_LIGHT_MODEL_COLOR_CONTROL: {
            const double v = argValues(call, 1, 1, vec)[0];
            const auto control = v >= 0 && v < 4294967296.0 && v == double(uint64_t(v)) ? enumFromGl<ColorControl>(uint64_t(v))
                                                                                        : std::nullopt;
            if (!control) fail(call, "not a colour control (GL_INVALID_ENUM)");
            model.colorControl = *control;
            return;
        }
        default: fail(call, "not a light-model parameter (GL_INVALID_ENUM)");
    }
}

void GlMachine::onMaterial(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t pname = call.args.at(1).toUInt();
    const std::optional<Face> face = enumFromGl<Face>(call.args.at(0).toUInt());
    if (!face) fail(call, "not a face (GL_INVALID_ENUM)");
    if (c.entry.form.type == ArgType::Int && pname != GL_SHININESS) fail(call, "integer material colours: not supported");
    const bool vec = c.entry.form.vector;
    // _mesa_Materialfv: while GL_COLOR_MATERIAL is on, the components it tracks are not set by glMaterial.
    const ColorMaterialState& cm = state_.lighting.colorMaterial;
    auto tracked = [&](ColorMaterialMode channel, Face f) {
        return cm.enabled && colorMaterialTracks(cm.mode, cm.face, f, channel);
    };
    for (Face f : {Face::Front, Face::Back}) {
        if ((f == Face::Front && *face == Face::Back) || (f == Face::Back && *face == Face::Front)) continue;
        GlMaterialFace& m = state_.lighting.material[f == Face::Front ? 0 : 1];
        switch (pname) {
            case GL_AMBIENT:
                if (!tracked(ColorMaterialMode::Ambient, f)) m.ambient = vec4Of(argValues(call, 2, 4, true));
                break;
            case GL_DIFFUSE:
                if (!tracked(ColorMaterialMode::Diffuse, f)) m.diffuse = vec4Of(argValues(call, 2, 4, true));
                break;
            case GL_AMBIENT_AND_DIFFUSE:
                if (!tracked(ColorMaterialMode::Ambient, f)) m.ambient = vec4Of(argValues(call, 2, 4, true));
                if (!tracked(ColorMaterialMode::Diffuse, f)) m.diffuse = vec4Of(argValues(call, 2, 4, true));
                break;
            case GL_SPECULAR:
                if (!tracked(ColorMaterialMode::Specular, f)) m.specular = vec4Of(argValues(call, 2, 4, true));
                break;
            case GL_EMISSION:
                if (!tracked(ColorMaterialMode::Emission, f)) m.emission = vec4Of(argValues(call, 2, 4, true));
                break;
            case GL_SHININESS: {
                const float s = float(argValues(call, 2, 1, vec)[0]);
                // Rejected before either face changes (a FRONT_AND_BACK call fails at its first face).
                if (auto p = shininessProblem(s)) return rejected(call, ("shininess " + *p + ": GL_INVALID_VALUE").c_str());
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
        if (lastTaken) beginMaterials_.push_back(state_.lighting.material);
        else beginMaterials_.back() = state_.lighting.material;
    }
    // (glMaterial outside glBegin/glEnd ends the merge of immediate quads, as the importer has always taken it.)
    if (vbo_.attribute(kAttribMaterial, begun_.has_value(), inList()) || !begun_) mergedQuads_.reset();
}

void GlMachine::colorMaterialTrack() {
    // GL 2.1 section 2.14.3: while GL_COLOR_MATERIAL is on, the tracked material components follow the
    // current colour, and keep the last one when it is turned off.
    const ColorMaterialState& cm = state_.lighting.colorMaterial;
    if (!cm.enabled) return;
    for (Face f : {Face::Front, Face::Back}) {
        GlMaterialFace& m = state_.lighting.material[f == Face::Front ? 0 : 1];
        auto follow = [&](ColorMaterialMode channel, glm::vec4& value) {
            if (colorMaterialTracks(cm.mode, cm.face, f, channel)) value = state_.current.color;
        };
        follow(ColorMaterialMode::Emission, m.emission);
        follow(ColorMaterialMode::Ambient, m.ambient);
        follow(ColorMaterialMode::Diffuse, m.diffuse);
        follow(ColorMaterialMode::Specular, m.specular);
    }
}

// Mesa 22.3 main/macros.h: the integer-to-float conversions vbo_attrib_tmp.h applies to glColor and
// glNormal arguments (float arithmetic, as C evaluates it on x86-64).
float convertComponent(ArgType type, double v) {
    switch (type) {
        case ArgType::Byte: return (2.0f * float(v) + 1.0f) * (1.0f / 255.0f);                 // BYTE_TO_FLOAT
        case ArgType::Short: return (2.0f * float(v) + 1.0f) * (1.0f / 65535.0f);              // SHORT_TO_FLOAT
        case ArgType::Int: return float((2.0f * float(v) + 1.0f) * (1.0f / 4294967294.0f));    // INT_TO_FLOAT
        case ArgType::UByte: return float(v) / 255.0f;                                        // UBYTE_TO_FLOAT's table
        case ArgType::UShort: return float(v) * (1.0f / 65535.0f);                            // USHORT_TO_FLOAT
        case ArgType::UInt: return float(v * (1.0f / 4294967295.0));                           // UINT_TO_FLOAT
        default: return float(v);                                                              // f, d
    }
}

void GlMachine::emitVertex(const trace::Call& call, const glm::vec3& p) {
    if (!begun_) return;  // outside glBegin/glEnd a glVertex draws nothing (undefined; Mesa ignores it)
    if (vertices_.size() >= limits_.maxFrameVertices)
        overBudget(call, std::to_string(vertices_.size() + 1) + " vertices in one glBegin (call " +
                             std::to_string(beginCall_) + ")", &ImportLimits::maxFrameVertices);
    const CurrentGroup& cur = state_.current;
    ImportVertex v{p, cur.normal, cur.color, glm::vec2(cur.texCoord), {}, cur.fogCoord};
    for (size_t u = 0; u < cur.unitTexCoord.size(); ++u) {
        v.unitTexCoord[u] = glm::vec2(cur.unitTexCoord[u]);
        if (cur.unitTexCoord[u].z != 0) unitTexCoordR_ |= 1u << u;
    }
    vertices_.push_back(v);
    texCoordR_ = texCoordR_ || cur.texCoord.z != 0;
    vbo_.vertex(inList());
    vertexMaterial_.push_back(uint32_t(beginMaterials_.size() - 1));
}

// glVertex{2,3,4}{s,i,f,d}[v]: coordinates are not normalised, each is converted to float as is (GL 2.1
// section 2.7).
void GlMachine::onVertex(const Context& c) {
    const CallForm& f = c.entry.form;
    const std::vector<double> v = argValues(c.call, 0, f.count, f.vector);
    if (f.count == 4 && float(v[3]) != 1.0f) fail(c.call, "a vertex w other than 1: not supported");
    emitVertex(c.call, glm::vec3(float(v[0]), float(v[1]), f.count >= 3 ? float(v[2]) : 0.0f));
}

// glNormal3{b,s,i,f,d}[v].
void GlMachine::onNormal(const Context& c) {
    const CallForm& f = c.entry.form;
    const std::vector<double> v = argValues(c.call, 0, 3, f.vector);
    state_.current.normal = glm::vec3(convertComponent(f.type, v[0]), convertComponent(f.type, v[1]), convertComponent(f.type, v[2]));
    if (vbo_.attribute(kAttribNormal, begun_.has_value(), inList())) mergedQuads_.reset();
}

// glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]; glColor3*: alpha 1.
void GlMachine::onColor(const Context& c) {
    const CallForm& f = c.entry.form;
    const std::vector<double> v = argValues(c.call, 0, f.count, f.vector);
    glm::vec4 colour(1.0f);
    for (size_t i = 0; i < f.count; ++i) colour[int(i)] = convertComponent(f.type, v[i]);
    state_.current.color = colour;  // unclamped, as GL keeps it (end() clamps the drawn vertices)
    colorMaterialTrack();
    if (vbo_.attribute(kAttribColor, begun_.has_value(), inList())) mergedQuads_.reset();
}

// glFogCoord{f,d}[v] (GL 1.4 section 2.7, and EXT_fog_coord's): the current fog coordinate, as given (not
// clamped or normalised); read by fog under GL_FOG_COORD_SRC GL_FOG_COORD (FogState::fromCoord).
void GlMachine::onFogCoord(const Context& c) {
    state_.current.fogCoord = float(argValues(c.call, 0, 1, c.entry.form.vector)[0]);
    if (vbo_.attribute(kAttribFogCoord, begun_.has_value(), inList())) mergedQuads_.reset();
}

// glTexCoord{1,2,3,4}{s,i,f,d}[v]: the current (s, t, r, q), missing t and r 0 and q 1; integers are not
// normalised, each value is converted to float as is (GL 2.1 section 2.7). A 2D texture with the identity
// texture matrix reads s/q and t/q; r is unused. lampa's TEXCOORD_0 has q = 1.
void GlMachine::onTexCoord(const Context& c) {
    const CallForm& f = c.entry.form;
    const std::vector<double> v = argValues(c.call, 0, f.count, f.vector);
    glm::vec4 t(0, 0, 0, 1);
    for (size_t i = 0; i < f.count; ++i) t[int(i)] = float(v[i]);
    setUnitTexCoord(c.call, 0, t);
    if (vbo_.attribute(kAttribTexCoord, begun_.has_value(), inList())) mergedQuads_.reset();
}

// glMultiTexCoord{1,2,3,4}{s,i,f,d}[v](target, ...) (GL 1.3): unit target - GL_TEXTURE0's current coordinate, as
// glTexCoord's for unit 0; a unit past 7 is GL_INVALID_ENUM (no effect).
void GlMachine::onMultiTexCoord(const Context& c) {
    const CallForm& f = c.entry.form;
    const uint64_t unit = argUInt(c.call, 0);
    if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureUnits) return rejected(c.call, "GL_INVALID_ENUM");
    const std::vector<double> v = argValues(c.call, 1, f.count, f.vector);
    glm::vec4 t(0, 0, 0, 1);
    for (size_t i = 0; i < f.count; ++i) t[int(i)] = float(v[i]);
    setUnitTexCoord(c.call, size_t(unit - GL_TEXTURE0), t);
    if (vbo_.attribute(kAttribTexCoord, begun_.has_value(), inList())) mergedQuads_.reset();
}

void GlMachine::setUnitTexCoord(const trace::Call& call, size_t unit, const glm::vec4& t) {
    if (t.w != 1.0f) fail(call, "a texture coordinate q other than 1: not supported");
    if (unit == 0) state_.current.texCoord = t;
    else state_.current.unitTexCoord[unit - 1] = t;
}

void GlMachine::onShadeModel(const Context& c) {
    const auto m = enumFromGl<ShadeModel>(argUInt(c.call, 0));
    if (!m) fail(c.call, "not GL_FLAT or GL_SMOOTH (GL_INVALID_ENUM)");
    state_.lighting.shadeModel = *m;
}

void GlMachine::onFrontFace(const Context& c) {
    const auto m = enumFromGl<FrontFace>(argUInt(c.call, 0));
    if (!m) fail(c.call, "not GL_CW or GL_CCW (GL_INVALID_ENUM)");
    state_.polygon.frontFace = *m;
}

void GlMachine::onCullFace(const Context& c) {
    const auto m = enumFromGl<Face>(argUInt(c.call, 0));
    if (!m) fail(c.call, "not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK (GL_INVALID_ENUM)");
    state_.polygon.cullFace = *m;
}

void GlMachine::onColorMaterial(const Context& c) {
    const auto face = enumFromGl<Face>(argUInt(c.call, 0));
    const auto mode = enumFromGl<ColorMaterialMode>(argUInt(c.call, 1));
    if (!face) fail(c.call, "not a face (GL_INVALID_ENUM)");
    if (!mode) fail(c.call, "not a colour material mode (GL_INVALID_ENUM)");
    state_.lighting.colorMaterial.face = *face;
    state_.lighting.colorMaterial.mode = *mode;
    colorMaterialTrack();
}

// GL_FILL is the default; GL_LINE and GL_POINT draw polygons as lines or points (checked at the draw:
// drawnPolygonMode).
void GlMachine::onPolygonMode(const Context& c) {
    const auto face = enumFromGl<Face>(argUInt(c.call, 0));
    const auto mode = enumFromGl<PolygonMode>(argUInt(c.call, 1));
    if (!mode) fail(c.call, "not a polygon mode (GL_INVALID_ENUM)");
    if (!face) fail(c.call, "not a face (GL_INVALID_ENUM)");
    if (*face != Face::Back) state_.polygon.mode[0] = *mode;
    if (*face != Face::Front) state_.polygon.mode[1] = *mode;
}

// glPolygonOffset(factor, units) (GL 2.1 section 3.5.5): stored as floats, as Mesa does.
void GlMachine::onPolygonOffset(const Context& c) {
    const double factor = argNum(c.call, 0), units = argNum(c.call, 1);
    // Finite values only (an infinite or NaN offset is no depth lampa's scene can hold).
    if (!(std::abs(factor) < 1e30 && std::abs(units) < 1e30)) fail(c.call, "a factor or units not a finite number: not supported");
    state_.polygon.offset.factor = float(factor);
    state_.polygon.offset.units = float(units);
}

// glStencilFunc, glStencilOp, glStencilMask, glClearStencil (GL 2.1 sections 4.1.5, 4.2.2, 4.2.3): an
// unknown function or operation (GL_INVALID_ENUM) leaves the state as it was.
void GlMachine::onStencilFunc(const Context& c) {
    const auto f = enumFromGl<CompareFunc>(argUInt(c.call, 0));
    if (!f) return rejected(c.call, "GL_INVALID_ENUM");
    state_.stencil.func = *f;
    state_.stencil.ref = int32_t(c.call.args.at(1).toSInt());
    state_.stencil.valueMask = uint32_t(argUInt(c.call, 2));
}

void GlMachine::onStencilOp(const Context& c) {
    const auto a = enumFromGl<StencilOp>(argUInt(c.call, 0)), b = enumFromGl<StencilOp>(argUInt(c.call, 1)),
               z = enumFromGl<StencilOp>(argUInt(c.call, 2));
    if (!a || !b || !z) return rejected(c.call, "GL_INVALID_ENUM");
    state_.stencil.fail = *a;
    state_.stencil.depthFail = *b;
    state_.stencil.depthPass = *z;
}

void GlMachine::onStencilMask(const Context& c) { state_.stencil.writeMask = uint32_t(argUInt(c.call, 0)); }

void GlMachine::onClearStencil(const Context& c) { state_.stencil.clear = int32_t(c.call.args.at(0).toSInt()); }

// glDepthRange(near, far): each clamped to [0, 1], stored as floats (Mesa's gl_viewport_attrib).
void GlMachine::onDepthRange(const Context& c) {
    const double n = argNum(c.call, 0), f = argNum(c.call, 1);
    if (std::isnan(n) || std::isnan(f)) fail(c.call, "a depth range that is not a number: not supported");
    state_.viewport.depthRange = {float(std::clamp(n, 0.0, 1.0)), float(std::clamp(f, 0.0, 1.0))};
}

void GlMachine::onLogicOp(const Context& c) {
    if (const auto op = enumFromGl<LogicOp>(argUInt(c.call, 0))) state_.color.logic.op = *op;
    else rejected(c.call, "GL_INVALID_ENUM");
}

// glFog{if}[v] (GL 2.1 section 3.10, Mesa's fog.c): the mode, density (GL_INVALID_VALUE below 0), start, end,
// index and coordinate source as numbers or enums in any form; the colour from glFogfv, clamped to [0, 1] (the
// value llvmpipe's fixed-point colour buffer is fogged with: STATE_FOG_COLOR under clamped fragment colours).
// A value GL rejects: no effect, as in GL.
void GlMachine::onFog(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t pname = argUInt(call, 0);
    const bool vec = c.entry.form.vector;
    FogGroup& fog = state_.fog;
    if (pname == GL_FOG_COLOR) {
        if (!vec) return rejected(call, "GL_INVALID_ENUM");  // a colour needs the v form
        if (c.entry.form.type != ArgType::Float) fail(call, "an integer fog colour: not supported");
        fog.color = glm::clamp(vec4Of(argValues(call, 1, 4, true)), 0.0f, 1.0f);
        return;
    }
    const double v = argValues(call, 1, 1, vec)[0];
    switch (pname) {
        case GL_FOG_MODE:
            if (const auto m = enumFromGl<FogMode>(enumOfNumber(v))) fog.mode = *m;
            else rejected(call, "GL_INVALID_ENUM");
            return;
        case GL_FOG_DENSITY:
            if (v >= 0) fog.density = float(v);
            else rejected(call, "GL_INVALID_VALUE");
            return;
        case GL_FOG_START: fog.start = float(v); return;
        case GL_FOG_END: fog.end = float(v); return;
        case GL_FOG_INDEX: fog.index = float(v); return;
        case GL_FOG_COORD_SRC:
            if (enumOfNumber(v) == GL_FOG_COORD) fog.fromCoord = true;
            else if (enumOfNumber(v) == GL_FRAGMENT_DEPTH) fog.fromCoord = false;
            else rejected(call, "GL_INVALID_ENUM");
            return;
        default: rejected(call, "GL_INVALID_ENUM");
    }
}

TexGenGroup& GlMachine::texGenGroup() {
    const size_t u = textures_.active();
    return u == 0 ? state_.texGen : state_.unitTexGen[u - 1];
}

// glActiveTexture(GL_TEXTURE0 + i) (GL 1.3): the unit glTexEnv, glBindTexture, glTexImage, glTexParameter,
// GL_TEXTURE_2D, glTexGen and the GL_TEXTURE matrix stack act on; i < 8 (llvmpipe's units for GL 1.x), else
// GL_INVALID_ENUM (no effect).
void GlMachine::onActiveTexture(const Context& c) {
    const uint64_t unit = argUInt(c.call, 0);
    if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureUnits) return rejected(c.call, "GL_INVALID_ENUM");
    textures_.setActive(size_t(unit - GL_TEXTURE0));
}

// glTexGen{i,f,d}[v] (GL 2.1 section 2.12.4, Mesa's texgen.c) of the active texture unit: GL_TEXTURE_GEN_MODE (SPHERE_MAP
// for s and t only, REFLECTION_MAP and NORMAL_MAP for s, t and r, as texgen.c accepts them), GL_OBJECT_PLANE
// as given, GL_EYE_PLANE times the inverse of the current modelview (_mesa_transform_vector: each component a
// row of the inverse dotted with the plane, in float). A value GL rejects: no effect, as in GL.
void GlMachine::onTexGen(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t coord = argUInt(call, 0), pname = argUInt(call, 1);
    if (coord < GL_S || coord > GL_Q) return rejected(call, "GL_INVALID_ENUM");
    TexGenGroup::Coord& g = texGenGroup().coord[size_t(coord - GL_S)];  // the active unit's
    const bool vec = c.entry.form.vector;
    switch (pname) {
        case GL_TEXTURE_GEN_MODE: {
            const auto m = enumFromGl<TexGenMode>(enumOfNumber(argValues(call, 2, 1, vec)[0]));
            const bool linear = m && (*m == TexGenMode::ObjectLinear || *m == TexGenMode::EyeLinear);
            if (!m || (coord == GL_Q && !linear) || (coord == GL_R && *m == TexGenMode::SphereMap))
                return rejected(call, "GL_INVALID_ENUM");
            g.mode = *m;
            return;
        }
        case GL_OBJECT_PLANE:
        case GL_EYE_PLANE: {
            if (!vec) return rejected(call, "GL_INVALID_ENUM");
            const glm::vec4 p = vec4Of(argValues(call, 2, 4, true));
            if (pname == GL_OBJECT_PLANE) {
                g.objectPlane = p;
                return;
            }
            // Mesa analyses a dirty modelview first (_math_matrix_analyse: its type, then the inverse).
            mesa::Matrix mv = modelview_.back();
            mesa::validate(mv);
            const float* inv = mv.inv;
            for (int i = 0; i < 4; ++i)
                g.eyePlane[i] = p[0] * inv[4 * i] + p[1] * inv[4 * i + 1] + p[2] * inv[4 * i + 2] + p[3] * inv[4 * i + 3];
            return;
        }
        default: rejected(call, "GL_INVALID_ENUM");
    }
}

// glClipPlane(plane, equation) (GL 2.1 section 2.12, Mesa's clip.c): the doubles as floats, times the inverse
// of the current modelview (analysed first), as _mesa_transform_vector does; GL stores that eye-space plane.
void GlMachine::onClipPlane(const Context& c) {
    const trace::Call& call = c.call;
    const uint64_t plane = argUInt(call, 0);
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return rejected(call, "GL_INVALID_ENUM");
    const std::vector<double> v = argValues(call, 1, 4, true);
    const float eq[4] = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
    mesa::Matrix mv = modelview_.back();
    mesa::validate(mv);
    glm::vec4& out = state_.transform.clipPlanes[size_t(plane - GL_CLIP_PLANE0)];
    for (int i = 0; i < 4; ++i)
        out[i] = eq[0] * mv.inv[4 * i] + eq[1] * mv.inv[4 * i + 1] + eq[2] * mv.inv[4 * i + 2] + eq[3] * mv.inv[4 * i + 3];
}

void GlMachine::onRenderMode(const Context& c) {
    const uint64_t mode = argUInt(c.call, 0);
    if (mode == GL_RENDER || mode == GL_SELECT || mode == GL_FEEDBACK) rendering_ = mode == GL_RENDER;
    else rejected(c.call, "GL_INVALID_ENUM");
}

void GlMachine::onDepthFunc(const Context& c) {
    if (const auto f = enumFromGl<CompareFunc>(argUInt(c.call, 0))) state_.depth.func = *f;
    else rejected(c.call, "GL_INVALID_ENUM");
}

void GlMachine::onDepthMask(const Context& c) { state_.depth.mask = argUInt(c.call, 0) != 0; }

// A value GL rejects (GL 2.1 section 2.5: the command has no effect besides the error) leaves the state as it
// was, as in GL -- GL_INVALID_ENUM: glBlendFunc(GL_NEVER, ...), glDepthFunc(0); GL_INVALID_VALUE: glScissor's
// negative width, glLineWidth(0), and the light and material values measured on Mesa 22.3 (glMaterialf
// GL_SHININESS 182, glLightf of a spot exponent 200, a cutoff 100, a negative attenuation); the import says so
// in its warnings, once per message with a count.
void GlMachine::rejected(const trace::Call& call, const char* error) {
    warn(call, std::string(error) + ": the call has no effect, as in GL");
}

void GlMachine::onScissor(const Context& c) {
    const auto i = [&](size_t k) { return int(c.call.args.at(k).toSInt()); };
    if (i(2) < 0 || i(3) < 0) return rejected(c.call, "GL_INVALID_VALUE");
    state_.scissor.box = glm::ivec4(i(0), i(1), i(2), i(3));
    scissorBoxSet_ = true;
}

void GlMachine::onLineWidth(const Context& c) {
    const double w = argNum(c.call, 0);
    if (w > 0) state_.line.width = float(w);
    else rejected(c.call, "GL_INVALID_VALUE");
}

void GlMachine::onLineStipple(const Context& c) {
    // GL 2.1 section 3.4.2: the factor is clamped to [1, 256].
    state_.line.stippleFactor = int32_t(std::clamp<int64_t>(c.call.args.at(0).toSInt(), 1, 256));
    state_.line.stipplePattern = uint16_t(argUInt(c.call, 1));
}

void GlMachine::onPointSize(const Context& c) {
    const double s = argNum(c.call, 0);
    if (s > 0) state_.point.size = float(s);
    else rejected(c.call, "GL_INVALID_VALUE");
}

// glBlendFunc(src, dst) and glBlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha) (GL 2.1 section 4.1.8,
// table 4.2; GL_SRC_ALPHA_SATURATE is a source factor only). A factor GL rejects: no effect, as in GL.
void GlMachine::onBlendFunc(const Context& c) { setBlendFactors(c.call, 2); }
void GlMachine::onBlendFuncSeparate(const Context& c) { setBlendFactors(c.call, 4); }

void GlMachine::setBlendFactors(const trace::Call& call, size_t count) {
    std::array<BlendFactor, 4> f{};
    for (size_t i = 0; i < count; ++i) {
        const auto e = enumFromGl<BlendFactor>(argUInt(call, i));
        if (!e || ((i == 1 || i == 3) && *e == BlendFactor::SrcAlphaSaturate)) return rejected(call, "GL_INVALID_ENUM");
        f[i] = *e;
    }
    if (count == 2) f[2] = f[0], f[3] = f[1];  // glBlendFunc sets the alpha factors too
    BlendState& b = state_.color.blend;
    b.srcRGB = f[0], b.dstRGB = f[1], b.srcAlpha = f[2], b.dstAlpha = f[3];
}

// glBlendEquation(mode), glBlendEquationSeparate(modeRGB, modeAlpha) (GL 2.1 section 4.1.8).
void GlMachine::onBlendEquation(const Context& c) { setBlendEquations(c.call, 1); }
void GlMachine::onBlendEquationSeparate(const Context& c) { setBlendEquations(c.call, 2); }

void GlMachine::setBlendEquations(const trace::Call& call, size_t count) {
    const auto rgb = enumFromGl<BlendEquation>(argUInt(call, 0));
    const auto alpha = count == 2 ? enumFromGl<BlendEquation>(argUInt(call, 1)) : rgb;
    if (!rgb || !alpha) return rejected(call, "GL_INVALID_ENUM");
    state_.color.blend.equationRGB = *rgb;
    state_.color.blend.equationAlpha = *alpha;
}

// glColorMask (GL 2.1 section 4.2.2): per channel, written or not.
void GlMachine::onColorMask(const Context& c) {
    for (size_t i = 0; i < 4; ++i) state_.color.colorMask[i] = argUInt(c.call, i) != 0;
}

// glBlendColor, clamped to [0, 1] (GL 2.1 section 4.1.8, fixed-point colour buffer).
void GlMachine::onBlendColor(const Context& c) {
    for (int i = 0; i < 4; ++i)
        state_.color.blend.color[i] = std::clamp(float(argNum(c.call, size_t(i))), 0.0f, 1.0f);
}

void GlMachine::onAlphaFunc(const Context& c) {
    const auto f = enumFromGl<CompareFunc>(argUInt(c.call, 0));
    if (!f) return rejected(c.call, "GL_INVALID_ENUM");
    state_.color.alphaFunc = *f;
    state_.color.alphaRef = std::clamp(float(argNum(c.call, 1)), 0.0f, 1.0f);  // GL 2.1 section 4.1.4
}

GlState GlMachine::drawState() const {
    // The renderers' view of the groups: lights as glLight stored them, the light model, the switches.
    GlState s;
    s.lighting = state_.lighting.enabled;
    s.lights = state_.lighting.lights;
    // A positional light's position is homogeneous (GL 2.1 section 2.14.1: VPpli is the vector between the
    // points the two homogeneous positions name): the eye-space (x, y, z, w != 0) glLight stored lights as
    // (x, y, z) times 1/w, w 1 -- Mesa's light.c divides so ("divide by W", wInv = 1.0F / w) -- which is what
    // lampa's lights carry. Measured: tests/trace_programs/trace_lights_between.c `light-w` (w 0.1 and 2.5),
    // 0 pixels; taking (x, y, z) as they are, 16,447.
    for (GlLight& l : s.lights)
        if (l.position.w != 0) l.position = glm::vec4(glm::vec3(l.position) * (1.0f / l.position.w), 1.0f);
    s.lightModel = state_.lighting.model;
    s.lightModel.twoSide = state_.lighting.model.twoSide.value_or(false);  // GL's default when never set
    s.normalize = state_.transform.normalize;
    s.rescaleNormal = state_.transform.rescaleNormal;
    s.frontFace = state_.polygon.frontFace;
    s.cullFace = !state_.polygon.cullEnabled          ? CullMode::None
                 : state_.polygon.cullFace == Face::Front ? CullMode::Front
                 : state_.polygon.cullFace == Face::Back  ? CullMode::Back
                                                          : CullMode::FrontAndBack;
    s.shadeModel = ShadeModel::Smooth;  // per draw (the draw's material)
    // The per-fragment state, where it differs from lampa's scene rule for an opaque material (gl_state.h): an
    // ordinary program's frame keeps the scene's default and writes no "depth" or "blend".
    DepthState depth = state_.depth;
    // No depth buffer: the test passes every fragment and nothing is written (GL 2.1 section 4.1.6), which
    // is the test off.
    if (!framebuffer_.depth) depth.test = depth.mask = false;
    if (depth != sceneDepth(false)) s.depth = depth;
    if (state_.color.blend.enabled) s.blend = state_.color.blend;
    if (state_.color.colorMask != kAllChannels) s.colorMask = state_.color.colorMask;
    if (state_.color.alphaTest) s.alphaTest = AlphaTestState{true, state_.color.alphaFunc, state_.color.alphaRef};
    // GL_SCISSOR_TEST with the program's glScissor box; before any glScissor the box is the window's (GL's
    // initial value, Mesa's at the first MakeCurrent), which the scene's framebuffer is: no limit.
    if (state_.scissor.test && scissorBoxSet_) s.scissor = ScissorState{true, state_.scissor.box};
    if (state_.polygon.offset.any()) s.polygonOffset = state_.polygon.offset;  // each mode's switch (drawIndices' draws)
    // The program's 8-bit stencil buffer (docs/trace-import.md); without one the test passes and nothing is
    // written (GL 2.1 section 4.1.5), which is the test off.
    if (state_.stencil.test && framebuffer_.stencil) s.stencil = state_.stencil;
    s.depthRange = state_.viewport.depthRange;
    if (state_.color.logic.enabled) s.logicOp = state_.color.logic;
    if (state_.fog.enabled) s.fog = state_.fog;  // the per-draw part (FogState)
    for (int i = 0; i < kMaxClipPlanes; ++i)  // the enabled user clip planes, in GL's order
        if (state_.transform.clipPlaneEnabled[size_t(i)]) s.clipPlanes.eyePlanes.push_back(state_.transform.clipPlanes[size_t(i)]);
    for (size_t k = 0; k < 4; ++k) {  // s, t, r, q: the switch, the mode and the plane it uses
        const TexGenGroup::Coord& g = state_.texGen.coord[k];
        if (!g.enabled) continue;
        s.texGen.coord[k] = TexGenCoord{true, g.mode, g.mode == TexGenMode::ObjectLinear ? g.objectPlane
                                                      : g.mode == TexGenMode::EyeLinear  ? g.eyePlane
                                                                                         : glm::vec4(0)};
    }
    return s;
}

// GL keeps the current colour unclamped; the vertex colour is clamped to [0, 1] per vertex, before
// interpolation (GL 2.1 section 2.14.9 with GL_CLAMP_VERTEX_COLOR's default; llvmpipe: the draw module's
// clamp_vertex_color). With lighting off the colour is that output: clamping it here is GL's pixels, and
// lampa's COLOR_0 is [0, 1]. Lit without colour material it is unused. Under GL_COLOR_MATERIAL it is the
// material, unclamped (ffvertex_prog.c reads the input as it is): kept as it is (gltf_export writes it as
// _LAMPA_COLOR beside a clamped COLOR_0).
void GlMachine::clampVertexColours(const trace::Call& call, ImportedDraw& d) const {
    const auto inside = [](const glm::vec4& c) {
        return c.r >= 0 && c.r <= 1 && c.g >= 0 && c.g <= 1 && c.b >= 0 && c.b <= 1 && c.a >= 0 && c.a <= 1;
    };
    bool all = true;
    for (const ImportVertex& v : d.vertices) all = all && inside(v.color);
    if (all) return;
    for (const ImportVertex& v : d.vertices)
        if (glm::any(glm::isnan(v.color))) fail(call, "a colour component that is not a number: not supported");
    if (state_.lighting.enabled && state_.lighting.colorMaterial.enabled) return;
    for (ImportVertex& v : d.vertices) v.color = glm::clamp(v.color, 0.0f, 1.0f);
}

// Per vertex of the draw being assembled, whether it is outside the view volume or an enabled user clip plane
// (Mesa's draw module then sends its triangles through the clipper).
std::vector<bool> GlMachine::verticesClipped() const {
    std::vector<glm::vec3> positions(vertices_.size());
    for (size_t i = 0; i < vertices_.size(); ++i) positions[i] = vertices_[i].position;
    std::vector<bool> outside = outsideViewVolume(positions, modelview_.back(), projection_.back());
    std::vector<glm::vec4> planes;
    for (int i = 0; i < kMaxClipPlanes; ++i)
        if (state_.transform.clipPlaneEnabled[size_t(i)]) planes.push_back(state_.transform.clipPlanes[size_t(i)]);
    markOutsideClipPlanes(outside, positions, modelview_.back(), planes);
    return outside;
}

// The glPolygonMode of the faces a polygon draw shows (GL 2.1 section 3.5.4): the back faces' when culling
// leaves only them, else the front faces' (drawnPolygonMode checks that both agree).
PolygonMode GlMachine::shownPolygonMode() const {
    const std::array<PolygonMode, 2>& m = state_.polygon.mode;
    const bool cull = state_.polygon.cullEnabled;
    if (cull && state_.polygon.cullFace == Face::FrontAndBack) return PolygonMode::Fill;  // nothing drawn
    return cull && state_.polygon.cullFace == Face::Front ? m[1] : m[0];
}

// glPolygonMode of the faces a polygon draw shows (GL 2.1 section 3.5.4), front and back: culling leaves one
// face, whose mode both get. GL_LINE is the triangles' edges as lines, GL_POINT
// their vertices as points (the line or point state and llvmpipe's draw module, its unfilled stage, on both
// sides); quads and polygons show only their own edges (the node's 1.2 "primitiveMode": Mesa's edge flags,
// listed by scene/polygon_split.h unfilledIndices). What it cannot carry yet is refused.
std::pair<PolygonMode, PolygonMode> GlMachine::drawnPolygonMode(const trace::Call& call, PrimitiveMode mode) const {
    const std::array<PolygonMode, 2>& m = state_.polygon.mode;
    const bool cull = state_.polygon.cullEnabled;
    // Without culling each face in its own mode (lampa draws each run of faces in its mode, in GL's order:
    // engine/vk/renderer.cpp); with it, the shown face's.
    const std::pair<PolygonMode, PolygonMode> drawn = cull ? std::pair{shownPolygonMode(), shownPolygonMode()} : std::pair{m[0], m[1]};
    // Faces in two modes under a polygon offset: Mesa's draw module decides whether to offset from the mode of
    // the first triangle after its pipeline was last flushed and then offsets every triangle or none
    // (draw_pipe_offset.c offset_first_tri; measured: trace_fragment faces, GL_POLYGON_OFFSET_POINT offset its
    // filled back faces too, GL_POLYGON_OFFSET_FILL none of them), which a draw alone does not tell.
    if (drawn.first != drawn.second && state_.polygon.offset.any())
        fail(call, std::string("glPolygonMode GL_") + toString(drawn.first) + " for front faces and GL_" + toString(drawn.second) +
                       " for back faces under a polygon offset: not supported");
    for (const PolygonMode shown : {drawn.first, drawn.second}) {
        if (shown == PolygonMode::Fill) continue;
        const std::string what = std::string("drawing with glPolygonMode GL_") + toString(shown);
        if (mode == PrimitiveMode::Quads || mode == PrimitiveMode::QuadStrip || mode == PrimitiveMode::Polygon) {
            // lampa draws the edges as a list of lines, restarting the stipple pattern where GL's continues
            // around the quad or polygon (draw_decompose_tmp.h resets it at the first triangle only).
            if (shown == PolygonMode::Line && state_.line.stipple)
                fail(call, what + " of quads or polygons with GL_LINE_STIPPLE: not supported");
            // GL_FLAT: GL gives every edge and point of a triangle its provoking vertex's colours
            // (draw_pipe_flatshade.c before the unfilled stage); lampa's lines and points take their own
            // vertices' (measured: trace_fragment edges with its lit quads flat, 444 pixels off).
            if (state_.lighting.shadeModel == ShadeModel::Flat)
                fail(call, what + " of quads or polygons under glShadeModel(GL_FLAT): not supported");
            // The offset is the triangle's (its depth slope), which lampa's lines and points do not have.
            if (state_.polygon.offset.enabledFor(shown))
                fail(call, what + " of quads or polygons with GL_POLYGON_OFFSET_" + toString(shown) + ": not supported");
            // GL clips the polygon, then draws its edges (and draws the edges clipping makes against a user
            // clip plane, draw_pipe_clip.c); lampa's lines and points are clipped as such: only unclipped ones
            // agree.
            for (const bool o : verticesClipped())
                if (o)
                    fail(call, what + " of quads or polygons that clipping cuts (a vertex outside the view volume or a clip plane): not supported");
        }
        if (shown == PolygonMode::Point && state_.point.smooth) fail(call, what + " and GL_POINT_SMOOTH: not supported");
    }
    return drawn;
}

// Immediate smooth quads merged with the ones before (Mesa's vbo merges consecutive glBegin(GL_QUADS) pairs
// into one primitive; measured on OSMesa: a grid of one glBegin per quad splits as the same grid in one glBegin,
// every quad of a clipped run the pipeline's way): the draw's vertices continue the merged primitive, and every
// part in a run that this draw's vertices make clipped is split again (primitive_assembly.h mergedQuadIndices).
void GlMachine::mergeQuads(size_t draw, const std::vector<bool>& outside) {
    MergedQuads& m = mergedQuads_ ? *mergedQuads_ : mergedQuads_.emplace();
    const uint32_t offset = m.vertices, count = uint32_t(outside.size());
    m.parts.push_back({draw, offset, count});
    m.vertices += count;
    m.clipped.resize((size_t(m.vertices) + kQuadSegment - 1) / kQuadSegment, false);
    std::vector<size_t> flipped;
    for (uint32_t i = 0; i < count; ++i) {
        const size_t segment = (size_t(offset) + i) / kQuadSegment;
        if (outside[i] && !m.clipped[segment]) {
            m.clipped[segment] = true;
            flipped.push_back(segment);
        }
    }
    // Each run turns clipped at most once, so the earlier parts are looked at no more often than there are runs.
    const MergedQuads::Part& last = m.parts.back();
    frame_.draws.at(last.draw).indices = mergedQuadIndices(last.offset, last.count, m.clipped);
    if (flipped.empty()) return;
    for (const MergedQuads::Part& p : m.parts) {
        const size_t first = p.offset / kQuadSegment, end = (size_t(p.offset) + std::max(p.count, 1u) - 1) / kQuadSegment;
        bool touched = false;
        for (const size_t f : flipped) touched = touched || (f >= first && f <= end);
        if (touched && &p != &last) frame_.draws.at(p.draw).indices = mergedQuadIndices(p.offset, p.count, m.clipped);
    }
}

// What a draw samples (GlTextures::forDraw); a textured draw's coordinates must be finite (glTF's accessors
// hold finite numbers; a NaN or infinite coordinate samples no texel lampa can name: xscreensaver splitflap).
// A textured draw carries the GL_TEXTURE matrix (GL 2.1 section 2.11.2; Mesa's texmat_enabled: other than the
// identity) and the texgen of s, t, r and q (drawState).
std::shared_ptr<const Texture> GlMachine::texturedDraw(const trace::Call& call, ImportedDraw& d) {
    if (bitmapTexture_) return bitmapTexture_;  // glBitmap's quad: its mask, GL_MODULATE, no unit past 0 (pixel_rectangles.cpp)
    texturedUnits(call, d);
    std::shared_ptr<const Texture> t = textures_.forDraw(call);
    if (!t) return t;
    for (const ImportVertex& v : d.vertices)
        if (!std::isfinite(v.texCoord.x) || !std::isfinite(v.texCoord.y))
            fail(call, "a texture coordinate that is not a finite number: not supported");
    const mesa::Matrix& m = texture_[0].back();
    const mesa::Matrix identity = mesa::identityMatrix();
    if (std::memcmp(m.m, identity.m, sizeof identity.m) != 0) {
        glm::mat4 columns;
        std::memcpy(&columns[0][0], m.m, sizeof m.m);
        d.gl.textureMatrix = columns;
        // The scene's TEXCOORD holds s and t, its r is GL's 0: a given r reaches the lookup through the matrix's
        // third column unless texgen of r replaces it.
        if (texCoordR_ && !d.gl.texGen.coord[2].enabled && columns[2] != glm::vec4(0))
            fail(call, "a texture coordinate r other than 0 under a texture matrix that reads it: not supported");
    }
    if (textures_.samplesOneD()) {
        // A 1-D texture reads s alone (GL 2.1 section 3.8): lampa's W x 1 texture at t = 0.5, its row's centre
        // (the edge clamp, textures.cpp). A texture matrix or texgen of t or q could move s or need t: refused.
        if (d.gl.textureMatrix) fail(call, "GL_TEXTURE_1D with a texture matrix: not supported");
        if (d.gl.texGen.coord[1].enabled) fail(call, "GL_TEXTURE_1D with texgen of t: not supported");
        if (d.gl.texGen.coord[3].enabled) fail(call, "GL_TEXTURE_1D with texgen of q: not supported");
        for (ImportVertex& v : d.vertices) v.texCoord.y = 0.5f;
    }
    // glTexEnv (GL 2.1 section 3.8.13) of this texture's base format, where lampa draws the pair.
    d.gl.texEnv = textures_.env();
    if (const char* why = texEnvProblem(d.gl.texEnv.mode, t->baseFormat)) fail(call, why);
    return t;
}

// GL 1.3 multitexture: units 1 .. 7 that sample a texture at this draw (GlTextures::forDraw of each), with the
// unit's glTexEnv, glTexGen and GL_TEXTURE matrix, in d.gl.textureUnits (their textures in d.unitTextures, the
// TEXCOORD set the unit's own number: gltf_export writes unit u's coordinates as TEXCOORD_u). Units past the last
// one on are left out. What unit 0 refuses is refused for each (coordinates that are not finite, an r other than 0
// under a matrix that reads it, an environment and format lampa does not draw); and 1-D textures past unit 0.
void GlMachine::texturedUnits(const trace::Call& call, ImportedDraw& d) {
    for (size_t u = 1; u < size_t(kMaxTextureUnits); ++u) {
        std::shared_ptr<const Texture> t = textures_.forDraw(call, u);
        if (!t) continue;
        const std::string unit = "texture unit " + std::to_string(u) + ": ";
        if (textures_.samplesOneD(u)) fail(call, unit + "GL_TEXTURE_1D past unit 0: not supported");
        for (const ImportVertex& v : d.vertices)
            if (!std::isfinite(v.unitTexCoord[u - 1].x) || !std::isfinite(v.unitTexCoord[u - 1].y))
                fail(call, unit + "a texture coordinate that is not a finite number: not supported");
        TextureUnit tu;
        tu.texCoord = int(u);
        tu.env = textures_.env(u);
        if (const char* why = texEnvProblem(tu.env.mode, t->baseFormat)) fail(call, unit + why);
        const TexGenGroup& gen = state_.unitTexGen[u - 1];
        for (size_t k = 0; k < 4; ++k) {
            const TexGenGroup::Coord& g = gen.coord[k];
            if (!g.enabled) continue;
            tu.texGen.coord[k] = TexGenCoord{true, g.mode, g.mode == TexGenMode::ObjectLinear ? g.objectPlane
                                                           : g.mode == TexGenMode::EyeLinear  ? g.eyePlane
                                                                                              : glm::vec4(0)};
        }
        const mesa::Matrix& m = texture_[u].back();
        const mesa::Matrix identity = mesa::identityMatrix();
        if (std::memcmp(m.m, identity.m, sizeof identity.m) != 0) {
            glm::mat4 columns;
            std::memcpy(&columns[0][0], m.m, sizeof m.m);
            tu.matrix = columns;
            if ((unitTexCoordR_ >> (u - 1) & 1) && !tu.texGen.coord[2].enabled && columns[2] != glm::vec4(0))
                fail(call, unit + "a texture coordinate r other than 0 under a texture matrix that reads it: not supported");
        }
        d.gl.textureUnits.resize(u);
        d.unitTextures.resize(u);
        d.gl.textureUnits[u - 1] = tu;
        d.unitTextures[u - 1] = t;
    }
}

bool GlMachine::perVertexMaterial(ImportedDraw& d) const {
    if (state_.lighting.colorMaterial.enabled) return false;  // glMaterial of tracked channels is ignored: not modelled
    // The versions the vertices use, and which (face, channel) differs from the first one's.
    const MaterialFaces& first = beginMaterials_.at(vertexMaterial_.at(d.indices.front()));
    using Channel = glm::vec4 GlMaterialFace::*;
    const Channel channels[4] = {&GlMaterialFace::ambient, &GlMaterialFace::diffuse, &GlMaterialFace::specular,
                                 &GlMaterialFace::emission};
    bool differs[2][4] = {};
    for (const uint32_t i : d.indices) {
        const MaterialFaces& m = beginMaterials_.at(vertexMaterial_.at(i));
        for (int f = 0; f < 2; ++f) {
            if (m[size_t(f)].shininess != first[size_t(f)].shininess) return false;
            for (int c = 0; c < 4; ++c) differs[f][c] = differs[f][c] || m[size_t(f)].*channels[c] != first[size_t(f)].*channels[c];
        }
    }
    const bool faces[2] = {differs[0][0] || differs[0][1] || differs[0][2] || differs[0][3],
                           differs[1][0] || differs[1][1] || differs[1][2] || differs[1][3]};
    bool which[4] = {};
    for (int c = 0; c < 4; ++c) which[c] = differs[0][c] || differs[1][c];
    ColorMaterialMode mode = ColorMaterialMode::None;
    if (which[0] && which[1] && !which[2] && !which[3]) mode = ColorMaterialMode::AmbientAndDiffuse;
    else if (which[0] + which[1] + which[2] + which[3] == 1)
        mode = which[0] ? ColorMaterialMode::Ambient : which[1] ? ColorMaterialMode::Diffuse
             : which[2] ? ColorMaterialMode::Specular : ColorMaterialMode::Emission;
    if (mode == ColorMaterialMode::None) return false;
    const Face face = faces[0] && faces[1] ? Face::FrontAndBack : faces[0] ? Face::Front : Face::Back;
    // glColorMaterial(GL_BACK, ...) under two-sided lighting is not what a per-vertex back material gives in
    // Mesa 22.3 (measured: trace_materials per-vertex, the back strip: the program's green and blue saturate
    // under colour material, not under glMaterial(GL_BACK)), so a back-only material is refused.
    if (face == Face::Back) return false;
    const size_t from = faces[0] ? 0 : 1;
    const Channel source = mode == ColorMaterialMode::Ambient ? channels[0] : mode == ColorMaterialMode::Diffuse ||
                           mode == ColorMaterialMode::AmbientAndDiffuse ? channels[1]
                           : mode == ColorMaterialMode::Specular ? channels[2] : channels[3];
    // Each vertex's value of the tracked channel(s), the same on both faces where both are tracked, and inside
    // [0, 1] as a colour (lampa's colours are; the importer refuses others) -- but for alpha: the lit vertex's
    // alpha is the diffuse material's, passed through and clamped to [0, 1] (GL 2.1 section 2.14.1;
    // ffvertex_prog.c takes it unchanged into the clamped output), and the other channels' alphas are unused,
    // so an alpha outside is clamped first with the same result (xscreensaver sonar fades a strip to -0.0185).
    std::vector<glm::vec4> colour(d.vertices.size());
    std::vector<bool> seen(d.vertices.size(), false);
    for (const uint32_t i : d.indices) {
        const MaterialFaces& m = beginMaterials_.at(vertexMaterial_.at(i));
        glm::vec4 v = m[from].*source;
        v.a = std::clamp(v.a, 0.0f, 1.0f);  // NaN stays NaN and is refused below
        if (mode == ColorMaterialMode::AmbientAndDiffuse && m[from].ambient != m[from].diffuse) return false;
        if (face == Face::FrontAndBack && (m[0].*source != m[1].*source ||
                                           (mode == ColorMaterialMode::AmbientAndDiffuse && m[0].ambient != m[1].ambient)))
            return false;
        for (int k = 0; k < 4; ++k)
            if (!(v[k] >= 0.0f && v[k] <= 1.0f)) return false;
        colour[i] = v;
        seen[i] = true;
    }
    for (size_t i = 0; i < d.vertices.size(); ++i)
        if (seen[i]) d.vertices[i].color = colour[i];
    d.material.front = first[0];
    d.material.back = first[1];
    d.material.colorMaterialMode = mode;
    d.material.colorMaterialFace = face;
    d.colorsMatter = true;
    d.colorVaries = true;  // the materials vary per vertex
    return true;
}

GlMaterial GlMachine::drawMaterial() const {
    const LightingGroup& l = state_.lighting;
    GlMaterial m;
    m.front = l.material[0];
    m.back = l.material[1];
    m.colorMaterialMode = l.colorMaterial.enabled ? l.colorMaterial.mode : ColorMaterialMode::None;
    m.colorMaterialFace = l.colorMaterial.face;
    return m;
}

void GlMachine::end(const trace::Call& call, bool indexed) {
    if (!begun_) fail(call, "glEnd without glBegin (GL_INVALID_OPERATION)");
    const PrimitiveMode mode = *begun_;
    begun_.reset();
    if (beginMaterials_.size() > 1) state_.lighting.material = beginMaterials_.back();
    ImportedDraw d;
    // Immediate: not run from a display list. GL_COMPILE_AND_EXECUTE's own draws are immediate: Mesa 22.3
    // compiles the vertices, then runs them through the immediate-mode calls (vbo_save_api.c
    // compile_vertex_list, vbo_loopback_vertex_list). Measured: trace_arrays lists, list 4's quads (the list
    // split there is off in 1,274 pixels).
    const bool immediate = executingLists_.empty();
    // Mesa stores the colour per vertex (vbo_format.h): else, unlit, the fragments read the current colour.
    const bool colourVaries = (vbo_.perVertex(inList()) & kAttribColor) != 0;
    // GL_FLAT changes Mesa's split of immediate quads only where a colour is flat-shaded: lit (the colour is the
    // vertex stage's) or a colour stored per vertex. Flat quads of the current colour, unlit, split as smooth
    // ones (measured with OSMesa, tools/mesa_probes/flat_quad_split.c: a textured flat quad of one colour is exact
    // split (a, b, c), (a, c, d), off in 53 pixels split (a, b, d), (b, c, d); with a colour per vertex the other
    // way round; xscreensaver raverhoop exact since).
    const bool flatShaded = state_.lighting.shadeModel == ShadeModel::Flat && (state_.lighting.enabled || colourVaries);
    // Quads drawn as lines or points go through Mesa's draw pipeline, which splits every quad the one way
    // (draw_decompose_tmp.h: (a, b, d), (b, c, d)) and never merges them (the split is the edges' shape).
    const std::array<PolygonMode, 2>& modes = state_.polygon.mode;
    const bool someUnfilled = state_.polygon.cullEnabled ? shownPolygonMode() != PolygonMode::Fill
                                                         : modes[0] != PolygonMode::Fill || modes[1] != PolygonMode::Fill;
    const bool unfilled = (mode == PrimitiveMode::Quads || mode == PrimitiveMode::QuadStrip || mode == PrimitiveMode::Polygon) &&
                          someUnfilled;
    const bool immediateSmooth = immediate && !indexed && !flatShaded && !unfilled;
    std::vector<bool> outside;  // immediate smooth quads: per vertex, outside the view volume
    if (immediateSmooth && mode == PrimitiveMode::Quads) outside = verticesClipped();
    const std::vector<bool> clippedSegments = quadSegmentsClipped(outside);
    d.indices = drawIndices(mode, uint32_t(vertices_.size()), immediateSmooth, clippedSegments);
    // Whether this draw joins the immediate quads Mesa merges into one primitive (mergeQuads), as a
    // glBegin/glEnd pair; any other draw ends the merge.
    const bool mergeable = immediateSmooth && mode == PrimitiveMode::Quads && call.name() == "glEnd" &&
                           vertices_.size() % 4 == 0;
    if (!mergeable) mergedQuads_.reset();
    if (d.indices.empty()) return;  // nothing drawn
    if (rendering_ && !frameDrawn_) {  // the frame's first draw: does its picture start from nothing earlier?
        frameDrawn_ = true;
        if (colorCleared_ || frameNo_ == 1) startFrame_ = frameNo_;
    }
    if (!collecting_ || !rendering_) {  // an earlier frame's draw (collect()), or one in GL_SELECT / GL_FEEDBACK: no pixel
        vertices_.clear();
        return;
    }
    // Blending that reads the destination alpha (GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE)
    // depends on the program's colour buffer: with alpha bits lampa's RGBA8 buffer holds the alpha it wrote; without,
    // GL reads 1 and Mesa's state tracker replaces the factors (st_atom_blend.c fix_xrgb_alpha, below: the
    // draw carries the replaced ones). Where the trace does not say which (framebuffer_config.h), refused.
    bool replaceDstAlpha = false;
    if (const BlendState& b = state_.color.blend; b.enabled)
        for (const BlendFactor f : {b.srcRGB, b.dstRGB, b.srcAlpha, b.dstAlpha})
            if (f == BlendFactor::DstAlpha || f == BlendFactor::OneMinusDstAlpha || f == BlendFactor::SrcAlphaSaturate) {
                if (!framebuffer_.alpha)
                    fail(call, "blending with GL_" + std::string(toString(f)) +
                                   " (the program's destination alpha; its visual's alpha bits are not in the trace): not supported yet");
                if (!*framebuffer_.alpha) {
                    replaceDstAlpha = true;
                    warn(call, "blending with GL_" + std::string(toString(f)) + " in a context without alpha bits (" +
                                   framebuffer_.chosenBy + "): the destination alpha reads 1 (GL 2.1 section 4.1.8); "
                                   "glretrace replays with alpha bits, so its snapshot differs from the program here");
                }
            }
    // Drawing before the frame clears its colour buffer (GLX and EGL windows alike; measured with
    // tests/trace_programs trace_fragment trails and trace_egl_trails against the programs' own pixels): frame
    // 1 starts black, which the scene's clear colour (0, 0, 0, 0) is (glretrace's window after the first swap
    // holds nothing of frame 0); a later frame starts from the previous frame's pixels, so importTrace collects
    // every frame from the last one that starts from nothing earlier (EarlierFramesNeeded, carryFrames). The
    // first frame's are the window's first contents, which GL leaves undefined.
    if (!colorCleared_) {
        if (frameNo_ == 0) fail(call, "drawing before the first frame cleared its colour buffer (the window's first pixels): not supported");
        if (frameNo_ == 1 || (carrying_ && startFrame_ && *startFrame_ == frameNo_)) {
            colorCleared_ = true;  // frame 1: black
            frame_.clearColor = glm::vec4(0.0f);
        } else if (signalEarlier_ && !carrying_ && startFrame_) {
            throw EarlierFramesNeeded(*startFrame_);
        } else if (!startFrame_) {
            fail(call, "drawing before the frame cleared its colour buffer: not supported");
        }
    }
    // The depth buffer is read by the depth test only (GL 2.1 section 4.1.6); not cleared in this frame it
    // holds the previous frame's values, which the scene does not have.
    if (state_.depth.test && framebuffer_.depth && !depthCleared_)
        fail(call, "the depth test on, and the depth buffer not cleared in this frame: not supported");
    if (state_.stencil.test && framebuffer_.stencil && !stencilCleared_)
        fail(call, "the stencil test on, and the stencil buffer not cleared in this frame: not supported");
    if (std::count(state_.transform.clipPlaneEnabled.begin(), state_.transform.clipPlaneEnabled.end(), true) > kMaxClipPlanesDrawn)
        fail(call, "six user clip planes at once: not supported (lampa draws 5)");
    // glretrace replays every trace into a window with depth and stencil buffers: where the program's has
    // none and the test is on, its snapshot is not the program's pixels (docs/trace-import.md "Framebuffer").
    if (!framebuffer_.depth)
        warn(call, "a window without a depth buffer (" + framebuffer_.chosenBy +
                       "): llvmpipe may draw simple draws into it with its 8-bit linear rasterizer, whose rounding "
                       "lampa does not reproduce (a colour component 1 off where it rounds a half; "
                       "LP_PERF=no_rast_linear turns it off, docs/trace-import.md \"Framebuffer\")");
    if (state_.depth.test && !framebuffer_.depth)
        warn(call, "the depth test on in a context without a depth buffer (" + framebuffer_.chosenBy +
                       "): it passes every fragment (GL 2.1 section 4.1.6); glretrace replays with a depth "
                       "buffer, so its snapshot differs from the program here");
    if (state_.stencil.test && !framebuffer_.stencil)
        warn(call, "the stencil test on in a context without a stencil buffer (" + framebuffer_.chosenBy +
                       "): it passes every fragment (GL 2.1 section 4.1.5); glretrace replays with a stencil "
                       "buffer, so its snapshot differs from the program here");
    // glViewport (GL 2.1 section 2.11.1): the window's size is the scene's framebuffer; a draw in another box
    // gets a node block "viewport". Mesa clamps the size to GL_MAX_VIEWPORT_DIMS (16384).
    const glm::ivec4 viewport(state_.viewport.box.x, state_.viewport.box.y, std::min(state_.viewport.box.z, 16384),
                              std::min(state_.viewport.box.w, 16384));
    const std::optional<glm::ivec2> window = drawable_;
    if (viewport.z < 1 || viewport.w < 1 || !window || window->x < 1 || window->y < 1)
        fail(call, "an empty viewport: not supported");
    if (window->x > 16384 || window->y > 16384) fail(call, "a drawable over 16384 pixels: not supported");
    if (std::abs(viewport.x) > 16384 || std::abs(viewport.y) > 16384)
        fail(call, "a viewport origin beyond 16384 pixels: not supported");
    const bool linesOrPoints = isLineOrPoint(mode);
    const auto [polygonMode, backPolygonMode] =
        linesOrPoints ? std::pair{PolygonMode::Fill, PolygonMode::Fill} : drawnPolygonMode(call, mode);
    const bool anyLine = polygonMode == PolygonMode::Line || backPolygonMode == PolygonMode::Line;

    // The state of this draw (lights as glLight stored them, switches, light model); the exporter writes the
    // first draw's as the scene's and a node block where a later draw's differs (LAMPA_fixed_function 1.1).
    const GlState s = drawState();
    // lampa's rules over GL's (gl/gl_limits.h: attenuation (0, 0, 0), zero spot direction), checked when
    // a draw uses the lights: GL sets the factors one call at a time.
    for (size_t i = 0; i < s.lights.size(); ++i)
        if (auto p = firstProblem(s.lights[i]))
            fail(call, "GL_LIGHT" + std::to_string(i) + " " + p->field + " " + p->problem + ": not supported");
    // What LAMPA_fixed_function cannot carry yet (the exporter writes a draw's modelview as its node's matrix
    // and each light as a KHR_lights_punctual node): checked here, at the draw, so that the refusal names the
    // call and --skip-unsupported skips the draw.
    const float* mv = modelview_.back().m;
    // A projective modelview (a planar shadow's: xscreensaver antinspect, endgame) has no node matrix; unlit, only
    // its product with the projection matters (and the eye position's z for fog, a DP4 of it either way), which the
    // node block's modelview.matrix gives both renderers. Lit, or with texgen from the eye normal (SPHERE_MAP,
    // REFLECTION_MAP, NORMAL_MAP), refused: lampa's lighting takes an affine eye space.
    const bool projective = mv[3] != 0 || mv[7] != 0 || mv[11] != 0 || mv[15] != 1;
    if (projective && state_.lighting.enabled) fail(call, "a projective modelview with lighting on: not supported");
    for (size_t u = 0; u < size_t(kMaxTextureUnits); ++u)  // every unit's texgen
        for (const TexGenGroup::Coord& g : (u == 0 ? state_.texGen : state_.unitTexGen[u - 1]).coord)
            if (projective && g.enabled && g.mode != TexGenMode::ObjectLinear && g.mode != TexGenMode::EyeLinear)
                fail(call, std::string("a projective modelview with GL_") + toString(g.mode) + " texgen: not supported");
    for (size_t i = 0; i < s.lights.size(); ++i) {
        const GlLight& l = s.lights[i];
        if (!l.enabled) continue;
        if (l.position.w == 0 && isSpotlight(l.spotCutoff))
            fail(call, "GL_LIGHT" + std::to_string(i) + ": a spotlight at infinity: not supported yet");
        // x/w, y/w, z/w (drawState) past the float range: no position a scene can hold (a w of 1e-38 left
        // uninitialised by xscreensaver glsnake, measured).
        const glm::vec3 p(l.position);
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
            fail(call, "GL_LIGHT" + std::to_string(i) + ": a position whose x/w, y/w, z/w are not finite: not supported");
    }
    if (!frameState_) {
        frameState_ = s;
        frame_.gl = s;
        // User clip planes go in node blocks only: a later draw without them would need an empty array, which
        // glTF's JSON forbids (every array has an element).
        frame_.gl.clipPlanes = ClipPlanes{};
        frame_.projection = projection_.back();
        frame_.viewport = *window;
    } else if (frame_.viewport != *window) {
        fail(call, "glretrace's drawable grew within the frame (a viewport reaching past it; the replay resizes its "
                   "window there): not supported");
    }
    d.gl = s;
    // A viewport other than the whole window: the draw's own (a node block; the scene's state never holds one).
    if (viewport != glm::ivec4(0, 0, window->x, window->y)) d.gl.viewport = viewport;
    if (replaceDstAlpha && d.gl.blend) {
        // st_atom_blend.c fix_xrgb_alpha: the destination alpha is 1, so DST_ALPHA is ONE, ONE_MINUS_DST_ALPHA is
        // ZERO and SRC_ALPHA_SATURATE (min(As, 1 - Ad)) is ZERO, for all four factors.
        const auto fix = [](BlendFactor& f) {
            if (f == BlendFactor::DstAlpha) f = BlendFactor::One;
            else if (f == BlendFactor::OneMinusDstAlpha || f == BlendFactor::SrcAlphaSaturate) f = BlendFactor::Zero;
        };
        BlendState& b = *d.gl.blend;
        for (BlendFactor* f : {&b.srcRGB, &b.dstRGB, &b.srcAlpha, &b.dstAlpha}) fix(*f);
    }
    // glLineWidth / glLineStipple and glPointSize for the draws they act on (GL 2.1 sections 3.3, 3.4); other
    // draws keep GL's initial values, so that they need no node block for them.
    if ((linesOrPoints && mode != PrimitiveMode::Points) || anyLine) d.gl.line = state_.line;
    d.gl.polygonMode = polygonMode;
    d.gl.backPolygonMode = backPolygonMode;
    if (mode == PrimitiveMode::Points || polygonMode == PolygonMode::Point || backPolygonMode == PolygonMode::Point)
        d.gl.point = state_.point;
    // A stippled line that clipping cuts (a vertex outside the view volume, GL 2.1 section 2.12): llvmpipe's GL
    // starts the pattern where the clipped line starts, lavapipe where the line does, so the dashes differ
    // along it and the rest of its strip (measured: scenes/demo_blend_lines_stencil's helix at 512x512, 43
    // pixels; unstippled lines agree). Refused until lampa cuts such lines itself.
    if (d.gl.line.stipple && (mode == PrimitiveMode::Lines || mode == PrimitiveMode::LineStrip ||
                              mode == PrimitiveMode::LineLoop || anyLine)) {
        for (const ImportVertex& v : vertices_) {
            const float p[4] = {v.position.x, v.position.y, v.position.z, 1.0f};
            float eye[4], clip[4];
            mesa::transformPoint(eye, modelview_.back().m, p);
            mesa::transformPoint(clip, projection_.back().m, eye);
            const float w = clip[3];
            if (!(std::fabs(clip[0]) <= w && std::fabs(clip[1]) <= w && std::fabs(clip[2]) <= w))
                fail(call, "a stippled line cut by the view volume's edge (GL_LINE_STIPPLE; llvmpipe restarts the "
                           "pattern where clipping cuts the line, lavapipe does not): not supported yet");
        }
    }
    // A mirrored modelview (negative determinant) reverses the winding the window sees, and GL judges facing
    // there with glFrontFace as it is (GL 2.1 section 2.14.1). glTF reverses a mirrored node's winding itself
    // (glTF 2.0 3.7.4; lampa's loader, draw_rules.h frontFace), and the draw's node matrix is this modelview:
    // so the draw is written with glFrontFace reversed, and the loader's reversal gives GL's back.
    // Measured: tests/trace_programs/trace_matrices.c `mirrored` (culling and two-sided lighting), 0 pixels;
    // without the reversal, 5,457 pixels off.
    // (A projective modelview is no node matrix: nothing to reverse; both renderers judge facing in the window.)
    d.projective = projective;
    if (!projective && glm::determinant(glm::mat3(mv[0], mv[1], mv[2], mv[4], mv[5], mv[6], mv[8], mv[9], mv[10])) < 0)
        d.gl.frontFace = d.gl.frontFace == FrontFace::CCW ? FrontFace::CW : FrontFace::CCW;
    d.projection = projection_.back();
    d.call = call.no;
    d.mode = mode;
    d.vertices = std::move(vertices_);
    vertices_.clear();
    d.modelview = modelview_.back();
    d.modelviewCalls = modelviewCalls_.back();
    d.material = drawMaterial();
    d.shadeModel = state_.lighting.shadeModel;
    d.colorsMatter = !state_.lighting.enabled || state_.lighting.colorMaterial.enabled;
    d.colorVaries = colourVaries;
    clampVertexColours(call, d);
    bool mixed = linesOrPoints && beginMaterials_.size() > 1;  // no triangle boundaries to split at
    for (size_t t = 0; !mixed && beginMaterials_.size() > 1 && t < d.indices.size(); t += 3) {
        const uint32_t version = vertexMaterial_[d.indices[t]];
        mixed = vertexMaterial_[d.indices[t + 1]] != version || vertexMaterial_[d.indices[t + 2]] != version;
    }
    if (mixed) {
        // glMaterial between the vertices of one primitive: Mesa makes the material a per-vertex attribute
        // (vbo's VBO_ATTRIB_MAT_*), and ffvertex_prog.c reads a varying material exactly as a colour-material
        // one (get_material / get_lightprod: both are p->materials inputs, multiplied by the light in the
        // program). So where one channel of one face set varies (xscreensaver's glColor + glMaterial
        // GL_AMBIENT_AND_DIFFUSE per vertex), the draw is that channel under GL_COLOR_MATERIAL with each
        // vertex's material as its colour; with lighting off the material is unused. Anything else is refused.
        if (state_.lighting.enabled && !perVertexMaterial(d))
            fail(call, "glMaterial between the vertices of one primitive (glBegin was call " + std::to_string(beginCall_) +
                           "), other than one colour-material channel: not supported");
        beginMaterials_.assign(1, state_.lighting.material);
    }
    if (beginMaterials_.size() == 1) {
        countDraw(call);
        countVertices(call, d.vertices.size());
        d.texture = texturedDraw(call, d);
        d.clear = std::exchange(pendingClear_, std::nullopt);
        d.copies = std::exchange(pendingCopies_, {});
        stencilDrawn_ = stencilDrawn_ || d.gl.stencil.test;
        if (unfilled) d.split = mode == PrimitiveMode::Polygon ? PrimitiveMode::Polygon : PrimitiveMode::Quads;
        frame_.draws.push_back(std::move(d));
        if (mergeable) mergeQuads(frame_.draws.size() - 1, outside);
        return;
    }
    mergedQuads_.reset();
    // glMaterial inside glBegin: each triangle's three vertices must carry one material state (a change at a
    // primitive boundary); runs of triangles with the same state become one draw each, in GL's order, which
    // is what GL rasterises (triangles are independent once assembled). Each draw holds the vertices its
    // triangles use, in order of first use (a triangle keeps its vertex order, so its provoking vertex).
    // Checked over every triangle before any part is recorded, so that a refusal (skipped under
    // --skip-unsupported) leaves no part of the draw behind.
    d.texture = texturedDraw(call, d);
    const std::vector<uint32_t> all = std::move(d.indices);
    const std::vector<ImportVertex> vertices = std::move(d.vertices);
    d.indices.clear();
    d.vertices.clear();
    std::vector<uint32_t> owner(vertices.size(), UINT32_MAX), local(vertices.size(), 0);  // per vertex: its draw
    uint32_t part = UINT32_MAX;
    for (size_t t = 0; t < all.size(); t += 3) {
        const uint32_t version = vertexMaterial_[all[t]];
        if (t == 0 || vertexMaterial_[all[t - 3]] != version) {
            // Quads drawn as lines or points: each part must hold whole quads (a polygon, all of it).
            if (unfilled && t > 0 && (mode == PrimitiveMode::Polygon || (t / 3) % 2 != 0))
                fail(call, "glMaterial inside a quad or polygon drawn with glPolygonMode GL_LINE or GL_POINT: not supported");
            countDraw(call);
            ImportedDraw next = d;
            if (unfilled) next.split = mode == PrimitiveMode::Polygon ? PrimitiveMode::Polygon : PrimitiveMode::Quads;
            const MaterialFaces& m = beginMaterials_[version];
            next.material.front = m[0];
            next.material.back = m[1];
            next.clear = std::exchange(pendingClear_, std::nullopt);  // the first part runs the clears
            next.copies = std::exchange(pendingCopies_, {});
            stencilDrawn_ = stencilDrawn_ || next.gl.stencil.test;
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
