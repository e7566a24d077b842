// The two ratified material-side extensions lampa maps to GL state (docs/LAMPA_fixed_function.md, rules U1
// and T2): KHR_materials_unlit (https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Khronos/
// KHR_materials_unlit) and KHR_texture_transform (.../Khronos/KHR_texture_transform), read from the JSON so
// that absent fields take the extension's defaults and present ones are type-checked, naming the property.
#include <cmath>

#include "io/error.h"
#include "gltf/gltf_extensions.h"

namespace lampa::gltf {
namespace {

using nlohmann::json;

double number(const std::string& where, const json& o, const char* key, double fallback) {
    auto it = o.find(key);
    if (it == o.end()) return fallback;
    if (!it->is_number()) throw InputError(where + "." + key + ": not a number");
    return it->get<double>();
}

glm::dvec2 pair(const std::string& where, const json& o, const char* key, glm::dvec2 fallback) {
    auto it = o.find(key);
    if (it == o.end()) return fallback;
    if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number())
        throw InputError(where + "." + key + ": not an array of 2 numbers");
    return {(*it)[0].get<double>(), (*it)[1].get<double>()};
}

}  // namespace

bool materialUnlit(const json& material) {
    auto e = material.find("extensions");
    return e != material.end() && e->is_object() && e->contains("KHR_materials_unlit");
}

std::optional<glm::mat4> textureTransformMatrix(const std::string& file, const std::string& where, const json& ext,
                                                int& texCoord) {
    const std::string w = file + ": " + where;
    if (!ext.is_object()) throw InputError(w + ": not an object");
    const glm::dvec2 offset = pair(w, ext, "offset", {0, 0});
    const double rotation = number(w, ext, "rotation", 0);
    const glm::dvec2 scale = pair(w, ext, "scale", {1, 1});
    if (auto t = ext.find("texCoord"); t != ext.end()) {
        if (!t->is_number_integer() || t->get<int64_t>() < 0 || t->get<int64_t>() > 31)
            throw InputError(w + ".texCoord: not an integer in [0, 31]");
        texCoord = int(t->get<int64_t>());  // overrides the textureInfo's (the extension's spec says so)
    }
    // Rule T2: glTF's uv' = T * R * S * uv, with (KHR_texture_transform's definition, a column-vector
    // convention) T = [1 0 ox; 0 1 oy], R = [cos sin; -sin cos], S = diag(sx, sy). Multiplied out in double,
    // each element rounded once to float: M = [cos*sx  sin*sy  ox; -sin*sx  cos*sy  oy]. As the GL texture
    // matrix (4x4, column-major, applied to (s, t, 0, 1)) the 2x2 fills the upper left and (ox, oy) column 3.
    const double c = std::cos(rotation), s = std::sin(rotation);
    glm::mat4 m(1.0f);
    m[0][0] = float(c * scale.x);
    m[0][1] = float(-s * scale.x);
    m[1][0] = float(s * scale.y);
    m[1][1] = float(c * scale.y);
    m[3][0] = float(offset.x);
    m[3][1] = float(offset.y);
    // Mesa enables the texture matrix only when it is not the identity (update_texture_matrices: the type
    // its matrix analysis gives, compared with ==, so -0 counts as 0); lampa then passes TEXCOORD through.
    if (m == glm::mat4(1.0f)) return std::nullopt;
    return m;
}

}  // namespace lampa::gltf
