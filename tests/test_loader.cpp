// loadScene: conversion of valid files (geometry, hierarchy, cameras, lights, materials).
#include <glm/gtc/matrix_transform.hpp>

#include "gl/gl_mapping.h"
#include "gltf/gltf_primitive.h"
#include "loader_test_support.h"

using namespace lampa;
using namespace lampa::test;

namespace {

std::vector<glm::vec3> strip5() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}}; }

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

}  // namespace

TEST(LoaderGeometry, EveryIndexTypeGivesTheSameTriangles) {
    TempDir dir;
    const std::vector<int> types = {kU8, kU16, kU32};
    for (int type : types) {
        GltfBuilder b;
        const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
        int idx = -1;
        if (type == kU8) idx = b.indices(std::vector<uint8_t>{0, 1, 2, 2, 1, 3}, type);
        if (type == kU16) idx = b.indices(std::vector<uint16_t>{0, 1, 2, 2, 1, 3}, type);
        if (type == kU32) idx = b.indices(std::vector<uint32_t>{0, 1, 2, 2, 1, 3}, type);
        b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}})}}}, {"indices", idx}})}})});
        const Scene s = loadScene(b.writeGltf(dir, "idx" + std::to_string(type)));
        ASSERT_EQ(s.primitives.size(), 1u) << type;
        EXPECT_EQ(s.primitives[0].indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3})) << type;
        EXPECT_EQ(s.primitives[0].vertices.size(), 4u);
    }
}

TEST(LoaderGeometry, TriangulateKeepsGlOrderWithProvokingVertexLast) {
    // GL 2.1 table 2.12: strip triangle i has provoking vertex i+2, fan triangle i has i+2.
    EXPECT_EQ(gltf::triangulate(5, 5), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
    EXPECT_EQ(gltf::triangulate(6, 5), (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    EXPECT_EQ(gltf::triangulate(4, 7), (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_TRUE(gltf::triangulate(5, 2).empty());
}

// glTF's POINTS (0), LINES (1), LINE_LOOP (2), LINE_STRIP (3) as GL draws them (GL 2.1 section 2.6.1): each
// point; segments in pairs, a trailing vertex dropped; one strip; a loop closed back to its first vertex (a strip
// of LINE_LOOP keeps GL's stipple counter and closing-segment provoking vertex; split into a list it would not).
TEST(LoaderGeometry, PointAndLineModesKeepGlsSequence) {
    EXPECT_EQ(gltf::lineTopology(0), Topology::Points);
    EXPECT_EQ(gltf::lineTopology(1), Topology::Lines);
    EXPECT_EQ(gltf::lineTopology(2), Topology::LineStrip);
    EXPECT_EQ(gltf::lineTopology(3), Topology::LineStrip);
    EXPECT_EQ(gltf::lineOrder(0, 3), (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(gltf::lineOrder(1, 5), (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(gltf::lineOrder(2, 3), (std::vector<uint32_t>{0, 1, 2, 0}));
    EXPECT_EQ(gltf::lineOrder(3, 3), (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(gltf::lineOrder(2, 1).empty());
    EXPECT_TRUE(gltf::lineOrder(3, 1).empty());
}

TEST(LoaderGeometry, StripAndFanFilesConvertThroughTheirIndices) {
    TempDir dir;
    for (int mode : {5, 6}) {
        GltfBuilder b;
        const int pos = b.positions(strip5());
        const int nrm = b.vec3s(std::vector<glm::vec3>(5, glm::vec3(0, 0, 1)));
        // Indices reversed, so the output shows the index values went through the mode's order.
        const int idx = b.indices(std::vector<uint16_t>{4, 3, 2, 1, 0}, kU16);
        b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}, {"mode", mode}})}})});
        const Scene s = loadScene(b.writeGltf(dir, "mode" + std::to_string(mode)));
        ASSERT_EQ(s.primitives.size(), 1u);
        const std::vector<uint32_t> expected = mode == 5 ? std::vector<uint32_t>{4, 3, 2, 2, 3, 1, 2, 1, 0}
                                                         : std::vector<uint32_t>{4, 3, 2, 4, 2, 1, 4, 1, 0};
        EXPECT_EQ(s.primitives[0].indices, expected) << "mode " << mode;
    }
}

TEST(LoaderGeometry, NonIndexedDrawGetsSequentialIndices) {
    TempDir dir;
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}});
    b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", b.vec3s(std::vector<glm::vec3>(6, {0, 0, 1}))}}}})}})});
    const Scene s = loadScene(b.writeGltf(dir, "noidx"));
    EXPECT_EQ(s.primitives.at(0).indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(LoaderGeometry, MissingNormalsBecomeFlatFaceNormals) {
    TempDir dir;
    GltfBuilder b;
    // Two triangles sharing an edge, one in z = 0 (CCW from +z), one in x = 0 (CCW from +x).
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    const int idx = b.indices(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kU16);
    b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}})}})});
    const Scene s = loadScene(b.writeGltf(dir, "flat"));
    const Primitive& p = s.primitives.at(0);
    ASSERT_EQ(p.vertices.size(), 6u);  // un-shared: three per triangle
    EXPECT_EQ(p.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    for (int i = 0; i < 3; ++i) expectNear(p.vertices[size_t(i)].normal, {0, 0, 1});
    for (int i = 3; i < 6; ++i) expectNear(p.vertices[size_t(i)].normal, {1, 0, 0});
    expectNear(p.vertices[5].position, {0, 0, 1});  // order kept: the provoking vertex stays last
}

TEST(LoaderGeometry, EmbeddedAndBinaryVariantsEqualTheExternalOne) {
    TempDir dir;
    GltfBuilder b;
    b.scene({b.node({{"mesh", b.triangleMesh()}, {"translation", {1, 2, 3}}})});
    const Scene a = loadScene(b.writeGltf(dir, "ext"));
    const Scene e = loadScene(b.writeEmbedded(dir, "emb"));
    const Scene g = loadScene(b.writeGlb(dir, "bin"));
    for (const Scene* s : {&e, &g}) {
        ASSERT_EQ(s->primitives.size(), 1u);
        ASSERT_EQ(s->primitives[0].vertices.size(), a.primitives[0].vertices.size());
        for (size_t i = 0; i < a.primitives[0].vertices.size(); ++i)
            EXPECT_EQ(s->primitives[0].vertices[i].position, a.primitives[0].vertices[i].position);
        EXPECT_EQ(s->draws.at(0).world, a.draws.at(0).world);
    }
    expectNear(a.boundsMin, {1, 2, 3});
    expectNear(a.boundsMax, {2, 3, 3});
}

TEST(LoaderGeometry, SparseAccessorIsApplied) {
    TempDir dir;
    GltfBuilder b;
    const std::vector<glm::vec3> base = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const int pv = b.view(base.data(), sizeof(glm::vec3) * 3, 34962);
    const std::vector<uint16_t> si = {2, 0};  // padded to 4 bytes by view()
    const int iv = b.view(si.data(), 4);
    const std::vector<glm::vec3> sv = {{0, 5, 0}};
    const int vv = b.view(sv.data(), sizeof(glm::vec3));
    const int acc = b.accessor({{"bufferView", pv}, {"componentType", kF32}, {"count", 3}, {"type", "VEC3"},
                                {"min", {0, 0, 0}}, {"max", {1, 5, 0}},
                                {"sparse", {{"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", kU16}}},
                                            {"values", {{"bufferView", vv}}}}}});
    b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", acc}}}})}})});
    const Scene s = loadScene(b.writeGltf(dir, "sparse"));
    expectNear(s.primitives.at(0).vertices[2].position, {0, 5, 0});
    expectNear(s.primitives.at(0).vertices[1].position, {1, 0, 0});
}

// LINES (issue 19): drawn, the three positions as one segment and a dropped vertex, with a warning; the
// triangle mesh beside it as before.
TEST(LoaderGeometry, LinesAreDrawnAndAnOddVertexIsDroppedWithAWarning) {
    TempDir dir;
    GltfBuilder b;
    b.scene({b.node({{"mesh", b.triangleMesh({{"mode", 1}})}}), b.node({{"mesh", b.triangleMesh()}})});
    const Scene s = loadScene(b.writeGltf(dir, "lines"));
    ASSERT_EQ(s.draws.size(), 2u);
    const Primitive& lines = s.primitives.at(size_t(s.draws[0].primitive));
    EXPECT_EQ(lines.topology, Topology::Lines);
    EXPECT_EQ(lines.indices, (std::vector<uint32_t>{0, 1}));
    EXPECT_EQ(lines.vertices[0].normal, glm::vec3(0, 0, 1));  // no NORMAL: GL's initial normal, not a face's
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_NE(s.warnings[0].find("LINES indices is not a multiple of 2"), std::string::npos) << s.warnings[0];
}

TEST(LoaderNodes, MatrixAndTrsGiveTheSameWorld) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = b.triangleMesh();
    // parent: translate (1,2,3); child: rotate 90 degrees about z, scale 2.
    const float s = std::sqrt(0.5f);
    const int childTrs = b.node({{"mesh", mesh}, {"rotation", {0, 0, s, s}}, {"scale", {2, 2, 2}}});
    const int parentTrs = b.node({{"translation", {1, 2, 3}}, {"children", {childTrs}}});
    glm::mat4 m = glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(0, 0, 1)) * glm::scale(glm::mat4(1), glm::vec3(2));
    std::vector<float> cm(&m[0][0], &m[0][0] + 16);
    const int childMat = b.node({{"mesh", mesh}, {"matrix", cm}});
    const int parentMat = b.node({{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1}}, {"children", {childMat}}});
    b.scene({parentTrs, parentMat});
    const Scene sc = loadScene(b.writeGltf(dir, "trs"));
    ASSERT_EQ(sc.draws.size(), 2u);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(sc.draws[0].world[c][r], sc.draws[1].world[c][r], 1e-5f);
    // (1,0,0) -> rotated to (0,1,0), scaled to (0,2,0), translated to (1,4,3).
    expectNear(glm::vec3(sc.draws[0].world * glm::vec4(1, 0, 0, 1)), {1, 4, 3});
    EXPECT_FALSE(sc.draws[0].mirrored);
}

TEST(LoaderNodes, NegativeDeterminantIsMirrored) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = b.triangleMesh();
    b.scene({b.node({{"mesh", mesh}, {"scale", {-1, 1, 1}}}), b.node({{"mesh", mesh}, {"scale", {-1, -1, 1}}})});
    const Scene s = loadScene(b.writeGltf(dir, "mirror"));
    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_TRUE(s.draws[0].mirrored);
    EXPECT_FALSE(s.draws[1].mirrored);  // two flips: a rotation
}

TEST(LoaderNodes, SceneIndexSelectsAndOutOfRangeIsRefused) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = b.triangleMesh();
    b.scene({b.node({{"mesh", mesh}, {"name", "first"}})});
    b.doc["scenes"].push_back({{"nodes", {b.node({{"mesh", mesh}, {"name", "second"}})}}});
    const std::string path = b.writeGltf(dir, "scenes");
    EXPECT_EQ(loadScene(path).draws.at(0).nodeName, "first");
    EXPECT_EQ(loadScene(path, LoadOptions{1}).draws.at(0).nodeName, "second");
    expectRefused(path, "scenes[5]", LoadOptions{5});
}

TEST(LoaderCameras, PerspectiveAndOrthographic) {
    TempDir dir;
    GltfBuilder b;
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "persp"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 50}, {"aspectRatio", 1.5}}}},
                        {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 3}, {"znear", 0.5}, {"zfar", 9}}}}};
    b.scene({b.node({{"mesh", b.triangleMesh()}}), b.node({{"camera", 0}, {"translation", {0, 0, 5}}}),
             b.node({{"camera", 1}, {"name", "orthoNode"}})});
    const Scene s = loadScene(b.writeGltf(dir, "cams"));
    ASSERT_EQ(s.cameras.size(), 2u);
    EXPECT_EQ(s.cameras[0].name, "persp");
    EXPECT_EQ(s.cameras[0].type, Camera::Type::Perspective);
    EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.5f);
    EXPECT_FLOAT_EQ(*s.cameras[0].aspect, 1.5f);
    EXPECT_FLOAT_EQ(*s.cameras[0].zfar, 50.0f);
    expectNear(glm::vec3(s.cameras[0].world[3]), {0, 0, 5});
    EXPECT_EQ(s.cameras[1].name, "orthoNode");  // no camera name: the node's
    EXPECT_EQ(s.cameras[1].type, Camera::Type::Orthographic);
    EXPECT_FLOAT_EQ(s.cameras[1].xmag, 2);
    EXPECT_FLOAT_EQ(s.cameras[1].ymag, 3);
    EXPECT_FLOAT_EQ(*s.cameras[1].zfar, 9);
}

TEST(LoaderLights, KhrLightsAreInWorldSpace) {
    TempDir dir;
    GltfBuilder b;
    b.use("KHR_lights_punctual");
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"name", "bulb"}, {"intensity", 4}, {"color", {1, 0.5, 0.25}}},
        {{"type", "directional"}, {"intensity", 2}},
        {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}}};
    const float s = std::sqrt(0.5f);
    const int point = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 1, 0}}});
    // rotate 90 degrees about x: node -Z becomes world +Y... (0,0,-1) -> (0,1,0)
    const int sun = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}, {"rotation", {s, 0, 0, s}}, {"name", "sunNode"}});
    const int spot = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}, {"rotation", {s, 0, 0, s}}, {"name", "spotNode"}});
    const int parent = b.node({{"translation", {10, 0, 0}}, {"children", {point, sun, spot}}});
    b.scene({parent, b.node({{"mesh", b.triangleMesh()}})});
    const Scene sc = loadScene(b.writeGltf(dir, "lights"));
    ASSERT_EQ(sc.lightNames, (std::vector<std::string>{"bulb", "sunNode", "spotNode"}));
    const GlLight& p = sc.gl.lights[0];
    EXPECT_TRUE(p.enabled);
    EXPECT_EQ(p.position, glm::vec4(10, 1, 0, 1));
    EXPECT_EQ(p.diffuse, glm::vec4(1, 0.5f, 0.25f, 1));  // rule L3: colour, intensity in the attenuation
    EXPECT_FLOAT_EQ(p.quadraticAttenuation, 0.25f);
    const GlLight& d = sc.gl.lights[1];
    expectNear(glm::vec3(d.position), {0, -1, 0});  // -(world direction (0,1,0))
    EXPECT_EQ(d.position.w, 0.0f);
    EXPECT_EQ(d.diffuse, glm::vec4(2, 2, 2, 1));  // rule L2
    const GlLight& sp = sc.gl.lights[2];
    EXPECT_EQ(sp.position, glm::vec4(10, 0, 0, 1));
    expectNear(sp.spotDirection, {0, 1, 0});
    EXPECT_NEAR(sp.spotCutoff, 0.6f * 180 / 3.14159265f, 1e-3f);
    EXPECT_NEAR(std::pow(std::cos(0.4f), sp.spotExponent), 0.5f, 1e-4f);  // rule L5
    EXPECT_FALSE(sc.gl.lights[3].enabled);
}

TEST(LoaderLights, DefaultLightWhenTheFileHasNone) {
    TempDir dir;
    GltfBuilder b;
    b.scene({b.node({{"mesh", b.triangleMesh()}})});
    const Scene s = loadScene(b.writeGltf(dir, "nolight"));
    EXPECT_TRUE(s.gl.lighting);
    EXPECT_TRUE(s.gl.normalize);
    EXPECT_EQ(s.gl.lights[0], mapping::defaultSceneLight());
    EXPECT_EQ(s.gl.lights[0].position, glm::vec4(0.5f, 0.8f, 1, 0));
    EXPECT_EQ(s.gl.lights[0].diffuse, glm::vec4(1));
    for (int i = 1; i < kMaxLights; ++i) EXPECT_FALSE(s.gl.lights[size_t(i)].enabled);
    EXPECT_EQ(s.gl.lightModel.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_EQ(s.lightNames, std::vector<std::string>{"default light"});
}

TEST(LoaderLights, MoreThanEightLightsWarnAndDrop) {
    TempDir dir;
    GltfBuilder b;
    b.use("KHR_lights_punctual");
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}}});
    std::vector<int> roots = {b.node({{"mesh", b.triangleMesh()}})};
    for (int i = 0; i < 10; ++i) roots.push_back(b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}));
    b.scene(roots);
    const Scene s = loadScene(b.writeGltf(dir, "many"));
    EXPECT_EQ(s.lightNames.size(), 8u);
    for (const GlLight& l : s.gl.lights) EXPECT_TRUE(l.enabled);
    EXPECT_EQ(s.warnings.size(), 2u);
}

TEST(LoaderMaterials, DefaultMaterialIsGltfsDefaultMapped) {
    const Material m = defaultMaterial();
    EXPECT_EQ(m.gl.front.diffuse, glm::vec4(1));
    EXPECT_EQ(m.gl.front.ambient, glm::vec4(1));
    EXPECT_EQ(m.gl.front.specular, glm::vec4(0, 0, 0, 1));  // roughness 1: no highlight (rule M3)
    EXPECT_EQ(m.gl.front.emission, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(m.gl.front.shininess, 0.0f);
    EXPECT_EQ(m.gl.back, m.gl.front);
    EXPECT_EQ(m.gl.colorMaterialMode, ColorMaterialMode::None);
    EXPECT_FALSE(m.doubleSided);
}

TEST(LoaderMaterials, PbrFactorsMapByTheDocumentedRules) {
    PbrMaterialInput in;
    in.baseColorFactor = {0.5f, 0.25f, 1.0f, 0.75f};
    in.metallicFactor = 0;
    in.roughnessFactor = 0.5f;
    in.emissiveFactor = {0.1f, 0.2f, 0.3f};
    in.emissiveStrength = 2;
    const GlMaterial m = mapping::materialFromPbr(in);
    EXPECT_EQ(m.front.diffuse, in.baseColorFactor);                        // M1
    EXPECT_EQ(m.front.ambient, in.baseColorFactor);                        // M2
    expectNear(glm::vec3(m.front.specular), glm::vec3(0.04f * 0.5f));      // M3: dielectric F0 * (1 - roughness)
    EXPECT_FLOAT_EQ(m.front.shininess, 2.0f / (0.0625f) - 2.0f);           // M4: alpha = 0.25 -> 30
    expectNear(glm::vec3(m.front.emission), {0.2f, 0.4f, 0.6f});          // M5
    in.metallicFactor = 1;
    in.roughnessFactor = 0;
    const GlMaterial metal = mapping::materialFromPbr(in);
    expectNear(glm::vec3(metal.front.specular), glm::vec3(in.baseColorFactor));
    EXPECT_FLOAT_EQ(metal.front.shininess, 128);
}

TEST(LoaderMaterials, MaterialsDoubleSidedAndVertexColours) {
    TempDir dir;
    GltfBuilder b;
    b.doc["materials"] = json::array({{{"name", "red"}, {"doubleSided", true}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}}});
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const std::vector<uint8_t> rgba = {255, 255, 255, 255, 0, 255, 0, 255, 0, 0, 255, 128};
    const int cv = b.view(rgba.data(), rgba.size(), 34962);
    const int col = b.accessor({{"bufferView", cv}, {"componentType", kU8}, {"normalized", true}, {"count", 3}, {"type", "VEC4"}});
    b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}, {"COLOR_0", col}}}, {"material", 0}})}}),
             b.node({{"mesh", b.triangleMesh({{"material", 0}})}})});
    const Scene s = loadScene(b.writeGltf(dir, "colors"));
    ASSERT_EQ(s.primitives.size(), 2u);
    const Primitive& coloured = s.primitives[0];
    EXPECT_TRUE(coloured.hasColors);
    // glTF: COLOR_0 multiplies baseColorFactor; GL's colour material then tracks it.
    EXPECT_EQ(coloured.vertices[0].color, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(coloured.vertices[1].color, glm::vec4(0, 0, 0, 1));
    EXPECT_NEAR(coloured.vertices[2].color.a, 128.0f / 255.0f, 1e-6f);
    const Material& cm = s.materials.at(size_t(coloured.material));
    EXPECT_EQ(cm.gl.colorMaterialMode, ColorMaterialMode::AmbientAndDiffuse);
    EXPECT_TRUE(cm.doubleSided);
    const Primitive& plain = s.primitives[1];
    EXPECT_EQ(plain.material, 0);
    EXPECT_EQ(plain.vertices[0].color, glm::vec4(1, 0, 0, 1));  // lighting off would show baseColorFactor
    EXPECT_EQ(s.materials[0].gl.colorMaterialMode, ColorMaterialMode::None);
    EXPECT_EQ(s.materials[0].gl.front.diffuse, glm::vec4(1, 0, 0, 1));
}

TEST(LoaderQuantization, IntegerPositionsLoadOnlyWithTheExtensionRequired) {
    TempDir dir;
    for (bool required : {true, false}) {
        GltfBuilder b;
        const std::vector<int16_t> p = {0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 0};  // stride 8: each element padded
        const int v = b.view(p.data(), 24, 34962, 8);
        const int acc = b.accessor({{"bufferView", v}, {"componentType", kI16}, {"count", 3}, {"type", "VEC3"},
                                    {"min", {0, 0, 0}}, {"max", {2, 3, 0}}});
        if (required) b.use("KHR_mesh_quantization", true);
        b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", acc}}}})}})});
        const std::string path = b.writeGltf(dir, required ? "q1" : "q0");
        if (required) {
            const Scene s = loadScene(path);
            expectNear(s.primitives.at(0).vertices[1].position, {2, 0, 0});
            expectNear(s.primitives.at(0).vertices[2].position, {0, 3, 0});
        } else {
            expectRefused(path, "attributes.POSITION: accessor format not allowed");
        }
    }
}
