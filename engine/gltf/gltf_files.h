// File access for the glTF loader: the only code that touches the file system on behalf of a scene.
// Everything a scene names (buffer and image uris) must resolve, after percent-decoding and realpath(),
// to a regular file inside the scene file's own folder; sizes are checked before anything is allocated.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/file_access.h"
#include "gltf/gltf_limits.h"

namespace tinygltf {
struct FsCallbacks;
}

namespace lampa::gltf {

// The scene file itself, read whole (after checking it is a regular file no larger than the cap).
struct SceneFile {
    std::string path;     // as the caller gave it (messages start with this)
    std::string rootDir;  // realpath() of the folder holding the scene file, no trailing '/'
    std::vector<unsigned char> bytes;
    bool binary = false;  // GLB container (magic "glTF")
    // GLB only, after the container was validated: the JSON chunk and the BIN chunk (may be empty).
    std::string_view json;
    const unsigned char* bin = nullptr;
    uint64_t binSize = 0;
    bool hasBinChunk = false;
    // Every file read for this scene so far (this one, then its buffers and images), for the output check.
    mutable std::vector<FileId> inputs;
};

// Reads and, for GLB, validates the container (header, chunk order, lengths, alignment).
SceneFile readSceneFile(const std::string& path, const LoadLimits& limits);

// glTF uris are percent-encoded (RFC 3986); returns the decoded string or throws on a bad escape.
std::string percentDecode(std::string_view uri, const std::string& where);

// Resolves a (not data:) uri against the scene folder. Returns the canonical path of a regular file whose
// size is <= maxBytes, or throws InputError(where + ": ...") saying why not: a scheme, an absolute path,
// a path leaving the folder, a missing file, a directory or device, a file too large.
std::string resolveContained(const SceneFile& scene, std::string_view uri, const std::string& where,
                             uint64_t maxBytes, uint64_t* sizeOut = nullptr);

// resolveContained, then reads the whole file (a regular file of at most maxBytes). Throws InputError(where...).
std::vector<unsigned char> readContainedFile(const SceneFile& scene, std::string_view uri, const std::string& where,
                                             uint64_t maxBytes);

// FsCallbacks handed to tinygltf. ExpandFilePath is the identity; FileExists and ReadWholeFile accept only
// paths under rootDir (so tinygltf's fallback to the current directory never finds anything) that pass
// resolveContained; WriteWholeFile always fails. The object must outlive the tinygltf load.
class ContainedFs {
public:
    ContainedFs(const SceneFile& scene, uint64_t maxFileBytes) : scene_(scene), maxFileBytes_(maxFileBytes) {}
    void install(tinygltf::FsCallbacks& fs);
    const std::string& refusal() const { return refusal_; }  // first reason a path was refused

private:
    static bool fileExists(const std::string& path, void* self);
    static std::string expandFilePath(const std::string& path, void* self);
    static bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                              void* self);
    static bool writeWholeFile(std::string* err, const std::string& path,
                               const std::vector<unsigned char>& contents, void* self);
    bool check(const std::string& path, std::string* resolved, uint64_t* size);

    const SceneFile& scene_;
    uint64_t maxFileBytes_;
    std::string refusal_;
};

}  // namespace lampa::gltf
