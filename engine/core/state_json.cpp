#include "core/state_json.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/file_access.h"
#include "core/output_files.h"

namespace lampa {
namespace {

using nlohmann::json;

// The shortest decimal that reads back as the same float ("0.12", not "0.11999999731779099"), stored as
// the double nearest that decimal: reading it to double and rounding to float gives the float back
// (double has more than 2 * 24 + 2 bits, so the double rounding is exact).
json number(float f) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    *r.ptr = '\0';
    return json(std::strtod(buf, nullptr));
}
json vec(const glm::vec4& v) { return json::array({number(v.x), number(v.y), number(v.z), number(v.w)}); }
json vec(const glm::vec3& v) { return json::array({number(v.x), number(v.y), number(v.z)}); }

json saveFace(const GlMaterialFace& f) {
    return {{"ambient", vec(f.ambient)},   {"diffuse", vec(f.diffuse)},     {"specular", vec(f.specular)},
            {"emission", vec(f.emission)}, {"shininess", number(f.shininess)}};
}

json saveLight(const GlLight& l) {
    return {{"enabled", l.enabled},
            {"ambient", vec(l.ambient)},
            {"diffuse", vec(l.diffuse)},
            {"specular", vec(l.specular)},
            {"position", vec(l.position)},
            {"spotDirection", vec(l.spotDirection)},
            {"spotExponent", number(l.spotExponent)},
            {"spotCutoff", number(l.spotCutoff)},
            {"constantAttenuation", number(l.constantAttenuation)},
            {"linearAttenuation", number(l.linearAttenuation)},
            {"quadraticAttenuation", number(l.quadraticAttenuation)}};
}

json saveCamera(const Camera& c) {
    json world = json::array();
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) world.push_back(number(c.world[col][row]));
    return {{"name", c.name},
            {"type", c.type == Camera::Type::Perspective ? "perspective" : "orthographic"},
            {"yfov", number(c.yfov)},
            {"aspect", c.aspect ? number(*c.aspect) : json(nullptr)},
            {"znear", number(c.znear)},
            {"zfar", c.zfar ? number(*c.zfar) : json(nullptr)},
            {"xmag", number(c.xmag)},
            {"ymag", number(c.ymag)},
            {"world", world}};
}

// Reads one document, naming the field of every problem ("gl.lights[2].spotCutoff").
class Reader {
public:
    explicit Reader(const std::string& source) : source_(source) {}

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
        throw InputError(source_ + ": " + (path.empty() ? "" : path + ": ") + problem);
    }

    // An object with exactly the listed keys (all required; `optional` ones may be missing).
    void expectObject(const json& v, const std::string& path, std::initializer_list<const char*> keys,
                      std::initializer_list<const char*> optional = {}) const {
        if (!v.is_object()) fail(path, std::string("expected an object, found ") + v.type_name());
        for (const char* k : keys)
            if (!v.contains(k)) fail(join(path, k), "missing");
        for (auto it = v.begin(); it != v.end(); ++it) {
            bool known = false;
            for (const char* k : keys) known = known || it.key() == k;
            for (const char* k : optional) known = known || it.key() == k;
            if (!known) fail(join(path, it.key()), "unknown field");
        }
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

    bool boolean(const json& v, const std::string& path) const {
        if (!v.is_boolean()) fail(path, std::string("expected true or false, found ") + v.type_name());
        return v.get<bool>();
    }

    std::string string(const json& v, const std::string& path) const {
        if (!v.is_string()) fail(path, std::string("expected a string, found ") + v.type_name());
        return v.get<std::string>();
    }

    float real(const json& v, const std::string& path) const {
        if (!v.is_number()) fail(path, std::string("expected a number, found ") + v.type_name());
        const double d = v.get<double>();
        if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
            fail(path, "not a finite 32-bit float");
        return float(d);
    }

    float realIn(const json& v, const std::string& path, float lo, float hi) const {
        const float f = real(v, path);
        if (f < lo || f > hi) fail(path, show(f) + " is outside [" + show(lo) + "," + show(hi) + "]");
        return f;
    }

    int integer(const json& v, const std::string& path, int lo, int hi) const {
        if (!v.is_number_integer()) fail(path, std::string("expected an integer, found ") + v.type_name());
        const long long i = v.get<long long>();
        if (i < lo || i > hi) fail(path, std::to_string(i) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
        return int(i);
    }

    template <int N>
    glm::vec<N, float> vector(const json& v, const std::string& path) const {
        if (!v.is_array() || v.size() != size_t(N))
            fail(path, "expected an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> r;
        for (int i = 0; i < N; ++i) r[i] = real(v[size_t(i)], index(path, size_t(i)));
        return r;
    }

    // Enums are written with their GL names (toString in gl_state.h).
    template <typename E>
    E enumeration(const json& v, const std::string& path, std::initializer_list<E> values) const {
        const std::string s = string(v, path);
        std::string names;
        for (E e : values) {
            if (s == toString(e)) return e;
            names += std::string(names.empty() ? "" : ", ") + toString(e);
        }
        fail(path, "\"" + s + "\" is not one of " + names);
    }

    static std::string show(float f) {
        std::ostringstream o;
        o << f;
        return o.str();
    }

private:
    const std::string& source_;
};

constexpr std::initializer_list<CullMode> kCullModes = {CullMode::None, CullMode::Front, CullMode::Back,
                                                        CullMode::FrontAndBack};
constexpr std::initializer_list<Face> kFaces = {Face::Front, Face::Back, Face::FrontAndBack};
constexpr std::initializer_list<ColorMaterialMode> kColorModes = {
    ColorMaterialMode::None,     ColorMaterialMode::Emission, ColorMaterialMode::Ambient,
    ColorMaterialMode::Diffuse, ColorMaterialMode::Specular, ColorMaterialMode::AmbientAndDiffuse};

GlMaterialFace readFace(const Reader& r, const json& v, const std::string& p) {
    r.expectObject(v, p, {"ambient", "diffuse", "specular", "emission", "shininess"});
    GlMaterialFace f;
    f.ambient = r.vector<4>(v["ambient"], p + ".ambient");
    f.diffuse = r.vector<4>(v["diffuse"], p + ".diffuse");
    f.specular = r.vector<4>(v["specular"], p + ".specular");
    f.emission = r.vector<4>(v["emission"], p + ".emission");
    f.shininess = r.realIn(v["shininess"], p + ".shininess", 0, 128);  // glMaterial: GL_INVALID_VALUE outside
    return f;
}

GlLight readLight(const Reader& r, const json& v, const std::string& p) {
    r.expectObject(v, p,
                   {"enabled", "ambient", "diffuse", "specular", "position", "spotDirection", "spotExponent",
                    "spotCutoff", "constantAttenuation", "linearAttenuation", "quadraticAttenuation"});
    GlLight l;
    l.enabled = r.boolean(v["enabled"], p + ".enabled");
    l.ambient = r.vector<4>(v["ambient"], p + ".ambient");
    l.diffuse = r.vector<4>(v["diffuse"], p + ".diffuse");
    l.specular = r.vector<4>(v["specular"], p + ".specular");
    l.position = r.vector<4>(v["position"], p + ".position");
    l.spotDirection = r.vector<3>(v["spotDirection"], p + ".spotDirection");
    // glLight's GL_INVALID_VALUE ranges.
    l.spotExponent = r.realIn(v["spotExponent"], p + ".spotExponent", 0, 128);
    l.spotCutoff = r.real(v["spotCutoff"], p + ".spotCutoff");
    if (!(l.spotCutoff >= 0 && l.spotCutoff <= 90) && l.spotCutoff != 180)
        r.fail(p + ".spotCutoff", Reader::show(l.spotCutoff) + " is outside [0,90] and not 180");
    const float inf = std::numeric_limits<float>::max();
    l.constantAttenuation = r.realIn(v["constantAttenuation"], p + ".constantAttenuation", 0, inf);
    l.linearAttenuation = r.realIn(v["linearAttenuation"], p + ".linearAttenuation", 0, inf);
    l.quadraticAttenuation = r.realIn(v["quadraticAttenuation"], p + ".quadraticAttenuation", 0, inf);
    return l;
}

GlState readGl(const Reader& r, const json& v) {
    const std::string p = "gl";
    r.expectObject(v, p, {"lighting", "normalize", "rescaleNormal", "frontFace", "cullFace", "shadeModel", "lightModel", "lights"});
    GlState gl;
    gl.lighting = r.boolean(v["lighting"], "gl.lighting");
    gl.normalize = r.boolean(v["normalize"], "gl.normalize");
    gl.rescaleNormal = r.boolean(v["rescaleNormal"], "gl.rescaleNormal");
    gl.frontFace = r.enumeration(v["frontFace"], "gl.frontFace", {FrontFace::CCW, FrontFace::CW});
    gl.cullFace = r.enumeration(v["cullFace"], "gl.cullFace", kCullModes);
    gl.shadeModel = r.enumeration(v["shadeModel"], "gl.shadeModel", {ShadeModel::Smooth, ShadeModel::Flat});
    const json& lm = v["lightModel"];
    r.expectObject(lm, "gl.lightModel", {"ambient", "localViewer", "twoSide", "colorControl"});
    gl.lightModel.ambient = r.vector<4>(lm["ambient"], "gl.lightModel.ambient");
    gl.lightModel.localViewer = r.boolean(lm["localViewer"], "gl.lightModel.localViewer");
    gl.lightModel.twoSide = r.boolean(lm["twoSide"], "gl.lightModel.twoSide");
    gl.lightModel.colorControl = r.enumeration(lm["colorControl"], "gl.lightModel.colorControl",
                                               {ColorControl::SingleColor, ColorControl::SeparateSpecular});
    const json& lights = v["lights"];
    if (!lights.is_array() || lights.size() != size_t(kMaxLights))
        r.fail("gl.lights", "expected an array of " + std::to_string(kMaxLights) + " lights");
    for (size_t i = 0; i < lights.size(); ++i) gl.lights[i] = readLight(r, lights[i], Reader::index("gl.lights", i));
    return gl;
}

Camera readCamera(const Reader& r, const json& v) {
    r.expectObject(v, "camera", {"name", "type", "yfov", "aspect", "znear", "zfar", "xmag", "ymag", "world"});
    Camera c;
    c.name = r.string(v["name"], "camera.name");
    const std::string type = r.string(v["type"], "camera.type");
    if (type == "perspective") c.type = Camera::Type::Perspective;
    else if (type == "orthographic") c.type = Camera::Type::Orthographic;
    else r.fail("camera.type", "\"" + type + "\" is not \"perspective\" or \"orthographic\"");
    c.yfov = r.real(v["yfov"], "camera.yfov");
    if (!(c.yfov > 0 && c.yfov < 3.14159f)) r.fail("camera.yfov", "must be in (0, pi) radians");
    if (!v["aspect"].is_null()) {
        c.aspect = r.real(v["aspect"], "camera.aspect");
        if (!(*c.aspect > 0)) r.fail("camera.aspect", "must be positive or null");
    }
    c.znear = r.real(v["znear"], "camera.znear");
    if (c.type == Camera::Type::Perspective && !(c.znear > 0)) r.fail("camera.znear", "must be positive");
    if (!v["zfar"].is_null()) {
        c.zfar = r.real(v["zfar"], "camera.zfar");
        if (!(*c.zfar > c.znear)) r.fail("camera.zfar", "must be greater than znear");
    }
    c.xmag = r.real(v["xmag"], "camera.xmag");
    c.ymag = r.real(v["ymag"], "camera.ymag");
    if (c.type == Camera::Type::Orthographic && (c.xmag == 0 || c.ymag == 0))
        r.fail("camera", "xmag and ymag must be non-zero");
    const json& w = v["world"];
    if (!w.is_array() || w.size() != 16) r.fail("camera.world", "expected 16 numbers (column-major 4x4)");
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            c.world[col][row] = r.real(w[size_t(col * 4 + row)], Reader::index("camera.world", size_t(col * 4 + row)));
    return c;
}

std::vector<Material> readMaterials(const Reader& r, const json& v, const Scene& scene) {
    if (!v.is_array()) r.fail("materials", "expected an array");
    if (v.size() != scene.materials.size())
        r.fail("materials", std::to_string(v.size()) + " entries, but " + scene.sourcePath + " has " +
                                std::to_string(scene.materials.size()) + " materials (a state belongs to one scene)");
    std::vector<Material> out = scene.materials;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string p = Reader::index("materials", i);
        const json& m = v[i];
        r.expectObject(m, p, {"name", "doubleSided", "front", "back", "colorMaterialFace", "colorMaterialMode"});
        const std::string name = r.string(m["name"], p + ".name");
        if (name != scene.materials[i].name)
            r.fail(p + ".name", "\"" + name + "\", but material " + std::to_string(i) + " of " + scene.sourcePath +
                                    " is \"" + scene.materials[i].name + "\"");
        out[i].doubleSided = r.boolean(m["doubleSided"], p + ".doubleSided");
        out[i].gl.front = readFace(r, m["front"], p + ".front");
        out[i].gl.back = readFace(r, m["back"], p + ".back");
        out[i].gl.colorMaterialFace = r.enumeration(m["colorMaterialFace"], p + ".colorMaterialFace", kFaces);
        out[i].gl.colorMaterialMode = r.enumeration(m["colorMaterialMode"], p + ".colorMaterialMode", kColorModes);
    }
    return out;
}

void checkTop(const Reader& r, const json& state) {
    if (!state.is_object()) r.fail("", "expected a JSON object (a lampa state file)");
    if (!state.contains("lampa_state")) r.fail("lampa_state", "missing (not a lampa state file)");
    r.integer(state["lampa_state"], "lampa_state", kStateVersion, kStateVersion);
    r.expectObject(state, "", {"lampa_state", "size", "camera", "gl", "overrides", "materials"}, {"info"});
}

}  // namespace

nlohmann::json saveState(const Scene& scene, const Camera& camera, int width, int height) {
    json lights = json::array();
    for (const GlLight& l : scene.gl.lights) lights.push_back(saveLight(l));
    json materials = json::array();
    for (const Material& m : scene.materials)
        materials.push_back({{"name", m.name},
                             {"doubleSided", m.doubleSided},
                             {"front", saveFace(m.gl.front)},
                             {"back", saveFace(m.gl.back)},
                             {"colorMaterialFace", toString(m.gl.colorMaterialFace)},
                             {"colorMaterialMode", toString(m.gl.colorMaterialMode)}});
    const GlState& gl = scene.gl;
    return {{"lampa_state", kStateVersion},
            {"info", {{"scene", scene.sourcePath}, {"sceneName", scene.name}, {"lights", scene.lightNames}}},
            {"size", {width, height}},
            {"camera", saveCamera(camera)},
            {"gl",
             {{"lighting", gl.lighting},
              {"normalize", gl.normalize},
              {"rescaleNormal", gl.rescaleNormal},
              {"frontFace", toString(gl.frontFace)},
              {"cullFace", toString(gl.cullFace)},
              {"shadeModel", toString(gl.shadeModel)},
              {"lightModel",
               {{"ambient", vec(gl.lightModel.ambient)},
                {"localViewer", gl.lightModel.localViewer},
                {"twoSide", gl.lightModel.twoSide},
                {"colorControl", toString(gl.lightModel.colorControl)}}},
              {"lights", lights}}},
            // null: glTF decides per material (engine/core/draw_rules.h).
            {"overrides",
             {{"cullFace", scene.cullFace ? json(toString(*scene.cullFace)) : json(nullptr)},
              {"twoSide", scene.twoSide ? json(*scene.twoSide) : json(nullptr)}}},
            {"materials", materials}};
}

void stateSize(const nlohmann::json& state, int& width, int& height, const std::string& source) {
    const Reader r(source);
    checkTop(r, state);
    const json& s = state["size"];
    if (!s.is_array() || s.size() != 2) r.fail("size", "expected [width, height]");
    width = r.integer(s[0], "size[0]", 1, 16384);
    height = r.integer(s[1], "size[1]", 1, 16384);
}

void applyState(Scene& scene, Camera& camera, const nlohmann::json& state, const std::string& source) {
    const Reader r(source);
    int w = 0, h = 0;
    stateSize(state, w, h, source);
    // Read everything into temporaries: an invalid document changes nothing.
    Camera cam = readCamera(r, state["camera"]);
    GlState gl = readGl(r, state["gl"]);
    const json& o = state["overrides"];
    r.expectObject(o, "overrides", {"cullFace", "twoSide"});
    std::optional<CullMode> cull;
    std::optional<bool> twoSide;
    if (!o["cullFace"].is_null()) cull = r.enumeration(o["cullFace"], "overrides.cullFace", kCullModes);
    if (!o["twoSide"].is_null()) twoSide = r.boolean(o["twoSide"], "overrides.twoSide");
    std::vector<Material> materials = readMaterials(r, state["materials"], scene);

    camera = std::move(cam);
    scene.gl = gl;
    scene.cullFace = cull;
    scene.twoSide = twoSide;
    scene.materials = std::move(materials);
}

nlohmann::json readStateFile(const std::string& path) {
    // docs/reliability.md, "Limits": a state file is a few kilobytes; 16 MiB and 64 levels of nesting are
    // far beyond any the viewer writes.
    constexpr uint64_t kMaxStateBytes = 16ull << 20;
    return parseStateText(readFile(path, kMaxStateBytes), path);
}

nlohmann::json parseStateText(const std::vector<unsigned char>& bytes, const std::string& path) {
    constexpr int kMaxDepth = 64;
    try {
        return json::parse(bytes.begin(), bytes.end(), [&](int depth, json::parse_event_t, json&) {
            if (depth > kMaxDepth)
                throw InputError(path + ": JSON nests deeper than " + std::to_string(kMaxDepth) + " levels");
            return true;
        });
    } catch (const json::parse_error& e) {
        throw InputError(path + ": not valid JSON: " + e.what());
    }
}

std::string stateFileText(const nlohmann::json& state) { return state.dump(2) + "\n"; }

void writeStateFile(const std::string& path, const nlohmann::json& state) {
    OutputFiles out;
    out.write(path, stateFileText(state));
    out.commit();
}

}  // namespace lampa
