// loadScene: baseColorTexture images decoded to RGBA8 (external uri, bufferView, data uri), glTF sampler
// mapping and defaults, CPU mip levels; hostile images refused with InputError naming images[N].
#include <fstream>
#include <iterator>

#include "image/image.h"
#include "loader_test_support.h"

using namespace lampa;
using namespace lampa::test;

namespace {

// 2x2 RGBA, top row first: red, green / blue, (200, 100, 50, 128).
const std::vector<uint8_t> kTexels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 200, 100, 50, 128};

std::vector<unsigned char> pngBytes(const TempDir& dir) {
    Image img;
    img.width = img.height = 2;
    img.rgba = kTexels;
    writePng(dir.file("tex.png"), img);
    std::ifstream f(dir.file("tex.png"), std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(f), {});
}

// A textured triangle (TEXCOORD_0) whose material's baseColorTexture is texture 0 of image 0.
GltfBuilder texturedTriangle(json image, json sampler = nullptr) {
    GltfBuilder b;
    const std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {0, 1}};
    const int uvView = b.view(uv.data(), uv.size() * sizeof(glm::vec2), 34962);
    const int uvAcc = b.accessor({{"bufferView", uvView}, {"componentType", kF32}, {"count", 3}, {"type", "VEC2"}});
    json prim = {{"attributes", {{"TEXCOORD_0", uvAcc}}}, {"material", 0}};
    const int mesh = b.triangleMesh(prim);
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    json tex = {{"source", 0}};
    if (!sampler.is_null()) {
        b.doc["samplers"] = json::array({sampler});
        tex["sampler"] = 0;
    }
    b.doc["textures"] = json::array({tex});
    b.doc["images"] = json::array({image});
    b.scene({b.node({{"mesh", mesh}})});
    return b;
}

}  // namespace

TEST(LoaderTextures, ExternalPngDecodesWithItsSampler) {
    TempDir dir;
    pngBytes(dir);
    GltfBuilder b = texturedTriangle({{"uri", "tex.png"}},
                                     {{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}, {"wrapT", 33648}});
    const Scene s = loadScene(b.writeGltf(dir, "ext"));
    ASSERT_EQ(s.textures.size(), 1u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].texture, 0);
    const Texture& t = s.textures[0];
    ASSERT_EQ(t.levels.size(), 2u);  // 2x2 and 1x1: NEAREST_MIPMAP_LINEAR needs the chain
    EXPECT_EQ(t.levels[0].width, 2u);
    EXPECT_EQ(t.levels[0].pixels, kTexels);
    EXPECT_EQ(t.levels[1].width, 1u);
    EXPECT_EQ(t.levels[1].pixels, (std::vector<uint8_t>{114, 89, 76, 223}));  // (sum + 2) / 4 per channel
    EXPECT_EQ(t.sampler.mag, TexFilter::Nearest);
    EXPECT_EQ(t.sampler.min, TexFilter::Nearest);
    EXPECT_TRUE(t.sampler.mipmapped);
    EXPECT_EQ(t.sampler.mip, TexFilter::Linear);
    EXPECT_EQ(t.sampler.wrapS, TexWrap::ClampToEdge);
    EXPECT_EQ(t.sampler.wrapT, TexWrap::MirroredRepeat);
}

TEST(LoaderTextures, BufferViewAndDataUriImagesWithDefaultSampler) {
    TempDir dir;
    const std::vector<unsigned char> png = pngBytes(dir);
    {
        GltfBuilder b = texturedTriangle(json::object());
        const int v = b.view(png.data(), png.size());
        b.doc["images"][0] = {{"bufferView", v}, {"mimeType", "image/png"}};
        const Scene s = loadScene(b.writeGlb(dir, "view"));
        ASSERT_EQ(s.textures.size(), 1u);
        EXPECT_EQ(s.textures[0].levels[0].pixels, kTexels);
        // glTF's undefined filters: LINEAR / LINEAR_MIPMAP_LINEAR; wraps REPEAT.
        const TexSampler& sm = s.textures[0].sampler;
        EXPECT_EQ(sm.mag, TexFilter::Linear);
        EXPECT_EQ(sm.min, TexFilter::Linear);
        EXPECT_TRUE(sm.mipmapped);
        EXPECT_EQ(sm.mip, TexFilter::Linear);
        EXPECT_EQ(sm.wrapS, TexWrap::Repeat);
        EXPECT_EQ(s.textures[0].levels.size(), 2u);
    }
    {
        GltfBuilder b = texturedTriangle({{"uri", "data:image/png;base64," + base64(png)}}, {{"minFilter", 9729}});
        const Scene s = loadScene(b.writeEmbedded(dir, "data"));
        ASSERT_EQ(s.textures.size(), 1u);
        EXPECT_EQ(s.textures[0].levels.size(), 1u);  // LINEAR: no mip levels built
        EXPECT_EQ(s.textures[0].levels[0].pixels, kTexels);
    }
}

TEST(LoaderTextures, TextureTransformGivesTheTextureMatrix) {
    TempDir dir;
    pngBytes(dir);
    GltfBuilder b = texturedTriangle({{"uri", "tex.png"}});
    b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform", {{"offset", {0.5, 0}}}}};
    b.use("KHR_texture_transform");
    const Scene s = loadScene(b.writeGltf(dir, "xf"));
    EXPECT_EQ(s.materials[0].texture, 0);
    ASSERT_TRUE(s.materials[0].textureMatrix.has_value());  // rule T2 (tests/test_gltf_features.cpp)
    EXPECT_EQ((*s.materials[0].textureMatrix)[3], glm::vec4(0.5f, 0, 0, 1));
    for (const std::string& w : s.warnings) EXPECT_EQ(w.find("KHR_texture_transform"), std::string::npos) << w;
}

TEST(LoaderTextures, HostileImagesAreRefusedNamingTheImage) {
    TempDir dir;
    const std::vector<unsigned char> png = pngBytes(dir);
    {   // bufferView index outside the file's bufferViews
        GltfBuilder b = texturedTriangle({{"bufferView", 9}, {"mimeType", "image/png"}});
        expectRefused(b.writeGlb(dir, "noview"), "images[0].bufferView");
    }
    {   // a bufferView reaching past the end of its buffer
        GltfBuilder b = texturedTriangle(json::object());
        const int v = b.view(png.data(), png.size());
        b.doc["bufferViews"][size_t(v)]["byteLength"] = png.size() + 4096;
        b.doc["images"][0] = {{"bufferView", v}, {"mimeType", "image/png"}};
        expectRefused(b.writeGlb(dir, "pastend"), "bufferViews[" + std::to_string(v) + "]");
    }
    {   // a header declaring 100000 x 100000 (refused from the header, nothing decoded)
        std::vector<unsigned char> huge = png;
        for (int off : {16, 20}) huge[size_t(off)] = 0, huge[size_t(off) + 1] = 0x01, huge[size_t(off) + 2] = 0x86,
                                 huge[size_t(off) + 3] = 0xA0;
        GltfBuilder b = texturedTriangle(json::object());
        const int v = b.view(huge.data(), huge.size());
        b.doc["images"][0] = {{"bufferView", v}, {"mimeType", "image/png"}};
        expectRefused(b.writeGlb(dir, "huge"), "images[0]");
    }
    {   // a valid header over a corrupt body: stb_image fails, the error names the image
        std::vector<unsigned char> bad(png.begin(), png.begin() + 33);
        for (int i = 0; i < 64; ++i) bad.push_back(uint8_t(i * 37));
        GltfBuilder b = texturedTriangle(json::object());
        const int v = b.view(bad.data(), bad.size());
        b.doc["images"][0] = {{"bufferView", v}, {"mimeType", "image/png"}};
        expectRefused(b.writeGlb(dir, "corrupt"), "images[0]");
    }
    {   // the decoded-texture budget is checked before decoding
        GltfBuilder b = texturedTriangle({{"uri", "tex.png"}});
        LoadOptions o;
        o.limits.maxTextureBytes = 8;
        expectRefused(b.writeGltf(dir, "budget"), "images[0]: decoded textures would exceed", o);
    }
}

// 1.2: a sampler's LAMPA_fixed_function lodBias (GL_TEXTURE_LOD_BIAS) and a texture's levels (the program's own
// mip levels, an image each from level 1); what does not fit GL's chain is refused naming the property.
TEST(LoaderTextures, SamplerLodBiasAndExplicitLevels) {
    TempDir dir;
    pngBytes(dir);  // tex.png, 2x2
    Image one;
    one.width = one.height = 1;
    one.rgba = {10, 20, 30, 40};
    writePng(dir.file("one.png"), one);
    const json mipmapped = {{"minFilter", 9987}, {"extensions", {{"LAMPA_fixed_function", {{"lodBias", 0.6}}}}}};
    const auto build = [&](json sampler, json levels) {
        GltfBuilder b = texturedTriangle({{"uri", "tex.png"}}, sampler);
        b.use("LAMPA_fixed_function");
        b.doc["images"].push_back({{"uri", "one.png"}});
        if (!levels.is_null()) b.doc["textures"][0]["extensions"]["LAMPA_fixed_function"]["levels"] = levels;
        return b;
    };
    const Scene s = loadScene(build(mipmapped, {1}).writeGltf(dir, "levels"));
    ASSERT_EQ(s.textures.size(), 1u);
    const Texture& t = s.textures[0];
    EXPECT_FLOAT_EQ(t.sampler.lodBias, 0.6f);
    EXPECT_EQ(samplerLodBias(t.sampler), 154.0f / 256.0f);  // Mesa's nearest 1/256
    ASSERT_EQ(t.levels.size(), 2u);
    EXPECT_EQ(t.levels[1].pixels, one.rgba);  // the file's level, not the box filter's (114, 89, 76, 223)
    const Scene box = loadScene(build(mipmapped, nullptr).writeGltf(dir, "box"));
    EXPECT_EQ(box.textures[0].levels[1].pixels, (std::vector<uint8_t>{114, 89, 76, 223}));
    const std::string w = "textures[0].extensions.LAMPA_fixed_function.levels";
    expectRefused(build(mipmapped, {0}).writeGltf(dir, "size"), w + "[0]: images[0] is 2x2, level 1 must be 1x1");
    expectRefused(build(mipmapped, {1, 1}).writeGltf(dir, "more"), w + ": more levels than the chain down to 1x1 has");
    expectRefused(build(mipmapped, {7}).writeGltf(dir, "index"), w + "[0]");
    expectRefused(build({{"minFilter", 9729}}, {1}).writeGltf(dir, "nomip"), w + ": given for a sampler without a mipmap filter");
    json far = mipmapped;
    far["extensions"]["LAMPA_fixed_function"]["lodBias"] = 17;
    expectRefused(build(far, nullptr).writeGltf(dir, "far"), "samplers[0].extensions.LAMPA_fixed_function.lodBias: must be in [-16, 16]");
    far["extensions"]["LAMPA_fixed_function"] = {{"bias", 1}};
    expectRefused(build(far, nullptr).writeGltf(dir, "unknown"), "samplers[0].extensions.LAMPA_fixed_function.bias: unknown property");
}

// A header claiming more pixels than its file can encode is refused before stb_image decodes it: its JPEG
// decoder allocated and filled buffers for the declared size first (a 23-byte JPEG claiming 16384x16384
// reached 2.1 GB RSS and 3 s before "outofmem"). Linear filters, so the decoded-texture budget (1 GiB) passes.
TEST(LoaderTextures, AHeaderClaimingMoreThanItsDataIsRefusedBeforeDecoding) {
    TempDir dir;
    const json linear = {{"minFilter", 9729}, {"magFilter", 9729}};
    {   // baseline JPEG: SOI, a frame header of 16384x16384 with 3 components, EOI; no scan data
        const std::vector<unsigned char> jpg = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08, 0x40, 0x00, 0x40, 0x00, 0x03,
                                                0x01, 0x11, 0x00, 0x02, 0x11, 0x00, 0x03, 0x11, 0x00, 0xFF, 0xD9};
        GltfBuilder b = texturedTriangle(json::object(), linear);
        const int v = b.view(jpg.data(), jpg.size());
        b.doc["images"][0] = {{"bufferView", v}, {"mimeType", "image/jpeg"}};
        expectRefused(b.writeGlb(dir, "jpeg"), "images[0]: the header claims 16384x16384: 4194304 blocks of 8x8 pixels, "
                                               "more than the 23 bytes of the JPEG can hold (at least one bit a block)");
    }
    {   // PNG: the 2x2 image's header rewritten to 16384x16384 (its 16 bytes of pixels stay)
        std::vector<unsigned char> png = pngBytes(dir);
        for (int off : {16, 20}) png[size_t(off)] = 0, png[size_t(off) + 1] = 0, png[size_t(off) + 2] = 0x40, png[size_t(off) + 3] = 0;
        GltfBuilder b = texturedTriangle(json::object(), linear);
        const int v = b.view(png.data(), png.size());
        b.doc["images"][0] = {{"bufferView", v}, {"mimeType", "image/png"}};
        expectRefused(b.writeGlb(dir, "png"), "images[0]: the header claims 16384x16384: 1073741824 bytes of pixels, "
                                              "more than the " + std::to_string(png.size()) + " bytes of the PNG can hold");
    }
}

// 1.2 node "copies" (glCopyTexSubImage2D between draws): the node's first draw carries them, the glTF texture
// index becomes the scene's and marks it a copy target; what GL rejects or lampa cannot copy is refused by name.
TEST(LoaderTextures, NodeCopiesReachTheFirstDrawAndAreChecked) {
    TempDir dir;
    pngBytes(dir);
    const json nearest = {{"magFilter", 9728}, {"minFilter", 9728}};
    const auto withCopies = [&](json copies, json sampler) {
        GltfBuilder b = texturedTriangle({{"uri", "tex.png"}}, sampler);
        for (json& n : b.doc["nodes"])
            if (n.contains("mesh")) n["extensions"]["LAMPA_fixed_function"]["copies"] = copies;
        b.doc["extensionsUsed"] = {"LAMPA_fixed_function"};
        b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 1;  // drawn (texturedTriangle's has none)
        return b;
    };
    const std::string file = withCopies(json::array({{{"texture", 0}, {"offset", {1, 0}}, {"box", {3, 4, 1, 2}}}}), nearest).writeGltf(dir, "copy");
    const Scene s = loadScene(file);
    ASSERT_EQ(s.draws.size(), 1u);
    ASSERT_EQ(s.draws[0].copies.size(), 1u);
    EXPECT_EQ(s.draws[0].copies[0], (TextureCopy{0, glm::ivec2(1, 0), glm::ivec4(3, 4, 1, 2)}));
    EXPECT_TRUE(s.textures[0].copyTarget);
    const auto refusal = [&](json copies, json sampler, const std::string& name) {
        try {
            loadScene(withCopies(copies, sampler).writeGltf(dir, name));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    EXPECT_NE(refusal(json::array({{{"texture", 1}, {"box", {0, 0, 1, 1}}}}), nearest, "t1").find("copies[0].texture: 1 is not a texture"),
              std::string::npos);
    EXPECT_NE(refusal(json::array({{{"texture", 0}, {"offset", {1, 1}}, {"box", {0, 0, 2, 1}}}}), nearest, "big").find("does not fit in"),
              std::string::npos);
    EXPECT_NE(refusal(json::array({{{"texture", 0}, {"box", {0, 0, 1, 1}}}}), nullptr, "mip").find("sampled with mip levels"), std::string::npos);
    EXPECT_NE(refusal(json::array({{{"texture", 0}, {"box", {-1, 0, 1, 1}}}}), nearest, "neg").find("copies[0].box[0]"), std::string::npos);
    EXPECT_NE(refusal(json::array({{{"box", {0, 0, 1, 1}}}}), nearest, "notex").find("needs texture and box"), std::string::npos);
    EXPECT_NE(refusal(json::array(), nearest, "empty").find("copies: empty array"), std::string::npos);
}

// 1.2 texture "maxLevel" (GL_TEXTURE_MAX_LEVEL): the chain stops there; past the 1x1 level or without a mipmap
// filter it is refused by name.
TEST(LoaderTextures, MaxLevelStopsTheChain) {
    TempDir dir;
    pngBytes(dir);
    const auto withMaxLevel = [&](int maxLevel, json sampler) {
        GltfBuilder b = texturedTriangle({{"uri", "tex.png"}}, sampler);
        b.doc["textures"][0]["extensions"]["LAMPA_fixed_function"]["maxLevel"] = maxLevel;
        b.doc["extensionsUsed"] = {"LAMPA_fixed_function"};
        return b;
    };
    const Scene s = loadScene(withMaxLevel(0, nullptr).writeGltf(dir, "max0"));
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].levels.size(), 1u);  // the 2x2 level alone, under the default mipmap filter
    const auto refusal = [&](int maxLevel, json sampler, const std::string& name) {
        try {
            loadScene(withMaxLevel(maxLevel, sampler).writeGltf(dir, name));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    EXPECT_NE(refusal(2, nullptr, "past").find("maxLevel: past the chain's 1x1 level 1"), std::string::npos);
    EXPECT_NE(refusal(0, {{"magFilter", 9728}, {"minFilter", 9728}}, "nomip").find("maxLevel: given for a sampler without a mipmap filter"),
              std::string::npos);
}
