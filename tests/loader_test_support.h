// Helpers for the loader tests: a temporary directory and a small glTF writer (JSON + one binary buffer,
// written as .gltf with an external .bin, as .gltf with a data: uri, or as .glb).
#pragma once

#include <gtest/gtest.h>

#include "test_paths.h"
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "io/error.h"
#include "gltf/gltf_loader.h"

namespace lampa::test {

using nlohmann::json;

class TempDir {
public:
    TempDir() {
        std::string t = (std::filesystem::temp_directory_path() / "lampa_loader_XXXXXX").string();
        if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
        path_ = t;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    void write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path_ / name, std::ios::binary) << bytes;
    }

private:
    std::filesystem::path path_;
};

inline std::string base64(const std::vector<unsigned char>& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8 | in[i + 2];
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
    }
    if (i + 1 == in.size()) {
        const uint32_t v = uint32_t(in[i]) << 16;
        out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
        const uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8;
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
    }
    return out;
}

constexpr int kU8 = 5121, kU16 = 5123, kU32 = 5125, kF32 = 5126, kI16 = 5122;

class GltfBuilder {
public:
    json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<unsigned char> bin;

    // Appends raw bytes (4-byte aligned) as a new bufferView; returns its index.
    int view(const void* data, size_t bytes, int target = 0, int stride = 0) {
        while (bin.size() % 4) bin.push_back(0);
        const size_t offset = bin.size();
        bin.insert(bin.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
        json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
        if (target) v["target"] = target;
        if (stride) v["byteStride"] = stride;
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size() - 1);
    }
    int accessor(json a) {
        doc["accessors"].push_back(std::move(a));
        return int(doc["accessors"].size() - 1);
    }
    int positions(const std::vector<glm::vec3>& p) {
        glm::vec3 lo = p[0], hi = p[0];
        for (const auto& v : p) lo = glm::min(lo, v), hi = glm::max(hi, v);
        const int v = view(p.data(), p.size() * sizeof(glm::vec3), 34962);
        return accessor({{"bufferView", v}, {"componentType", kF32}, {"count", p.size()}, {"type", "VEC3"},
                         {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
    }
    int vec3s(const std::vector<glm::vec3>& p) {
        const int v = view(p.data(), p.size() * sizeof(glm::vec3), 34962);
        return accessor({{"bufferView", v}, {"componentType", kF32}, {"count", p.size()}, {"type", "VEC3"}});
    }
    template <typename T>
    int indices(const std::vector<T>& idx, int componentType) {
        const int v = view(idx.data(), idx.size() * sizeof(T), 34963);
        return accessor({{"bufferView", v}, {"componentType", componentType}, {"count", idx.size()}, {"type", "SCALAR"}});
    }
    int mesh(json primitive) {
        doc["meshes"].push_back({{"primitives", json::array({std::move(primitive)})}});
        return int(doc["meshes"].size() - 1);
    }
    int node(json n) {
        doc["nodes"].push_back(std::move(n));
        return int(doc["nodes"].size() - 1);
    }
    void scene(std::vector<int> roots, json extra = json::object()) {
        json s = {{"nodes", roots}};
        s.update(extra);
        doc["scenes"].push_back(s);
        doc["scene"] = 0;
    }
    void use(const std::string& ext, bool required = false) {
        doc["extensionsUsed"].push_back(ext);
        if (required) doc["extensionsRequired"].push_back(ext);
    }
    // A unit triangle in the z = 0 plane, counter-clockwise seen from +z.
    int triangleMesh(json extra = json::object()) {
        json prim = {{"attributes", {{"POSITION", positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})}}}};
        prim.update(extra);
        return mesh(prim);
    }

    std::string writeGltf(const TempDir& dir, const std::string& name) {
        json d = doc;
        if (!bin.empty()) {
            d["buffers"] = json::array({{{"uri", name + ".bin"}, {"byteLength", bin.size()}}});
            dir.write(name + ".bin", std::string(bin.begin(), bin.end()));
        }
        dir.write(name + ".gltf", d.dump());
        return dir.file(name + ".gltf");
    }
    std::string writeEmbedded(const TempDir& dir, const std::string& name) {
        json d = doc;
        if (!bin.empty())
            d["buffers"] = json::array({{{"uri", "data:application/octet-stream;base64," + base64(bin)}, {"byteLength", bin.size()}}});
        dir.write(name + ".gltf", d.dump());
        return dir.file(name + ".gltf");
    }
    std::string writeGlb(const TempDir& dir, const std::string& name) {
        json d = doc;
        std::vector<unsigned char> b = bin;
        while (b.size() % 4) b.push_back(0);
        if (!bin.empty()) d["buffers"] = json::array({{{"byteLength", bin.size()}}});
        std::string j = d.dump();
        while (j.size() % 4) j += ' ';
        std::string out;
        auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        const uint32_t total = uint32_t(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size()));
        out += "glTF";
        u32(2);
        u32(total);
        u32(uint32_t(j.size()));
        u32(0x4E4F534A);
        out += j;
        if (!b.empty()) {
            u32(uint32_t(b.size()));
            u32(0x004E4942);
            out.append(b.begin(), b.end());
        }
        dir.write(name + ".glb", out);
        return dir.file(name + ".glb");
    }
};

// Expects loadScene to throw InputError whose message starts with the path and contains `needle`.
inline void expectRefused(const std::string& path, const std::string& needle, const LoadOptions& o = {}) {
    try {
        loadScene(path, o);
        ADD_FAILURE() << path << " loaded; expected an InputError containing \"" << needle << "\"";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
        EXPECT_NE(msg.find(needle), std::string::npos) << "message: " << msg << "\nexpected to contain: " << needle;
    }
}

}  // namespace lampa::test
