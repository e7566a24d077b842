// glTF 2.0 (.gltf / .glb) -> Scene, for untrusted files: every reference and range is validated before
// use (docs/loader.md).
#pragma once

#include <cstdint>
#include <string>

#include "core/scene.h"

namespace lampa {

// Caps on what one scene may make the loader read or allocate (docs/loader.md, "Limits"). Every cap is
// checked before the allocation it guards.
struct LoadLimits {
    uint64_t maxFileBytes = 512ull << 20;         // the .gltf/.glb itself, and each external file
    uint64_t maxBufferBytes = 1024ull << 20;      // all buffers together
    uint64_t maxObjects = 1u << 20;               // entries in any one top-level array
    uint64_t maxVertices = 32u << 20;             // all output vertices together
    uint64_t maxIndices = 96u << 20;              // all output indices together
    uint64_t maxImagePixels = 16384ull * 16384;   // width * height read from an image header
    uint64_t maxTextureBytes = 1024ull << 20;     // all decoded textures together, RGBA8 with every mip level
};

struct LoadOptions {
    int sceneIndex = -1;  // -1: the file's default scene ("scene"), else scene 0
    LoadLimits limits;
};

// Throws InputError whose message starts with the file name and names the object, e.g.
// "room.gltf: accessors[3]: ...". Never reads outside the scene's folder.
Scene loadScene(const std::string& path, const LoadOptions& options = {});

}  // namespace lampa
