// The reference renderer against the GL equation worked by hand, its two backends against each other, and
// its two clip conventions against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "image/image_compare.h"
#include "reference/reference_renderer.h"
#include "test_reference_support.h"
#include "test_support.h"

namespace lampa {
namespace {

using reference::ClipConvention;
using reference::GlBackend;
using reference::ReferenceRenderer;

FrameSettings settings(int w, int h) { return FrameSettings{.width = w, .height = h, .background = {0, 0, 0, 1}}; }

// Bounding box of pixels whose red channel is set, top row first.
struct Box {
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
};
Box redBox(const Image& img) {
    Box b;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (img.pixel(x, y)[0]) {
                b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
                b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
            }
    return b;
}

TEST(Reference, WorkedExampleGivesTheHandComputedColourOnBothBackends) {
    // ambient (0,0,30)*(0.5,0.4,1) + diffuse N.L=1 * (100*0.2, 0, 200*0.15) + specular N.H=1 * (20,30,50)
    // = (40, 30, 110) / 255, alpha = material diffuse alpha 1.
    const Scene scene = test::workedExampleScene();
    const ViewSetup view = viewSetup(scene.cameras[0], 64, 64);
    for (GlBackend backend : {GlBackend::OSMesa, GlBackend::Egl}) {
        ReferenceRenderer r(backend);
        const Image img = r.render(scene, view, settings(64, 64));
        for (const auto& [x, y] : {std::pair{32, 32}, {28, 30}, {36, 35}}) {
            const uint8_t* p = img.pixel(x, y);
            EXPECT_NEAR(p[0], 40, 1) << r.info().backend;
            EXPECT_NEAR(p[1], 30, 1) << r.info().backend;
            EXPECT_NEAR(p[2], 110, 1) << r.info().backend;
            EXPECT_EQ(p[3], 255) << r.info().backend;
        }
        // The corner is outside the quad: the background.
        EXPECT_EQ(std::memcmp(img.pixel(0, 0), "\0\0\0\xff", 4), 0);
    }
}

TEST(Reference, ReportsLlvmpipeCompatibilityContext) {
    for (GlBackend backend : {GlBackend::OSMesa, GlBackend::Egl}) {
        ReferenceRenderer r(backend);
        EXPECT_NE(r.info().glRenderer.find("llvmpipe"), std::string::npos) << r.info().glRenderer;
        EXPECT_NE(r.info().glVersion.find("Compatibility Profile"), std::string::npos) << r.info().glVersion;
        EXPECT_EQ(r.rendererText(ClipConvention::Vulkan),
                  std::string("lampa reference (") + reference::toString(backend) + ", convention vulkan)");
    }
}

TEST(Reference, BothConventionsComeBackTopRowFirstInTheSameOrientation) {
    const Scene scene = test::asymmetricScene();  // red upper-left, green lower-right
    const ViewSetup view = viewSetup(scene.cameras[0], 64, 48);
    for (GlBackend backend : {GlBackend::OSMesa, GlBackend::Egl}) {
        ReferenceRenderer r(backend);
        for (ClipConvention c : {ClipConvention::Gl, ClipConvention::Vulkan}) {
            const Image img = r.render(scene, view, settings(64, 48), c);
            EXPECT_EQ(img.pixel(10, 8)[0], 255) << r.rendererText(c);  // upper-left: red
            EXPECT_EQ(img.pixel(10, 8)[1], 0) << r.rendererText(c);
            EXPECT_EQ(img.pixel(54, 40)[1], 255) << r.rendererText(c);  // lower-right: green
            EXPECT_EQ(img.pixel(54, 40)[0], 0) << r.rendererText(c);
            EXPECT_EQ(img.pixel(54, 8)[0] | img.pixel(54, 8)[1], 0) << r.rendererText(c);  // upper-right: empty
        }
    }
}

TEST(Reference, ConventionsDifferOnlyInEdgeTies) {
    // A square whose edges run exactly through pixel centres (NDC +-16.5/32 at 64 pixels): every edge pixel
    // is a tie. GL's rule takes the bottom row, Vulkan's top-left rule the top row; columns agree (left).
    Scene scene = test::asymmetricScene();
    scene.primitives.clear();
    scene.draws.clear();
    test::addTriangles(scene, test::square(16.5f / 32.0f), {0, 0, 1}, -1);
    const ViewSetup view = viewSetup(scene.cameras[0], 64, 64);
    for (GlBackend backend : {GlBackend::OSMesa, GlBackend::Egl}) {
        ReferenceRenderer r(backend);
        const Image gl = r.render(scene, view, settings(64, 64), ClipConvention::Gl);
        const Image vk = r.render(scene, view, settings(64, 64), ClipConvention::Vulkan);
        const Box bg = redBox(gl), bv = redBox(vk);
        EXPECT_EQ(bg.x0, 15);
        EXPECT_EQ(bg.x1, 47);
        EXPECT_EQ(bv.x0, 15);
        EXPECT_EQ(bv.x1, 47);
        EXPECT_EQ(bg.y0, 16) << "gl: the top edge's ties are left out";
        EXPECT_EQ(bg.y1, 48) << "gl: the bottom edge's ties are drawn";
        EXPECT_EQ(bv.y0, 15) << "vulkan: the top edge's ties are drawn";
        EXPECT_EQ(bv.y1, 47);
        const ImageDiff d = compareImages(gl, vk);
        EXPECT_EQ(d.differing, 2u * 33u);  // rows 15 and 48, 33 pixels each
    }
}

// Every pixel where the two conventions differ lies on an edge: a 4-neighbour differs in colour.
bool onEdge(const Image& img, int x, int y) {
    const uint8_t* p = img.pixel(x, y);
    const int nx[] = {x - 1, x + 1, x, x}, ny[] = {y, y, y - 1, y + 1};
    for (int i = 0; i < 4; ++i) {
        if (nx[i] < 0 || ny[i] < 0 || nx[i] >= img.width || ny[i] >= img.height) return true;
        if (std::memcmp(p, img.pixel(nx[i], ny[i]), 4) != 0) return true;
    }
    return false;
}

TEST(Reference, ConventionsAgreeAwayFromEdgesOnALitScene) {
    Scene scene = test::workedExampleScene();
    scene.gl.lights[0].position = {0.3f, 0.5f, 2.0f, 1.0f};  // positional: colour varies over the quad
    scene.gl.lights[0].quadraticAttenuation = 0.05f;
    scene.gl.normalize = true;
    scene.cameras[0].world = glm::rotate(glm::mat4(1), 0.3f, glm::vec3(0, 1, 0)) * scene.cameras[0].world;
    const ViewSetup view = viewSetup(scene.cameras[0], 96, 80);
    ReferenceRenderer r(GlBackend::OSMesa);
    const Image gl = r.render(scene, view, settings(96, 80), ClipConvention::Gl);
    const Image vk = r.render(scene, view, settings(96, 80), ClipConvention::Vulkan);
    size_t interiorDiffs = 0, lit = 0;
    for (int y = 0; y < gl.height; ++y)
        for (int x = 0; x < gl.width; ++x) {
            lit += gl.pixel(x, y)[2] != 0;
            if (std::memcmp(gl.pixel(x, y), vk.pixel(x, y), 4) != 0 && !onEdge(gl, x, y) && !onEdge(vk, x, y))
                ++interiorDiffs;
        }
    EXPECT_GT(lit, 1000u);
    // Lighting is done in eye space, untouched by the clip convention; interpolation is per pixel centre,
    // which both conventions place identically.
    EXPECT_EQ(interiorDiffs, 0u);
}

TEST(Reference, OsMesaAndEglAgreeBitForBit) {
    Scene scene = test::workedExampleScene();
    scene.gl.lights[0].position = {0.3f, 0.5f, 2.0f, 1.0f};
    scene.gl.lights[0].spotCutoff = 40;
    scene.gl.lights[0].spotExponent = 8;
    scene.gl.lights[0].spotDirection = {-0.1f, -0.2f, -1.0f};
    scene.gl.lights[0].linearAttenuation = 0.2f;
    scene.cameras[0].world = glm::rotate(glm::mat4(1), 0.25f, glm::vec3(1, 0, 0)) * scene.cameras[0].world;
    const ViewSetup view = viewSetup(scene.cameras[0], 80, 64);
    for (ClipConvention c : {ClipConvention::Gl, ClipConvention::Vulkan}) {
        // Fresh contexts: the first float frame of each backend is bit-identical.
        ReferenceRenderer osmesa(GlBackend::OSMesa), egl(GlBackend::Egl);
        const ImageF fo = osmesa.renderFloat(scene, view, settings(80, 64), c);
        const ImageF fe = egl.renderFloat(scene, view, settings(80, 64), c);
        const FloatDiff f = compareFloatImages(fo, fe);
        EXPECT_EQ(f.identical, f.pixels) << reference::toString(c) << " max ULP " << f.maxUlp;
        // RGBA8 agrees on every frame.
        for (int frame = 0; frame < 2; ++frame)
            EXPECT_EQ(compareImages(osmesa.render(scene, view, settings(80, 64), c),
                                    egl.render(scene, view, settings(80, 64), c))
                          .differing,
                      0u)
                << reference::toString(c) << " frame " << frame;
        // EGL is frame-stable in float; OSMesa's later frames drift by a few ULP on this spot-lit quad
        // (measured 2778 of 5120 pixels identical, max 5 ULP; docs/exactness.md, "Backends"). Pinned.
        const FloatDiff eglAgain = compareFloatImages(fe, egl.renderFloat(scene, view, settings(80, 64), c));
        EXPECT_EQ(eglAgain.identical, eglAgain.pixels);
        const FloatDiff osAgain = compareFloatImages(fo, osmesa.renderFloat(scene, view, settings(80, 64), c));
        EXPECT_GE(osAgain.identical, 2700u);
        EXPECT_LE(osAgain.maxUlp, 8u);
    }
}

TEST(Reference, FloatTargetMatchesTheByteTargetAfterRounding) {
    const Scene scene = test::workedExampleScene();
    const ViewSetup view = viewSetup(scene.cameras[0], 64, 64);
    ReferenceRenderer r(GlBackend::OSMesa);
    const ImageF f = r.renderFloat(scene, view, settings(64, 64));
    const Image b = r.render(scene, view, settings(64, 64));
    const size_t i = (size_t(32) * 64 + 32) * 4;
    EXPECT_NEAR(f.rgba[i + 0], 40.0f / 255.0f, 0.5f / 255.0f);
    EXPECT_NEAR(f.rgba[i + 1], 30.0f / 255.0f, 0.5f / 255.0f);
    EXPECT_NEAR(f.rgba[i + 2], 110.0f / 255.0f, 0.5f / 255.0f);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(int(std::lround(f.rgba[i + c] * 255.0f)), b.rgba[i + c]);
}

// GL's equation for one positional, attenuated light with an infinite viewer (gl-semantics.md), in double.
glm::dvec3 positionalColour(const Scene& s, const ViewSetup& view, const Vertex& v) {
    const GlLight& l = s.gl.lights[0];
    const GlMaterialFace& m = s.materials[0].gl.front;
    const glm::dvec3 eyePos = glm::dvec3(glm::dmat4(view.view) * glm::dvec4(v.position, 1.0));
    const glm::dvec3 n = glm::normalize(glm::dmat3(view.view) * glm::dvec3(v.normal));
    const glm::dvec3 lightEye = glm::dvec3(glm::dmat4(view.view) * glm::dvec4(l.position));
    glm::dvec3 vp = lightEye - eyePos;
    const double d = glm::length(vp);
    vp /= d;
    const double att = 1.0 / (l.constantAttenuation + l.linearAttenuation * d + l.quadraticAttenuation * d * d);
    const double ndotl = std::max(0.0, glm::dot(n, vp));
    const glm::dvec3 h = glm::normalize(vp + glm::dvec3(0, 0, 1));
    const double spec = ndotl > 0 ? std::pow(std::max(0.0, glm::dot(n, h)), double(m.shininess)) : 0.0;
    const glm::dvec3 c = glm::dvec3(m.emission) + glm::dvec3(s.gl.lightModel.ambient) * glm::dvec3(m.ambient) +
                         att * (glm::dvec3(l.ambient) * glm::dvec3(m.ambient) +
                                ndotl * glm::dvec3(l.diffuse) * glm::dvec3(m.diffuse) +
                                spec * glm::dvec3(l.specular) * glm::dvec3(m.specular));
    return glm::clamp(c, 0.0, 1.0);
}

TEST(Reference, VertexDumpGivesGlsPerVertexColours) {
    Scene scene = test::workedExampleScene();
    scene.primitives[0] = test::squareGrid(4, 1.0f);
    scene.primitives[0].material = 0;
    scene.gl.lights[0].position = {0.4f, -0.3f, 1.5f, 1.0f};
    scene.gl.lights[0].linearAttenuation = 0.3f;
    scene.gl.lights[0].diffuse = {0.9f, 0.7f, 0.5f, 1};
    const ViewSetup view = viewSetup(scene.cameras[0], 64, 64);
    ReferenceRenderer r(GlBackend::OSMesa);
    const auto colors = r.vertexColors(scene, view);
    ASSERT_EQ(colors.size(), scene.primitives[0].vertices.size());
    float spread = 0;
    for (const reference::VertexColor& c : colors) {
        const glm::dvec3 expect = positionalColour(scene, view, scene.primitives[0].vertices[c.vertex]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.color[k], expect[k], 2e-6) << "vertex " << c.vertex << " channel " << k;
        EXPECT_EQ(c.color.a, 1.0f);
        spread = std::max(spread, std::fabs(c.color.r - colors[0].color.r));
    }
    EXPECT_GT(spread, 0.05f) << "the light must vary over the grid for this test to mean anything";
}

}  // namespace
}  // namespace lampa
