// baseColorTexture -> lampa::Texture: decodes the image (PNG/JPEG, stb_image) of each texture a material
// uses for its base colour, once per glTF texture, and builds its mip levels when the sampler needs them.
// Runs after gltf_validate (every index, bufferView and uri has been checked); sizes are checked from the
// image header (stbi_info_from_memory) against LoadLimits before anything is decoded.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gltf/gltf_files.h"
#include "scene/scene.h"
#include "gltf/tinygltf_config.h"

namespace lampa::gltf {

class TextureDecoder {
public:
    // dataImages: the bytes of data-uri images (index -> bytes), captured by the loader's image callback.
    // doc: the file's JSON (for the samplers' LAMPA_fixed_function extension).
    TextureDecoder(const SceneFile& file, const nlohmann::json& doc, const tinygltf::Model& model,
                   const std::map<int, std::vector<unsigned char>>& dataImages, const LoadLimits& limits)
        : file_(file), doc_(doc), m_(model), data_(dataImages), limits_(limits) {}

    // Material `material`'s baseColorTexture: its Scene::textures index (-1: none), the TEXCOORD_n set it
    // reads (its texCoord, or KHR_texture_transform's texCoord) and KHR_texture_transform's GL_TEXTURE
    // matrix (rule T2, gltf::textureTransformMatrix). Throws InputError naming images[N] when an image
    // cannot be decoded, or naming the property when the transform is malformed.
    struct BaseColor {
        int texture = -1;
        int texCoord = 0;
        std::optional<glm::mat4> matrix;
    };
    BaseColor baseColorTexture(size_t material, const nlohmann::json& materialJson, std::vector<Texture>& textures);
    // The Scene::textures index of glTF texture `textureIndex` (valid), decoded now if no material has it yet: a
    // texture unit past 0 samples it (LAMPA_fixed_function 1.2 textureUnits).
    int texture(int textureIndex, std::vector<Texture>& textures) {
        if (auto it = done_.find(textureIndex); it != done_.end()) return it->second;
        textures.push_back(decode(textureIndex));
        return done_[textureIndex] = int(textures.size() - 1);
    }
    // The Scene::textures index of glTF texture `textureIndex` (a material's, decoded above), or -1: no material
    // samples it.
    int sceneIndex(int textureIndex) const {
        const auto it = done_.find(textureIndex);
        return it == done_.end() ? -1 : it->second;
    }

private:
    Texture decode(int textureIndex);
    // One image as an RGBA8 level, its bytes counted against the texture budget (withChain: with the 1/3 more
    // that lampa's mip levels built from it take).
    TexLevel decodeImage(int imageIndex, const std::string& where, bool withChain);
    std::vector<unsigned char> imageBytes(int imageIndex, const std::string& where) const;

    const SceneFile& file_;
    const nlohmann::json& doc_;
    const tinygltf::Model& m_;
    const std::map<int, std::vector<unsigned char>>& data_;
    const LoadLimits& limits_;
    std::map<int, int> done_;  // glTF texture -> Scene::textures
    uint64_t bytes_ = 0;       // decoded so far, all levels
};

}  // namespace lampa::gltf
