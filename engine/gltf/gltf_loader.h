// glTF 2.0 (.gltf / .glb) -> Scene, for untrusted files: every reference and range is validated before
// use (docs/loader.md).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "gltf/gltf_limits.h"
#include "scene/scene.h"

namespace lampa {

struct LoadOptions {
    // Unset: the file's default scene ("scene"), else scene 0. A set value must be an index of the file's
    // scenes (a negative one is refused, never taken for "the default").
    std::optional<int> sceneIndex;
    LoadLimits limits;
    // Called once the document's own checks passed (the JSON, its structure, indices, limits, extensions:
    // what refuses most bad files), before the buffers, images and geometry are read: a caller loading on
    // another thread starts its costlier work (a Vulkan device) from here (tools/job/render_job.cpp).
    std::function<void()> documentChecked;
};

// Throws InputError whose message starts with the file name and names the object, e.g.
// "room.gltf: accessors[3]: ...". Never reads outside the scene's folder.
Scene loadScene(const std::string& path, const LoadOptions& options = {});

}  // namespace lampa
