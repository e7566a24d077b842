#include "gltf/gltf_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "gltf/tinygltf_config.h"

#include "io/error.h"

namespace lampa::gltf {
namespace {

std::string canonical(const std::string& path) {
    std::unique_ptr<char, decltype(&std::free)> r(::realpath(path.c_str(), nullptr), &std::free);
    return r ? std::string(r.get()) : std::string();
}

bool isInside(const std::string& root, const std::string& path) {
    if (root == "/") return path.size() > 1 && path[0] == '/';
    return path.size() > root.size() + 1 && path.compare(0, root.size(), root) == 0 && path[root.size()] == '/';
}

// Every file a scene names is read through io/file_access (regular files only, size checked first).
std::string readRegular(const SceneFile& scene, const std::string& path, uint64_t maxBytes,
                        std::vector<unsigned char>& out) {
    FileId id;
    std::string why = tryReadFile(path, maxBytes, out, &id);
    if (why.empty()) scene.inputs.push_back(id);
    else if (why.find("over the limit") != std::string::npos) why += " " + limitHint(&LoadLimits::maxFileBytes);
    return why;
}

uint32_t le32(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;

// The GLB container rules of glTF 2.0 section 4.4, checked completely before tinygltf sees the bytes.
void validateGlb(SceneFile& s) {
    const std::string& f = s.path;
    const uint64_t size = s.bytes.size();
    if (size < 12) throw InputError(f + ": GLB: file is shorter than the 12-byte header");
    const unsigned char* b = s.bytes.data();
    if (le32(b) != kGlbMagic) throw InputError(f + ": GLB: bad magic (not \"glTF\")");
    if (le32(b + 4) != 2) throw InputError(f + ": GLB: container version " + std::to_string(le32(b + 4)) + ", expected 2");
    const uint64_t length = le32(b + 8);
    if (length != size)
        throw InputError(f + ": GLB: header length " + std::to_string(length) + " differs from the file size " +
                         std::to_string(size));
    uint64_t pos = 12;
    int chunk = 0;
    bool haveJson = false;
    while (pos < size) {
        if (size - pos < 8) throw InputError(f + ": GLB: chunk " + std::to_string(chunk) + ": truncated chunk header");
        const uint64_t len = le32(b + pos);
        const uint32_t type = le32(b + pos + 4);
        const std::string where = f + ": GLB: chunk " + std::to_string(chunk);
        if (len % 4 != 0) throw InputError(where + ": length " + std::to_string(len) + " is not a multiple of 4");
        if (len > size - pos - 8) throw InputError(where + ": length " + std::to_string(len) + " runs past the end of the file");
        const unsigned char* data = b + pos + 8;
        if (chunk == 0) {
            if (type != kChunkJson) throw InputError(where + ": the first chunk must be JSON");
            if (len == 0) throw InputError(where + ": empty JSON chunk");
            s.json = std::string_view(reinterpret_cast<const char*>(data), size_t(len));
            haveJson = true;
        } else if (type == kChunkJson) {
            throw InputError(where + ": a second JSON chunk");
        } else if (type == kChunkBin) {
            if (chunk != 1) throw InputError(where + ": the BIN chunk must be the second chunk");
            s.bin = data;
            s.binSize = len;
            s.hasBinChunk = true;
        }  // other chunk types: ignored, as the spec says
        pos += 8 + len;
        ++chunk;
    }
    if (!haveJson) throw InputError(f + ": GLB: no JSON chunk");
}

bool hasScheme(std::string_view uri) {
    // RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":" -- anything with a ':' before the
    // first '/' is treated as a scheme (this also catches Windows drive letters).
    const size_t colon = uri.find(':');
    return colon != std::string_view::npos && colon < uri.find('/');
}

}  // namespace

SceneFile readSceneFile(const std::string& path, const LoadLimits& limits) {
    SceneFile s;
    s.path = path;
    const std::string real = canonical(path);
    if (real.empty()) throw InputError(path + ": cannot open: " + std::strerror(errno));
    const size_t slash = real.find_last_of('/');
    s.rootDir = slash == 0 ? "/" : real.substr(0, slash);
    const std::string why = readRegular(s, real, std::min<uint64_t>(limits.maxFileBytes, 0xFFFFFFFFull), s.bytes);
    if (!why.empty()) throw InputError(path + ": " + why);
    const bool glbName = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    s.binary = (s.bytes.size() >= 4 && le32(s.bytes.data()) == kGlbMagic) || glbName;
    if (s.binary) {
        validateGlb(s);
    } else {
        s.json = std::string_view(reinterpret_cast<const char*>(s.bytes.data()), s.bytes.size());
    }
    return s;
}

std::string percentDecode(std::string_view uri, const std::string& where) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    out.reserve(uri.size());
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size()) throw InputError(where + ": truncated %-escape in uri");
        const int hi = hex(uri[i + 1]), lo = hex(uri[i + 2]);
        if (hi < 0 || lo < 0) throw InputError(where + ": bad %-escape in uri");
        const char c = char(hi * 16 + lo);
        if (c == '\0') throw InputError(where + ": %00 in uri");
        out += c;
        i += 2;
    }
    return out;
}

std::string resolveContained(const SceneFile& scene, std::string_view rawUri, const std::string& where,
                             uint64_t maxBytes, uint64_t* sizeOut) {
    const std::string uri = percentDecode(rawUri, where);
    if (uri.empty()) throw InputError(where + ": empty uri");
    if (hasScheme(uri)) throw InputError(where + ": uri \"" + uri + "\" has a scheme; only data: and relative paths are allowed");
    if (uri[0] == '/' || uri[0] == '\\') throw InputError(where + ": uri \"" + uri + "\" is an absolute path");
    if (uri.find('\0') != std::string::npos) throw InputError(where + ": uri contains NUL");
    const std::string joined = (scene.rootDir == "/" ? std::string() : scene.rootDir) + "/" + uri;
    const std::string real = canonical(joined);
    if (real.empty()) throw InputError(where + ": uri \"" + uri + "\": file not found");
    if (!isInside(scene.rootDir, real))
        throw InputError(where + ": uri \"" + uri + "\" resolves outside the scene's folder");
    struct stat st {};
    if (::stat(real.c_str(), &st) != 0) throw InputError(where + ": uri \"" + uri + "\": cannot stat");
    if (!S_ISREG(st.st_mode)) throw InputError(where + ": uri \"" + uri + "\" is not a regular file");
    if (uint64_t(st.st_size) > maxBytes)
        throw InputError(where + ": uri \"" + uri + "\" is " + std::to_string(st.st_size) +
                         " bytes, over the limit of " + std::to_string(maxBytes) + " " + limitHint(&LoadLimits::maxFileBytes));
    if (sizeOut) *sizeOut = uint64_t(st.st_size);
    return real;
}

std::vector<unsigned char> readContainedFile(const SceneFile& scene, std::string_view uri, const std::string& where,
                                             uint64_t maxBytes) {
    const std::string real = resolveContained(scene, uri, where, maxBytes);
    std::vector<unsigned char> out;
    const std::string why = readRegular(scene, real, maxBytes, out);
    if (!why.empty()) throw InputError(where + ": " + why);
    return out;
}

void ContainedFs::install(tinygltf::FsCallbacks& fs) {
    fs.FileExists = &ContainedFs::fileExists;
    fs.ExpandFilePath = &ContainedFs::expandFilePath;
    fs.ReadWholeFile = &ContainedFs::readWholeFile;
    fs.WriteWholeFile = &ContainedFs::writeWholeFile;
    fs.user_data = this;
}

// tinygltf hands us JoinPath(baseDir, decodedUri) with baseDir == rootDir, then JoinPath(".", uri) as a
// fallback. Only the first form is accepted, so the current directory is never searched.
bool ContainedFs::check(const std::string& path, std::string* resolved, uint64_t* size) {
    const std::string prefix = scene_.rootDir == "/" ? "/" : scene_.rootDir + "/";
    if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
    // The uri was already percent-decoded by tinygltf; re-encode '%' so it is not decoded twice.
    std::string uri;
    for (char c : path.substr(prefix.size())) uri += (c == '%') ? std::string("%25") : std::string(1, c);
    try {
        *resolved = resolveContained(scene_, uri, "uri", maxFileBytes_, size);
        return true;
    } catch (const InputError& e) {
        if (refusal_.empty()) refusal_ = e.what();
        return false;
    }
}

bool ContainedFs::fileExists(const std::string& path, void* self) {
    std::string resolved;
    uint64_t size = 0;
    return static_cast<ContainedFs*>(self)->check(path, &resolved, &size);
}

std::string ContainedFs::expandFilePath(const std::string& path, void*) { return path; }

bool ContainedFs::readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                                void* self) {
    auto* fs = static_cast<ContainedFs*>(self);
    std::string resolved;
    uint64_t size = 0;
    if (!fs->check(path, &resolved, &size)) {
        if (err) *err += "refused: " + fs->refusal_;
        return false;
    }
    const std::string why = readRegular(fs->scene_, resolved, fs->maxFileBytes_, *out);
    if (!why.empty()) {
        if (err) *err += why;
        if (fs->refusal_.empty()) fs->refusal_ = why;
        return false;
    }
    return true;
}

bool ContainedFs::writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "lampa never writes files while loading";
    return false;
}

}  // namespace lampa::gltf
