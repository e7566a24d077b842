// How a glTF file that does not carry LAMPA_fixed_function becomes GL fixed-function state: the PBR
// metallic-roughness material -> glMaterial, a KHR_lights_punctual light -> glLight, and the light a scene
// gets when it has none. The rules, with their reasons, are in gl_mapping.cpp and
// docs/LAMPA_fixed_function.md ("Mapping when the extension is absent"); they live here and only here.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "gl/gl_state.h"

namespace lampa {

// The glTF facts the material mapping reads (glTF's defaults when the file says nothing).
struct PbrMaterialInput {
    glm::vec4 baseColorFactor{1, 1, 1, 1};
    float metallicFactor = 1;
    float roughnessFactor = 1;
    glm::vec3 emissiveFactor{0, 0, 0};
    float emissiveStrength = 1;  // KHR_materials_emissive_strength, when present
};

// A KHR_lights_punctual light, validated (ranges checked), in its node's space.
struct KhrLight {
    enum class Type { Directional, Point, Spot };
    std::string name;
    Type type = Type::Point;
    glm::vec3 color{1, 1, 1};
    float intensity = 1;
    std::optional<float> range;
    float innerConeAngle = 0;               // radians
    float outerConeAngle = 0.7853981634f;   // radians, pi/4
};

namespace mapping {
// Rule M1-M5 (gl_mapping.cpp).
GlMaterial materialFromPbr(const PbrMaterialInput& pbr);
// Rules L1-L6: colours, attenuation and spot parameters. Position and spot direction are left at GL's
// defaults: the loader places the light from its node (world space).
GlLight lightFromKhr(const KhrLight& light);
// Rule D1: GL_LIGHT0-like white directional light from the upper front right, in world space.
GlLight defaultSceneLight();
// Rule S1: a scene's starting GL state (the one place it is made); the scene extension's fields, when the
// scene has it, are applied on top (gltf::applySceneExtension).
GlState sceneStartState(bool withExtension);
// Rule L5 (used also by tests): the spot exponent that makes cos(angle)^e == 0.5 halfway between the cones.
float spotExponentFromCones(float innerConeAngle, float outerConeAngle);
}  // namespace mapping

}  // namespace lampa
