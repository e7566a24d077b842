// glTF 2.0 (.gltf / .glb) -> Scene, for untrusted files: every reference and range is validated before
// use (docs/gltf-input-safety in ../shared/docs, summarised in docs/loader.md).
#pragma once

#include <string>

#include "core/scene.h"

namespace lampa {

struct LoadOptions {
    int sceneIndex = -1;  // -1: the file's default scene ("scene"), else scene 0
};

// Throws InputError whose message starts with the file name and names the object, e.g.
// "room.gltf: accessors[3]: ...". Never reads outside the scene's folder.
Scene loadScene(const std::string& path, const LoadOptions& options = {});

}  // namespace lampa
