// KHR_lights_punctual (https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Khronos/KHR_lights_punctual):
// read from the JSON so that absent fields take the extension's defaults and present ones are range-checked.
#include <cmath>

#include "io/error.h"
#include "gltf/gltf_extensions.h"

namespace lampa::gltf {
namespace {

using nlohmann::json;

constexpr double kHalfPi = 1.5707963267948966;

double number(const std::string& where, const json& o, const char* key, double fallback) {
    auto it = o.find(key);
    if (it == o.end()) return fallback;
    if (!it->is_number()) throw InputError(where + "." + key + ": not a number");
    return it->get<double>();
}

}  // namespace

std::vector<KhrLight> parseKhrLights(const std::string& f, const json& doc) {
    std::vector<KhrLight> out;
    auto ext = doc.find("extensions");
    if (ext == doc.end() || !ext->contains("KHR_lights_punctual")) return out;
    const json& root = ext->at("KHR_lights_punctual");
    auto lights = root.find("lights");
    if (lights == root.end()) throw InputError(f + ": extensions.KHR_lights_punctual.lights: missing (required)");
    if (!lights->is_array()) throw InputError(f + ": extensions.KHR_lights_punctual.lights: not an array");
    for (size_t i = 0; i < lights->size(); ++i) {
        const json& l = (*lights)[i];
        const std::string where = f + ": extensions.KHR_lights_punctual.lights[" + std::to_string(i) + "]";
        if (!l.is_object()) throw InputError(where + ": not an object");
        KhrLight k;
        if (auto n = l.find("name"); n != l.end() && n->is_string()) k.name = n->get<std::string>();
        auto t = l.find("type");
        if (t == l.end() || !t->is_string()) throw InputError(where + ".type: missing (required)");
        if (*t == "directional") k.type = KhrLight::Type::Directional;
        else if (*t == "point") k.type = KhrLight::Type::Point;
        else if (*t == "spot") k.type = KhrLight::Type::Spot;
        else throw InputError(where + ".type: \"" + t->get<std::string>() + "\" is not directional, point or spot");
        if (auto c = l.find("color"); c != l.end()) {
            if (!c->is_array() || c->size() != 3) throw InputError(where + ".color: must be 3 numbers");
            for (int j = 0; j < 3; ++j) {
                if (!(*c)[size_t(j)].is_number()) throw InputError(where + ".color: must be 3 numbers");
                const double v = (*c)[size_t(j)].get<double>();
                if (!(v >= 0 && v <= 1)) throw InputError(where + ".color: components must be in [0, 1]");
                k.color[j] = float(v);
            }
        }
        const double intensity = number(where, l, "intensity", 1.0);
        if (!(intensity >= 0) || !std::isfinite(intensity)) throw InputError(where + ".intensity: must be >= 0");
        k.intensity = float(intensity);
        if (l.contains("range")) {
            const double r = number(where, l, "range", 0);
            if (!(r > 0) || !std::isfinite(r)) throw InputError(where + ".range: must be > 0");
            k.range = float(r);
        }
        const bool hasSpot = l.contains("spot");
        if (k.type == KhrLight::Type::Spot) {
            if (!hasSpot || !l.at("spot").is_object()) throw InputError(where + ".spot: required for a spot light");
            const json& s = l.at("spot");
            const double inner = number(where + ".spot", s, "innerConeAngle", 0.0);
            const double outer = number(where + ".spot", s, "outerConeAngle", kHalfPi / 2);
            if (!(outer > 0 && outer <= kHalfPi)) throw InputError(where + ".spot.outerConeAngle: must be in (0, pi/2]");
            if (!(inner >= 0 && inner < outer))
                throw InputError(where + ".spot.innerConeAngle: must be in [0, outerConeAngle)");
            k.innerConeAngle = float(inner);
            k.outerConeAngle = float(outer);
        }  // a spot object on another type is ignored (the extension's schema does not forbid it)
        out.push_back(k);
    }
    return out;
}

int nodeLight(const std::string& f, const json& doc, size_t node, size_t lightCount) {
    const json& n = doc.at("nodes").at(node);
    auto ext = n.find("extensions");
    if (ext == n.end() || !ext->contains("KHR_lights_punctual")) return -1;
    const std::string where = f + ": nodes[" + std::to_string(node) + "].extensions.KHR_lights_punctual";
    const json& e = ext->at("KHR_lights_punctual");
    auto l = e.find("light");
    if (l == e.end() || !l->is_number_integer()) throw InputError(where + ".light: missing or not an integer");
    const int64_t i = l->get<int64_t>();
    if (i < 0 || uint64_t(i) >= lightCount)
        throw InputError(where + ".light: refers to light " + std::to_string(i) + ", which does not exist");
    return int(i);
}

}  // namespace lampa::gltf
