// LAMPA_fixed_function 1.1 (docs/LAMPA_fixed_function.md): exact GL 1.x lighting parameters in glTF.
// Every field is optional; present fields are type- and range-checked with GL's own limits, unknown
// property names are refused (a misspelt field would otherwise silently render something else).
#include <array>
#include <cmath>
#include <initializer_list>
#include <tuple>
#include <utility>
#include <vector>

#include "io/error.h"
#include "gl/gl_limits.h"
#include "gltf/gltf_extensions.h"
#include "gl/gl_enums_json.h"
#include "io/json_read.h"

namespace lampa::gltf {
namespace {

using nlohmann::json;

// Extension objects may carry glTF's own "extensions" and "extras" besides their fields.
struct Ctx : JsonReader {
    explicit Ctx(const std::string& file) : JsonReader(file) {}
    void fields(const std::string& where, const json& v, std::initializer_list<const char*> allowed) const {
        if (!v.is_object()) fail(where, "not an object");
        for (auto it = v.begin(); it != v.end(); ++it) {
            bool ok = it.key() == "extensions" || it.key() == "extras";
            for (const char* a : allowed) ok = ok || it.key() == a;
            if (!ok) fail(where + "." + it.key(), "unknown property");
        }
    }
    // GL accepts colours above 1 and below 0 (they are not clamped until the lighting result is).
    glm::vec4 color(const std::string& where, const json& v) const { return vec<4>(v, where); }
    // A colour GL clamps to [0, 1] when it is specified (`call`, e.g. "glFog"): the file holds the clamped value.
    glm::vec4 unitColor(const std::string& where, const json& v, const char* call) const {
        const glm::vec4 c = color(where, v);
        for (int i = 0; i < 4; ++i)
            if (c[i] < 0 || c[i] > 1) fail(where + "[" + std::to_string(i) + "]", std::string("must be in [0, 1] (") + call + " clamps)");
        return c;
    }
};

GlMaterialFace parseFace(const Ctx& c, const std::string& where, const json& v) {
    c.fields(where, v, {"ambient", "diffuse", "specular", "emission", "shininess"});
    GlMaterialFace f;  // glMaterial's defaults
    if (v.contains("ambient")) f.ambient = c.color(where + ".ambient", v["ambient"]);
    if (v.contains("diffuse")) f.diffuse = c.color(where + ".diffuse", v["diffuse"]);
    if (v.contains("specular")) f.specular = c.color(where + ".specular", v["specular"]);
    if (v.contains("emission")) f.emission = c.color(where + ".emission", v["emission"]);
    if (v.contains("shininess")) {
        f.shininess = c.number(v["shininess"], where + ".shininess");
        c.check(shininessProblem(f.shininess), where + ".shininess");
    }
    return f;
}

// 1.1 `lights`: KHR_lights_punctual light indices, at most GL_MAX_LIGHTS, each once (the loader checks that
// each names a light the scene instantiates exactly once).
std::vector<int> parseLights(const Ctx& c, const std::string& where, const json& v) {
    if (!v.is_array()) c.fail(where, "must be an array of light indices");
    if (v.size() > size_t(kMaxLights))
        c.fail(where, "lists " + std::to_string(v.size()) + " lights; GL enables at most " + std::to_string(kMaxLights));
    std::vector<int> out;
    for (size_t i = 0; i < v.size(); ++i) {
        const int l = c.integer(v[i], JsonReader::index(where, i), 0, 0x7fffffff);
        for (int seen : out)
            if (seen == l) c.fail(JsonReader::index(where, i), "light " + std::to_string(l) + " is listed twice");
        out.push_back(l);
    }
    return out;
}

glm::mat4 parseMatrix(const Ctx& c, const std::string& where, const json& m) {
    if (!m.is_array() || m.size() != 16) c.fail(where, "must be an array of 16 numbers");
    glm::mat4 p;
    for (int i = 0; i < 16; ++i) p[i / 4][i % 4] = c.number(m[size_t(i)], where + "[" + std::to_string(i) + "]");
    return p;
}

// LAMPA_fixed_function 1.2 node "modelview": "flags", the Mesa matrix flags the modelview kept at glLoadIdentity
// (names, each once: GENERAL, ROTATION, TRANSLATION, UNIFORM_SCALE, GENERAL_SCALE, GENERAL_3D, PERSPECTIVE), and
// "calls", the glTranslatef / glRotatef / glScalef calls after it, each an object with one of "translate"
// [x, y, z], "rotate" [angle, x, y, z], "scale" [x, y, z]; finite floats; at most mesa::kMaxMatrixCalls. Or,
// alone, "matrix": a projective modelview (16 numbers, column-major, its last row not (0, 0, 0, 1)).
mesa::ModelviewCalls parseModelview(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"flags", "calls", "matrix"});
    mesa::ModelviewCalls out;
    if (v.contains("matrix")) {
        if (v.contains("flags") || v.contains("calls")) c.fail(w + ".matrix", "goes alone, without flags or calls");
        const glm::mat4 m = parseMatrix(c, w + ".matrix", v["matrix"]);
        if (m[0][3] == 0 && m[1][3] == 0 && m[2][3] == 0 && m[3][3] == 1)
            c.fail(w + ".matrix", "is not projective (its last row is 0, 0, 0, 1): the node's matrix holds it");
        std::array<float, 16> a{};
        for (int i = 0; i < 16; ++i) a[size_t(i)] = m[i / 4][i % 4];
        out.matrix = a;
        return out;
    }
    if (v.contains("flags")) {
        const json& f = v["flags"];
        if (!f.is_array()) c.fail(w + ".flags", "must be an array of flag names");
        for (size_t i = 0; i < f.size(); ++i) {
            const std::string fw = w + ".flags[" + std::to_string(i) + "]";
            const std::string name = c.string(f[i], fw);
            unsigned bit = 0;
            for (unsigned b = 1; b <= mesa::MAT_FLAG_PERSPECTIVE; b <<= 1)
                if ((b & mesa::kReplayableFlags) && name == mesa::matrixFlagName(b)) bit = b;
            if (!bit) c.fail(fw, "\"" + name + "\" is not one of GENERAL, ROTATION, TRANSLATION, UNIFORM_SCALE, GENERAL_SCALE, GENERAL_3D, PERSPECTIVE");
            if (out.flags & bit) c.fail(fw, "\"" + name + "\" is listed twice");
            out.flags |= bit;
        }
    }
    if (!v.contains("calls")) return out;
    const json& list = v["calls"];
    if (!list.is_array()) c.fail(w + ".calls", "must be an array of calls");
    if (list.size() > mesa::kMaxMatrixCalls)
        c.fail(w + ".calls", "more than " + std::to_string(mesa::kMaxMatrixCalls) + " calls");
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string cw = w + ".calls[" + std::to_string(i) + "]";
        const json& call = list[i];
        c.fields(cw, call, {"translate", "rotate", "scale"});
        if (call.size() != 1) c.fail(cw, "must hold exactly one of translate, rotate, scale");
        mesa::MatrixCall m;
        const auto read = [&](const char* key, size_t n) {
            const json& a = call[key];
            if (!a.is_array() || a.size() != n) c.fail(cw + "." + key, "must be an array of " + std::to_string(n) + " numbers");
            for (size_t k = 0; k < n; ++k) m.args[k] = c.number(a[k], cw + "." + key + "[" + std::to_string(k) + "]");
        };
        if (call.contains("translate")) {
            m.kind = mesa::MatrixCall::Kind::Translate;
            read("translate", 3);
        } else if (call.contains("rotate")) {
            m.kind = mesa::MatrixCall::Kind::Rotate;
            read("rotate", 4);
        } else {
            m.kind = mesa::MatrixCall::Kind::Scale;
            read("scale", 3);
        }
        out.calls.push_back(m);
    }
    return out;
}

// LAMPA_fixed_function 1.2 "depth": glEnable(GL_DEPTH_TEST), glDepthFunc, glDepthMask. A field left out keeps
// lampa's scene rule (gl_state.h sceneDepth: the test on, GL_LESS, writes on).
DepthState parseDepth(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"test", "func", "mask"});
    DepthState d = sceneDepth(false);
    if (v.contains("test")) d.test = c.boolean(v["test"], w + ".test");
    if (v.contains("func")) d.func = readGlEnum<CompareFunc>(c, v["func"], w + ".func");
    if (v.contains("mask")) d.mask = c.boolean(v["mask"], w + ".mask");
    return d;
}

// LAMPA_fixed_function 1.2 "blend": glEnable(GL_BLEND) (on unless "enabled" says false), glBlendFuncSeparate
// (srcAlpha / dstAlpha default to src / dst, as glBlendFunc sets both; src / dst to GL's ONE / ZERO),
// glBlendEquationSeparate (FUNC_ADD), glBlendColor ([0, 1], GL's (0, 0, 0, 0)).
BlendState parseBlend(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "src", "dst", "srcAlpha", "dstAlpha", "equation", "equationAlpha", "color"});
    BlendState b;
    b.enabled = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("src")) b.srcRGB = readGlEnum<BlendFactor>(c, v["src"], w + ".src");
    if (v.contains("dst")) b.dstRGB = readGlEnum<BlendFactor>(c, v["dst"], w + ".dst");
    b.srcAlpha = v.contains("srcAlpha") ? readGlEnum<BlendFactor>(c, v["srcAlpha"], w + ".srcAlpha") : b.srcRGB;
    b.dstAlpha = v.contains("dstAlpha") ? readGlEnum<BlendFactor>(c, v["dstAlpha"], w + ".dstAlpha") : b.dstRGB;
    for (const auto& [f, key] : {std::pair{b.dstRGB, "dst"}, std::pair{b.dstAlpha, "dstAlpha"}})
        if (f == BlendFactor::SrcAlphaSaturate)
            c.fail(w + "." + key, "SRC_ALPHA_SATURATE is a source factor only (GL 2.1 table 4.2)");
    if (v.contains("equation")) b.equationRGB = readGlEnum<BlendEquation>(c, v["equation"], w + ".equation");
    b.equationAlpha = v.contains("equationAlpha") ? readGlEnum<BlendEquation>(c, v["equationAlpha"], w + ".equationAlpha")
                                                  : b.equationRGB;
    if (v.contains("color")) {
        b.color = c.unitColor(w + ".color", v["color"], "glBlendColor");
    }
    return b;
}

// LAMPA_fixed_function 1.2 "colorMask": glColorMask(red, green, blue, alpha).
ColorMask parseColorMask(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_array() || v.size() != 4) c.fail(w, "must be an array of 4 booleans (red, green, blue, alpha)");
    ColorMask m;
    for (size_t i = 0; i < 4; ++i) m[i] = c.boolean(v[i], w + "[" + std::to_string(i) + "]");
    return m;
}

// LAMPA_fixed_function 1.2 "alphaTest": glEnable(GL_ALPHA_TEST) (on unless "enabled" says false) and
// glAlphaFunc(func, ref): GL's ALWAYS and 0 when left out, ref in [0, 1] (glAlphaFunc clamps).
AlphaTestState parseAlphaTest(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "func", "ref"});
    AlphaTestState a;
    a.enabled = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("func")) a.func = readGlEnum<CompareFunc>(c, v["func"], w + ".func");
    if (v.contains("ref")) {
        a.ref = float(c.number(v["ref"], w + ".ref"));
        if (!(a.ref >= 0 && a.ref <= 1)) c.fail(w + ".ref", "must be in [0, 1] (glAlphaFunc clamps)");
    }
    return a;
}

// LAMPA_fixed_function 1.2 "line": glLineWidth(width) (positive; the renderers clamp it to GL's range,
// gl/gl_limits.h) and, when "stipple" is given, glEnable(GL_LINE_STIPPLE) with glLineStipple(factor, pattern)
// (factor in [1, 256], GL's clamp; pattern a 16-bit integer, bit 0 first); "smooth": glEnable(GL_LINE_SMOOTH).
LineState parseLine(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"width", "stipple", "smooth"});
    LineState l;
    if (v.contains("smooth")) l.smooth = c.boolean(v["smooth"], w + ".smooth");  // GL_LINE_SMOOTH
    if (v.contains("width")) {
        l.width = c.number(v["width"], w + ".width");
        if (!(l.width > 0)) c.fail(w + ".width", "must be positive (glLineWidth)");
    }
    if (v.contains("stipple")) {
        const std::string sw = w + ".stipple";
        const json& st = v["stipple"];
        c.fields(sw, st, {"factor", "pattern"});
        l.stipple = true;
        if (st.contains("factor")) l.stippleFactor = c.integer(st["factor"], sw + ".factor", 1, 256);
        if (st.contains("pattern")) l.stipplePattern = uint16_t(c.integer(st["pattern"], sw + ".pattern", 0, 0xFFFF));
    }
    return l;
}

// LAMPA_fixed_function 1.2 "point": glPointSize(size) (positive; clamped by the renderers as GL does);
// "smooth": glEnable(GL_POINT_SMOOTH).
PointState parsePoint(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"size", "smooth"});
    PointState p;
    if (v.contains("smooth")) p.smooth = c.boolean(v["smooth"], w + ".smooth");  // GL_POINT_SMOOTH
    if (v.contains("size")) {
        p.size = c.number(v["size"], w + ".size");
        if (!(p.size > 0)) c.fail(w + ".size", "must be positive (glPointSize)");
    }
    return p;
}

// A glScissor box: [x, y, width, height] in window pixels from the lower left, width and height >= 0
// (glScissor's GL_INVALID_VALUE otherwise); the range keeps x + width within an int.
glm::ivec4 parseScissorBox(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_array() || v.size() != 4) c.fail(w, "must be an array of 4 integers [x, y, width, height]");
    constexpr int kMax = 1 << 30;
    glm::ivec4 b;
    for (int i = 0; i < 4; ++i)
        b[i] = c.integer(v[size_t(i)], w + "[" + std::to_string(i) + "]", i < 2 ? -kMax : 0, kMax);
    return b;
}

// LAMPA_fixed_function 1.2 node "viewport": glViewport(x, y, width, height) in window pixels from the lower
// left; width and height in [1, 16384] (GL clamps to GL_MAX_VIEWPORT_DIMS, Mesa's 16384; Vulkan has no empty
// viewport), x and y in [-16384, 16384] (inside Vulkan's viewport bounds).
glm::ivec4 parseViewportBox(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_array() || v.size() != 4) c.fail(w, "must be an array of 4 integers [x, y, width, height]");
    constexpr int kMax = 16384;
    glm::ivec4 b;
    for (int i = 0; i < 4; ++i)
        b[i] = c.integer(v[size_t(i)], w + "[" + std::to_string(i) + "]", i < 2 ? -kMax : 1, kMax);
    return b;
}

// LAMPA_fixed_function 1.2 "scissor": glEnable(GL_SCISSOR_TEST) (on unless "enabled" says false) with
// glScissor(box); a box is needed when it is on.
ScissorState parseScissor(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "box"});
    ScissorState s;
    s.enabled = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("box")) s.box = parseScissorBox(c, w + ".box", v["box"]);
    else if (s.enabled) c.fail(w + ".box", "missing: GL_SCISSOR_TEST on needs the glScissor box");
    if (!s.enabled) s.box = glm::ivec4(0);  // off: the box matters not (gl_state.h ScissorState)
    return s;
}

// LAMPA_fixed_function 1.2 "polygonOffset": glEnable(GL_POLYGON_OFFSET_FILL) (on unless "enabled" says false),
// GL_POLYGON_OFFSET_LINE ("line") and GL_POLYGON_OFFSET_POINT ("point", both off unless true) with
// glPolygonOffset(factor, units), any finite numbers.
PolygonOffsetState parsePolygonOffset(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "line", "point", "factor", "units"});
    PolygonOffsetState o;
    o.fill = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("line")) o.line = c.boolean(v["line"], w + ".line");
    if (v.contains("point")) o.point = c.boolean(v["point"], w + ".point");
    if (v.contains("factor")) o.factor = float(c.number(v["factor"], w + ".factor"));
    if (v.contains("units")) o.units = float(c.number(v["units"], w + ".units"));
    if (!o.any()) o.factor = o.units = 0;  // off: the values matter not
    return o;
}

// LAMPA_fixed_function 1.2 "stencil": glEnable(GL_STENCIL_TEST) (on unless "enabled" says false),
// glStencilFunc(func, ref, valueMask), glStencilOp(fail, depthFail, depthPass), glStencilMask(writeMask);
// GL's defaults (ALWAYS, 0, all ones, KEEP) where left out. ref and the masks are integers in [0, 255] (the
// 8-bit stencil buffer's range: GL clamps ref and masks them).
StencilState parseStencil(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "func", "ref", "valueMask", "writeMask", "fail", "depthFail", "depthPass"});
    StencilState s;
    s.test = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("func")) s.func = readGlEnum<CompareFunc>(c, v["func"], w + ".func");
    if (v.contains("ref")) s.ref = c.integer(v["ref"], w + ".ref", 0, 255);
    if (v.contains("valueMask")) s.valueMask = uint32_t(c.integer(v["valueMask"], w + ".valueMask", 0, 255));
    if (v.contains("writeMask")) s.writeMask = uint32_t(c.integer(v["writeMask"], w + ".writeMask", 0, 255));
    if (v.contains("fail")) s.fail = readGlEnum<StencilOp>(c, v["fail"], w + ".fail");
    if (v.contains("depthFail")) s.depthFail = readGlEnum<StencilOp>(c, v["depthFail"], w + ".depthFail");
    if (v.contains("depthPass")) s.depthPass = readGlEnum<StencilOp>(c, v["depthPass"], w + ".depthPass");
    return s;
}

// LAMPA_fixed_function 1.2 "depthRange": glDepthRange(near, far), each in [0, 1] (GL clamps; near > far allowed).
DepthRange parseDepthRange(const Ctx& c, const std::string& w, const json& v) {
    const glm::vec2 r = c.vec<2>(v, w);
    for (int i = 0; i < 2; ++i)
        if (!(r[i] >= 0 && r[i] <= 1)) c.fail(w + "[" + std::to_string(i) + "]", "must be in [0, 1] (glDepthRange clamps)");
    return DepthRange{r[0], r[1]};
}

// LAMPA_fixed_function 1.2 "logicOp": glEnable(GL_COLOR_LOGIC_OP) (on unless "enabled" says false) with
// glLogicOp(op) (COPY where left out).
LogicOpState parseLogicOp(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "op"});
    LogicOpState l;
    l.enabled = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("op")) l.op = readGlEnum<LogicOp>(c, v["op"], w + ".op");
    return l;
}

// LAMPA_fixed_function 1.2 "fog": glEnable(GL_FOG) (on unless "enabled" says false) with glFog's mode (EXP where
// left out), density (>= 0: a negative one is GL_INVALID_VALUE), start, end (any finite numbers) and colour
// (each in [0, 1]: glFog clamps), GL's defaults (1, 0, 1, transparent black) where left out; "coordSource"
// FRAGMENT_DEPTH (GL's default) or FOG_COORD (GL_FOG_COORD_SRC: the primitives' _LAMPA_FOG_COORD).
FogState parseFog(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"enabled", "mode", "density", "start", "end", "color", "coordSource"});
    FogState f;
    f.enabled = v.contains("enabled") ? c.boolean(v["enabled"], w + ".enabled") : true;
    if (v.contains("mode")) f.mode = readGlEnum<FogMode>(c, v["mode"], w + ".mode");
    if (v.contains("density")) f.density = c.number(v["density"], w + ".density");
    if (v.contains("start")) f.start = c.number(v["start"], w + ".start");
    if (v.contains("end")) f.end = c.number(v["end"], w + ".end");
    if (f.density < 0) c.fail(w + ".density", "must not be negative (glFog's GL_INVALID_VALUE)");
    if (v.contains("color")) {
        f.color = c.unitColor(w + ".color", v["color"], "glFog");
    }
    if (v.contains("coordSource")) {
        const json& s = v["coordSource"];
        if (s == "FOG_COORD") f.fromCoord = true;
        else if (s != "FRAGMENT_DEPTH") c.fail(w + ".coordSource", "must be FRAGMENT_DEPTH or FOG_COORD");
    }
    return f;
}

// LAMPA_fixed_function 1.2 "texGen": glTexGen of texture unit 0's s, t, r and/or q (each given coordinate on):
// "mode" OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP (s and t only), REFLECTION_MAP or NORMAL_MAP (s, t and r only: GL
// 2.1 section 2.12.4 makes the others GL_INVALID_ENUM), and for the linear modes "plane" (4 numbers: the object
// plane, or the eye plane as glTexGen stored it, in eye space).
TexGenState parseTexGen(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"s", "t", "r", "q"});
    TexGenState t;
    static constexpr const char* kNames[4] = {"s", "t", "r", "q"};
    for (size_t k = 0; k < 4; ++k) {
        const char* name = kNames[k];
        if (!v.contains(name)) continue;
        const std::string cw = w + "." + name;
        const json& g = v[name];
        c.fields(cw, g, {"mode", "plane"});
        TexGenCoord& coord = t.coord[k];
        coord.enabled = true;
        if (!g.contains("mode")) c.fail(cw + ".mode", "missing");
        coord.mode = readGlEnum<TexGenMode>(c, g["mode"], cw + ".mode");
        if (coord.mode == TexGenMode::SphereMap && k >= 2) c.fail(cw + ".mode", "SPHERE_MAP is for s and t only");
        if ((coord.mode == TexGenMode::NormalMap || coord.mode == TexGenMode::ReflectionMap) && k == 3)
            c.fail(cw + ".mode", std::string(toString(coord.mode)) + " is for s, t and r only");
        const bool linear = coord.mode == TexGenMode::ObjectLinear || coord.mode == TexGenMode::EyeLinear;
        if (linear && !g.contains("plane")) c.fail(cw + ".plane", std::string("missing: ") + toString(coord.mode) + " needs its plane");
        if (!linear && g.contains("plane")) c.fail(cw + ".plane", std::string("is given for ") + toString(coord.mode) + ", which uses none");
        if (linear) coord.plane = c.vec<4>(g["plane"], cw + ".plane");
    }
    return t;
}

// LAMPA_fixed_function 1.2 "texEnv": glTexEnv(GL_TEXTURE_ENV_MODE) MODULATE, REPLACE, DECAL, BLEND or ADD (MODULATE
// where left out) and GL_TEXTURE_ENV_COLOR (each in [0, 1]: glTexEnv clamps; transparent black).
// With COMBINE, "combine": GL 1.3's combiner (tables 3.24-3.25), GL's initial values where left out: "rgb" and
// "alpha" functions (DOT3_RGB and DOT3_RGBA for rgb only), "rgbSources" / "alphaSources" (TEXTURE, CONSTANT,
// PRIMARY_COLOR, PREVIOUS) and "rgbOperands" / "alphaOperands" (SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA,
// ONE_MINUS_SRC_ALPHA; the alpha ones SRC_ALPHA or ONE_MINUS_SRC_ALPHA), 3 each, "rgbScale" / "alphaScale" 1, 2 or 4.
CombineState parseCombine(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"rgb", "alpha", "rgbSources", "alphaSources", "rgbOperands", "alphaOperands", "rgbScale", "alphaScale"});
    CombineState k;
    if (v.contains("rgb")) k.rgb = readGlEnum<CombineFunc>(c, v["rgb"], w + ".rgb");
    if (v.contains("alpha")) k.alpha = readGlEnum<CombineFunc>(c, v["alpha"], w + ".alpha");
    if (k.alpha == CombineFunc::Dot3Rgb || k.alpha == CombineFunc::Dot3Rgba) c.fail(w + ".alpha", "DOT3 is an RGB function only");
    const auto three = [&](const char* name, auto& out) {
        if (!v.contains(name)) return;
        const std::string aw = w + "." + name;
        if (!v[name].is_array() || v[name].size() != 3) c.fail(aw, "must be an array of 3 names");
        for (size_t i = 0; i < 3; ++i) out[i] = readGlEnum<typename std::decay_t<decltype(out)>::value_type>(c, v[name][i], aw + "[" + std::to_string(i) + "]");
    };
    three("rgbSources", k.rgbSource);
    three("alphaSources", k.alphaSource);
    three("rgbOperands", k.rgbOperand);
    three("alphaOperands", k.alphaOperand);
    for (size_t i = 0; i < 3; ++i)
        if (k.alphaOperand[i] == CombineOperand::SrcColor || k.alphaOperand[i] == CombineOperand::OneMinusSrcColor)
            c.fail(w + ".alphaOperands[" + std::to_string(i) + "]", "must be SRC_ALPHA or ONE_MINUS_SRC_ALPHA");
    for (const char* name : {"rgbScale", "alphaScale"}) {
        if (!v.contains(name)) continue;
        const float s = c.number(v[name], w + "." + name);
        if (s != 1 && s != 2 && s != 4) c.fail(w + "." + name, "must be 1, 2 or 4");
        (std::string(name) == "rgbScale" ? k.rgbScale : k.alphaScale) = s;
    }
    return k;
}

TexEnvState parseTexEnv(const Ctx& c, const std::string& w, const json& v);

// LAMPA_fixed_function 1.2 "textureUnits": GL 1.3's texture units 1, 2, ... in order, at most kMaxTextureUnits - 1.
// Each: "texture" {"index": a glTF texture, "texCoord": the TEXCOORD_n set its coordinates come from (0 .. 7,
// default 0)} -- left out, the unit is off --, "texEnv", "texGen" and "textureMatrix" as unit 0's. The texture
// index is the file's (the loader checks and maps it).
std::vector<TextureUnit> parseTextureUnits(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_array() || v.size() > size_t(kMaxTextureUnits - 1))
        c.fail(w, "must be an array of at most " + std::to_string(kMaxTextureUnits - 1) + " texture units (units 1 .. " +
                      std::to_string(kMaxTextureUnits - 1) + ")");
    std::vector<TextureUnit> units;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string uw = w + "[" + std::to_string(i) + "]";
        const json& e = v[i];
        c.fields(uw, e, {"texture", "texEnv", "texGen", "textureMatrix"});
        TextureUnit u;
        if (e.contains("texture")) {
            const json& t = e["texture"];
            c.fields(uw + ".texture", t, {"index", "texCoord"});
            if (!t.contains("index")) c.fail(uw + ".texture.index", "missing");
            u.texture = c.integer(t["index"], uw + ".texture.index", 0, 1 << 30);
            if (t.contains("texCoord")) u.texCoord = c.integer(t["texCoord"], uw + ".texture.texCoord", 0, kMaxTextureUnits - 1);
        }
        if (e.contains("texEnv")) u.env = parseTexEnv(c, uw + ".texEnv", e["texEnv"]);
        if (e.contains("texGen")) u.texGen = parseTexGen(c, uw + ".texGen", e["texGen"]);
        if (e.contains("textureMatrix")) u.matrix = parseMatrix(c, uw + ".textureMatrix", e["textureMatrix"]);
        units.push_back(u);
    }
    return units;
}

TexEnvState parseTexEnv(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"mode", "color", "combine"});
    TexEnvState e;
    if (v.contains("mode")) e.mode = readGlEnum<TexEnvMode>(c, v["mode"], w + ".mode");
    if (v.contains("combine")) {
        if (e.mode != TexEnvMode::Combine) c.fail(w + ".combine", "is given without mode COMBINE");
        e.combine = parseCombine(c, w + ".combine", v["combine"]);
    }
    if (v.contains("color")) {
        e.color = c.unitColor(w + ".color", v["color"], "glTexEnv");
    }
    return e;
}

// LAMPA_fixed_function 1.2 "clipPlanes": the enabled user clip planes in GL's index order, at most 5, each 4
// numbers: the plane as glClipPlane stored it (eye space).
ClipPlanes parseClipPlanes(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_array() || v.size() > size_t(kMaxClipPlanesDrawn)) c.fail(w, "must be an array of at most 5 planes");
    ClipPlanes p;
    for (size_t i = 0; i < v.size(); ++i) p.eyePlanes.push_back(c.vec<4>(v[i], w + "[" + std::to_string(i) + "]"));
    return p;
}

// LAMPA_fixed_function 1.2 "polygonMode": glPolygonMode(GL_FRONT_AND_BACK, FILL, LINE or POINT), or an object
// {"front": mode, "back": mode} (glPolygonMode(GL_FRONT, ...), glPolygonMode(GL_BACK, ...); FILL where left out).
std::pair<PolygonMode, PolygonMode> parsePolygonMode(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_object()) {
        const PolygonMode m = readGlEnum<PolygonMode>(c, v, w);
        return {m, m};
    }
    c.fields(w, v, {"front", "back"});
    return {v.contains("front") ? readGlEnum<PolygonMode>(c, v["front"], w + ".front") : PolygonMode::Fill,
            v.contains("back") ? readGlEnum<PolygonMode>(c, v["back"], w + ".back") : PolygonMode::Fill};
}

// LAMPA_fixed_function 1.2 node "clear": glClear before the node's draws, of the colour buffer to "color"
// (glClearColor, each in [0, 1]) and/or the depth buffer to "depth" (glClearDepth, in [0, 1]) and/or the stencil
// buffer to "stencil"; one at least; within the box "scissor" (GL_SCISSOR_TEST on) when given; the colour
// channels "colorMask" (glColorMask) and the stencil bits "stencilMask" (glStencilMask) written, all by default.
ClearState parseClear(const Ctx& c, const std::string& w, const json& v) {
    c.fields(w, v, {"color", "depth", "stencil", "scissor", "colorMask", "stencilMask"});
    ClearState k;
    if (v.contains("stencil")) k.stencil = c.integer(v["stencil"], w + ".stencil", 0, 255);
    if (v.contains("colorMask")) {
        if (!v.contains("color")) c.fail(w + ".colorMask", "is given without color");
        k.colorMask = parseColorMask(c, w + ".colorMask", v["colorMask"]);
    }
    if (v.contains("stencilMask")) {
        if (!v.contains("stencil")) c.fail(w + ".stencilMask", "is given without stencil");
        k.stencilMask = uint32_t(c.integer(v["stencilMask"], w + ".stencilMask", 0, 255));
    }
    if (v.contains("scissor")) k.scissor = parseScissorBox(c, w + ".scissor", v["scissor"]);
    if (v.contains("color")) {
        const glm::vec4 cc = c.unitColor(w + ".color", v["color"], "glClearColor");
        k.color = cc;
    }
    if (v.contains("depth")) {
        const float d = c.number(v["depth"], w + ".depth");
        if (!(d >= 0 && d <= 1)) c.fail(w + ".depth", "must be in [0, 1] (glClearDepth clamps)");
        k.depth = d;
    }
    if (!k.color && !k.depth && !k.stencil) c.fail(w, "clears nothing: give color, depth or stencil");
    return k;
}

// LAMPA_fixed_function 1.2 node "copies": glCopyTexSubImage2D calls before the node's draws (before its clear), in
// order, each {"texture": glTF texture index, "offset": [xoffset, yoffset] (default [0, 0]), "box": [x, y, width,
// height]} (window pixels from the lower left, inside Vulkan's image bounds); at most 64. The loader checks the
// texture and that the copy lands inside its level 0 (GL_INVALID_VALUE otherwise).
std::vector<TextureCopy> parseCopies(const Ctx& c, const std::string& w, const json& v) {
    if (!v.is_array() || v.empty() || v.size() > 64) c.fail(w, "must be an array of 1 to 64 copies");
    std::vector<TextureCopy> copies;
    constexpr int kMax = 16384;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string cw = w + "[" + std::to_string(i) + "]";
        const json& e = v[i];
        c.fields(cw, e, {"texture", "offset", "box"});
        if (!e.contains("texture") || !e.contains("box")) c.fail(cw, "needs texture and box");
        TextureCopy t;
        t.texture = c.integer(e["texture"], cw + ".texture", 0, 1 << 30);
        const json& box = e["box"];
        if (!box.is_array() || box.size() != 4) c.fail(cw + ".box", "must be an array of 4 integers [x, y, width, height]");
        for (int k = 0; k < 4; ++k)
            t.box[k] = c.integer(box[size_t(k)], cw + ".box[" + std::to_string(k) + "]", k < 2 ? 0 : 1, kMax);
        if (e.contains("offset")) {
            const json& o = e["offset"];
            if (!o.is_array() || o.size() != 2) c.fail(cw + ".offset", "must be an array of 2 integers [xoffset, yoffset]");
            for (int k = 0; k < 2; ++k) t.offset[k] = c.integer(o[size_t(k)], cw + ".offset[" + std::to_string(k) + "]", 0, kMax);
        }
        copies.push_back(t);
    }
    return copies;
}

}  // namespace

const json* lampaExtension(const json& obj) {
    if (!obj.is_object()) return nullptr;
    auto e = obj.find("extensions");
    if (e == obj.end() || !e->is_object()) return nullptr;
    auto l = e->find(kLampaExtension);
    return l == e->end() ? nullptr : &*l;
}

std::optional<std::vector<int>> applySceneExtension(const std::string& file, const std::string& w, const json& v,
                                                   Scene& scene) {
    const Ctx c{file};
    c.fields(w, v, {"lighting", "lightModel", "normalize", "rescaleNormal", "shadeModel", "frontFace", "cullFace",
                    "viewport", "clearColor", "lights", "depth", "blend", "colorMask", "alphaTest", "line", "point", "scissor", "polygonOffset", "stencil", "depthRange", "logicOp", "polygonMode", "fog", "texGen", "textureMatrix", "texEnv", "clipPlanes", "textureUnits"});
    // scene.gl is the scene's starting state (mapping::sceneStartState); present fields replace it.
    GlState& gl = scene.gl;
    if (v.contains("lighting")) gl.lighting = c.boolean(v["lighting"], w + ".lighting");
    if (v.contains("lightModel")) {
        const std::string lw = w + ".lightModel";
        const json& lm = v["lightModel"];
        c.fields(lw, lm, {"ambient", "localViewer", "twoSide", "colorControl"});
        if (lm.contains("ambient")) gl.lightModel.ambient = c.color(lw + ".ambient", lm["ambient"]);
        if (lm.contains("localViewer")) gl.lightModel.localViewer = c.boolean(lm["localViewer"], lw + ".localViewer");
        if (lm.contains("twoSide")) gl.lightModel.twoSide = c.boolean(lm["twoSide"], lw + ".twoSide");
        if (lm.contains("colorControl"))
            gl.lightModel.colorControl = readGlEnum<ColorControl>(c, lm["colorControl"], lw + ".colorControl");
    }
    if (v.contains("normalize")) gl.normalize = c.boolean(v["normalize"], w + ".normalize");
    if (v.contains("rescaleNormal")) gl.rescaleNormal = c.boolean(v["rescaleNormal"], w + ".rescaleNormal");
    if (v.contains("shadeModel"))
        gl.shadeModel = readGlEnum<ShadeModel>(c, v["shadeModel"], w + ".shadeModel");
    if (v.contains("frontFace"))
        gl.frontFace = readGlEnum<FrontFace>(c, v["frontFace"], w + ".frontFace");
    if (v.contains("cullFace")) gl.cullFace = readGlEnum<CullMode>(c, v["cullFace"], w + ".cullFace");
    if (v.contains("depth")) gl.depth = parseDepth(c, w + ".depth", v["depth"]);  // 1.2
    if (v.contains("blend")) gl.blend = parseBlend(c, w + ".blend", v["blend"]);
    if (v.contains("colorMask")) gl.colorMask = parseColorMask(c, w + ".colorMask", v["colorMask"]);
    if (v.contains("alphaTest")) gl.alphaTest = parseAlphaTest(c, w + ".alphaTest", v["alphaTest"]);
    if (v.contains("line")) gl.line = parseLine(c, w + ".line", v["line"]);
    if (v.contains("point")) gl.point = parsePoint(c, w + ".point", v["point"]);
    if (v.contains("scissor")) gl.scissor = parseScissor(c, w + ".scissor", v["scissor"]);
    if (v.contains("polygonOffset")) gl.polygonOffset = parsePolygonOffset(c, w + ".polygonOffset", v["polygonOffset"]);
    if (v.contains("stencil")) gl.stencil = parseStencil(c, w + ".stencil", v["stencil"]);
    if (v.contains("depthRange")) gl.depthRange = parseDepthRange(c, w + ".depthRange", v["depthRange"]);
    if (v.contains("logicOp")) gl.logicOp = parseLogicOp(c, w + ".logicOp", v["logicOp"]);
    if (v.contains("polygonMode"))
        std::tie(gl.polygonMode, gl.backPolygonMode) = parsePolygonMode(c, w + ".polygonMode", v["polygonMode"]);
    if (v.contains("fog")) gl.fog = parseFog(c, w + ".fog", v["fog"]);
    if (v.contains("texGen")) gl.texGen = parseTexGen(c, w + ".texGen", v["texGen"]);
    if (v.contains("texEnv")) gl.texEnv = parseTexEnv(c, w + ".texEnv", v["texEnv"]);
    if (v.contains("clipPlanes")) gl.clipPlanes = parseClipPlanes(c, w + ".clipPlanes", v["clipPlanes"]);
    if (v.contains("textureMatrix")) gl.textureMatrix = parseMatrix(c, w + ".textureMatrix", v["textureMatrix"]);
    if (v.contains("textureUnits")) gl.textureUnits = parseTextureUnits(c, w + ".textureUnits", v["textureUnits"]);
    // 1.1: the framebuffer an imported program drew into, and its glClearColor.
    if (v.contains("viewport")) {
        const glm::vec2 size = c.vec<2>(v["viewport"], w + ".viewport");
        for (int i = 0; i < 2; ++i)
            if (size[i] < 1 || size[i] > 16384 || size[i] != std::floor(size[i]))
                c.fail(w + ".viewport[" + std::to_string(i) + "]", "must be a whole number in [1, 16384]");
        scene.viewport = glm::ivec2(size);
    }
    if (v.contains("clearColor")) {
        const glm::vec4 cc = c.unitColor(w + ".clearColor", v["clearColor"], "glClearColor");
        scene.clearColor = cc;
    }
    if (v.contains("lights")) return parseLights(c, w + ".lights", v["lights"]);
    return std::nullopt;
}

NodeState parseNodeExtension(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    c.fields(w, v, {"lights", "lighting", "lightModel", "normalize", "rescaleNormal", "frontFace", "cullFace",
                    "projectionMatrix", "depth", "blend", "colorMask", "alphaTest", "line", "point", "clear", "scissor", "viewport", "polygonOffset", "stencil", "depthRange", "logicOp", "polygonMode", "fog", "texGen", "textureMatrix", "texEnv", "clipPlanes", "modelview", "primitiveMode", "copies", "textureUnits"});
    NodeState b;
    if (v.contains("lights")) b.lights = parseLights(c, w + ".lights", v["lights"]);  // KHR indices for now
    if (v.contains("lighting")) b.lighting = c.boolean(v["lighting"], w + ".lighting");
    if (v.contains("lightModel")) {
        const std::string lw = w + ".lightModel";
        const json& lm = v["lightModel"];
        c.fields(lw, lm, {"ambient", "localViewer", "twoSide", "colorControl"});
        if (lm.contains("ambient")) b.lightModelAmbient = c.color(lw + ".ambient", lm["ambient"]);
        if (lm.contains("localViewer")) b.localViewer = c.boolean(lm["localViewer"], lw + ".localViewer");
        if (lm.contains("twoSide")) b.twoSide = c.boolean(lm["twoSide"], lw + ".twoSide");
        if (lm.contains("colorControl"))
            b.colorControl = readGlEnum<ColorControl>(c, lm["colorControl"], lw + ".colorControl");
    }
    if (v.contains("normalize")) b.normalize = c.boolean(v["normalize"], w + ".normalize");
    if (v.contains("rescaleNormal")) b.rescaleNormal = c.boolean(v["rescaleNormal"], w + ".rescaleNormal");
    if (v.contains("frontFace")) b.frontFace = readGlEnum<FrontFace>(c, v["frontFace"], w + ".frontFace");
    if (v.contains("cullFace")) b.cullFace = readGlEnum<CullMode>(c, v["cullFace"], w + ".cullFace");
    if (v.contains("projectionMatrix")) b.projection = parseMatrix(c, w + ".projectionMatrix", v["projectionMatrix"]);
    if (v.contains("depth")) b.depth = parseDepth(c, w + ".depth", v["depth"]);  // 1.2
    if (v.contains("blend")) b.blend = parseBlend(c, w + ".blend", v["blend"]);
    if (v.contains("colorMask")) b.colorMask = parseColorMask(c, w + ".colorMask", v["colorMask"]);
    if (v.contains("alphaTest")) b.alphaTest = parseAlphaTest(c, w + ".alphaTest", v["alphaTest"]);
    if (v.contains("line")) b.line = parseLine(c, w + ".line", v["line"]);
    if (v.contains("point")) b.point = parsePoint(c, w + ".point", v["point"]);
    if (v.contains("clear")) b.clear = parseClear(c, w + ".clear", v["clear"]);
    if (v.contains("copies")) b.copies = parseCopies(c, w + ".copies", v["copies"]);
    if (v.contains("scissor")) b.scissor = parseScissor(c, w + ".scissor", v["scissor"]);
    if (v.contains("viewport")) b.viewport = parseViewportBox(c, w + ".viewport", v["viewport"]);
    if (v.contains("polygonOffset")) b.polygonOffset = parsePolygonOffset(c, w + ".polygonOffset", v["polygonOffset"]);
    if (v.contains("stencil")) b.stencil = parseStencil(c, w + ".stencil", v["stencil"]);
    if (v.contains("depthRange")) b.depthRange = parseDepthRange(c, w + ".depthRange", v["depthRange"]);
    if (v.contains("logicOp")) b.logicOp = parseLogicOp(c, w + ".logicOp", v["logicOp"]);
    if (v.contains("polygonMode")) {
        const auto [front, back] = parsePolygonMode(c, w + ".polygonMode", v["polygonMode"]);
        b.polygonMode = front;
        b.backPolygonMode = back;
    }
    if (v.contains("fog")) b.fog = parseFog(c, w + ".fog", v["fog"]);
    if (v.contains("texGen")) b.texGen = parseTexGen(c, w + ".texGen", v["texGen"]);
    if (v.contains("texEnv")) b.texEnv = parseTexEnv(c, w + ".texEnv", v["texEnv"]);
    if (v.contains("clipPlanes")) b.clipPlanes = parseClipPlanes(c, w + ".clipPlanes", v["clipPlanes"]);
    if (v.contains("textureMatrix")) b.textureMatrix = parseMatrix(c, w + ".textureMatrix", v["textureMatrix"]);
    if (v.contains("textureUnits")) b.textureUnits = parseTextureUnits(c, w + ".textureUnits", v["textureUnits"]);
    if (v.contains("modelview")) b.modelview = parseModelview(c, w + ".modelview", v["modelview"]);
    if (v.contains("primitiveMode")) {
        b.primitiveMode = readGlEnum<PrimitiveMode>(c, v["primitiveMode"], w + ".primitiveMode");
        if (*b.primitiveMode != PrimitiveMode::Quads && *b.primitiveMode != PrimitiveMode::Polygon &&
            *b.primitiveMode != PrimitiveMode::Triangles)
            c.fail(w + ".primitiveMode", "not TRIANGLES, QUADS or POLYGON (the primitives whose triangles are a polygon's split)");
    }
    return b;
}

void applyCameraExtension(const std::string& file, const std::string& w, const json& v, Camera& camera) {
    const Ctx c{file};
    c.fields(w, v, {"projectionMatrix"});
    if (v.contains("projectionMatrix")) camera.projection = parseMatrix(c, w + ".projectionMatrix", v["projectionMatrix"]);
}

std::vector<int> textureLevels(const std::string& file, const std::string& w, const json& v, int imageCount) {
    const Ctx c{file};
    c.fields(w, v, {"levels", "baseFormat", "maxLevel"});
    std::vector<int> out;
    if (!v.contains("levels")) return out;
    const json& l = v["levels"];
    // At most 15 levels below level 0 (a 16384-texel side, Mesa's limit, halves 14 times to 1).
    if (!l.is_array() || l.empty() || l.size() > 15) c.fail(w + ".levels", "must be an array of 1 to 15 image indices");
    for (size_t i = 0; i < l.size(); ++i) out.push_back(c.integer(l[i], w + ".levels[" + std::to_string(i) + "]", 0, imageCount - 1));
    return out;
}

// 1.2 texture "maxLevel": GL_TEXTURE_MAX_LEVEL of a chain that stops above 1x1 (the level number of its last
// level, 0 to 14); absent: the chain goes down to 1x1.
std::optional<int> textureMaxLevel(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    if (!v.contains("maxLevel")) return std::nullopt;
    return c.integer(v["maxLevel"], w + ".maxLevel", 0, 14);
}

InternalFormat textureBaseFormat(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    if (!v.contains("baseFormat")) return InternalFormat::Rgba;
    const InternalFormat f = readGlEnum<InternalFormat>(c, v["baseFormat"], w + ".baseFormat");
    if (f > InternalFormat::Rgba)  // the six base formats come first (gl_enums.h)
        c.fail(w + ".baseFormat", "must be ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB or RGBA");
    return f;
}

void applySamplerExtension(const std::string& file, const std::string& w, const json& v, TexSampler& sampler) {
    const Ctx c{file};
    c.fields(w, v, {"lodBias", "maxAnisotropy", "wrapS", "wrapT", "minLod", "maxLod"});
    // GL 1.2 GL_TEXTURE_MIN_LOD / MAX_LOD: any finite numbers (GL's defaults -1000 and 1000).
    if (v.contains("minLod")) sampler.minLod = c.number(v["minLod"], w + ".minLod");
    if (v.contains("maxLod")) sampler.maxLod = c.number(v["maxLod"], w + ".maxLod");
    if (!(std::abs(sampler.minLod) <= 1000 && std::abs(sampler.maxLod) <= 1000)) c.fail(w, "minLod and maxLod must be in [-1000, 1000]");
    if (sampler.maxLod < std::max(sampler.minLod, 0.0f)) c.fail(w + ".maxLod", "must not be below minLod (nor below 0): GL leaves that undefined");
    // GL 1.x GL_CLAMP, which glTF's wraps lack: "CLAMP" here (the glTF wrap beside it CLAMP_TO_EDGE for other viewers).
    for (const char* axis : {"wrapS", "wrapT"}) {
        if (!v.contains(axis)) continue;
        if (readGlEnum<TexWrap>(c, v[axis], w + "." + axis) != TexWrap::Clamp) c.fail(w + "." + axis, "must be CLAMP (glTF's own wraps are the sampler's)");
        (std::string(axis) == "wrapS" ? sampler.wrapS : sampler.wrapT) = TexWrap::Clamp;
    }
    if (v.contains("maxAnisotropy")) {
        const float a = c.number(v["maxAnisotropy"], w + ".maxAnisotropy");
        if (!(a >= 1 && a <= 16)) c.fail(w + ".maxAnisotropy", "must be in [1, 16] (llvmpipe's GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT)");
        sampler.maxAnisotropy = a;
    }
    if (v.contains("lodBias")) {
        const float b = c.number(v["lodBias"], w + ".lodBias");
        // Mesa clamps the bias to [-16, 16] (texture.h samplerLodBias): a value past it says something else.
        if (!(b >= -16 && b <= 16)) c.fail(w + ".lodBias", "must be in [-16, 16] (GL_TEXTURE_LOD_BIAS as llvmpipe applies it)");
        sampler.lodBias = b;
    }
}

std::optional<ShadeModel> parseMaterialShadeModel(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    if (!v.is_object() || !v.contains("shadeModel")) return std::nullopt;
    return readGlEnum<ShadeModel>(c, v["shadeModel"], w + ".shadeModel");
}

void applyLightExtension(const std::string& file, const std::string& w, const json& v, GlLight& l,
                         glm::vec3& spotDirection) {
    const Ctx c{file};
    c.fields(w, v, {"ambient", "diffuse", "specular", "spotCutoff", "spotExponent", "spotDirection", "attenuation"});
    if (v.contains("ambient")) l.ambient = c.color(w + ".ambient", v["ambient"]);
    if (v.contains("diffuse")) {
        l.diffuse = c.color(w + ".diffuse", v["diffuse"]);
        if (!v.contains("specular")) l.specular = l.diffuse;  // absent specular: as diffuse
    }
    if (v.contains("specular")) l.specular = c.color(w + ".specular", v["specular"]);
    if (v.contains("spotCutoff")) {
        l.spotCutoff = c.number(v["spotCutoff"], w + ".spotCutoff");
        c.check(spotCutoffProblem(l.spotCutoff), w + ".spotCutoff");
    }
    if (v.contains("spotExponent")) {
        l.spotExponent = c.number(v["spotExponent"], w + ".spotExponent");
        c.check(spotExponentProblem(l.spotExponent), w + ".spotExponent");
    }
    if (v.contains("spotDirection")) {
        spotDirection = c.vec<3>(v["spotDirection"], w + ".spotDirection");
        c.check(spotDirectionProblem(spotDirection), w + ".spotDirection");
    }
    if (v.contains("attenuation")) {
        const glm::vec3 a = c.vec<3>(v["attenuation"], w + ".attenuation");
        for (int i = 0; i < 3; ++i) c.check(attenuationProblem(a[i]), w + ".attenuation[" + std::to_string(i) + "]");
        c.check(attenuationSumProblem(a.x, a.y, a.z), w + ".attenuation");
        l.constantAttenuation = a.x;
        l.linearAttenuation = a.y;
        l.quadraticAttenuation = a.z;
    }
}

GlMaterial parseMaterialExtension(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    c.fields(w, v, {"front", "back", "colorMaterial", "shadeModel"});
    GlMaterial m;
    if (v.contains("front")) m.front = parseFace(c, w + ".front", v["front"]);
    m.back = v.contains("back") ? parseFace(c, w + ".back", v["back"]) : m.front;
    if (v.contains("colorMaterial")) {
        const std::string cw = w + ".colorMaterial";
        const json& cm = v["colorMaterial"];
        c.fields(cw, cm, {"face", "mode"});
        m.colorMaterialFace = Face::FrontAndBack;
        m.colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
        if (cm.contains("face")) m.colorMaterialFace = readGlEnum<Face>(c, cm["face"], cw + ".face");
        // NONE is not a mode: leaving colorMaterial out is how a file says GL_COLOR_MATERIAL is off.
        if (cm.contains("mode")) m.colorMaterialMode = readGlEnum<ColorMaterialMode>(c, cm["mode"], cw + ".mode", false);
    }
    return m;
}

}  // namespace lampa::gltf
