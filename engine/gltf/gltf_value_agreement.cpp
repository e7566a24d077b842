#include "gltf/gltf_value_agreement.h"

#include <cmath>
#include <cstdio>

namespace lampa::gltf {
namespace {

using nlohmann::json;

// Equal as files write them: within 1e-4 of the larger magnitude (at least 1), far below what an 8-bit pixel shows,
// far above the rounding of a value through the mappings (an exponent from cones written with 6 decimals).
bool same(float a, float b) { return std::abs(a - b) <= 1e-4f * std::max(1.0f, std::max(std::abs(a), std::abs(b))); }

template <int N>
bool same(const glm::vec<N, float>& a, const glm::vec<N, float>& b) {
    for (int i = 0; i < N; ++i)
        if (!same(a[i], b[i])) return false;
    return true;
}

std::string text(float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", double(v));
    return b;
}
template <int N>
std::string text(const glm::vec<N, float>& v) {
    std::string s = "(";
    for (int i = 0; i < N; ++i) s += (i ? "," : "") + text(v[i]);
    return s + ")";
}

bool has(const json& o, const char* key) { return o.is_object() && o.contains(key); }

// The one warning: "FILE: WHERE.FIELD gives GL_X VALUE, EXT.FIELD gives VALUE: the extension's value is drawn ...".
std::string disagreement(const std::string& file, const std::string& where, const std::string& gltfField,
                         const std::string& gltfValue, const std::string& ext, const std::string& extField,
                         const std::string& extValue, const char* glName) {
    return file + ": " + where + "." + gltfField + " gives " + glName + " " + gltfValue + ", " + ext + "." + extField +
           " gives " + extValue + ": the extension's value is drawn (one truth per value: make them agree, or leave "
           "the glTF field out)";
}

// A JSON array of N numbers (the validator checked the types of what is drawn; this is read again, so it checks).
template <int N>
bool numbers(const json& a, glm::vec<N, float>& out) {
    if (!a.is_array() || a.size() != size_t(N)) return false;
    for (int i = 0; i < N; ++i) {
        if (!a[size_t(i)].is_number()) return false;
        out[i] = a[size_t(i)].get<float>();
    }
    return true;
}

}  // namespace

std::vector<std::string> lightDisagreements(const std::string& file, const std::string& where, const json& khr,
                                            const json& ext, const GlLight& mapped, const GlLight& gl) {
    std::vector<std::string> out;
    const std::string e = where + ".extensions.LAMPA_fixed_function";
    const auto differ = [&](const std::string& gltfField, const std::string& gltfValue, const std::string& extField,
                            const std::string& extValue, const char* glName) {
        out.push_back(disagreement(file, where, gltfField, gltfValue, e, extField, extValue, glName));
    };
    const bool directional = khr.value("type", "") == "directional";
    // L2/L3: the diffuse colour comes from color (and, for a directional light, intensity).
    if (has(ext, "diffuse") && (has(khr, "color") || (directional && has(khr, "intensity"))) &&
        !same(glm::vec3(mapped.diffuse), glm::vec3(gl.diffuse)))
        differ(directional && has(khr, "intensity") ? "color x intensity" : "color", text(glm::vec3(mapped.diffuse)),
               "diffuse", text(glm::vec3(gl.diffuse)), "GL_DIFFUSE");
    // L3/L4: a point or spot light's attenuation comes from intensity (and range).
    if (!directional && has(ext, "attenuation") && (has(khr, "intensity") || has(khr, "range"))) {
        const glm::vec3 a(mapped.constantAttenuation, mapped.linearAttenuation, mapped.quadraticAttenuation);
        const glm::vec3 b(gl.constantAttenuation, gl.linearAttenuation, gl.quadraticAttenuation);
        if (!same(a, b)) differ(has(khr, "range") ? "intensity and range" : "intensity", text(a), "attenuation", text(b),
                                "the attenuation");
    }
    // L5/L6: a spot light's cutoff and exponent come from its cones.
    const json* spot = has(khr, "spot") ? &khr.at("spot") : nullptr;
    if (spot && has(ext, "spotCutoff") && has(*spot, "outerConeAngle") && !same(mapped.spotCutoff, gl.spotCutoff))
        differ("spot.outerConeAngle", text(mapped.spotCutoff) + " degrees", "spotCutoff", text(gl.spotCutoff),
               "GL_SPOT_CUTOFF");
    if (spot && has(ext, "spotExponent") && has(*spot, "innerConeAngle") && !same(mapped.spotExponent, gl.spotExponent))
        differ("spot.innerConeAngle", "(rule L5) " + text(mapped.spotExponent), "spotExponent", text(gl.spotExponent),
               "GL_SPOT_EXPONENT");
    return out;
}

std::vector<std::string> materialDisagreements(const std::string& file, const std::string& where, const json& material,
                                               const json& ext, const GlMaterial& gl) {
    std::vector<std::string> out;
    const std::string e = where + ".extensions.LAMPA_fixed_function.front";
    const json* front = has(ext, "front") ? &ext.at("front") : nullptr;
    if (!front) return out;
    const auto differ = [&](const std::string& gltfField, const std::string& gltfValue, const std::string& extField,
                            const std::string& extValue, const char* glName) {
        out.push_back(disagreement(file, where, gltfField, gltfValue, e, extField, extValue, glName));
    };
    // M1: the diffuse colour is baseColorFactor. With colour material the vertex colour (baseColorFactor without
    // COLOR_0) replaces the extension's diffuse in GL too: nothing to disagree.
    const json* pbr = has(material, "pbrMetallicRoughness") ? &material.at("pbrMetallicRoughness") : nullptr;
    const bool tracksDiffuse = gl.colorMaterialMode == ColorMaterialMode::Diffuse ||
                               gl.colorMaterialMode == ColorMaterialMode::AmbientAndDiffuse;
    // KHR_materials_unlit: the base colour is the colour shown (lighting off, rule U1), GL_DIFFUSE unused.
    const bool unlit = has(material, "extensions") && has(material.at("extensions"), "KHR_materials_unlit");
    if (pbr && has(*pbr, "baseColorFactor") && has(*front, "diffuse") && !tracksDiffuse && !unlit) {
        glm::vec4 base;
        if (numbers(pbr->at("baseColorFactor"), base)) {
            if (!same(base, gl.front.diffuse))
                differ("pbrMetallicRoughness.baseColorFactor", text(base), "diffuse", text(gl.front.diffuse), "GL_DIFFUSE");
        }
    }
    // M5: the emission is emissiveFactor (x KHR_materials_emissive_strength).
    if (has(material, "emissiveFactor") && has(*front, "emission")) {
        float strength = 1;
        if (has(material, "extensions") && has(material.at("extensions"), "KHR_materials_emissive_strength")) {
            const json& k = material.at("extensions").at("KHR_materials_emissive_strength");
            if (has(k, "emissiveStrength") && k.at("emissiveStrength").is_number()) strength = k.at("emissiveStrength").get<float>();
        }
        glm::vec3 em;
        if (numbers(material.at("emissiveFactor"), em)) {
            em *= strength;
            if (!same(em, glm::vec3(gl.front.emission)))
                differ("emissiveFactor", text(em), "emission", text(glm::vec3(gl.front.emission)), "GL_EMISSION");
        }
    }
    return out;
}

}  // namespace lampa::gltf
