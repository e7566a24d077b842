#include "gltf/gltf_textures.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <memory>
#include <string>

#include <stb/stb_image.h>

#include "io/error.h"
#include "gltf/gltf_extensions.h"

namespace lampa::gltf {
namespace {

// The least data an image of w x h can be encoded in, for the formats stb_image decodes here, so that a
// header claiming more than its file can hold is refused before stb_image allocates for it (its JPEG decoder
// allocates and fills buffers for the declared size first: a 30-byte JPEG claiming 16384x16384 reached 2.1 GB):
// - PNG: deflate expands at most 1032:1 (RFC 1951: a 258-byte match costs at least 2 bits; the rule
//   compare's PNG reader applies, image.cpp), and the filtered rows hold at least w * h * channels * depth / 8
//   bytes (IHDR bit depth and colour type, PNG 1.2 section 4.1.1);
// - JPEG (baseline and progressive Huffman; stb_image decodes no arithmetic coding): the full-resolution
//   component has ceil(w / 8) * ceil(h / 8) blocks, and each costs at least one bit (its DC code: Huffman
//   codes are 1 to 16 bits, ITU T.81 annex C), so N bytes hold at most 8 N blocks.
// Returns "" when the data can hold the image, else why not.
std::string dataTooSmall(const std::vector<unsigned char>& d, int w, int h) {
    const uint64_t n = d.size(), pixels = uint64_t(w) * uint64_t(h);
    static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (n >= 26 && std::equal(kPng, kPng + 8, d.data())) {
        const uint64_t depth = d[24], type = d[25];
        const uint64_t channels = type == 2 ? 3 : type == 4 ? 2 : type == 6 ? 4 : 1;  // grey, palette: 1
        const uint64_t bytes = (pixels * channels * depth + 7) / 8;
        if (bytes > 1032 * n + 4096)
            return std::to_string(bytes) + " bytes of pixels, more than the " + std::to_string(n) +
                   " bytes of the PNG can hold (deflate expands at most 1032:1)";
        return {};
    }
    if (n >= 2 && d[0] == 0xFF && d[1] == 0xD8) {
        const uint64_t blocks = (uint64_t(w) + 7) / 8 * ((uint64_t(h) + 7) / 8);
        if (blocks > 8 * n)
            return std::to_string(blocks) + " blocks of 8x8 pixels, more than the " + std::to_string(n) +
                   " bytes of the JPEG can hold (at least one bit a block)";
    }
    return {};
}

}  // namespace

TextureDecoder::BaseColor TextureDecoder::baseColorTexture(size_t material, const nlohmann::json& materialJson,
                                                           std::vector<Texture>& textures) {
    const tinygltf::TextureInfo& info = m_.materials[material].pbrMetallicRoughness.baseColorTexture;
    BaseColor out;
    if (info.index < 0) return out;
    out.texCoord = info.texCoord;
    // KHR_texture_transform (rule T2): the GL texture matrix, and possibly another TEXCOORD_n set.
    const nlohmann::json& ti = materialJson.at("pbrMetallicRoughness").at("baseColorTexture");
    if (auto e = ti.find("extensions"); e != ti.end())
        if (auto t = e->find("KHR_texture_transform"); t != e->end())
            out.matrix = textureTransformMatrix(file_.path, "materials[" + std::to_string(material) +
                                                "].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform",
                                                *t, out.texCoord);
    if (auto it = done_.find(info.index); it != done_.end()) {
        out.texture = it->second;
        return out;
    }
    textures.push_back(decode(info.index));
    out.texture = done_[info.index] = int(textures.size() - 1);
    return out;
}

std::vector<unsigned char> TextureDecoder::imageBytes(int imageIndex, const std::string& where) const {
    const tinygltf::Image& im = m_.images[size_t(imageIndex)];
    if (im.bufferView >= 0) {
        // gltf_validate has checked the view lies inside its buffer.
        const tinygltf::BufferView& v = m_.bufferViews[size_t(im.bufferView)];
        const std::vector<unsigned char>& b = m_.buffers[size_t(v.buffer)].data;
        if (v.byteOffset > b.size() || v.byteLength > b.size() - v.byteOffset)
            throw InputError(where + ": bufferView " + std::to_string(im.bufferView) + " lies outside its buffer");
        return std::vector<unsigned char>(b.begin() + ptrdiff_t(v.byteOffset),
                                          b.begin() + ptrdiff_t(v.byteOffset + v.byteLength));
    }
    if (auto it = data_.find(imageIndex); it != data_.end()) return it->second;
    if (im.uri.empty()) throw InputError(where + ": no image data");
    return readContainedFile(file_, im.uri, where, limits_.maxFileBytes);
}

Texture TextureDecoder::decode(int textureIndex) {
    const tinygltf::Texture& t = m_.textures[size_t(textureIndex)];
    if (t.source < 0)
        throw InputError(file_.path + ": textures[" + std::to_string(textureIndex) + "]: no source image");
    const std::string where = file_.path + ": images[" + std::to_string(t.source) + "]";
    Texture out;
    out.name = "textures[" + std::to_string(textureIndex) + "] (images[" + std::to_string(t.source) + "])";
    if (t.sampler >= 0) {
        const tinygltf::Sampler& s = m_.samplers[size_t(t.sampler)];
        if (!samplerFromGl(s.magFilter < 0 ? 0 : s.magFilter, s.minFilter < 0 ? 0 : s.minFilter, s.wrapS, s.wrapT,
                           out.sampler))
            throw InputError(file_.path + ": samplers[" + std::to_string(t.sampler) + "]: a filter or wrap value glTF does not allow");
    }
    const std::vector<unsigned char> bytes = imageBytes(t.source, where);
    if (bytes.empty() || bytes.size() > size_t(INT_MAX)) throw InputError(where + ": image data is empty or too large");
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp))
        throw InputError(where + ": not a decodable PNG or JPEG (" + std::string(stbi_failure_reason()) + ")");
    if (w <= 0 || h <= 0 || uint64_t(w) > limits_.maxImagePixels / uint64_t(h))
        throw InputError(where + ": image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the pixel limit of " + std::to_string(limits_.maxImagePixels) + " " +
                         limitHint(&LoadLimits::maxImagePixels));
    if (const std::string why = dataTooSmall(bytes, w, h); !why.empty())
        throw InputError(where + ": the header claims " + std::to_string(w) + "x" + std::to_string(h) + ": " + why);
    // RGBA8 with a full mip chain is below 4/3 of the base level; checked before decoding.
    const uint64_t need = uint64_t(w) * uint64_t(h) * 4 * (out.sampler.mipmapped ? 4 : 3) / 3;
    if (need > limits_.maxTextureBytes - std::min(bytes_, limits_.maxTextureBytes))
        throw InputError(where + ": decoded textures would exceed the limit of " + std::to_string(limits_.maxTextureBytes) + " bytes " + limitHint(&LoadLimits::maxTextureBytes));
    int dw = 0, dh = 0;
    std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> px(
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &dw, &dh, &comp, 4), &stbi_image_free);
    if (!px) throw InputError(where + ": cannot decode the image (" + std::string(stbi_failure_reason()) + ")");
    if (dw != w || dh != h) throw InputError(where + ": decoded size differs from the header's");
    TexLevel base;
    base.width = uint32_t(w);
    base.height = uint32_t(h);
    base.pixels.assign(px.get(), px.get() + size_t(w) * size_t(h) * 4);
    px.reset();
    if (out.sampler.mipmapped) out.levels = buildMipLevels(std::move(base));
    else out.levels.push_back(std::move(base));
    bytes_ += need;
    return out;
}

}  // namespace lampa::gltf
