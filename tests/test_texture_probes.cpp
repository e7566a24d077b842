// Texturing (GL_MODULATE of the base colour texture): analytic probes on a 2x2 NEAREST texture, lit and
// unlit, for both renderers; and bit-exact agreement with the GL reference over every sampler state on a
// tilted, perspective plane (minification across mip levels, wraps, NPOT).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "image/image_compare.h"
#include "reference/reference_renderer.h"
#include "test_reference_support.h"
#include "test_support.h"
#include "vk/headless_renderer.h"

namespace lampa {
namespace {

using test::pixelAt;
using test::toByte;

// texels, row 0 (v = 0, the top of the image) first: red, green / blue, (200, 100, 50, 128).
const uint8_t kTexels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 200, 100, 50, 128};

Texture probeTexture(TexFilter filter, bool mipmapped) {
    Texture t;
    t.name = "probe";
    t.sampler.mag = t.sampler.min = filter;
    t.sampler.mipmapped = mipmapped;
    TexLevel base{2, 2, std::vector<uint8_t>(kTexels, kTexels + 16)};
    if (mipmapped) t.levels = buildMipLevels(std::move(base));
    else t.levels.push_back(std::move(base));
    return t;
}

// The quad [-1,1]^2 filling an orthographic view; uv (0,0) at the top left, (1,1) at the bottom right.
Scene probeScene(bool lighting, glm::vec4 colour) {
    Scene s;
    s.name = "texture-probe";
    s.sourcePath = "texture-probe (in code)";
    s.gl.lighting = lighting;
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    GlLight& l = s.gl.lights[0];
    l.enabled = true;
    l.position = {0, 0, 1, 0};
    l.diffuse = {0.5f, 0.75f, 1.0f, 1};
    l.ambient = {0.25f, 0.0f, 0.0f, 1};
    l.specular = {0, 0, 0, 1};
    Material m;
    m.name = "textured";
    m.gl.front.diffuse = {0.5f, 1.0f, 0.5f, 0.5f};
    m.gl.front.ambient = {1, 1, 1, 1};
    m.gl.front.specular = {0, 0, 0, 1};
    m.gl.back = m.gl.front;
    m.texture = 0;
    s.materials.push_back(m);
    s.textures.push_back(probeTexture(TexFilter::Nearest, false));
    test::addTriangles(s, test::square(1.0f), {0, 0, 1}, 0);
    for (Vertex& v : s.primitives[0].vertices) {
        v.uv = {(v.position.x + 1) / 2, (1 - v.position.y) / 2};
        v.color = colour;
    }
    Camera c;
    c.name = "ortho";
    c.type = Camera::Type::Orthographic;
    c.xmag = c.ymag = 1;
    c.znear = 0.1f;
    c.zfar = 10;
    c.world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2));
    s.cameras.push_back(c);
    s.boundsMin = {-1, -1, 0};
    s.boundsMax = {1, 1, 0};
    return s;
}

glm::ivec4 expected(glm::vec4 colour, int texel) {
    const uint8_t* t = kTexels + 4 * texel;
    glm::ivec4 out;
    for (int c = 0; c < 4; ++c) out[c] = toByte(colour[c] * (float(t[c]) / 255.0f));
    return out;
}

void checkProbe(const Scene& s, glm::vec4 fragmentColour) {
    const int w = 64, h = 64;
    const ViewSetup view = viewSetup(s.cameras[0], w, h);
    vk::HeadlessRenderer vk(s, {.validation = true});
    const Image lampaImg = vk.render(view, {.width = w, .height = h, .background = {0, 0, 0, 1}});
    EXPECT_EQ(vk.validationMessageCount(), 0);
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    const Image refImg = ref.render(s, view, {.width = w, .height = h}, reference::ClipConvention::Vulkan);
    const int at[4][2] = {{16, 16}, {48, 16}, {16, 48}, {48, 48}};  // the texel quadrants, top row first
    for (int i = 0; i < 4; ++i) {
        SCOPED_TRACE("texel " + std::to_string(i));
        EXPECT_EQ(pixelAt(lampaImg, at[i][0], at[i][1]), expected(fragmentColour, i));
        EXPECT_EQ(pixelAt(refImg, at[i][0], at[i][1]), expected(fragmentColour, i));
    }
    EXPECT_EQ(compareImages(refImg, lampaImg).differing, 0u);
}

// A perspective plane tilted away from the camera, uv 0..6 (wraps, and minification down the mip chain).
Scene tiltedScene(const TexSampler& sampler, uint32_t w, uint32_t h) {
    Scene s = probeScene(true, {1, 1, 1, 1});
    TexLevel base{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            uint8_t* p = base.pixels.data() + (size_t(y) * w + x) * 4;
            const bool check = ((x / 4) + (y / 4)) % 2 == 0;
            p[0] = uint8_t(check ? 230 : 20 + 3 * x);
            p[1] = uint8_t(7 * y + x);
            p[2] = uint8_t(check ? 40 : 250 - 2 * y);
            p[3] = uint8_t(255 - x);
        }
    s.textures[0].sampler = sampler;
    s.textures[0].levels = sampler.mipmapped ? buildMipLevels(std::move(base)) : std::vector<TexLevel>{std::move(base)};
    for (Vertex& v : s.primitives[0].vertices) v.uv = {(v.position.x + 1) * 3 - 0.3f, (1 - v.position.y) * 3 + 0.2f};
    s.draws[0].world = glm::rotate(glm::mat4(1.0f), -1.1f, glm::vec3(1, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(2.5f));
    s.cameras[0] = test::axisCamera(3.0f);
    return s;
}

}  // namespace

TEST(TextureProbes, ModulateNearestUnlit) {
    const glm::vec4 colour{0.5f, 0.75f, 1.0f, 0.25f};
    checkProbe(probeScene(false, colour), colour);
}

// Lit: primary = ambient_l * ambient_m + diffuse_l * diffuse_m (N.L = 1), alpha = diffuse_m alpha; then
// modulated by the texel.
TEST(TextureProbes, ModulateNearestLit) {
    checkProbe(probeScene(true, {1, 1, 1, 1}), glm::vec4(0.25f + 0.25f, 0.75f, 0.5f, 0.5f));
}

TEST(TextureProbes, MipLevelsAreBoxFiltered) {
    const std::vector<TexLevel> levels = buildMipLevels(TexLevel{3, 2, std::vector<uint8_t>(24, 10)});
    ASSERT_EQ(levels.size(), 2u);  // 3x2, 1x1
    EXPECT_EQ(levels[1].width, 1u);
    EXPECT_EQ(levels[1].height, 1u);
    TexLevel b{2, 2, std::vector<uint8_t>(kTexels, kTexels + 16)};
    const std::vector<TexLevel> l2 = buildMipLevels(b);
    ASSERT_EQ(l2.size(), 2u);
    EXPECT_EQ(l2[1].pixels, (std::vector<uint8_t>{(255 + 200 + 2) / 4, (255 + 100 + 2) / 4, (255 + 50 + 2) / 4,
                                                  (255 * 3 + 128 + 2) / 4}));
}

// Every sampler state glTF can express, on a tilted perspective plane, RGBA8 and RGBA32F bit-identical to
// the vulkan-convention reference.
TEST(TextureAgreement, EverySamplerStateMatchesTheReference) {
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    const int w = 96, h = 72;
    int cases = 0;
    for (TexWrap wrap : {TexWrap::Repeat, TexWrap::ClampToEdge, TexWrap::MirroredRepeat})
        for (TexFilter mag : {TexFilter::Nearest, TexFilter::Linear})
            for (int minMode = 0; minMode < 6; ++minMode) {
                TexSampler sm;
                sm.wrapS = wrap;
                sm.wrapT = wrap == TexWrap::ClampToEdge ? TexWrap::Repeat : wrap;
                sm.mag = mag;
                sm.min = minMode % 2 ? TexFilter::Linear : TexFilter::Nearest;
                sm.mipmapped = minMode >= 2;
                sm.mip = minMode >= 4 ? TexFilter::Linear : TexFilter::Nearest;
                const bool npot = (minMode + int(mag)) % 2 == 1;
                const Scene s = tiltedScene(sm, npot ? 40 : 32, npot ? 24 : 32);
                SCOPED_TRACE("wrap " + std::to_string(int(wrap)) + " mag " + std::to_string(int(mag)) + " min mode " +
                             std::to_string(minMode) + (npot ? " npot" : ""));
                const ViewSetup view = viewSetup(s.cameras[0], w, h);
                vk::HeadlessRenderer vk(s, {.validation = true});
                const FrameSettings frame{.width = w, .height = h};
                constexpr auto kVulkan = reference::ClipConvention::Vulkan;
                const Image a = vk.render(view, frame), b = ref.render(s, view, frame, kVulkan);
                const ImageDiff d = compareImages(b, a);
                EXPECT_EQ(d.differing, 0u) << "first at (" << d.any.x << "," << d.any.y << ") max " << d.any.delta;
                const FloatDiff f = compareFloatImages(ref.renderFloat(s, view, frame, kVulkan), vk.renderFloat(view, frame));
                EXPECT_EQ(f.percentIdentical(), 100.0);
                EXPECT_EQ(vk.validationMessageCount(), 0);
                ++cases;
            }
    EXPECT_EQ(cases, 36);
}

}  // namespace lampa
