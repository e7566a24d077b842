// The glTF loader's limits (docs/loader.md, "Limits"): LoadLimits with its defaults, the table of their
// environment variables, and the messages of a hit limit. Its own header, so that the loader's parts
// (files, JSON check, validation, primitives, textures) include the limits and not the loader above them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lampa {

// Caps on what one scene may make the loader read, allocate or draw (docs/loader.md, "Limits"): every
// limit of the loader is here, with its default, and nowhere else. Every cap is checked, in time linear in
// the input, before the work or allocation it guards. The library has no other source for them (no
// environment, no globals): the lampa CLI raises them from LAMPA_MAX_* variables (tools/lampa/load_limits_env.cpp).
struct LoadLimits {
    uint64_t maxFileBytes = 512ull << 20;         // the .gltf/.glb itself, and each external file
    uint64_t maxBufferBytes = 1024ull << 20;      // all buffers together
    uint64_t maxObjects = 1u << 20;               // entries in any one top-level array
    uint64_t maxJsonDepth = 64;                   // nesting of JSON arrays/objects anywhere (extras included)
    uint64_t maxNodes = 100000;                   // entries of "nodes"
    uint64_t maxNodeDepth = 1024;                 // nodes on one root-to-leaf path of the node hierarchy
    uint64_t maxPrimitives = 100000;              // primitives of all meshes of the file together
    uint64_t maxDraws = 4096;                     // drawn primitives after instancing (one draw call each)
    uint64_t maxTriangles = 16u << 20;            // triangles after instancing (sum over drawn nodes of their mesh's)
    uint64_t maxInstancedVertices = 48u << 20;    // vertices after instancing (sum over drawn nodes of their mesh's)
    uint64_t maxVertices = 32u << 20;             // all output vertices together
    uint64_t maxIndices = 96u << 20;              // all output indices together
    uint64_t maxImagePixels = 16384ull * 16384;   // width * height read from an image header
    uint64_t maxTextureBytes = 1024ull << 20;     // all decoded textures together, RGBA8 with every mip level
};

// JSON nesting the loader honours at most, whatever maxJsonDepth says: the parsers (nlohmann's DOM,
// tinygltf's Value, the document walk) recurse once per level on one thread's stack.
inline constexpr uint64_t kJsonDepthCeiling = 4096;

// One row per LoadLimits field: the environment variable the lampa CLI reads it from, what it counts
// (for messages), and the largest value that may be set.
struct LimitInfo {
    const char* env;
    uint64_t LoadLimits::*field;
    const char* what;
    uint64_t ceiling;
};
const std::vector<LimitInfo>& loadLimitTable();

// "<value> <what> exceed the limit of <limit> (<ENV>=N raises it)", for the InputError of a hit limit.
std::string overLimit(uint64_t LoadLimits::*field, uint64_t value, const LoadLimits& limits);

// "(<ENV>=N raises it)".
std::string limitHint(uint64_t LoadLimits::*field);

}  // namespace lampa
