// The mapping from glTF's PBR materials and KHR_lights_punctual to GL 1.x lighting, used when a file does
// not give exact GL parameters through LAMPA_fixed_function. Each function says which rule of
// docs/LAMPA_fixed_function.md ("Mapping when the extension is absent") it implements.
#include "gl/gl_mapping.h"

#include "gl/gl_limits.h"

#include <algorithm>
#include <cmath>

namespace lampa::mapping {
namespace {

constexpr float kMaxShininess = gl_limits::kMaxShininess;        // GL_SHININESS range (gl/gl_limits.h)
constexpr float kMaxSpotExponent = gl_limits::kMaxSpotExponent;  // GL_SPOT_EXPONENT range
constexpr float kDielectricF0 = 0.04f;   // glTF 2.0 Appendix B: specular reflectance of dielectrics
constexpr float kRangeFloor = 1.0f / 256.0f;  // below one 8-bit step: "the light has reached zero"

float degrees(float radians) { return radians * 180.0f / 3.14159265358979f; }

}  // namespace

GlMaterial materialFromPbr(const PbrMaterialInput& pbr) {
    GlMaterialFace f;
    // M1: diffuse = baseColorFactor, alpha included (GL's alpha is the diffuse alpha). The base-colour
    // texture is not part of the material: it is texture unit 0 with GL_MODULATE (rule T1, applied per
    // fragment by both renderers), so factor x texture is glTF's base colour. Metalness does not darken the
    // diffuse term: GL has no environment light, and a black metal would show nothing but highlights.
    f.diffuse = pbr.baseColorFactor;
    // M2: ambient = diffuse, so GL_LIGHT_MODEL_AMBIENT (0.2 by default) gives a dim fill of the same colour.
    f.ambient = pbr.baseColorFactor;
    // M3: specular = F0 * (1 - roughness): F0 = mix(0.04, baseColor, metallic) as glTF's BRDF defines it;
    // (1 - roughness) removes the highlight of rough surfaces, which in Blinn-Phong at a low exponent would
    // otherwise light the whole lit side (glTF's default material, metallic 1 roughness 1, gets none).
    const glm::vec3 f0 = glm::mix(glm::vec3(kDielectricF0), glm::vec3(pbr.baseColorFactor), pbr.metallicFactor);
    f.specular = glm::vec4(f0 * (1.0f - pbr.roughnessFactor), 1.0f);
    // M4: shininess = 2 / alpha^2 - 2 with alpha = roughness^2 (the Blinn-Phong exponent whose lobe matches
    // a GGX lobe of that roughness, Walter et al. 2007 / Karis 2013), clamped to GL's [0, 128].
    const float alpha = pbr.roughnessFactor * pbr.roughnessFactor;
    f.shininess = alpha <= 0 ? kMaxShininess : std::clamp(2.0f / (alpha * alpha) - 2.0f, 0.0f, kMaxShininess);
    // M5: emission = emissiveFactor * KHR_materials_emissive_strength, alpha 1.
    f.emission = glm::vec4(pbr.emissiveFactor * pbr.emissiveStrength, 1.0f);
    GlMaterial m;
    m.front = f;
    m.back = f;  // glTF has one material for both faces
    return m;
}

float spotExponentFromCones(float inner, float outer) {
    // L5: KHR fades the spot from 1 at innerConeAngle to 0 at outerConeAngle; GL multiplies by
    // cos(angle)^exponent inside the cutoff. Pick the exponent that gives 0.5 halfway between the cones;
    // equal cones are a hard edge (exponent 0).
    if (outer - inner <= 1e-6f) return 0;
    const float mid = 0.5f * (inner + outer);
    const float c = std::cos(mid);
    if (c >= 1.0f || c <= 0.0f) return 0;
    return std::clamp(std::log(0.5f) / std::log(c), 0.0f, kMaxSpotExponent);
}

GlLight lightFromKhr(const KhrLight& k) {
    GlLight l;
    l.enabled = true;
    l.ambient = {0, 0, 0, 1};  // L1: KHR lights have no ambient part (GL's default)
    if (k.type == KhrLight::Type::Directional) {
        // L2: directional intensity is in lux; taken as GL colour scale directly (1 lux -> colour 1).
        l.diffuse = glm::vec4(k.color * k.intensity, 1);
    } else if (k.intensity > 0) {
        // L3: point / spot intensity is in candela, and KHR falls off as intensity / d^2. GL gets
        // diffuse = color and attenuation 1 / (1 + d^2 / intensity): for d^2 >> intensity that is exactly
        // color * intensity / d^2, and near the light it saturates at the colour instead of growing without
        // bound (GL clamps, it has no exposure).
        l.diffuse = glm::vec4(k.color, 1);
        l.constantAttenuation = 1;
        l.linearAttenuation = 0;
        l.quadraticAttenuation = 1.0f / k.intensity;
        // L4: GL has no cut-off distance; with a range the quadratic term is raised where needed so that
        // the light is below 1/256 of its colour at the range.
        if (k.range) {
            const float r2 = *k.range * *k.range;
            l.quadraticAttenuation = std::max(l.quadraticAttenuation, (1.0f / kRangeFloor - 1.0f) / r2);
        }
    } else {
        l.diffuse = {0, 0, 0, 1};  // intensity 0: a light that adds nothing
    }
    l.specular = l.diffuse;  // L1: specular = diffuse
    if (k.type == KhrLight::Type::Spot) {
        // L5/L6: cutoff = outerConeAngle in degrees (KHR keeps it in (0, pi/2], GL's [0, 90]).
        l.spotCutoff = std::min(degrees(k.outerConeAngle), gl_limits::kMaxSpotCutoff);
        l.spotExponent = spotExponentFromCones(k.innerConeAngle, k.outerConeAngle);
    }
    return l;
}

GlLight defaultSceneLight() {
    // D1: GL_LIGHT0's own colours (diffuse and specular white, ambient black), directional, in world space
    // from the upper front right: position (0.5, 0.8, 1, 0) (GL normalizes the direction).
    GlLight l = GlState::defaultLight(0);
    l.enabled = true;
    l.position = {0.5f, 0.8f, 1.0f, 0.0f};
    return l;
}

GlState sceneStartState(bool withExtension) {
    // S1: the ONE starting GL state of a scene, before the scene's LAMPA_fixed_function fields (if any) and
    // its lights are applied. Lighting on (a scene file wants light; GL's own default is off). Without the
    // extension GL_NORMALIZE is on, because glTF nodes may scale and GL would then light with non-unit
    // normals; with it, GL's default (off) unless the file says. Cull face and two-side stay unset: glTF's
    // per-material doubleSided rule (scene/draw_rules.cpp) until the extension or the user sets them.
    // Everything else is GL's default (gl_state.h), including GL_LIGHT_MODEL_AMBIENT (0.2, 0.2, 0.2, 1).
    // All lights start disabled: the loader enables those the file places.
    GlState s;
    s.lighting = true;
    s.normalize = !withExtension;
    for (GlLight& l : s.lights) l.enabled = false;
    return s;
}

}  // namespace lampa::mapping
