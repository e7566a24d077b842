#include "scene/state_json.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/error.h"
#include "io/file_access.h"
#include "gl/gl_limits.h"
#include "gl/gl_enums_json.h"
#include "io/json_read.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "io/sha256.h"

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

using Reader = JsonReader;

GlMaterialFace readFace(const Reader& r, const json& v, const std::string& p) {
    r.object(v, p, {"ambient", "diffuse", "specular", "emission", "shininess"});
    GlMaterialFace f;
    f.ambient = r.vec<4>(v["ambient"], p + ".ambient");
    f.diffuse = r.vec<4>(v["diffuse"], p + ".diffuse");
    f.specular = r.vec<4>(v["specular"], p + ".specular");
    f.emission = r.vec<4>(v["emission"], p + ".emission");
    f.shininess = r.number(v["shininess"], p + ".shininess");
    r.check(shininessProblem(f.shininess), p + ".shininess");  // glMaterial's range (gl/gl_limits.h)
    return f;
}

GlLight readLight(const Reader& r, const json& v, const std::string& p) {
    r.object(v, p,
                   {"enabled", "ambient", "diffuse", "specular", "position", "spotDirection", "spotExponent",
                    "spotCutoff", "constantAttenuation", "linearAttenuation", "quadraticAttenuation"});
    GlLight l;
    l.enabled = r.boolean(v["enabled"], p + ".enabled");
    l.ambient = r.vec<4>(v["ambient"], p + ".ambient");
    l.diffuse = r.vec<4>(v["diffuse"], p + ".diffuse");
    l.specular = r.vec<4>(v["specular"], p + ".specular");
    l.position = r.vec<4>(v["position"], p + ".position");
    l.spotDirection = r.vec<3>(v["spotDirection"], p + ".spotDirection");
    l.spotExponent = r.number(v["spotExponent"], p + ".spotExponent");
    l.spotCutoff = r.number(v["spotCutoff"], p + ".spotCutoff");
    l.constantAttenuation = r.number(v["constantAttenuation"], p + ".constantAttenuation");
    l.linearAttenuation = r.number(v["linearAttenuation"], p + ".linearAttenuation");
    l.quadraticAttenuation = r.number(v["quadraticAttenuation"], p + ".quadraticAttenuation");
    // glLight's ranges and lampa's (0, 0, 0) attenuation rule (gl/gl_limits.h).
    if (auto problem = firstProblem(l)) r.fail(p + "." + problem->field, problem->problem);
    return l;
}

// Version 2 keeps cull face and two-side in gl (null: glTF's per-material rule). Version 1 kept them
// twice, in gl (never used for drawing) and in "overrides" (what was drawn): its overrides are read.
GlState readGl(const Reader& r, const json& v, const json* v1Overrides) {
    const std::string p = "gl";
    r.object(v, p, {"lighting", "normalize", "rescaleNormal", "frontFace", "cullFace", "shadeModel", "lightModel", "lights"});
    GlState gl;
    gl.lighting = r.boolean(v["lighting"], "gl.lighting");
    gl.normalize = r.boolean(v["normalize"], "gl.normalize");
    gl.rescaleNormal = r.boolean(v["rescaleNormal"], "gl.rescaleNormal");
    gl.frontFace = readGlEnum<FrontFace>(r, v["frontFace"], "gl.frontFace");
    gl.shadeModel = readGlEnum<ShadeModel>(r, v["shadeModel"], "gl.shadeModel");
    const json& lm = v["lightModel"];
    r.object(lm, "gl.lightModel", {"ambient", "localViewer", "twoSide", "colorControl"});
    gl.lightModel.ambient = r.vec<4>(lm["ambient"], "gl.lightModel.ambient");
    gl.lightModel.localViewer = r.boolean(lm["localViewer"], "gl.lightModel.localViewer");
    gl.lightModel.colorControl = readGlEnum<ColorControl>(r, lm["colorControl"], "gl.lightModel.colorControl");
    if (v1Overrides) {
        readGlEnum<CullMode>(r, v["cullFace"], "gl.cullFace");  // still checked, as version 1 did
        r.boolean(lm["twoSide"], "gl.lightModel.twoSide");
    }
    const json& cull = v1Overrides ? (*v1Overrides)["cullFace"] : v["cullFace"];
    const json& twoSide = v1Overrides ? (*v1Overrides)["twoSide"] : lm["twoSide"];
    if (!cull.is_null()) gl.cullFace = readGlEnum<CullMode>(r, cull, v1Overrides ? "overrides.cullFace" : "gl.cullFace");
    if (!twoSide.is_null())
        gl.lightModel.twoSide = r.boolean(twoSide, v1Overrides ? "overrides.twoSide" : "gl.lightModel.twoSide");
    const json& lights = v["lights"];
    if (!lights.is_array() || lights.size() != size_t(kMaxLights))
        r.fail("gl.lights", "expected an array of " + std::to_string(kMaxLights) + " lights");
    for (size_t i = 0; i < lights.size(); ++i) gl.lights[i] = readLight(r, lights[i], Reader::index("gl.lights", i));
    return gl;
}

Camera readCamera(const Reader& r, const json& v) {
    r.object(v, "camera", {"name", "type", "yfov", "aspect", "znear", "zfar", "xmag", "ymag", "world"});
    Camera c;
    c.name = r.string(v["name"], "camera.name");
    const std::string type = r.string(v["type"], "camera.type");
    if (type == "perspective") c.type = Camera::Type::Perspective;
    else if (type == "orthographic") c.type = Camera::Type::Orthographic;
    else r.fail("camera.type", "\"" + type + "\" is not \"perspective\" or \"orthographic\"");
    c.yfov = r.number(v["yfov"], "camera.yfov");
    if (!(c.yfov > 0 && c.yfov < 3.14159f)) r.fail("camera.yfov", "must be in (0, pi) radians");
    if (!v["aspect"].is_null()) {
        c.aspect = r.number(v["aspect"], "camera.aspect");
        if (!(*c.aspect > 0)) r.fail("camera.aspect", "must be positive or null");
    }
    c.znear = r.number(v["znear"], "camera.znear");
    if (c.type == Camera::Type::Perspective && !(c.znear > 0)) r.fail("camera.znear", "must be positive");
    if (!v["zfar"].is_null()) {
        c.zfar = r.number(v["zfar"], "camera.zfar");
        if (!(*c.zfar > c.znear)) r.fail("camera.zfar", "must be greater than znear");
    }
    c.xmag = r.number(v["xmag"], "camera.xmag");
    c.ymag = r.number(v["ymag"], "camera.ymag");
    if (c.type == Camera::Type::Orthographic && (c.xmag == 0 || c.ymag == 0))
        r.fail("camera", "xmag and ymag must be non-zero");
    const json& w = v["world"];
    if (!w.is_array() || w.size() != 16) r.fail("camera.world", "expected 16 numbers (column-major 4x4)");
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            c.world[col][row] = r.number(w[size_t(col * 4 + row)], Reader::index("camera.world", size_t(col * 4 + row)));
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
        r.object(m, p, {"name", "doubleSided", "front", "back", "colorMaterialFace", "colorMaterialMode"});
        const std::string name = r.string(m["name"], p + ".name");
        if (name != scene.materials[i].name)
            r.fail(p + ".name", "\"" + name + "\", but material " + std::to_string(i) + " of " + scene.sourcePath +
                                    " is \"" + scene.materials[i].name + "\"");
        out[i].doubleSided = r.boolean(m["doubleSided"], p + ".doubleSided");
        out[i].gl.front = readFace(r, m["front"], p + ".front");
        out[i].gl.back = readFace(r, m["back"], p + ".back");
        out[i].gl.colorMaterialFace = readGlEnum<Face>(r, m["colorMaterialFace"], p + ".colorMaterialFace");
        out[i].gl.colorMaterialMode = readGlEnum<ColorMaterialMode>(r, m["colorMaterialMode"], p + ".colorMaterialMode");
    }
    return out;
}

void checkTop(const Reader& r, const json& state) {
    if (!state.is_object()) r.fail("", "expected a JSON object (a lampa state file)");
    if (!state.contains("lampa_state")) r.fail("lampa_state", "missing (not a lampa state file)");
    if (r.integer(state["lampa_state"], "lampa_state", 1, kStateVersion) == 1)
        r.object(state, "", {"lampa_state", "size", "camera", "gl", "overrides", "materials"}, {"info"});
    else
        r.object(state, "", {"lampa_state", "size", "camera", "gl", "materials"}, {"info"});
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
              // null: glTF decides per material (engine/scene/draw_rules.h).
              {"cullFace", gl.cullFace ? json(toString(*gl.cullFace)) : json(nullptr)},
              {"shadeModel", toString(gl.shadeModel)},
              {"lightModel",
               {{"ambient", vec(gl.lightModel.ambient)},
                {"localViewer", gl.lightModel.localViewer},
                {"twoSide", gl.lightModel.twoSide ? json(*gl.lightModel.twoSide) : json(nullptr)},
                {"colorControl", toString(gl.lightModel.colorControl)}}},
              {"lights", lights}}},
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
    const json* overrides = nullptr;
    if (state["lampa_state"] == 1) {
        overrides = &state["overrides"];
        r.object(*overrides, "overrides", {"cullFace", "twoSide"});
    }
    GlState gl = readGl(r, state["gl"], overrides);
    std::vector<Material> materials = readMaterials(r, state["materials"], scene);

    // The per-fragment state (LAMPA_fixed_function 1.2) is not in the state file yet: the scene's stays.
    gl.depth = scene.gl.depth;
    gl.blend = scene.gl.blend;
    gl.colorMask = scene.gl.colorMask;
    gl.alphaTest = scene.gl.alphaTest;
    camera = std::move(cam);
    scene.gl = gl;
    scene.materials = std::move(materials);
}

nlohmann::json readStateFile(const std::string& path, std::string* sha256) {
    // docs/reliability.md, "Limits": a state file is a few kilobytes; 16 MiB and 64 levels of nesting are
    // far beyond any the viewer writes.
    constexpr uint64_t kMaxStateBytes = 16ull << 20;
    const std::vector<unsigned char> bytes = readFile(path, kMaxStateBytes);
    if (sha256) *sha256 = sha256Hex(bytes);  // of the bytes parsed, read once
    return parseStateText(bytes, path);
}

namespace {

// nlohmann's DOM builder with the nesting limit checked as each array or object opens (docs/reliability.md,
// "Limits": 64 levels), so that no recursion over the document goes deeper. Not json::parse with a
// callback: nlohmann 3.11's callback parser scans the whole parent container at the end of every object,
// O(n^2) in a long array of objects (a 3 MB views file of 100 001 views took 19 s to parse; 0.2 s this way).
class DepthLimitedDom {
public:
    static constexpr int kMaxDepth = 64;
    DepthLimitedDom(json& root, const std::string& path) : dom_(root), path_(path) {}

    bool null() { return dom_.null(); }
    bool boolean(bool v) { return dom_.boolean(v); }
    bool number_integer(json::number_integer_t v) { return dom_.number_integer(v); }
    bool number_unsigned(json::number_unsigned_t v) { return dom_.number_unsigned(v); }
    bool number_float(json::number_float_t v, const json::string_t& text) { return dom_.number_float(v, text); }
    bool string(json::string_t& v) { return dom_.string(v); }
    bool binary(json::binary_t& v) { return dom_.binary(v); }
    bool key(json::string_t& v) { return dom_.key(v); }
    bool start_object(std::size_t n) { return open() && dom_.start_object(n); }
    bool start_array(std::size_t n) { return open() && dom_.start_array(n); }
    bool end_object() { return --depth_, dom_.end_object(); }
    bool end_array() { return --depth_, dom_.end_array(); }
    template <class Exception>
    bool parse_error(std::size_t at, const std::string& token, const Exception& e) {
        return dom_.parse_error(at, token, e);  // throws e (a json::exception)
    }

private:
    bool open() {
        if (++depth_ > kMaxDepth)
            throw InputError(path_ + ": JSON nests deeper than " + std::to_string(kMaxDepth) + " levels");
        return true;
    }
    nlohmann::detail::json_sax_dom_parser<json> dom_;
    const std::string& path_;
    int depth_ = 0;
};

}  // namespace

nlohmann::json parseStateText(const std::vector<unsigned char>& bytes, const std::string& path) {
    try {
        json doc;
        DepthLimitedDom dom(doc, path);
        json::sax_parse(bytes.begin(), bytes.end(), &dom);
        return doc;
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number past double (1e400)
        throw InputError(path + ": not valid JSON: " + e.what());
    }
}

std::string stateFileText(const nlohmann::json& state, const std::string& path) { return jsonFileText(state, 2, path); }

void writeStateFile(const std::string& path, const nlohmann::json& state) {
    OutputFiles out;
    out.write(path, stateFileText(state, path));
    out.commit();
}

}  // namespace lampa
