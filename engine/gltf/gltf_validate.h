// Second validation stage: the parsed tinygltf::Model, before any of it is used. Every index field, every
// byte range (64-bit, overflow-checked), every accessor's data (finite floats, min/max, sparse indices),
// every index value, the node forest, cameras, materials, skins and animations (docs/loader.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include "gltf/tinygltf_config.h"

#include "gltf/gltf_limits.h"

namespace lampa::gltf {

struct ValidateOptions {
    std::string file;           // for messages
    bool quantization = false;  // KHR_mesh_quantization is required by the file: integer attributes allowed
    LoadLimits limits;
};

// Throws InputError(file + ": <object>: <what>") at the first problem.
void validateModel(const tinygltf::Model& model, const nlohmann::json& doc, const ValidateOptions& options);

}  // namespace lampa::gltf
