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
        if (const nlohmann::json* ext = lampaExtension(doc_.at("samplers").at(size_t(t.sampler))))
            applySamplerExtension(file_.path, "samplers[" + std::to_string(t.sampler) + "].extensions.LAMPA_fixed_function",
                                  *ext, out.sampler);
    }
    // LAMPA_fixed_function 1.2 texture "levels": the images of levels 1.. as the program uploaded them, in
    // place of lampa's 2x2 box filter of level 0 (both renderers then upload these very texels).
    const std::string extWhere = "textures[" + std::to_string(textureIndex) + "].extensions.LAMPA_fixed_function";
    const nlohmann::json* ext = lampaExtension(doc_.at("textures").at(size_t(textureIndex)));
    const std::vector<int> levelImages = ext ? textureLevels(file_.path, extWhere, *ext, int(m_.images.size())) : std::vector<int>{};
    if (ext) out.baseFormat = textureBaseFormat(file_.path, extWhere, *ext);
    if (const char* why = clampProblem(out)) throw InputError(file_.path + ": textures[" + std::to_string(textureIndex) + "]: " + why);
    if (!levelImages.empty() && !out.sampler.mipmapped)
        throw InputError(file_.path + ": " + extWhere + ".levels: given for a sampler without a mipmap filter");
    const std::optional<int> maxLevel = ext ? textureMaxLevel(file_.path, extWhere, *ext) : std::nullopt;
    if (maxLevel && !out.sampler.mipmapped)
        throw InputError(file_.path + ": " + extWhere + ".maxLevel: given for a sampler without a mipmap filter");
    if (maxLevel && !levelImages.empty() && size_t(*maxLevel) != levelImages.size())
        throw InputError(file_.path + ": " + extWhere + ".maxLevel: " + std::to_string(*maxLevel) + " with " +
                         std::to_string(levelImages.size()) + " levels below level 0 (they must be as many)");
    TexLevel base = decodeImage(t.source, where, out.sampler.mipmapped && levelImages.empty());
    if (!out.sampler.mipmapped) {
        out.levels.push_back(std::move(base));
    } else if (levelImages.empty()) {
        out.levels = buildMipLevels(std::move(base));
        if (maxLevel && size_t(*maxLevel) + 1 > out.levels.size())
            throw InputError(file_.path + ": " + extWhere + ".maxLevel: past the chain's 1x1 level " + std::to_string(out.levels.size() - 1));
        if (maxLevel) out.levels.resize(size_t(*maxLevel) + 1);  // GL_TEXTURE_MAX_LEVEL: the chain stops there
    } else {
        out.levels.push_back(std::move(base));
        for (size_t i = 0; i < levelImages.size(); ++i) {
            const TexLevel& above = out.levels.back();
            const uint32_t w = std::max(1u, above.width / 2), h = std::max(1u, above.height / 2);
            if (above.width == 1 && above.height == 1)
                throw InputError(file_.path + ": " + extWhere + ".levels: more levels than the chain down to 1x1 has");
            const std::string lw = "images[" + std::to_string(levelImages[i]) + "]";
            TexLevel l = decodeImage(levelImages[i], file_.path + ": " + lw, false);
            if (l.width != w || l.height != h)
                throw InputError(file_.path + ": " + extWhere + ".levels[" + std::to_string(i) + "]: " + lw + " is " +
                                 std::to_string(l.width) + "x" + std::to_string(l.height) + ", level " +
                                 std::to_string(i + 1) + " must be " + std::to_string(w) + "x" + std::to_string(h));
            out.levels.push_back(std::move(l));
        }
        if (!maxLevel && (out.levels.back().width != 1 || out.levels.back().height != 1))
            throw InputError(file_.path + ": " + extWhere + ".levels: the chain stops above 1x1 (GL needs every level for a mipmap filter; maxLevel says where it stops)");
    }
    return out;
}

TexLevel TextureDecoder::decodeImage(int imageIndex, const std::string& where, bool withChain) {
    const std::vector<unsigned char> bytes = imageBytes(imageIndex, where);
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
    const uint64_t need = uint64_t(w) * uint64_t(h) * 4 * (withChain ? 4 : 3) / 3;
    if (need > limits_.maxTextureBytes - std::min(bytes_, limits_.maxTextureBytes))
        throw InputError(where + ": decoded textures would exceed the limit of " + std::to_string(limits_.maxTextureBytes) + " bytes " + limitHint(&LoadLimits::maxTextureBytes));
    int dw = 0, dh = 0;
    std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> px(
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &dw, &dh, &comp, 4), &stbi_image_free);
    if (!px) throw InputError(where + ": cannot decode the image (" + std::string(stbi_failure_reason()) + ")");
    if (dw != w || dh != h) throw InputError(where + ": decoded size differs from the header's");
    TexLevel level;
    level.width = uint32_t(w);
    level.height = uint32_t(h);
    level.pixels.assign(px.get(), px.get() + size_t(w) * size_t(h) * 4);
    bytes_ += need;
    return level;
}

}  // namespace lampa::gltf
