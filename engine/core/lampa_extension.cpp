// LAMPA_fixed_function 1.1 (docs/LAMPA_fixed_function.md): exact GL 1.x lighting parameters in glTF.
// Every field is optional; present fields are type- and range-checked with GL's own limits, unknown
// property names are refused (a misspelt field would otherwise silently render something else).
#include <cmath>
#include <initializer_list>
#include <utility>

#include "core/error.h"
#include "core/gltf_extensions.h"

namespace lampa::gltf {
namespace {

using nlohmann::json;

struct Ctx {
    const std::string& file;
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw InputError(file + ": " + where + ": " + what);
    }
    void object(const std::string& where, const json& v, std::initializer_list<const char*> allowed) const {
        if (!v.is_object()) fail(where, "not an object");
        for (auto it = v.begin(); it != v.end(); ++it) {
            bool ok = it.key() == "extensions" || it.key() == "extras";
            for (const char* a : allowed) ok = ok || it.key() == a;
            if (!ok) fail(where + "." + it.key(), "unknown property");
        }
    }
    bool boolean(const std::string& where, const json& v) const {
        if (!v.is_boolean()) fail(where, "not a boolean");
        return v.get<bool>();
    }
    float number(const std::string& where, const json& v, double lo, double hi) const {
        if (!v.is_number()) fail(where, "not a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(where, "not finite");
        if (d < lo || d > hi) fail(where, std::to_string(d) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return float(d);
    }
    template <int N>
    glm::vec<N, float> vec(const std::string& where, const json& v) const {
        if (!v.is_array() || v.size() != size_t(N)) fail(where, "must be an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> out;
        for (int i = 0; i < N; ++i) out[i] = number(where + "[" + std::to_string(i) + "]", v[size_t(i)], -HUGE_VAL, HUGE_VAL);
        return out;
    }
    // GL accepts colours above 1 and below 0 (they are not clamped until the lighting result is).
    glm::vec4 color(const std::string& where, const json& v) const { return vec<4>(where, v); }
    template <typename E>
    E enumeration(const std::string& where, const json& v, std::initializer_list<std::pair<const char*, E>> names) const {
        if (!v.is_string()) fail(where, "not a string");
        for (const auto& [n, e] : names)
            if (v == n) return e;
        std::string list;
        for (const auto& [n, e] : names) list += std::string(list.empty() ? "" : ", ") + n;
        fail(where, "\"" + v.get<std::string>() + "\" is not one of " + list);
    }
};

GlMaterialFace parseFace(const Ctx& c, const std::string& where, const json& v) {
    c.object(where, v, {"ambient", "diffuse", "specular", "emission", "shininess"});
    GlMaterialFace f;  // glMaterial's defaults
    if (v.contains("ambient")) f.ambient = c.color(where + ".ambient", v["ambient"]);
    if (v.contains("diffuse")) f.diffuse = c.color(where + ".diffuse", v["diffuse"]);
    if (v.contains("specular")) f.specular = c.color(where + ".specular", v["specular"]);
    if (v.contains("emission")) f.emission = c.color(where + ".emission", v["emission"]);
    if (v.contains("shininess")) f.shininess = c.number(where + ".shininess", v["shininess"], 0, 128);
    return f;
}

}  // namespace

const json* lampaExtension(const json& obj) {
    if (!obj.is_object()) return nullptr;
    auto e = obj.find("extensions");
    if (e == obj.end() || !e->is_object()) return nullptr;
    auto l = e->find(kLampaExtension);
    return l == e->end() ? nullptr : &*l;
}

void applySceneExtension(const std::string& file, const std::string& w, const json& v, Scene& scene) {
    const Ctx c{file};
    c.object(w, v, {"lighting", "lightModel", "normalize", "rescaleNormal", "shadeModel", "frontFace", "cullFace",
                    "viewport", "clearColor"});
    GlState& gl = scene.gl;
    // With the extension present, absent fields take GL's defaults, except lighting (default on).
    gl.normalize = false;
    gl.lighting = v.contains("lighting") ? c.boolean(w + ".lighting", v["lighting"]) : true;
    if (v.contains("lightModel")) {
        const std::string lw = w + ".lightModel";
        const json& lm = v["lightModel"];
        c.object(lw, lm, {"ambient", "localViewer", "twoSide", "colorControl"});
        if (lm.contains("ambient")) gl.lightModel.ambient = c.color(lw + ".ambient", lm["ambient"]);
        if (lm.contains("localViewer")) gl.lightModel.localViewer = c.boolean(lw + ".localViewer", lm["localViewer"]);
        if (lm.contains("twoSide")) {
            gl.lightModel.twoSide = c.boolean(lw + ".twoSide", lm["twoSide"]);
            scene.twoSide = gl.lightModel.twoSide;
        }
        if (lm.contains("colorControl"))
            gl.lightModel.colorControl = c.enumeration<ColorControl>(
                lw + ".colorControl", lm["colorControl"],
                {{"SINGLE_COLOR", ColorControl::SingleColor}, {"SEPARATE_SPECULAR_COLOR", ColorControl::SeparateSpecular}});
    }
    if (v.contains("normalize")) gl.normalize = c.boolean(w + ".normalize", v["normalize"]);
    if (v.contains("rescaleNormal")) gl.rescaleNormal = c.boolean(w + ".rescaleNormal", v["rescaleNormal"]);
    if (v.contains("shadeModel"))
        gl.shadeModel = c.enumeration<ShadeModel>(w + ".shadeModel", v["shadeModel"],
                                                  {{"SMOOTH", ShadeModel::Smooth}, {"FLAT", ShadeModel::Flat}});
    if (v.contains("frontFace"))
        gl.frontFace = c.enumeration<FrontFace>(w + ".frontFace", v["frontFace"], {{"CCW", FrontFace::CCW}, {"CW", FrontFace::CW}});
    if (v.contains("cullFace")) {
        gl.cullFace = c.enumeration<CullMode>(w + ".cullFace", v["cullFace"],
                                              {{"BACK", CullMode::Back},
                                               {"FRONT", CullMode::Front},
                                               {"FRONT_AND_BACK", CullMode::FrontAndBack},
                                               {"NONE", CullMode::None}});
        scene.cullFace = gl.cullFace;
    }
    // 1.1: the framebuffer an imported program drew into, and its glClearColor.
    if (v.contains("viewport")) {
        const glm::vec2 size = c.vec<2>(w + ".viewport", v["viewport"]);
        for (int i = 0; i < 2; ++i)
            if (size[i] < 1 || size[i] > 16384 || size[i] != std::floor(size[i]))
                c.fail(w + ".viewport[" + std::to_string(i) + "]", "must be a whole number in [1, 16384]");
        scene.viewport = glm::ivec2(size);
    }
    if (v.contains("clearColor")) {
        const glm::vec4 cc = c.color(w + ".clearColor", v["clearColor"]);
        for (int i = 0; i < 4; ++i)
            if (cc[i] < 0 || cc[i] > 1) c.fail(w + ".clearColor[" + std::to_string(i) + "]", "must be in [0, 1] (glClearColor clamps)");
        scene.clearColor = cc;
    }
}

void applyCameraExtension(const std::string& file, const std::string& w, const json& v, Camera& camera) {
    const Ctx c{file};
    c.object(w, v, {"projectionMatrix"});
    if (v.contains("projectionMatrix")) {
        const json& m = v["projectionMatrix"];
        if (!m.is_array() || m.size() != 16) c.fail(w + ".projectionMatrix", "must be an array of 16 numbers");
        glm::mat4 p;
        for (int i = 0; i < 16; ++i)
            p[i / 4][i % 4] = c.number(w + ".projectionMatrix[" + std::to_string(i) + "]", m[size_t(i)], -HUGE_VAL, HUGE_VAL);
        camera.projection = p;
    }
}

std::optional<ShadeModel> parseMaterialShadeModel(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    if (!v.is_object() || !v.contains("shadeModel")) return std::nullopt;
    return c.enumeration<ShadeModel>(w + ".shadeModel", v["shadeModel"],
                                     {{"SMOOTH", ShadeModel::Smooth}, {"FLAT", ShadeModel::Flat}});
}

void applyLightExtension(const std::string& file, const std::string& w, const json& v, GlLight& l,
                         glm::vec3& spotDirection) {
    const Ctx c{file};
    c.object(w, v, {"ambient", "diffuse", "specular", "spotCutoff", "spotExponent", "spotDirection", "attenuation"});
    if (v.contains("ambient")) l.ambient = c.color(w + ".ambient", v["ambient"]);
    if (v.contains("diffuse")) {
        l.diffuse = c.color(w + ".diffuse", v["diffuse"]);
        if (!v.contains("specular")) l.specular = l.diffuse;  // absent specular: as diffuse
    }
    if (v.contains("specular")) l.specular = c.color(w + ".specular", v["specular"]);
    if (v.contains("spotCutoff")) {
        l.spotCutoff = c.number(w + ".spotCutoff", v["spotCutoff"], 0, 180);
        if (l.spotCutoff > 90 && l.spotCutoff != 180) c.fail(w + ".spotCutoff", "must be in [0, 90] or 180");
    }
    if (v.contains("spotExponent")) l.spotExponent = c.number(w + ".spotExponent", v["spotExponent"], 0, 128);
    if (v.contains("spotDirection")) {
        spotDirection = c.vec<3>(w + ".spotDirection", v["spotDirection"]);
        if (spotDirection == glm::vec3(0)) c.fail(w + ".spotDirection", "must not be zero");
    }
    if (v.contains("attenuation")) {
        const glm::vec3 a = c.vec<3>(w + ".attenuation", v["attenuation"]);
        if (a.x < 0 || a.y < 0 || a.z < 0) c.fail(w + ".attenuation", "factors must be >= 0");
        if (a == glm::vec3(0)) c.fail(w + ".attenuation", "factors must not all be zero");
        l.constantAttenuation = a.x;
        l.linearAttenuation = a.y;
        l.quadraticAttenuation = a.z;
    }
}

GlMaterial parseMaterialExtension(const std::string& file, const std::string& w, const json& v) {
    const Ctx c{file};
    c.object(w, v, {"front", "back", "colorMaterial", "shadeModel"});
    GlMaterial m;
    if (v.contains("front")) m.front = parseFace(c, w + ".front", v["front"]);
    m.back = v.contains("back") ? parseFace(c, w + ".back", v["back"]) : m.front;
    if (v.contains("colorMaterial")) {
        const std::string cw = w + ".colorMaterial";
        const json& cm = v["colorMaterial"];
        c.object(cw, cm, {"face", "mode"});
        m.colorMaterialFace = Face::FrontAndBack;
        m.colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
        if (cm.contains("face"))
            m.colorMaterialFace = c.enumeration<Face>(
                cw + ".face", cm["face"], {{"FRONT", Face::Front}, {"BACK", Face::Back}, {"FRONT_AND_BACK", Face::FrontAndBack}});
        if (cm.contains("mode"))
            m.colorMaterialMode = c.enumeration<ColorMaterialMode>(cw + ".mode", cm["mode"],
                                                                   {{"EMISSION", ColorMaterialMode::Emission},
                                                                    {"AMBIENT", ColorMaterialMode::Ambient},
                                                                    {"DIFFUSE", ColorMaterialMode::Diffuse},
                                                                    {"SPECULAR", ColorMaterialMode::Specular},
                                                                    {"AMBIENT_AND_DIFFUSE", ColorMaterialMode::AmbientAndDiffuse}});
    }
    return m;
}

}  // namespace lampa::gltf
