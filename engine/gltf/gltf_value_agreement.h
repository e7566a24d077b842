// One truth per value (docs/LAMPA_fixed_function.md, "glTF and the extension"): where a file gives a light or
// material value both in glTF (KHR_lights_punctual, pbrMetallicRoughness, emissiveFactor) and in
// LAMPA_fixed_function, the extension's value is GL's; when the two disagree, a warning names both fields and
// which one wins. Only values the file states count: a glTF default never disagrees.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl/gl_state.h"

namespace lampa::gltf {

// A KHR light `khr` (its JSON, at `where`, "extensions.KHR_lights_punctual.lights[0]") with the extension `ext`:
// `mapped` is the light as glTF alone gives it (rules L1-L6), `gl` as the extension made it.
std::vector<std::string> lightDisagreements(const std::string& file, const std::string& where, const nlohmann::json& khr,
                                            const nlohmann::json& ext, const GlLight& mapped, const GlLight& gl);

// A material (its JSON, at `where`, "materials[2]") with the extension `ext` and the GL material it made.
std::vector<std::string> materialDisagreements(const std::string& file, const std::string& where,
                                               const nlohmann::json& material, const nlohmann::json& ext,
                                               const GlMaterial& gl);

}  // namespace lampa::gltf
