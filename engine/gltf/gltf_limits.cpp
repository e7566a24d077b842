// The loader's limits: their names, environment variables and messages (gltf_limits.h, LoadLimits).
#include "gltf/gltf_limits.h"

#include "io/error.h"

namespace lampa {

const std::vector<LimitInfo>& loadLimitTable() {
    // One row per LoadLimits field. The variables are read by the lampa CLI only (tools/lampa), never by
    // the library. ceiling: the largest value the loader can honour safely.
    static const std::vector<LimitInfo> table = {
        {"LAMPA_MAX_FILE_BYTES", &LoadLimits::maxFileBytes, "bytes in one file", 0xFFFFFFFFull},
        {"LAMPA_MAX_BUFFER_BYTES", &LoadLimits::maxBufferBytes, "bytes of all buffers", UINT64_MAX},
        {"LAMPA_MAX_OBJECTS", &LoadLimits::maxObjects, "entries in one top-level array", UINT64_MAX},
        {"LAMPA_MAX_JSON_DEPTH", &LoadLimits::maxJsonDepth, "levels of JSON nesting", kJsonDepthCeiling},
        {"LAMPA_MAX_NODES", &LoadLimits::maxNodes, "nodes", UINT64_MAX},
        {"LAMPA_MAX_NODE_DEPTH", &LoadLimits::maxNodeDepth, "levels of node hierarchy", UINT64_MAX},
        {"LAMPA_MAX_PRIMITIVES", &LoadLimits::maxPrimitives, "mesh primitives", UINT64_MAX},
        {"LAMPA_MAX_DRAWS", &LoadLimits::maxDraws, "drawn primitives after instancing", UINT64_MAX},
        {"LAMPA_MAX_TRIANGLES", &LoadLimits::maxTriangles, "triangles after instancing", UINT64_MAX},
        {"LAMPA_MAX_INSTANCED_VERTICES", &LoadLimits::maxInstancedVertices, "vertices after instancing", UINT64_MAX},
        {"LAMPA_MAX_VERTICES", &LoadLimits::maxVertices, "output vertices", UINT64_MAX},
        {"LAMPA_MAX_INDICES", &LoadLimits::maxIndices, "output indices", UINT64_MAX},
        {"LAMPA_MAX_IMAGE_PIXELS", &LoadLimits::maxImagePixels, "pixels in one image", UINT64_MAX},
        {"LAMPA_MAX_TEXTURE_BYTES", &LoadLimits::maxTextureBytes, "bytes of decoded textures", UINT64_MAX},
    };
    return table;
}

std::string limitHint(uint64_t LoadLimits::*field) {
    for (const LimitInfo& l : loadLimitTable())
        if (l.field == field) return std::string("(") + l.env + "=N raises it)";
    return {};
}

std::string overLimit(uint64_t LoadLimits::*field, uint64_t value, const LoadLimits& limits) {
    for (const LimitInfo& l : loadLimitTable())
        if (l.field == field)
            return std::to_string(value) + " " + l.what + " exceed the limit of " + std::to_string(limits.*field) + " (" +
                   l.env + "=N raises it)";
    return std::to_string(value) + " exceeds a limit of " + std::to_string(limits.*field);
}

}  // namespace lampa
