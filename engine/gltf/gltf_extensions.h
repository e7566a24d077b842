// The glTF extensions lampa reads, parsed from the JSON document (where "absent" and "0" differ) and
// validated: KHR_lights_punctual (gltf_khr_lights.cpp), KHR_materials_unlit and KHR_texture_transform
// (gltf_khr_materials.cpp) and the project's own LAMPA_fixed_function
// (lampa_extension.cpp, specified in docs/LAMPA_fixed_function.md). Messages name the file and the object.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl/gl_mapping.h"
#include "scene/scene.h"

namespace lampa::gltf {

inline constexpr const char* kLampaExtension = "LAMPA_fixed_function";

// extensions.KHR_lights_punctual.lights, validated (type, color in [0,1], intensity >= 0, range > 0,
// 0 <= innerConeAngle < outerConeAngle <= pi/2). Empty when the file has none.
std::vector<KhrLight> parseKhrLights(const std::string& file, const nlohmann::json& doc);

// nodes[node].extensions.KHR_lights_punctual.light, checked against lightCount; -1 when absent.
int nodeLight(const std::string& file, const nlohmann::json& doc, size_t node, size_t lightCount);

// The JSON object of extensions.LAMPA_fixed_function on obj, or nullptr.
const nlohmann::json* lampaExtension(const nlohmann::json& obj);

// scenes[i].extensions.LAMPA_fixed_function onto the scene: gl (lighting, lightModel, normalize,
// rescaleNormal, shadeModel, frontFace, cullFace) and, when present, Scene::cullFace / Scene::twoSide.
// `where` names the object, e.g. "scenes[0].extensions.LAMPA_fixed_function".
// 1.1: returns the scene's `lights` (KHR_lights_punctual indices, checked for form only), when given.
std::optional<std::vector<int>> applySceneExtension(const std::string& file, const std::string& where,
                                                   const nlohmann::json& ext, Scene& scene);

// 1.1: nodes[i].extensions.LAMPA_fixed_function, the node's state block. Its `lights` are still
// KHR_lights_punctual indices (the loader maps them to Scene::lightPool once the lights are placed).
NodeState parseNodeExtension(const std::string& file, const std::string& where, const nlohmann::json& ext);

// A light's extension onto the GL light mapped from KHR. spotDirection (node space) is returned through
// nodeSpotDirection when given, so the loader can move it to world space.
void applyLightExtension(const std::string& file, const std::string& where, const nlohmann::json& ext,
                         GlLight& light, glm::vec3& nodeSpotDirection);

// materials[i].extensions.LAMPA_fixed_function as a complete GlMaterial (absent fields: glMaterial defaults;
// absent back: same as front; absent colorMaterial: off).
// 1.1: materials[i].extensions.LAMPA_fixed_function.shadeModel (overrides the scene's), or nullopt.
std::optional<ShadeModel> parseMaterialShadeModel(const std::string& file, const std::string& where, const nlohmann::json& ext);
// 1.1: cameras[i].extensions.LAMPA_fixed_function (projectionMatrix: 16 numbers, column-major) onto the camera.
void applyCameraExtension(const std::string& file, const std::string& where, const nlohmann::json& ext, Camera& camera);
// 1.2: textures[i].extensions.LAMPA_fixed_function.levels: the image indices of mip levels 1.. (each in
// [0, imageCount)); empty when absent.
std::vector<int> textureLevels(const std::string& file, const std::string& where, const nlohmann::json& ext, int imageCount);
// 1.2: samplers[i].extensions.LAMPA_fixed_function (lodBias: GL_TEXTURE_LOD_BIAS, in [-16, 16]) onto the sampler.
void applySamplerExtension(const std::string& file, const std::string& where, const nlohmann::json& ext, TexSampler& sampler);
// LAMPA_fixed_function 1.2 texture "baseFormat" (ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA; RGBA
// where absent): the base internal format a texture environment reads (gl/texture.h Texture::baseFormat).
InternalFormat textureBaseFormat(const std::string& file, const std::string& where, const nlohmann::json& ext);
// 1.2 texture "maxLevel" (GL_TEXTURE_MAX_LEVEL): the chain's last level when it stops above 1x1.
std::optional<int> textureMaxLevel(const std::string& file, const std::string& where, const nlohmann::json& ext);
GlMaterial parseMaterialExtension(const std::string& file, const std::string& where, const nlohmann::json& ext);

// KHR_materials_unlit on materials[i] (its JSON): the material is drawn with GL_LIGHTING off (rule U1).
bool materialUnlit(const nlohmann::json& material);

// KHR_texture_transform on a textureInfo (`ext`, named by `where`): the GL_TEXTURE matrix glTF's T * R * S
// gives (rule T2), or nullopt when it is the identity; its texCoord, when given, replaces `texCoord`.
std::optional<glm::mat4> textureTransformMatrix(const std::string& file, const std::string& where,
                                                const nlohmann::json& ext, int& texCoord);

}  // namespace lampa::gltf
