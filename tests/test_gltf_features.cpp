// Ratified glTF features and their GL equivalents (docs/LAMPA_fixed_function.md, rules U1, A1-A3, T2):
// KHR_materials_unlit, alphaMode MASK / BLEND, KHR_texture_transform. Loader facts, the draw order, and
// pixel probes whose expected values come from the GL equation, each checked on both renderers (lavapipe
// and the OSMesa reference in the vulkan convention) so a probe cannot pass on one side only.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/draw_rules.h"
#include "loader_test_support.h"
#include "reference/reference_renderer.h"
#include "test_support.h"
#include "vk/headless_renderer.h"

namespace lampa {
namespace {

using test::GltfBuilder;
using test::json;
using test::kF32;
using test::TempDir;

// ---- loader ------------------------------------------------------------------------------------------

// A triangle with COLOR_0, TEXCOORD_0 and TEXCOORD_1, material 0 a PBR material; `material` is merged in.
GltfBuilder featureTriangle(json material) {
    GltfBuilder b;
    const std::vector<glm::vec4> colors = {{0.5f, 0.25f, 1, 1}, {0.5f, 0.25f, 1, 1}, {0.5f, 0.25f, 1, 1}};
    const std::vector<glm::vec2> uv0 = {{0, 0}, {1, 0}, {0, 1}}, uv1 = {{0.25f, 0.5f}, {0.75f, 0.5f}, {0.25f, 1}};
    const int c = b.accessor({{"bufferView", b.view(colors.data(), colors.size() * 16, 34962)}, {"componentType", kF32},
                              {"count", 3}, {"type", "VEC4"}});
    const int t0 = b.accessor({{"bufferView", b.view(uv0.data(), uv0.size() * 8, 34962)}, {"componentType", kF32},
                               {"count", 3}, {"type", "VEC2"}});
    const int t1 = b.accessor({{"bufferView", b.view(uv1.data(), uv1.size() * 8, 34962)}, {"componentType", kF32},
                               {"count", 3}, {"type", "VEC2"}});
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int mesh = b.mesh({{"attributes", {{"POSITION", pos}, {"COLOR_0", c}, {"TEXCOORD_0", t0}, {"TEXCOORD_1", t1}}},
                             {"material", 0}});
    json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.6, 0.4, 1.0}}}}};
    m.update(material, true);
    b.doc["materials"] = json::array({m});
    b.scene({b.node({{"mesh", mesh}})});
    return b;
}

// A 1x1 white texture (data uri) as material 0's base colour texture, with KHR_texture_transform when given.
void addTexture(GltfBuilder& b, json transform = nullptr) {
    static const unsigned char kPng[] = {  // 1x1 white RGBA PNG
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
        0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00,
        0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0xf8, 0xff, 0xff, 0xff, 0x7f, 0x00, 0x09, 0xfb, 0x03, 0xfd,
        0x05, 0x43, 0x45, 0xca, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    b.doc["images"] = json::array({{{"uri", "data:image/png;base64," + test::base64(std::vector<unsigned char>(std::begin(kPng), std::end(kPng)))}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    json info = {{"index", 0}};
    if (!transform.is_null()) {
        info["extensions"] = {{"KHR_texture_transform", transform}};
        b.use("KHR_texture_transform");
    }
    b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = info;
}

TEST(GltfFeatures, UnlitRequiredIsAcceptedAndTurnsLightingOff) {
    TempDir dir;
    GltfBuilder b = featureTriangle({{"extensions", {{"KHR_materials_unlit", json::object()}}}});
    b.use("KHR_materials_unlit", true);
    const Scene s = loadScene(b.writeGltf(dir, "unlit"));
    const DrawItem& d = s.draws.at(0);
    const ResolvedDraw r = resolveDraw(s, d);
    EXPECT_TRUE(r.material->unlit);
    EXPECT_FALSE(r.lighting);       // the draw's GL_LIGHTING
    EXPECT_TRUE(s.gl.lighting);     // the scene's stays on: only this material's draws are unlit
    // The vertex colour GL shows with lighting off: COLOR_0 x baseColorFactor (glTF's unlit base colour).
    EXPECT_EQ(s.primitives.at(size_t(d.primitive)).vertices[0].color, glm::vec4(0.5f * 0.8f, 0.25f * 0.6f, 1.0f * 0.4f, 1));
    for (const std::string& w : s.warnings) EXPECT_EQ(w.find("KHR_materials_unlit"), std::string::npos) << w;
}

TEST(GltfFeatures, OtherRequiredExtensionsAreStillRefusedByName) {
    TempDir dir;
    GltfBuilder b = featureTriangle({{"extensions", {{"KHR_materials_unlit", json::object()}}}});
    b.use("KHR_materials_unlit", true);
    b.use("EXT_meshopt_compression", true);
    test::expectRefused(b.writeGltf(dir, "meshopt"), "\"EXT_meshopt_compression\" is not implemented by lampa");
}

TEST(GltfFeatures, AlphaModesAreRead) {
    TempDir dir;
    {
        const Scene s = loadScene(featureTriangle({{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}}).writeGltf(dir, "mask"));
        EXPECT_EQ(s.materials[0].alphaMode, AlphaMode::Mask);
        EXPECT_FLOAT_EQ(s.materials[0].alphaCutoff, 0.3f);
    }
    {
        const Scene s = loadScene(featureTriangle({{"alphaMode", "MASK"}}).writeGltf(dir, "mask_default"));
        EXPECT_FLOAT_EQ(s.materials[0].alphaCutoff, 0.5f);  // glTF's default cutoff
    }
    EXPECT_EQ(loadScene(featureTriangle({{"alphaMode", "BLEND"}}).writeGltf(dir, "blend")).materials[0].alphaMode,
              AlphaMode::Blend);
    EXPECT_EQ(loadScene(featureTriangle(json::object()).writeGltf(dir, "opaque")).materials[0].alphaMode, AlphaMode::Opaque);
}

TEST(GltfFeatures, UnusedAttributeSetsAreIgnoredSilently) {
    TempDir dir;
    GltfBuilder b = featureTriangle(json::object());
    addTexture(b);
    const Scene s = loadScene(b.writeGltf(dir, "sets"));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    EXPECT_EQ(s.primitives[0].vertices[1].uv, glm::vec2(1, 0));  // TEXCOORD_0, not TEXCOORD_1
}

TEST(GltfFeatures, TextureTransformIsTheGlTextureMatrix) {
    TempDir dir;
    GltfBuilder b = featureTriangle(json::object());
    const double pi = 3.14159265358979323846;
    addTexture(b, {{"offset", {0.5, 0.25}}, {"rotation", pi / 2}, {"scale", {2.0, 3.0}}});
    const Scene s = loadScene(b.writeGltf(dir, "xf"));
    for (const std::string& w : s.warnings) EXPECT_EQ(w.find("KHR_texture_transform"), std::string::npos) << w;
    ASSERT_TRUE(s.materials[0].textureMatrix.has_value());
    const glm::mat4& m = *s.materials[0].textureMatrix;
    // glTF: uv' = T R S uv, R = [cos sin; -sin cos]. For rotation pi/2, scale (2,3), offset (0.5,0.25):
    // (1,0) -> S (2,0) -> R (0,-2) -> T (0.5,-1.75); (0,1) -> (0,3) -> (3,0) -> (3.5,0.25).
    const glm::vec4 a = m * glm::vec4(1, 0, 0, 1), c = m * glm::vec4(0, 1, 0, 1);
    EXPECT_NEAR(a.x, 0.5f, 1e-6f);
    EXPECT_NEAR(a.y, -1.75f, 1e-6f);
    EXPECT_NEAR(c.x, 3.5f, 1e-6f);
    EXPECT_NEAR(c.y, 0.25f, 1e-6f);
    EXPECT_EQ(a.z, 0.0f);
    EXPECT_EQ(a.w, 1.0f);
    // Only a textured draw carries it.
    EXPECT_TRUE(resolveDraw(s, s.draws[0]).textureMatrix.has_value());
}

TEST(GltfFeatures, TextureTransformTexCoordPicksTheSet) {
    TempDir dir;
    GltfBuilder b = featureTriangle(json::object());
    addTexture(b, {{"texCoord", 1}});
    const Scene s = loadScene(b.writeGltf(dir, "set1"));
    EXPECT_FALSE(s.materials[0].textureMatrix.has_value());  // the identity: no texture matrix (as Mesa)
    EXPECT_EQ(s.materials[0].texture, 0);
    EXPECT_EQ(s.primitives[0].vertices[1].uv, glm::vec2(0.75f, 0.5f));  // TEXCOORD_1
}

TEST(GltfFeatures, MalformedTextureTransformIsRefusedNamingTheProperty) {
    TempDir dir;
    GltfBuilder b = featureTriangle(json::object());
    addTexture(b, {{"scale", {1.0}}});
    test::expectRefused(b.writeGltf(dir, "bad"),
                        "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform.scale");
}

// ---- draw order ----------------------------------------------------------------------------------------

TEST(GltfFeatures, BlendDrawsComeLastBackToFrontTiesInSceneOrder) {
    Material opaque, blend;
    blend.alphaMode = AlphaMode::Blend;
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 0.5f), opaque);
    s.materials.push_back(blend);
    Primitive p = s.primitives[0];
    p.material = 1;
    s.primitives.push_back(p);
    auto draw = [&](int prim, float z) {
        DrawItem d;
        d.primitive = prim;
        d.world = glm::translate(glm::mat4(1), glm::vec3(0, 0, z));
        s.draws.push_back(d);
    };
    s.draws.clear();
    draw(1, 0.5f);   // 0: blend, nearest
    draw(0, 0.0f);   // 1: opaque
    draw(1, -2.0f);  // 2: blend, farthest
    draw(1, 0.0f);   // 3: blend, middle
    draw(0, -1.0f);  // 4: opaque
    draw(1, 0.0f);   // 5: blend, middle (tie with 3: scene order)
    const glm::mat4 view = glm::translate(glm::mat4(1), glm::vec3(0, 0, -3));  // eye at z = 3
    EXPECT_EQ(drawOrder(s, view), (std::vector<size_t>{1, 4, 2, 3, 5, 0}));
}

// ---- pixel probes from the GL equation ------------------------------------------------------------------

struct Renders {
    Image lampa, reference;
};

Renders renderBoth(const Scene& scene, int w = 32, int h = 32) {
    vk::HeadlessRenderer r(scene, {.validation = true});
    const ViewSetup view = viewSetup(scene.cameras.at(0), w, h);
    const FrameSettings frame{.width = w, .height = h, .background = {0, 0, 0, 1}};
    Renders out{r.render(view, frame), {}};
    EXPECT_EQ(r.validationMessageCount(), 0) << "Vulkan validation messages";
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    out.reference = ref.render(scene, view, frame, reference::ClipConvention::Vulkan);
    return out;
}

// A bright light that an unlit draw must ignore.
void brightLight(Scene& s) {
    GlLight& l = s.gl.lights[0];
    l = GlState::defaultLight(0);
    l.enabled = true;
    l.position = {0, 0, 1, 0};
    l.ambient = {1, 1, 1, 1};
}

Material unlitMaterial(glm::vec4 diffuse = {0.8f, 0.8f, 0.8f, 1}) {
    Material m;
    m.unlit = true;
    m.gl.front.diffuse = m.gl.back.diffuse = diffuse;
    return m;
}

// U1: an unlit draw's colour is its vertex colour (COLOR_0 x baseColorFactor), whatever the lights say.
TEST(GltfFeatures, UnlitPixelIsTheVertexColour) {
    const glm::vec4 c(0.5f * 0.8f, 0.25f * 0.6f, 1.0f * 0.4f, 1);
    Scene s = test::singleSurfaceScene(test::squareGrid(2, 1.0f, c), unlitMaterial());
    brightLight(s);
    const Renders r = renderBoth(s);
    const glm::ivec4 expected(test::toByte(c.r), test::toByte(c.g), test::toByte(c.b), 255);
    EXPECT_EQ(test::centre(r.lampa), expected);
    EXPECT_EQ(test::centre(r.reference), expected);
    // The same material lit is another colour (the probe would notice lighting left on).
    s.materials[0].unlit = false;
    EXPECT_NE(test::centre(renderBoth(s).lampa), expected);
}

// A2: glAlphaFunc(GL_GEQUAL, cutoff): alpha >= cutoff is drawn, below it discarded (background shows).
glm::ivec4 maskProbe(float alpha, float cutoff, bool lampaSide) {
    Material m = unlitMaterial();
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = cutoff;
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f, {1, 0.5f, 0, alpha}), m);
    const Renders r = renderBoth(s);
    const glm::ivec4 l = test::centre(r.lampa), g = test::centre(r.reference);
    EXPECT_EQ(l, g) << "alpha " << alpha << " cutoff " << cutoff << ": lampa and the reference disagree";
    return lampaSide ? l : g;
}

TEST(GltfFeatures, MaskKeepsAlphaAtOrAboveTheCutoff) {
    const glm::ivec4 background(0, 0, 0, 255);
    EXPECT_EQ(maskProbe(0.5f, 0.5f, true), glm::ivec4(255, 128, 0, 128));  // equal: kept (GEQUAL)
    EXPECT_EQ(maskProbe(0.8f, 0.5f, true), glm::ivec4(255, 128, 0, 204));
    EXPECT_EQ(maskProbe(0.3f, 0.5f, true), background);
    EXPECT_EQ(maskProbe(0.5f, 0.52f, true), background);  // 8 bits: 128 < 133
    EXPECT_EQ(maskProbe(1.0f, 1.0f, true), glm::ivec4(255, 128, 0, 255));
    // llvmpipe tests an RGBA8 buffer's alpha in 8 bits (lp_build_alpha_test): 0.499 and 0.4995 are both
    // 127, so the fragment is kept although 0.499 < 0.4995 as floats. lampa does the same.
    EXPECT_EQ(maskProbe(0.499f, 0.4995f, true), glm::ivec4(255, 128, 0, 127));
}

// A cutoff above 1 (glTF allows any cutoff >= 0): Mesa hands llvmpipe the unclamped reference
// (st_atom_depth.c, Color.AlphaRefUnclamped). In 8 bits both sides are clamped (255 >= 255: kept); in a float
// buffer 1.0 >= 1.5 fails: discarded. lampa's two paths do the same.
TEST(GltfFeatures, MaskCutoffAboveOneIsClampedIn8BitsOnly) {
    Material m = unlitMaterial();
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = 1.5f;
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f, {1, 0.5f, 0, 1}), m);
    EXPECT_EQ(test::centre(renderBoth(s).lampa), glm::ivec4(255, 128, 0, 255));
    vk::HeadlessRenderer r(s, {.validation = true});
    const ViewSetup view = viewSetup(s.cameras.at(0), 32, 32);
    const FrameSettings frame{.width = 32, .height = 32, .background = {0, 0, 0, 1}};
    const ImageF lampaF = r.renderFloat(view, frame);
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    const ImageF refF = ref.renderFloat(s, view, frame, reference::ClipConvention::Vulkan);
    const size_t c = (size_t(16) * 32 + 16) * 4;
    EXPECT_EQ(refF.rgba.at(c), 0.0f) << "the reference kept the fragment";
    EXPECT_EQ(lampaF.rgba.at(c), refF.rgba.at(c));
    EXPECT_EQ(r.validationMessageCount(), 0);
}

// A3: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) over an opaque draw: C = Cs*As + Cd*(1 - As). With
// As = 0.4 = 102/255, red over blue: R = 255*102/255 = 102, B = 255*153/255 = 153 exactly in 8 bits.
TEST(GltfFeatures, BlendIsSourceAlphaOverTheOpaqueDraw) {
    Material back = unlitMaterial(), front = unlitMaterial();
    front.alphaMode = AlphaMode::Blend;
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f, {0, 0, 1, 1}), back);
    s.materials.push_back(front);
    Primitive p = test::squareGrid(1, 0.6f, {1, 0, 0, 0.4f});
    p.material = 1;
    s.primitives.push_back(p);
    // The blended square is listed first and nearer: it must still be drawn after the opaque one.
    DrawItem d;
    d.primitive = 1;
    d.world = glm::translate(glm::mat4(1), glm::vec3(0, 0, 0.5f));
    s.draws.insert(s.draws.begin(), d);
    const Renders r = renderBoth(s);
    const glm::ivec4 l = test::centre(r.lampa), g = test::centre(r.reference);
    EXPECT_EQ(glm::ivec3(l), glm::ivec3(102, 0, 153));
    EXPECT_EQ(l, g);
    EXPECT_EQ(test::pixelAt(r.lampa, 5, 16), glm::ivec4(0, 0, 255, 255));  // outside it: the opaque square
}

}  // namespace
}  // namespace lampa
