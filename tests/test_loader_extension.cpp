// LAMPA_fixed_function (docs/LAMPA_fixed_function.md): every field parsed, bad values refused by name.
#include "loader_test_support.h"

#include "scene/draw_rules.h"

using namespace lampa;
using namespace lampa::test;

namespace {

// A scene with one material, one spot light and the extension on scene, light and material.
GltfBuilder extensionScene(json sceneExt, json lightExt, json materialExt) {
    GltfBuilder b;
    b.use("KHR_lights_punctual");
    b.use("LAMPA_fixed_function");
    json light = {{"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}};
    if (!lightExt.is_null()) light["extensions"]["LAMPA_fixed_function"] = lightExt;
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({light});
    json mat = {{"name", "m"}, {"doubleSided", true}};
    if (!materialExt.is_null()) mat["extensions"]["LAMPA_fixed_function"] = materialExt;
    b.doc["materials"] = json::array({mat});
    const int mesh = b.triangleMesh({{"material", 0}});
    const float s = std::sqrt(0.5f);
    const int lightNode = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}},
                                  {"translation", {0, 0, 4}}, {"rotation", {0, s, 0, s}}});  // 90 deg about y
    json extra = json::object();
    if (!sceneExt.is_null()) extra["extensions"]["LAMPA_fixed_function"] = sceneExt;
    b.scene({b.node({{"mesh", mesh}}), lightNode}, extra);
    return b;
}

}  // namespace

TEST(LoaderExtension, EverySceneFieldIsParsed) {
    TempDir dir;
    const json ext = {{"lighting", false},
                      {"lightModel", {{"ambient", {0.1, 0.2, 0.3, 0.4}}, {"localViewer", true}, {"twoSide", true},
                                      {"colorControl", "SEPARATE_SPECULAR_COLOR"}}},
                      {"normalize", true}, {"rescaleNormal", true}, {"shadeModel", "FLAT"},
                      {"frontFace", "CW"}, {"cullFace", "FRONT_AND_BACK"}};
    const Scene s = loadScene(extensionScene(ext, nullptr, nullptr).writeGltf(dir, "scene"));
    EXPECT_FALSE(s.gl.lighting);
    EXPECT_EQ(s.gl.lightModel.ambient, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    EXPECT_TRUE(s.gl.lightModel.localViewer);
    EXPECT_EQ(s.gl.lightModel.twoSide, true);
    EXPECT_EQ(s.gl.lightModel.colorControl, ColorControl::SeparateSpecular);
    EXPECT_TRUE(s.gl.normalize);
    EXPECT_TRUE(s.gl.rescaleNormal);
    EXPECT_EQ(s.gl.shadeModel, ShadeModel::Flat);
    EXPECT_EQ(s.gl.frontFace, FrontFace::CW);
    EXPECT_EQ(s.gl.cullFace, CullMode::FrontAndBack);
    EXPECT_EQ(s.gl.lightModel.twoSide, true);
}

TEST(LoaderExtension, AbsentSceneFieldsTakeGlDefaultsButLightingIsOn) {
    TempDir dir;
    const Scene s = loadScene(extensionScene(json::object(), nullptr, nullptr).writeGltf(dir, "empty"));
    EXPECT_TRUE(s.gl.lighting);
    EXPECT_FALSE(s.gl.normalize);  // GL's default once the extension speaks
    EXPECT_EQ(s.gl.lightModel, GlLightModel{});
    EXPECT_FALSE(s.gl.cullFace.has_value());  // absent: glTF's doubleSided rule per material
    EXPECT_FALSE(s.gl.lightModel.twoSide.has_value());
    const Scene none = loadScene(extensionScene(nullptr, nullptr, nullptr).writeGltf(dir, "none"));
    EXPECT_TRUE(none.gl.normalize);  // rule S1 without the extension
}

TEST(LoaderExtension, EveryLightFieldIsParsed) {
    TempDir dir;
    const json ext = {{"ambient", {0.1, 0.1, 0.1, 1}}, {"diffuse", {0.5, 0.6, 0.7, 1}}, {"specular", {0.2, 0.3, 0.4, 1}},
                      {"spotCutoff", 30}, {"spotExponent", 12}, {"spotDirection", {0, -1, 0}}, {"attenuation", {0.5, 0.25, 0.125}}};
    const Scene s = loadScene(extensionScene(nullptr, ext, nullptr).writeGltf(dir, "light"));
    const GlLight& l = s.gl.lights[0];
    EXPECT_EQ(l.ambient, glm::vec4(0.1f, 0.1f, 0.1f, 1));
    EXPECT_EQ(l.diffuse, glm::vec4(0.5f, 0.6f, 0.7f, 1));
    EXPECT_EQ(l.specular, glm::vec4(0.2f, 0.3f, 0.4f, 1));
    EXPECT_EQ(l.spotCutoff, 30.0f);
    EXPECT_EQ(l.spotExponent, 12.0f);
    EXPECT_EQ(l.constantAttenuation, 0.5f);
    EXPECT_EQ(l.linearAttenuation, 0.25f);
    EXPECT_EQ(l.quadraticAttenuation, 0.125f);
    // Node-space (0,-1,0) under a rotation about y stays (0,-1,0); the position is the node's origin.
    EXPECT_NEAR(l.spotDirection.y, -1.0f, 1e-6f);
    EXPECT_EQ(l.position, glm::vec4(0, 0, 4, 1));
    // Without spotDirection the node's -Z, rotated 90 degrees about y: world -X.
    const Scene d = loadScene(extensionScene(nullptr, json::object(), nullptr).writeGltf(dir, "light2"));
    EXPECT_NEAR(d.gl.lights[0].spotDirection.x, -1.0f, 1e-6f);
    EXPECT_NEAR(d.gl.lights[0].spotCutoff, 0.5f * 180 / 3.14159265f, 1e-3f);  // KHR mapping kept
}

TEST(LoaderExtension, EveryMaterialFieldIsParsed) {
    TempDir dir;
    const json front = {{"ambient", {0.1, 0.2, 0.3, 1}}, {"diffuse", {0.4, 0.5, 0.6, 0.7}}, {"specular", {0.7, 0.8, 0.9, 1}},
                        {"emission", {0.01, 0.02, 0.03, 1}}, {"shininess", 64}};
    const json ext = {{"front", front}, {"back", {{"diffuse", {1, 0, 0, 1}}}},
                      {"colorMaterial", {{"face", "BACK"}, {"mode", "SPECULAR"}}}};
    const Scene s = loadScene(extensionScene(nullptr, nullptr, ext).writeGltf(dir, "mat"));
    const Material& m = s.materials.at(0);
    EXPECT_EQ(m.gl.front.ambient, glm::vec4(0.1f, 0.2f, 0.3f, 1));
    EXPECT_EQ(m.gl.front.diffuse, glm::vec4(0.4f, 0.5f, 0.6f, 0.7f));
    EXPECT_EQ(m.gl.front.specular, glm::vec4(0.7f, 0.8f, 0.9f, 1));
    EXPECT_EQ(m.gl.front.emission, glm::vec4(0.01f, 0.02f, 0.03f, 1));
    EXPECT_EQ(m.gl.front.shininess, 64.0f);
    EXPECT_EQ(m.gl.back.diffuse, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(m.gl.back.ambient, GlMaterialFace{}.ambient);  // absent fields: glMaterial defaults
    EXPECT_EQ(m.gl.colorMaterialFace, Face::Back);
    EXPECT_EQ(m.gl.colorMaterialMode, ColorMaterialMode::Specular);
    EXPECT_TRUE(m.doubleSided);
    const Scene d = loadScene(extensionScene(nullptr, nullptr, {{"front", front}}).writeGltf(dir, "mat2"));
    EXPECT_EQ(d.materials.at(0).gl.back, d.materials.at(0).gl.front);  // absent back: as front
    EXPECT_EQ(d.materials.at(0).gl.colorMaterialMode, ColorMaterialMode::None);
    const Scene e = loadScene(extensionScene(nullptr, nullptr, {{"colorMaterial", json::object()}}).writeGltf(dir, "mat3"));
    EXPECT_EQ(e.materials.at(0).gl.colorMaterialMode, ColorMaterialMode::AmbientAndDiffuse);  // GL's defaults
    EXPECT_EQ(e.materials.at(0).gl.colorMaterialFace, Face::FrontAndBack);
    EXPECT_EQ(e.materials.at(0).gl.front, GlMaterialFace{});
}

TEST(LoaderExtension, BadValuesAreRefusedByName) {
    TempDir dir;
    const std::string m = "materials[0].extensions.LAMPA_fixed_function";
    const std::string l = "extensions.KHR_lights_punctual.lights[0].extensions.LAMPA_fixed_function";
    const std::string sc = "scenes[0].extensions.LAMPA_fixed_function";
    struct Case { json scene, light, material; std::string needle; };
    const std::vector<Case> cases = {
        {nullptr, nullptr, {{"front", {{"shininess", 129}}}}, m + ".front.shininess"},
        {nullptr, nullptr, {{"back", {{"shininess", -1}}}}, m + ".back.shininess"},
        {nullptr, nullptr, {{"front", {{"diffuse", {1, 1, 1}}}}}, m + ".front.diffuse: must be an array of 4 numbers"},
        {nullptr, nullptr, {{"colorMaterial", {{"mode", "GLOW"}}}}, m + ".colorMaterial.mode: \"GLOW\" is not one of"},
        {nullptr, nullptr, {{"colorMaterial", {{"face", "SIDE"}}}}, m + ".colorMaterial.face"},
        {nullptr, nullptr, {{"frnt", json::object()}}, m + ".frnt: unknown property"},
        {nullptr, {{"spotExponent", 200}}, nullptr, l + ".spotExponent"},
        {nullptr, {{"spotCutoff", 95}}, nullptr, l + ".spotCutoff: 95 is outside [0, 90] and not 180"},
        {nullptr, {{"spotCutoff", -1}}, nullptr, l + ".spotCutoff"},
        {nullptr, {{"attenuation", {0, 0, 0}}}, nullptr, l + ".attenuation: (0, 0, 0): the attenuation factors must not all be 0"},
        {nullptr, {{"attenuation", {1, -1, 0}}}, nullptr, l + ".attenuation[1]: -1 is negative"},
        {nullptr, nullptr, {{"front", {{"shininess", 129}}}}, m + ".front.shininess: 129 is outside [0, 128]"},
        {nullptr, nullptr, {{"colorMaterial", {{"mode", "NONE"}}}}, m + ".colorMaterial.mode: \"NONE\" is not one of EMISSION"},
        {nullptr, {{"spotDirection", {0, 0, 0}}}, nullptr, l + ".spotDirection"},
        {{{"shadeModel", "PHONG"}}, nullptr, nullptr, sc + ".shadeModel"},
        {{{"frontFace", "LEFT"}}, nullptr, nullptr, sc + ".frontFace"},
        {{{"cullFace", "BOTH"}}, nullptr, nullptr, sc + ".cullFace"},
        {{{"lighting", 1}}, nullptr, nullptr, sc + ".lighting: not a boolean"},
        {{{"lightModel", {{"colorControl", "SEPARATE"}}}}, nullptr, nullptr, sc + ".lightModel.colorControl"},
        {{{"lightModel", {{"ambient", "grey"}}}}, nullptr, nullptr, sc + ".lightModel.ambient"},
    };
    int n = 0;
    for (const Case& c : cases) expectRefused(extensionScene(c.scene, c.light, c.material).writeGltf(dir, "bad" + std::to_string(n++)), c.needle);
}

TEST(LoaderExtension, MisplacedOrUndeclaredExtensionIsRefused) {
    TempDir dir;
    GltfBuilder b = extensionScene(nullptr, nullptr, nullptr);
    b.doc["meshes"][0]["extensions"]["LAMPA_fixed_function"] = json::object();
    expectRefused(b.writeGltf(dir, "mesh"), "meshes[0].extensions.LAMPA_fixed_function: this extension does not belong on this object");
    GltfBuilder c = extensionScene(nullptr, nullptr, {{"front", json::object()}});
    c.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    expectRefused(c.writeGltf(dir, "undeclared"), "not declared in extensionsUsed");
}

namespace {

// extensionScene with a second light (directional, placed by its own node) and `block` on the mesh node.
GltfBuilder nodeBlockScene(json block, json sceneExt = nullptr) {
    GltfBuilder b = extensionScene(sceneExt, nullptr, nullptr);
    b.doc["extensions"]["KHR_lights_punctual"]["lights"].push_back({{"type", "directional"}});
    const int second = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.doc["scenes"][0]["nodes"].push_back(second);
    for (json& n : b.doc["nodes"])
        if (n.contains("mesh") && !block.is_null()) n["extensions"]["LAMPA_fixed_function"] = block;
    return b;
}

std::string meshNodePath(const GltfBuilder& b) {
    for (size_t i = 0; i < b.doc["nodes"].size(); ++i)
        if (b.doc["nodes"][i].contains("mesh")) return "nodes[" + std::to_string(i) + "].extensions.LAMPA_fixed_function";
    return "?";
}

}  // namespace

TEST(LoaderExtension, EveryNodeBlockFieldIsParsedAndApplied) {
    TempDir dir;
    const json block = {{"lights", {1}}, {"lighting", false},
                        {"lightModel", {{"ambient", {0.1, 0.2, 0.3, 0.4}}, {"localViewer", true}, {"twoSide", true},
                                        {"colorControl", "SEPARATE_SPECULAR_COLOR"}}},
                        {"normalize", true}, {"rescaleNormal", true}, {"frontFace", "CW"}, {"cullFace", "FRONT"},
                        {"projectionMatrix", {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, -1, 0, 0, 0, -0.5, 1}}};
    const Scene s = loadScene(nodeBlockScene(block).writeGltf(dir, "node"));
    ASSERT_EQ(s.draws.size(), 1u);
    ASSERT_EQ(s.draws[0].state, 0);
    ASSERT_EQ(s.lightPool.size(), 2u);
    EXPECT_TRUE(s.gl.lights[0].enabled && s.gl.lights[1].enabled);  // the scene: every placed light
    const GlState gl = drawGlState(s, s.draws[0]);
    EXPECT_EQ(gl.lights[0], s.lightPool[1]);  // the listed light becomes GL_LIGHT0
    EXPECT_EQ(gl.lights[0].position.w, 0.0f);
    EXPECT_FALSE(gl.lights[1].enabled);
    EXPECT_FALSE(gl.lighting);
    EXPECT_EQ(gl.lightModel.ambient, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    EXPECT_TRUE(gl.lightModel.localViewer);
    EXPECT_EQ(gl.lightModel.twoSide, true);
    EXPECT_EQ(gl.lightModel.colorControl, ColorControl::SeparateSpecular);
    EXPECT_TRUE(gl.normalize && gl.rescaleNormal);
    EXPECT_EQ(gl.frontFace, FrontFace::CW);
    EXPECT_EQ(gl.cullFace, CullMode::Front);
    const glm::mat4* p = drawProjection(s, s.draws[0]);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ((*p)[1][1], 3.0f);
    EXPECT_EQ((*p)[3][2], -0.5f);
    const ResolvedDraw rd = resolveDraw(s, s.draws[0]);
    EXPECT_EQ(rd.cull, CullMode::Front);  // the block's, over the material's doubleSided
    EXPECT_EQ(rd.frontFace, FrontFace::CW);
}

// LAMPA_fixed_function 1.2: the per-fragment state, on the scene and on a node; left-out fields and the rule.
TEST(LoaderExtension, DepthAndBlendAreParsedWithTheirDefaultsAndWinOverTheMaterialRule) {
    TempDir dir;
    const json block = {{"depth", {{"func", "LEQUAL"}, {"mask", false}}}, {"colorMask", {true, false, true, false}},
                        {"blend", {{"src", "SRC_ALPHA"}, {"dst", "ONE"}, {"equationAlpha", "MAX"}, {"color", {0.1, 0.2, 0.3, 0.4}}}}};
    const json scene = {{"depth", {{"test", false}}}, {"blend", {{"enabled", false}}}};
    const Scene s = loadScene(nodeBlockScene(block, scene).writeGltf(dir, "fragment"));
    ASSERT_TRUE(s.gl.depth && s.gl.blend);
    EXPECT_EQ(*s.gl.depth, (DepthState{false, CompareFunc::Less, true}));  // given: the test off; left out: LESS, writes
    EXPECT_FALSE(s.gl.blend->enabled);
    const GlState gl = drawGlState(s, s.draws[0]);
    EXPECT_EQ(*gl.depth, (DepthState{true, CompareFunc::LessEqual, false}));  // the block's, test left out: on
    const BlendState want{true, BlendFactor::SrcAlpha, BlendFactor::One, BlendFactor::SrcAlpha, BlendFactor::One,
                          BlendEquation::Add, BlendEquation::Max, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f)};
    EXPECT_EQ(*gl.blend, want);  // srcAlpha/dstAlpha follow src/dst; enabled defaults to true
    const ResolvedDraw rd = resolveDraw(s, s.draws[0]);
    EXPECT_EQ(rd.depth, *gl.depth);
    EXPECT_EQ(rd.blend, want);
    EXPECT_EQ(rd.colorMask, (ColorMask{true, false, true, false}));
    // Without 1.2 state: lampa's rule for the material (opaque here).
    const Scene plain = loadScene(nodeBlockScene(nullptr).writeGltf(dir, "plain"));
    EXPECT_EQ(resolveDraw(plain, plain.draws[0]).depth, sceneDepth(false));
    EXPECT_EQ(resolveDraw(plain, plain.draws[0]).blend, sceneBlend(false));
}

// LAMPA_fixed_function 1.2 "alphaTest": GL's defaults (ALWAYS, 0) for left-out fields, on unless "enabled"
// says false, the node's over the scene's, and over glTF MASK's rule A2.
TEST(LoaderExtension, AlphaTestIsParsedAndWinsOverTheMaskRule) {
    TempDir dir;
    const json block = {{"alphaTest", {{"func", "LESS"}, {"ref", 0.25}}}};
    const json scene = {{"alphaTest", {{"func", "NOTEQUAL"}}}};
    const Scene s = loadScene(nodeBlockScene(block, scene).writeGltf(dir, "alpha"));
    ASSERT_TRUE(s.gl.alphaTest);
    EXPECT_EQ(*s.gl.alphaTest, (AlphaTestState{true, CompareFunc::NotEqual, 0.0f}));
    const ResolvedDraw rd = resolveDraw(s, s.draws[0]);
    EXPECT_EQ(rd.alphaTest, (AlphaTestState{true, CompareFunc::Less, 0.25f}));
    // Off by name on a MASK material: no test at all; unset: rule A2.
    GltfBuilder mask = nodeBlockScene({{"alphaTest", {{"enabled", false}}}});
    mask.doc["materials"][0]["alphaMode"] = "MASK";
    mask.doc["materials"][0]["alphaCutoff"] = 0.3;
    const Scene off = loadScene(mask.writeGltf(dir, "mask_off"));
    EXPECT_FALSE(resolveDraw(off, off.draws[0]).alphaTest.enabled);
    for (json& n : mask.doc["nodes"])
        if (n.contains("mesh")) n.erase("extensions");
    const Scene rule = loadScene(mask.writeGltf(dir, "mask_rule"));
    EXPECT_EQ(resolveDraw(rule, rule.draws[0]).alphaTest, (AlphaTestState{true, CompareFunc::GreaterEqual, 0.3f}));
}

// LAMPA_fixed_function 1.2 "line" and "point": glLineWidth, glLineStipple, glPointSize; the node's win over the
// scene's, and the draw gets them clamped to GL's range [1, 255] (gl/gl_limits.h).
TEST(LoaderExtension, LineAndPointStateIsParsedAndClamped) {
    TempDir dir;
    const json block = {{"line", {{"width", 300}, {"stipple", {{"factor", 3}, {"pattern", 0xF0F0}}}, {"smooth", true}}},
                        {"point", {{"size", 0.25}}}};
    const json scene = {{"line", {{"width", 2.5}}}, {"point", {{"size", 4}}}};
    const Scene s = loadScene(nodeBlockScene(block, scene).writeGltf(dir, "line"));
    EXPECT_EQ(s.gl.line, (LineState{2.5f, false, 1, 0xFFFF}));
    EXPECT_EQ(s.gl.point, (PointState{4.0f}));
    const ResolvedDraw rd = resolveDraw(s, s.draws[0]);
    EXPECT_EQ(rd.line, (LineState{255.0f, true, 3, 0xF0F0, true}));
    EXPECT_EQ(rd.point, (PointState{1.0f}));
}

// 1.2 node "clear": a glClear before the node's first draw, on that DrawItem only.
TEST(LoaderExtension, NodeClearIsTheFirstDrawsClear) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"clear", {{"color", {0.25, 0.5, 0.75, 1}}, {"depth", 0.5}}}}).writeGltf(dir, "clear"));
    ASSERT_FALSE(s.draws.empty());
    ASSERT_TRUE(s.draws[0].clear.has_value());
    EXPECT_EQ(s.draws[0].clear->color, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(s.draws[0].clear->depth, 0.5f);
    for (size_t d = 1; d < s.draws.size(); ++d) EXPECT_FALSE(s.draws[d].clear.has_value()) << d;
    EXPECT_FALSE(s.draws[0].clear->scissor.has_value());
    const Scene none = loadScene(nodeBlockScene({{"clear", {{"depth", 0}, {"scissor", {-3, 2, 10, 0}}}}}).writeGltf(dir, "depth"));
    EXPECT_FALSE(none.draws[0].clear->color.has_value());
    EXPECT_EQ(none.draws[0].clear->depth, 0.0f);
    EXPECT_EQ(none.draws[0].clear->scissor, glm::ivec4(-3, 2, 10, 0));
    EXPECT_EQ(s.draws[0].clear->colorMask, kAllChannels);  // every channel and bit unless the node says fewer
    EXPECT_EQ(s.draws[0].clear->stencilMask, 0xFFu);
    EXPECT_FALSE(s.draws[0].clear->masked());
    const Scene masked = loadScene(nodeBlockScene({{"clear", {{"color", {0, 0, 0, 1}}, {"colorMask", {true, false, true, false}},
                                                             {"stencil", 9}, {"stencilMask", 0xF0}}}}).writeGltf(dir, "masked"));
    EXPECT_EQ(masked.draws[0].clear->colorMask, (ColorMask{true, false, true, false}));
    EXPECT_EQ(masked.draws[0].clear->stencilMask, 0xF0u);
    EXPECT_TRUE(masked.draws[0].clear->masked());
}

// 1.2 "scissor": scene and node; a node's replaces the scene's; off keeps no box.
TEST(LoaderExtension, ScissorIsParsedForSceneAndNode) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"scissor", {{"enabled", false}, {"box", {1, 2, 3, 4}}}}},
                                             {{"scissor", {{"box", {-5, 10, 300, 20}}}}}).writeGltf(dir, "scissor"));
    EXPECT_EQ(s.gl.scissor, (ScissorState{true, glm::ivec4(-5, 10, 300, 20)}));
    EXPECT_EQ(resolveDraw(s, s.draws[0]).scissor, ScissorState{});
}

// 1.2 "stencil": GL's defaults where left out; a node's replaces the scene's.
TEST(LoaderExtension, StencilIsParsedWithGlsDefaults) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"stencil", {{"enabled", false}}}},
                                             {{"stencil", {{"func", "EQUAL"}, {"ref", 3}, {"depthPass", "INCR_WRAP"}}}})
                                  .writeGltf(dir, "stencil"));
    StencilState want;
    want.test = true;
    want.func = CompareFunc::Equal;
    want.ref = 3;
    want.depthPass = StencilOp::IncrWrap;
    EXPECT_EQ(s.gl.stencil, want);
    EXPECT_EQ(resolveDraw(s, s.draws[0]).stencil, StencilState{});  // the node turns it off
}

// 1.2 "logicOp": on unless "enabled" is false, COPY by default; off resolves to GL's defaults.
TEST(LoaderExtension, LogicOpIsParsed) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"logicOp", {{"enabled", false}, {"op", "XOR"}}}}, {{"logicOp", {{"op", "XOR"}}}})
                                  .writeGltf(dir, "logic"));
    EXPECT_EQ(s.gl.logicOp, (LogicOpState{true, LogicOp::Xor}));
    EXPECT_EQ(resolveDraw(s, s.draws[0]).logicOp, LogicOpState{});
}

// 1.2 "fog": on unless "enabled" is false, GL's defaults (EXP, density 1, start 0, end 1, transparent black) where
// left out; a node's block replaces the scene's fog whole, and off resolves to GL's defaults.
TEST(LoaderExtension, FogIsParsed) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"fog", {{"enabled", false}, {"mode", "LINEAR"}}}},
                                             {{"fog", {{"mode", "EXP2"}, {"density", 0.25}, {"color", {0.5, 0.25, 1, 0}}}}})
                                  .writeGltf(dir, "fog"));
    EXPECT_EQ(s.gl.fog, (FogState{true, FogMode::Exp2, 0.25f, 0, 1, glm::vec4(0.5f, 0.25f, 1, 0)}));
    EXPECT_EQ(resolveDraw(s, s.draws[0]).fog, FogState{});  // the node turns it off
    const Scene d = loadScene(nodeBlockScene({}, {{"fog", json::object()}}).writeGltf(dir, "fogdefault"));
    EXPECT_EQ(d.gl.fog, (FogState{.enabled = true}));
    EXPECT_EQ(resolveDraw(d, d.draws[0]).fog, (FogState{.enabled = true}));
    const Scene c = loadScene(nodeBlockScene({}, {{"fog", {{"coordSource", "FOG_COORD"}}}}).writeGltf(dir, "fogcoord"));
    EXPECT_EQ(c.gl.fog, (FogState{.enabled = true, .fromCoord = true}));
    EXPECT_FALSE(c.primitives[0].hasFogCoords);  // no _LAMPA_FOG_COORD: every vertex's coordinate is 0
    EXPECT_EQ(c.primitives[0].vertices[0].fogCoord, 0.0f);
}

// 1.2 "texEnv" and "texGen": parsed with GL's defaults where left out; texGen turns on the coordinates it names.
TEST(LoaderExtension, TexEnvAndTexGenAreParsed) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"texEnv", {{"mode", "REPLACE"}}}},
                                             {{"texEnv", {{"mode", "BLEND"}, {"color", {0.5, 0.25, 1, 0}}}},
                                              {"texGen", {{"t", {{"mode", "OBJECT_LINEAR"}, {"plane", {1, 2, 3, 4}}}},
                                                          {"r", {{"mode", "REFLECTION_MAP"}}},
                                                          {"q", {{"mode", "EYE_LINEAR"}, {"plane", {0, 0, 1, 2}}}}}}})
                                  .writeGltf(dir, "env"));
    EXPECT_EQ(s.gl.texEnv, (TexEnvState{TexEnvMode::Blend, glm::vec4(0.5f, 0.25f, 1, 0)}));
    EXPECT_FALSE(s.gl.texGen.coord[0].enabled);
    EXPECT_EQ(s.gl.texGen.coord[1], (TexGenCoord{true, TexGenMode::ObjectLinear, glm::vec4(1, 2, 3, 4)}));
    EXPECT_EQ(s.gl.texGen.coord[2], (TexGenCoord{true, TexGenMode::ReflectionMap, glm::vec4(0)}));
    EXPECT_EQ(s.gl.texGen.coord[3], (TexGenCoord{true, TexGenMode::EyeLinear, glm::vec4(0, 0, 1, 2)}));
    ASSERT_TRUE(s.nodeStates.back().texEnv.has_value());
    EXPECT_EQ(*s.nodeStates.back().texEnv, (TexEnvState{TexEnvMode::Replace, glm::vec4(0)}));
}

// 1.2 "textureUnits" (GL 1.3 multitexture): units 1.. with their texture (the file's index, read as a Scene::textures
// one), TEXCOORD set, environment, texgen and matrix; GL's defaults where left out; an entry without a texture is a
// unit that is off; a node's list replaces the scene's.
TEST(LoaderExtension, TextureUnitsAreParsed) {
    TempDir dir;
    const std::string path = (std::filesystem::path(LAMPA_SOURCE_DIR) / "scenes" / "demo_multitexture.gltf").string();
    const Scene s = loadScene(path);
    ASSERT_EQ(s.draws.size(), 3u);
    const ResolvedDraw wall = resolveDraw(s, s.draws[1]), ball = resolveDraw(s, s.draws[2]);
    ASSERT_EQ(wall.units.size(), 1u);
    EXPECT_EQ(wall.units[0].texCoord, 1);
    EXPECT_EQ(wall.units[0].env, TexEnvState{});
    EXPECT_FALSE(wall.units[0].texGen.any());
    ASSERT_GE(wall.units[0].texture, 0);
    EXPECT_EQ(s.textures.at(size_t(wall.units[0].texture)).name.find("images[1]") != std::string::npos, true);
    // The light map's TEXCOORD_1 is read (unit 1 names it); the ball's unit reads no set (texgen) and TEXCOORD_0.
    const Primitive& wallPrim = s.primitives.at(size_t(s.draws[1].primitive));
    ASSERT_GT(wallPrim.texCoordSets.size(), 1u);
    EXPECT_EQ(wallPrim.texCoordSets[1].size(), wallPrim.vertices.size());
    ASSERT_EQ(ball.units.size(), 1u);
    EXPECT_EQ(ball.units[0].env.mode, TexEnvMode::Add);
    EXPECT_TRUE(ball.units[0].texGen.coord[0].enabled && ball.units[0].texGen.coord[1].enabled);
    EXPECT_EQ(ball.units[0].texGen.coord[1].mode, TexGenMode::SphereMap);
    EXPECT_TRUE(resolveDraw(s, s.draws[0]).units.empty());  // the floor: none
    // An entry without a texture: that unit off; texturing off: every unit off.
    const Scene off = loadScene(nodeBlockScene({{"textureUnits", {json::object()}}}).writeGltf(dir, "off"));
    ASSERT_TRUE(off.nodeStates.back().textureUnits.has_value());
    EXPECT_EQ(off.nodeStates.back().textureUnits->size(), 1u);
    EXPECT_TRUE(resolveDraw(off, off.draws[0]).units.empty());
    Scene untextured = loadScene(path);
    untextured.texturing = false;
    EXPECT_TRUE(resolveDraw(untextured, untextured.draws[1]).units.empty());
}

// 1.2 "modelview": the flags and calls, replayed as Mesa does (mesa_matrix_ops.h); the node's matrix is not used
// for its draws then.
TEST(LoaderExtension, ModelviewCallsAreParsed) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"modelview", {{"flags", {"GENERAL_SCALE", "ROTATION"}},
                                                             {"calls", {{{"translate", {1, 2, 3}}}, {{"rotate", {30, 0, 0, 1}}},
                                                                        {{"scale", {2, 2, 2}}}}}}}})
                                  .writeGltf(dir, "modelview"));
    ASSERT_EQ(s.draws[0].state >= 0, true);
    const std::optional<mesa::ModelviewCalls>& m = s.nodeStates.at(size_t(s.draws[0].state)).modelview;
    ASSERT_TRUE(m);
    EXPECT_EQ(m->flags, mesa::MAT_FLAG_GENERAL_SCALE | mesa::MAT_FLAG_ROTATION);
    ASSERT_EQ(m->calls.size(), 3u);
    EXPECT_EQ(m->calls[1], (mesa::MatrixCall{mesa::MatrixCall::Kind::Rotate, {30, 0, 0, 1}}));
}

// 1.2 "depthRange": reversed ranges are GL's too.
TEST(LoaderExtension, DepthRangeIsParsed) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene({{"depthRange", {1, 0.25}}}).writeGltf(dir, "range"));
    EXPECT_EQ(s.gl.depthRange, DepthRange{});
    EXPECT_EQ(resolveDraw(s, s.draws[0]).depthRange, (DepthRange{1.0f, 0.25f}));
}

// 1.2 "polygonOffset": on unless "enabled" is false; it acts on triangle draws.
TEST(LoaderExtension, PolygonOffsetIsParsedAndActsOnTriangles) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene(json::object(), {{"polygonOffset", {{"factor", -1.5}, {"units", -2}}}})
                                  .writeGltf(dir, "offset"));
    const PolygonOffsetState fill{.fill = true, .factor = -1.5f, .units = -2.0f};
    EXPECT_EQ(s.gl.polygonOffset, fill);
    EXPECT_EQ(resolveDraw(s, s.draws[0]).polygonOffset, fill);
    const Scene off = loadScene(nodeBlockScene({{"polygonOffset", {{"enabled", false}, {"units", 3}}}}).writeGltf(dir, "off"));
    EXPECT_EQ(resolveDraw(off, off.draws[0]).polygonOffset, PolygonOffsetState{});
    // GL 2.1 section 3.5.5: each polygon mode has its own switch; a LINE-mode draw is offset by "line" alone.
    const json lineOnly = {{"enabled", false}, {"line", true}, {"units", 3}};
    const Scene lines = loadScene(nodeBlockScene({{"polygonMode", "LINE"}, {"polygonOffset", lineOnly}}).writeGltf(dir, "line"));
    const PolygonOffsetState line{.line = true, .units = 3.0f};
    EXPECT_EQ(resolveDraw(lines, lines.draws[0]).polygonOffset, line);
    const Scene filled = loadScene(nodeBlockScene({{"polygonOffset", lineOnly}}).writeGltf(dir, "fill_not_line"));
    EXPECT_EQ(resolveDraw(filled, filled.draws[0]).polygonOffset, PolygonOffsetState{});
    const Scene lineFill = loadScene(nodeBlockScene({{"polygonMode", "LINE"}, {"polygonOffset", {{"units", 3}}}}).writeGltf(dir, "line_fill"));
    EXPECT_EQ(resolveDraw(lineFill, lineFill.draws[0]).polygonOffset, PolygonOffsetState{});
}

// 1.2 "polygonMode" per face: {"front", "back"} (FILL where left out); culling leaves one face's mode.
TEST(LoaderExtension, PolygonModePerFace) {
    TempDir dir;
    const Scene both = loadScene(nodeBlockScene({{"polygonMode", {{"back", "LINE"}}}, {"cullFace", "NONE"}}).writeGltf(dir, "faces"));
    const ResolvedDraw r = resolveDraw(both, both.draws[0]);
    EXPECT_EQ(r.polygonMode, PolygonMode::Fill);
    EXPECT_EQ(r.backPolygonMode, PolygonMode::Line);
    EXPECT_TRUE(r.mixedPolygonModes());
    const Scene culled = loadScene(nodeBlockScene({{"polygonMode", {{"front", "POINT"}, {"back", "LINE"}}}, {"cullFace", "BACK"}})
                                       .writeGltf(dir, "culled"));
    const ResolvedDraw c = resolveDraw(culled, culled.draws[0]);
    EXPECT_EQ(c.polygonMode, PolygonMode::Point);
    EXPECT_EQ(c.backPolygonMode, PolygonMode::Point);
    const std::string w = meshNodePath(nodeBlockScene(nullptr));
    expectRefused(nodeBlockScene({{"polygonMode", {{"side", "LINE"}}}}).writeGltf(dir, "bad_face"), w + ".polygonMode.side: unknown property");
    expectRefused(nodeBlockScene({{"polygonMode", {{"back", "LINES"}}}}).writeGltf(dir, "bad_mode"), w + ".polygonMode.back");
}

// 1.2 node "primitiveMode": the node's triangles as Mesa's split of quads ((a, b, d), (b, c, d)) or of one polygon
// ((v[i+1], v[i+2], v0)), kept with the GL primitive's vertex order for the reference; anything else refused by name.
TEST(LoaderExtension, PrimitiveModeIsTheSplitOfQuadsOrAPolygon) {
    TempDir dir;
    const auto sceneOf = [&](const std::string& mode, const std::vector<uint32_t>& idx) {
        GltfBuilder b;
        b.use("LAMPA_fixed_function");
        const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 1.5f, 0}});
        const int nrm = b.positions(std::vector<glm::vec3>(5, glm::vec3(0, 0, 1)));  // normals: the vertices stay shared
        const int mesh = b.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", b.indices(idx, 5125)}});
        b.doc["scenes"] = json::array({{{"nodes", {b.node({{"mesh", mesh}, {"extensions", {{"LAMPA_fixed_function", {{"primitiveMode", mode}}}}}})}}}});
        b.doc["scene"] = 0;
        return b.writeGltf(dir, mode + std::to_string(idx.size()) + "_" + std::to_string(idx[1]));
    };
    const Scene quads = loadScene(sceneOf("QUADS", {0, 1, 3, 1, 2, 3}));
    EXPECT_EQ(quads.draws.at(0).primitiveMode, PrimitiveMode::Quads);
    EXPECT_EQ(quads.draws.at(0).glIndices, (std::vector<uint32_t>{0, 1, 2, 3}));
    const Scene polygon = loadScene(sceneOf("POLYGON", {1, 2, 0, 2, 4, 0, 4, 3, 0}));
    EXPECT_EQ(polygon.draws.at(0).glIndices, (std::vector<uint32_t>{0, 1, 2, 4, 3}));
    const std::string w = "nodes[0].extensions.LAMPA_fixed_function.primitiveMode";
    expectRefused(sceneOf("QUADS", {0, 1, 3}), w + ": QUADS needs pairs of triangles (3 indices)");
    expectRefused(sceneOf("QUADS", {0, 1, 2, 0, 2, 3}), w + ": triangles 0 and 1 are not a quad (a, b, d), (b, c, d)");
    expectRefused(sceneOf("POLYGON", {1, 2, 0, 2, 4, 3}), w + ": triangle 1 does not end at the polygon's first vertex");
    expectRefused(sceneOf("POLYGON", {1, 2, 0, 3, 4, 0}), w + ": triangle 1 does not start at the previous one's second vertex");
    expectRefused(sceneOf("LINES", {0, 1, 3}), w + ": not TRIANGLES, QUADS or POLYGON");
}

TEST(LoaderExtension, SceneLightsPickTheScenesSetInOrder) {
    TempDir dir;
    const Scene s = loadScene(nodeBlockScene(json::object(), {{"lights", {1}}}).writeGltf(dir, "scene_lights"));
    ASSERT_EQ(s.lightPool.size(), 2u);
    EXPECT_EQ(s.gl.lights[0], s.lightPool[1]);
    EXPECT_FALSE(s.gl.lights[1].enabled);
    EXPECT_EQ(drawGlState(s, s.draws[0]), s.gl);  // an empty block changes nothing
}

TEST(LoaderExtension, NodeBlockBadValuesAreRefusedByName) {
    TempDir dir;
    const std::string w = meshNodePath(nodeBlockScene(nullptr));
    struct Case { json block; std::string needle; };
    const std::vector<Case> cases = {
        {{{"lightning", false}}, w + ".lightning: unknown property"},
        {{{"shadeModel", "FLAT"}}, w + ".shadeModel: unknown property"},
        {{{"lightModel", {{"twoSided", true}}}}, w + ".lightModel.twoSided: unknown property"},
        {{{"lights", 0}}, w + ".lights: must be an array of light indices"},
        {{{"lights", {0, 0}}}, w + ".lights[1]: light 0 is listed twice"},
        {{{"lights", {-1}}}, w + ".lights[0]: -1 is outside"},
        {{{"lights", {0, 1, 0, 1, 0, 1, 0, 1, 0}}}, w + ".lights: lists 9 lights; GL enables at most 8"},
        {{{"lights", {2}}}, w + ".lights[0]: light 2 does not exist"},
        {{{"cullFace", "BOTH"}}, w + ".cullFace"},
        {{{"lighting", 1}}, w + ".lighting: not a boolean"},
        {{{"projectionMatrix", {1, 0, 0}}}, w + ".projectionMatrix: must be an array of 16 numbers"},
        {{{"depth", {{"func", "LOWER"}}}}, w + ".depth.func: \"LOWER\" is not one of NEVER, LESS"},
        {{{"depth", {{"clear", 1}}}}, w + ".depth.clear: unknown property"},
        {{{"blend", {{"dst", "SRC_ALPHA_SATURATE"}}}}, w + ".blend.dst: SRC_ALPHA_SATURATE is a source factor only"},
        {{{"blend", {{"equation", "ADD"}}}}, w + ".blend.equation: \"ADD\" is not one of FUNC_ADD"},
        {{{"blend", {{"color", {0, 0, 2, 0}}}}}, w + ".blend.color[2]: must be in [0, 1]"},
        {{{"blend", true}}, w + ".blend: not an object"},
        {{{"colorMask", {true, true, true}}}, w + ".colorMask: must be an array of 4 booleans"},
        {{{"colorMask", {true, true, true, 1}}}, w + ".colorMask[3]: not a boolean"},
        {{{"alphaTest", {{"ref", 1.5}}}}, w + ".alphaTest.ref: must be in [0, 1] (glAlphaFunc clamps)"},
        {{{"alphaTest", {{"func", "GEQUALS"}}}}, w + ".alphaTest.func: \"GEQUALS\" is not one of NEVER"},
        {{{"alphaTest", {{"cutoff", 0.5}}}}, w + ".alphaTest.cutoff: unknown property"},
        {{{"line", {{"width", 0}}}}, w + ".line.width: must be positive (glLineWidth)"},
        {{{"line", {{"stipple", {{"factor", 257}}}}}}, w + ".line.stipple.factor"},
        {{{"line", {{"stipple", {{"pattern", 65536}}}}}}, w + ".line.stipple.pattern"},
        {{{"line", {{"smooth", 1}}}}, w + ".line.smooth: not a boolean"},
        {{{"point", {{"size", -1}}}}, w + ".point.size: must be positive (glPointSize)"},
        {{{"point", {{"smooth", "yes"}}}}, w + ".point.smooth: not a boolean"},
        {{{"viewport", {0, 0, 4}}}, w + ".viewport: must be an array of 4 integers [x, y, width, height]"},
        {{{"viewport", {0, 0, 0, 4}}}, w + ".viewport[2]"},
        {{{"viewport", {-20000, 0, 8, 4}}}, w + ".viewport[0]"},
        {{{"clear", json::object()}}, w + ".clear: clears nothing: give color, depth or stencil"},
        {{{"clear", {{"depth", 1.5}}}}, w + ".clear.depth: must be in [0, 1] (glClearDepth clamps)"},
        {{{"clear", {{"color", {0, 0, 0, -1}}}}}, w + ".clear.color[3]: must be in [0, 1] (glClearColor clamps)"},
        {{{"clear", {{"accum", 0}}}}, w + ".clear.accum: unknown property"},
        {{{"clear", {{"depth", 1}, {"scissor", {0, 0, 4}}}}}, w + ".clear.scissor: must be an array of 4 integers"},
        {{{"scissor", {{"enabled", true}}}}, w + ".scissor.box: missing: GL_SCISSOR_TEST on needs the glScissor box"},
        {{{"scissor", {{"box", {0, 0, -1, 4}}}}}, w + ".scissor.box[2]"},
        {{{"scissor", {{"box", {0, 0.5, 1, 4}}}}}, w + ".scissor.box[1]"},
        {{{"scissor", {{"test", true}}}}, w + ".scissor.test: unknown property"},
        {{{"polygonOffset", {{"factor", "1"}}}}, w + ".polygonOffset.factor"},
        {{{"polygonOffset", {{"line", 1}}}}, w + ".polygonOffset.line: not a boolean"},
        {{{"stencil", {{"ref", 256}}}}, w + ".stencil.ref"},
        {{{"stencil", {{"fail", "INCREMENT"}}}}, w + ".stencil.fail: \"INCREMENT\" is not one of KEEP"},
        {{{"clear", {{"stencil", -1}}}}, w + ".clear.stencil"},
        {{{"clear", {{"depth", 1}, {"colorMask", {true, true, true, false}}}}}, w + ".clear.colorMask: is given without color"},
        {{{"clear", {{"color", {0, 0, 0, 0}}, {"colorMask", {true, true}}}}}, w + ".clear.colorMask: must be an array of 4 booleans"},
        {{{"clear", {{"stencil", 1}, {"stencilMask", 256}}}}, w + ".clear.stencilMask"},
        {{{"clear", {{"depth", 1}, {"stencilMask", 1}}}}, w + ".clear.stencilMask: is given without stencil"},
        {{{"depthRange", {0, 1.5}}}, w + ".depthRange[1]: must be in [0, 1] (glDepthRange clamps)"},
        {{{"logicOp", {{"op", "XNOR"}}}}, w + ".logicOp.op: \"XNOR\" is not one of CLEAR"},
        {{{"polygonMode", "WIRE"}}, w + ".polygonMode: \"WIRE\" is not one of POINT"},
        {{{"fog", {{"mode", "EXP3"}}}}, w + ".fog.mode: \"EXP3\" is not one of"},
        {{{"fog", {{"density", -0.5}}}}, w + ".fog.density: must not be negative (glFog's GL_INVALID_VALUE)"},
        {{{"fog", {{"color", {0, 0, 1.5, 1}}}}}, w + ".fog.color[2]: must be in [0, 1] (glFog clamps)"},
        {{{"fog", {{"start", "near"}}}}, w + ".fog.start"},
        {{{"fog", {{"index", 1}}}}, w + ".fog.index: unknown property"},
        {{{"fog", {{"coordSource", "DEPTH"}}}}, w + ".fog.coordSource: must be FRAGMENT_DEPTH or FOG_COORD"},
        {{{"texEnv", {{"mode", "COMBINE"}, {"combine", {{"alpha", "DOT3_RGBA"}}}}}}, w + ".texEnv.combine.alpha: DOT3 is an RGB function only"},
        {{{"texEnv", {{"color", {0, 0, 2, 0}}}}}, w + ".texEnv.color[2]: must be in [0, 1] (glTexEnv clamps)"},
        {{{"texGen", {{"s", {{"mode", "EYE_LINEAR"}}}}}}, w + ".texGen.s.plane: missing: EYE_LINEAR needs its plane"},
        {{{"texGen", {{"s", {{"mode", "SPHERE_MAP"}, {"plane", {1, 0, 0, 0}}}}}}}, w + ".texGen.s.plane: is given for SPHERE_MAP"},
        {{{"texGen", {{"r", {{"mode", "SPHERE_MAP"}}}}}}, w + ".texGen.r.mode: SPHERE_MAP is for s and t only"},
        {{{"texGen", {{"q", {{"mode", "NORMAL_MAP"}}}}}}, w + ".texGen.q.mode: NORMAL_MAP is for s, t and r only"},
        {{{"texGen", {{"r", {{"mode", "REFLECTION_MAP"}, {"plane", {1, 0, 0, 0}}}}}}}, w + ".texGen.r.plane: is given for REFLECTION_MAP"},
        {{{"texGen", {{"p", {{"mode", "OBJECT_LINEAR"}}}}}}, w + ".texGen.p: unknown property"},
        {{{"textureMatrix", {1, 0, 0}}}, w + ".textureMatrix"},
        {{{"textureUnits", json::object()}}, w + ".textureUnits: must be an array of at most 7 texture units"},
        {{{"textureUnits", json(std::vector<json>(8, json::object()))}}, w + ".textureUnits: must be an array of at most 7"},
        {{{"textureUnits", {{{"texture", {{"texCoord", 1}}}}}}}, w + ".textureUnits[0].texture.index: missing"},
        {{{"textureUnits", {{{"texture", {{"index", 0}, {"texCoord", 8}}}}}}}, w + ".textureUnits[0].texture.texCoord"},
        {{{"textureUnits", {{{"texture", {{"index", 7}}}}}}}, w + ".textureUnits[0].texture.index: 7 is not a texture"},
        {{{"textureUnits", {{{"texEnv", {{"mode", "SUBTRACT"}}}}}}}, w + ".textureUnits[0].texEnv.mode"},
        {{{"textureUnits", {{{"texGen", {{"q", {{"mode", "SPHERE_MAP"}}}}}}}}}, w + ".textureUnits[0].texGen.q.mode"},
        {{{"textureUnits", {{{"sampler", 0}}}}}, w + ".textureUnits[0].sampler: unknown property"},
        {{{"modelview", {1, 2}}}, w + ".modelview: not an object"},
        {{{"modelview", {{"flags", {"SINGULAR"}}}}}, w + ".modelview.flags[0]: \"SINGULAR\" is not one of GENERAL"},
        {{{"modelview", {{"flags", {"ROTATION", "ROTATION"}}}}}, w + ".modelview.flags[1]: \"ROTATION\" is listed twice"},
        {{{"modelview", {{"calls", {{{"rotate", {1, 0, 0}}}}}}}}, w + ".modelview.calls[0].rotate: must be an array of 4 numbers"},
        {{{"modelview", {{"calls", {{{"scale", {1, 1, 1}}, {"translate", {0, 0, 0}}}}}}}}, w + ".modelview.calls[0]: must hold exactly one"},
        {{{"modelview", {{"calls", {{{"shear", {1, 1, 1}}}}}}}}, w + ".modelview.calls[0].shear: unknown property"},
        {{{"modelview", {{"calls", {{{"translate", {1, "x", 1}}}}}}}}, w + ".modelview.calls[0].translate[1]"},
        {{{"modelview", {{"calls", json(std::vector<json>(65, {{"scale", {1, 1, 1}}}))}}}}, w + ".modelview.calls: more than 64 calls"},
    };
    int n = 0;
    for (const Case& c : cases) expectRefused(nodeBlockScene(c.block).writeGltf(dir, "bad" + std::to_string(n++)), c.needle);
    // A light placed by two nodes is two GL lights: a block cannot name it.
    GltfBuilder twice = nodeBlockScene({{"lights", {1}}});
    const int again = twice.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    twice.doc["scenes"][0]["nodes"].push_back(again);
    expectRefused(twice.writeGltf(dir, "twice"), w + ".lights[0]: light 1 is placed by 2 nodes of the scene");
    GltfBuilder scene = nodeBlockScene(nullptr, {{"lights", {3}}});
    expectRefused(scene.writeGltf(dir, "scene"), "scenes[0].extensions.LAMPA_fixed_function.lights[0]: light 3 does not exist");
}

// 1.2 texEnv "combine" (GL 1.3 GL_COMBINE): GL's initial values where left out; what GL rejects is refused by name.
TEST(LoaderExtension, TexEnvCombineIsParsedWithGlsDefaults) {
    TempDir dir;
    const json combine = {{"rgb", "DOT3_RGBA"}, {"alphaSources", {"CONSTANT", "TEXTURE", "PREVIOUS"}},
                          {"alphaOperands", {"ONE_MINUS_SRC_ALPHA", "SRC_ALPHA", "SRC_ALPHA"}}, {"rgbScale", 4}};
    const Scene s = loadScene(nodeBlockScene({}, {{"texEnv", {{"mode", "COMBINE"}, {"combine", combine}}}}).writeGltf(dir, "combine"));
    ASSERT_EQ(s.gl.texEnv.mode, TexEnvMode::Combine);
    CombineState want;
    want.rgb = CombineFunc::Dot3Rgba;
    want.alphaSource = {CombineSource::Constant, CombineSource::Texture, CombineSource::Previous};
    want.alphaOperand = {CombineOperand::OneMinusSrcAlpha, CombineOperand::SrcAlpha, CombineOperand::SrcAlpha};
    want.rgbScale = 4;
    EXPECT_EQ(s.gl.texEnv.combine, want);
    const auto refusal = [&](json texEnv, const std::string& name) {
        try {
            loadScene(nodeBlockScene({}, {{"texEnv", texEnv}}).writeGltf(dir, name));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    EXPECT_NE(refusal({{"mode", "MODULATE"}, {"combine", {{"rgb", "ADD"}}}}, "nocombine").find("without mode COMBINE"), std::string::npos);
    EXPECT_NE(refusal({{"mode", "COMBINE"}, {"combine", {{"alpha", "DOT3_RGB"}}}}, "dot3").find("DOT3 is an RGB function only"), std::string::npos);
    EXPECT_NE(refusal({{"mode", "COMBINE"}, {"combine", {{"alphaOperands", {"SRC_COLOR", "SRC_ALPHA", "SRC_ALPHA"}}}}}, "op")
                  .find("alphaOperands[0]: must be SRC_ALPHA or ONE_MINUS_SRC_ALPHA"), std::string::npos);
    EXPECT_NE(refusal({{"mode", "COMBINE"}, {"combine", {{"rgbScale", 3}}}}, "scale").find("rgbScale: must be 1, 2 or 4"), std::string::npos);
    EXPECT_NE(refusal({{"mode", "COMBINE"}, {"combine", {{"rgbSources", {"TEXTURE"}}}}}, "short").find("must be an array of 3 names"), std::string::npos);
}
