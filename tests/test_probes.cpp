// Analytic probes: pixels of the Vulkan renderer against colours computed by hand from the GL lighting
// equation (gl-semantics: c = e + a_s*a_m + sum att*spot*(a_l*a_m + max(N.L,0) d_l*d_m + spec s_l*s_m)).
#include <gtest/gtest.h>

#include "test_support.h"
#include "vk/headless_renderer.h"

namespace lampa {
namespace {

using test::centre;
using test::toByte;

Image renderScene(const Scene& scene, int w = 64, int h = 64) {
    vk::HeadlessRenderer r(scene, {.validation = true});
    const Camera cam = selectCamera(scene, "");
    Image img = r.render(viewSetup(cam, w, h), {.width = w, .height = h, .background = {0, 0, 0, 1}});
    EXPECT_EQ(r.validationMessageCount(), 0) << "Vulkan validation messages";
    return img;
}

Material plain(glm::vec4 ambient, glm::vec4 diffuse, glm::vec4 specular, float shininess) {
    Material m;
    m.name = "probe";
    m.gl.front.ambient = m.gl.back.ambient = ambient;
    m.gl.front.diffuse = m.gl.back.diffuse = diffuse;
    m.gl.front.specular = m.gl.back.specular = specular;
    m.gl.front.shininess = m.gl.back.shininess = shininess;
    return m;
}

}  // namespace

// The lecture's worked example (erratum: it labels components R,B,G but computes R,G,B):
// light diffuse (100,0,200), specular (20,30,50), ambient (0,0,30) /255; material diffuse (0.2,1,0.15),
// specular (1,1,1), ambient (0.5,0.4,1); global ambient 0; surface facing a directional light along the
// view axis: diffuse (20,0,30) + specular (20,30,50) + ambient (0,0,30) = (40,30,110).
TEST(Probes, LectureWorkedExample) {
    Material m = plain({0.5f, 0.4f, 1.0f, 1}, {0.2f, 1.0f, 0.15f, 1}, {1, 1, 1, 1}, 10.0f);
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f), m);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    GlLight& l = s.gl.lights[0];
    l.enabled = true;
    l.position = {0, 0, 1, 0};  // directional, along the view axis
    l.diffuse = glm::vec4(100, 0, 200, 255) / 255.0f;
    l.specular = glm::vec4(20, 30, 50, 255) / 255.0f;
    l.ambient = glm::vec4(0, 0, 30, 255) / 255.0f;
    const Image img = renderScene(s);
    EXPECT_EQ(centre(img), glm::ivec4(40, 30, 110, 255));
}

// Same example with shininess 0: Mesa's degenerate case gives specular factor 1 for N.L > 0.
TEST(Probes, ShininessZeroIsFullSpecularWhenLit) {
    Material m = plain({0.5f, 0.4f, 1.0f, 1}, {0.2f, 1.0f, 0.15f, 1}, {1, 1, 1, 1}, 0.0f);
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f), m);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    GlLight& l = s.gl.lights[0];
    l.enabled = true;
    l.diffuse = glm::vec4(100, 0, 200, 255) / 255.0f;
    l.specular = glm::vec4(20, 30, 50, 255) / 255.0f;
    l.ambient = glm::vec4(0, 0, 30, 255) / 255.0f;
    EXPECT_EQ(centre(renderScene(s)), glm::ivec4(40, 30, 110, 255));
}

// Global ambient x material ambient + emission, and alpha = material diffuse alpha (not a sum, not 1).
TEST(Probes, SceneColourAndAlpha) {
    Material m = plain({0.5f, 0.25f, 1.0f, 1}, {0.8f, 0.8f, 0.8f, 0.6f}, {0, 0, 0, 1}, 0.0f);
    m.gl.front.emission = {0.1f, 0.2f, 0.0f, 1};
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f), m);
    s.gl.lightModel.ambient = {0.4f, 0.4f, 0.4f, 1};
    const glm::ivec4 px = centre(renderScene(s));  // no light enabled
    EXPECT_EQ(px, glm::ivec4(toByte(0.1f + 0.4f * 0.5f), toByte(0.2f + 0.4f * 0.25f), toByte(0.4f), toByte(0.6f)));
}

// Positional light straight in front at distance 2 with linear attenuation: 1/(k0 + k1 d + k2 d^2).
TEST(Probes, DistanceAttenuation) {
    Material m = plain({0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1}, 0.0f);
    Scene s = test::singleSurfaceScene(test::squareGrid(16, 1.0f), m);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    GlLight& l = s.gl.lights[0];
    l.enabled = true;
    l.position = {0, 0, 2, 1};
    l.constantAttenuation = 1.0f;
    l.linearAttenuation = 0.5f;
    l.quadraticAttenuation = 0.25f;
    const float att = 1.0f / (1.0f + 0.5f * 2.0f + 0.25f * 4.0f);  // N.L = 1 at the centre vertex
    const glm::ivec4 px = centre(renderScene(s, 65, 65));
    EXPECT_EQ(px, glm::ivec4(toByte(att), toByte(att), toByte(att), 255));
}

// A spotlight aimed away from the surface contributes nothing (strict cutoff), not even its ambient;
// aimed at it, the centre gets pow(cos, exponent) = 1.
TEST(Probes, SpotCutoffRemovesAllTermsOfTheLight) {
    Material m = plain({1, 1, 1, 1}, {1, 1, 1, 1}, {0, 0, 0, 1}, 0.0f);
    Scene s = test::singleSurfaceScene(test::squareGrid(16, 1.0f), m);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    GlLight& l = s.gl.lights[0];
    l.enabled = true;
    l.position = {0, 0, 2, 1};
    l.ambient = {0.25f, 0.25f, 0.25f, 1};
    l.diffuse = {0.5f, 0.5f, 0.5f, 1};
    l.spotCutoff = 20.0f;
    l.spotExponent = 8.0f;
    l.spotDirection = {0, 0, 1};  // away from the surface
    EXPECT_EQ(centre(renderScene(s, 65, 65)), glm::ivec4(0, 0, 0, 255));
    s.gl.lights[0].spotDirection = {0, 0, -1};  // at the surface: spot factor 1 at the centre
    EXPECT_EQ(centre(renderScene(s, 65, 65)), glm::ivec4(191, 191, 191, 255));
}

// Specular is 0 on a surface facing away from the light, even with shininess 0.
TEST(Probes, NoSpecularWhenFacingAway) {
    Material m = plain({0, 0, 0, 1}, {0, 0, 0, 1}, {1, 1, 1, 1}, 0.0f);
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f), m);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    s.gl.lights[0].enabled = true;
    s.gl.lights[0].position = {0, 0, -1, 0};  // behind the surface
    EXPECT_EQ(centre(renderScene(s)), glm::ivec4(0, 0, 0, 255));
}

// Two-sided lighting: a surface seen from behind shows the back material lit with -N.
TEST(Probes, TwoSidedUsesBackMaterial) {
    Material m = plain({0, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 0, 1}, 0.0f);
    m.gl.back.diffuse = {0, 0, 1, 1};
    m.doubleSided = true;  // glTF: no culling, two-sided lighting
    // Turn the square around (rotate 180 degrees about y): the camera sees its back.
    glm::mat4 world(1);
    world[0][0] = -1;
    world[2][2] = -1;
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f), m, world);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    s.gl.lights[0].enabled = true;  // directional along +z (towards the camera)
    EXPECT_EQ(centre(renderScene(s)), glm::ivec4(0, 0, 255, 255));
    s.materials[0].doubleSided = false;  // culled: background
    EXPECT_EQ(centre(renderScene(s)), glm::ivec4(0, 0, 0, 255));
}

// Lighting off: the vertex colour as is.
TEST(Probes, LightingOffUsesVertexColour) {
    Material m = plain({1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}, 0.0f);
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f, {0.2f, 0.6f, 1.0f, 1.0f}), m);
    s.gl.lighting = false;
    EXPECT_EQ(centre(renderScene(s)), glm::ivec4(toByte(0.2f), toByte(0.6f), 255, 255));
}

// Colour material AMBIENT_AND_DIFFUSE tracks COLOR_0.
TEST(Probes, ColourMaterialTracksVertexColour) {
    Material m = plain({0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1}, 0.0f);
    m.gl.colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
    Scene s = test::singleSurfaceScene(test::squareGrid(1, 1.0f, {0.5f, 0.25f, 0.0f, 1.0f}), m);
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    s.gl.lights[0].enabled = true;
    EXPECT_EQ(centre(renderScene(s)), glm::ivec4(toByte(0.5f), toByte(0.25f), 0, 255));
}

}  // namespace lampa
