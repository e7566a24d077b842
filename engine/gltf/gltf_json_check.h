// First validation stage: the JSON document as written, before tinygltf parses it. tinygltf forgets what
// this stage needs (an empty array looks like an absent one, a 0 like a default), and it reads buffer files
// while parsing, so uris, sizes and the totals are checked here, before any of that is allocated.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "gltf/gltf_files.h"
#include "gltf/gltf_limits.h"

namespace lampa::gltf {

// Extensions lampa implements (it may appear in extensionsRequired).
bool isImplementedExtension(const std::string& name);

// Before any JSON parser sees the text (nlohmann and tinygltf recurse once per nesting level, so a deep
// document overflows the stack): arrays and objects nest at most limits.maxJsonDepth levels anywhere,
// extras and extensions included. One linear pass over the bytes; strings and escapes honoured.
void checkJsonDepth(const std::string& file, std::string_view text, const LoadLimits& limits);

// Throws InputError naming the file and the object. Checks: document shape (root object, every top-level
// collection a non-empty array of objects within maxObjects, every array non-empty), asset.version 2.x and
// minVersion <= 2.0, extensionsUsed / extensionsRequired (unique, required subset of used, required ones
// implemented), every extension object declared in extensionsUsed, buffers (byteLength, uri: data: mime
// type, contained external file, GLB BIN chunk, total bytes <= maxBufferBytes), images (uri xor bufferView,
// mime types, contained external file whose header is PNG or JPEG within maxImagePixels).
void checkDocument(const SceneFile& scene, const nlohmann::json& doc, const LoadLimits& limits);

// PNG / JPEG header check of image bytes: returns an empty string when fine, else the reason.
std::string checkImageHeader(const unsigned char* data, uint64_t size, uint64_t maxPixels);

}  // namespace lampa::gltf
