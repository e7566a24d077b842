// Issue 11: the loader's limits (LoadLimits, docs/loader.md "Limits") and index-field typing. Every hostile
// input is generated here at test time: JSON nested 10^5 / 10^6 deep (extras, extensions, GLB), node
// chains of 10^5 / 10^6, instancing amplification, and index fields of every wrong JSON type. Each must be
// refused quickly with a message naming the file, the object and the limit (and how to raise it), or, when
// within the limits, load correctly in time linear in its size.
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <functional>

#include "loader_test_support.h"
#include "test_support.h"

using namespace lampa;
using namespace lampa::test;

namespace {

// Generous: the linear checks take well under a second for these sizes; the quadratic ones took minutes.
// Generous for a 2-core machine; 10x under tools/check_sanitize.sh (ASan + UBSan at -O0 run the loader
// about 5x slower: ChainOf100000Nodes took 12.7 s there).
const double kQuickSeconds = std::getenv("LAMPA_SANITIZED") ? 100.0 : 10.0;

// CPU seconds of this process (not wall time): these are guards against quadratic work and hangs, and a
// busy machine (ctest -j2 beside other builds: a 10 s wall-time bound was missed at 12.9 s) must not fail them.
double secondsOf(const std::function<void()>& f) {
    timespec t0{}, t1{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t0);
    f();
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t1);
    return double(t1.tv_sec - t0.tv_sec) + 1e-9 * double(t1.tv_nsec - t0.tv_nsec);
}

GltfBuilder triangleScene() {
    GltfBuilder b;
    b.scene({b.node({{"mesh", b.triangleMesh()}})});
    return b;
}

// The document of `b` (with its buffer as a data: uri), with `member` spliced in as raw JSON text after
// the root's opening brace: lets a test write nesting no JSON library here would build (or survive).
std::string withRawMember(GltfBuilder& b, const std::string& member) {
    json d = b.doc;
    d["buffers"] = json::array({{{"uri", "data:application/octet-stream;base64," + base64(b.bin)}, {"byteLength", b.bin.size()}}});
    std::string text = d.dump();
    return "{" + member + "," + text.substr(1);
}

std::string nestedObjects(size_t n) {
    std::string s;
    s.reserve(n * 6 + 1);
    for (size_t i = 0; i < n; ++i) s += "{\"a\":";
    s += "1";
    s.append(n, '}');
    return s;
}

std::string nestedArrays(size_t n) { return std::string(n, '[') + std::string(n, ']'); }

// A .glb whose JSON chunk is `text` (padded) and whose BIN chunk is `bin`.
std::string writeRawGlb(const TempDir& dir, const std::string& name, std::string text, const std::vector<unsigned char>& bin) {
    while (text.size() % 4) text += ' ';
    std::vector<unsigned char> b = bin;
    while (b.size() % 4) b.push_back(0);
    std::string out;
    auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    out += "glTF";
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + b.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);
    out += text;
    u32(uint32_t(b.size()));
    u32(0x004E4942);
    out.append(b.begin(), b.end());
    dir.write(name, out);
    return dir.file(name);
}

// n nodes, each the only child of the one before; the last draws the triangle. Each node moves by +1 in x,
// so the triangle ends at x = n - 1.
GltfBuilder chain(size_t n) {
    GltfBuilder b;
    const int mesh = b.triangleMesh();
    json nodes = json::array();
    for (size_t i = 0; i < n; ++i) {
        json node = {{"translation", {i == 0 ? 0.0 : 1.0, 0.0, 0.0}}};
        if (i + 1 < n) node["children"] = {i + 1};
        else node["mesh"] = mesh;
        nodes.push_back(std::move(node));
    }
    b.doc["nodes"] = std::move(nodes);
    b.scene({0});
    return b;
}

}  // namespace

// --- JSON nesting: everywhere, before any parser recurses -------------------------------------------------

TEST(LoaderLimits, DeepExtrasObjectsAreRefusedNotACrash) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    dir.write("t.gltf", withRawMember(b, "\"extras\":" + nestedObjects(100000)));
    double s = secondsOf([&] {
        expectRefused(dir.file("t.gltf"), "extras.a.a.a...: 65 levels of JSON nesting exceed the limit of 64 (LAMPA_MAX_JSON_DEPTH=N raises it)");
    });
    EXPECT_LT(s, kQuickSeconds);
}

TEST(LoaderLimits, DeepExtrasArraysAreRefusedNotACrash) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    dir.write("t.gltf", withRawMember(b, "\"extras\":" + nestedArrays(1000000)));
    expectRefused(dir.file("t.gltf"), "extras[0][0][0]...: 65 levels of JSON nesting exceed the limit of 64");
}

TEST(LoaderLimits, DeepExtensionsAndNodeExtrasAreRefused) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.use("X_deep");
    dir.write("e.gltf", withRawMember(b, "\"extensions\":{\"X_deep\":" + nestedObjects(100000) + "}"));
    expectRefused(dir.file("e.gltf"), "extensions.X_deep.a.a...: 65 levels of JSON nesting exceed the limit of 64");
    // Deep inside an array element: the path names the element.
    GltfBuilder c = triangleScene();
    json d = c.doc;
    d["buffers"] = json::array({{{"uri", "data:application/octet-stream;base64," + base64(c.bin)}, {"byteLength", c.bin.size()}}});
    std::string text = d.dump();
    const std::string node = "{\"mesh\":0}";
    text.replace(text.find(node), node.size(), "{\"mesh\":0,\"extras\":" + nestedArrays(1000000) + "}");
    dir.write("n.gltf", text);
    expectRefused(dir.file("n.gltf"), "nodes[0].extras[0]...: 65 levels of JSON nesting exceed the limit of 64");
}

TEST(LoaderLimits, DeepArraysInAGlbJsonChunkAreRefused) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    json d = b.doc;
    d["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
    const std::string text = "{\"extras\":" + nestedArrays(1000000) + "," + d.dump().substr(1);
    const std::string path = writeRawGlb(dir, "t.glb", text, b.bin);
    expectRefused(path, "extras[0][0][0]...: 65 levels of JSON nesting exceed the limit of 64");
}

TEST(LoaderLimits, NestingCountsBracketsOutsideStringsOnly) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    // 1000 brackets and an escaped quote inside a string are text, not nesting: this file loads.
    b.doc["extras"] = {{"note", std::string(1000, '[') + "\\\"{" + std::string(1000, '{')}};
    EXPECT_EQ(loadScene(b.writeEmbedded(dir, "s")).draws.size(), 1u);
    // Exactly at the limit loads; one deeper is refused.
    LoadOptions o;
    o.limits.maxJsonDepth = 12;
    GltfBuilder c = triangleScene();
    dir.write("at.gltf", withRawMember(c, "\"extras\":" + nestedArrays(11)));  // root + 11 = 12
    EXPECT_EQ(loadScene(dir.file("at.gltf"), o).draws.size(), 1u);
    dir.write("over.gltf", withRawMember(c, "\"extras\":" + nestedArrays(12)));
    expectRefused(dir.file("over.gltf"), "13 levels of JSON nesting exceed the limit of 12", o);
}

// --- Node count and hierarchy depth: linear checks ---------------------------------------------------------

TEST(LoaderLimits, ChainOf100000NodesIsRefusedByDepthQuickly) {
    TempDir dir;
    const std::string path = chain(100000).writeGltf(dir, "chain");
    const double s = secondsOf([&] {
        expectRefused(path, "nodes[99999]: 100000 levels of node hierarchy exceed the limit of 1024 (LAMPA_MAX_NODE_DEPTH=N raises it)");
    });
    EXPECT_LT(s, kQuickSeconds);
}

TEST(LoaderLimits, ChainOf100000NodesLoadsCorrectlyInLinearTimeWhenAllowed) {
    TempDir dir;
    const std::string path = chain(100000).writeGltf(dir, "chain");
    LoadOptions o;
    o.limits.maxNodeDepth = 100000;
    Scene s;
    const double t = secondsOf([&] { s = loadScene(path, o); });
    EXPECT_LT(t, kQuickSeconds);  // the old cycle check walked every parent chain: 11 s here, minutes under ASan
    ASSERT_EQ(s.draws.size(), 1u);
    EXPECT_FLOAT_EQ(s.draws[0].world[3].x, 99999.0f);
}

// A builder's file with its one array element "@" replaced by n elements written as text: a DOM of a million
// objects, copied and dumped, took as long as the load the tests time (2.5 s, 20 s under ASan).
std::string writeSpliced(GltfBuilder& b, const TempDir& dir, const std::string& name, size_t n,
                         const std::function<std::string(size_t)>& element) {
    std::string text = test::fileText(b.writeGltf(dir, name));
    const std::string placeholder = "[\"@\"]";
    const size_t at = text.find(placeholder);
    if (at == std::string::npos) throw std::runtime_error("writeSpliced: no placeholder");
    std::string list = "[";
    list.reserve(n * 48);
    for (size_t i = 0; i < n; ++i) list += (i ? "," : "") + element(i);
    list += "]";
    text.replace(at, placeholder.size(), list);
    dir.write(name + ".gltf", text);
    return dir.file(name + ".gltf");
}

TEST(LoaderLimits, MillionNodesAreRefusedByTheNodeLimitQuickly) {
    TempDir dir;
    GltfBuilder b;  // chain(1000000), spliced
    const std::string mesh = std::to_string(b.triangleMesh());
    b.doc["nodes"] = json::array({"@"});
    b.scene({0});
    const size_t n = 1000000;
    const std::string path = writeSpliced(b, dir, "chain", n, [&](size_t i) {
        return std::string("{\"translation\":[") + (i == 0 ? "0.0" : "1.0") + ",0.0,0.0]," +
               (i + 1 < n ? "\"children\":[" + std::to_string(i + 1) + "]}" : "\"mesh\":" + mesh + "}");
    });
    const double s = secondsOf([&] { expectRefused(path, ": 1000000 nodes exceed the limit of 100000 (LAMPA_MAX_NODES=N raises it)"); });
    EXPECT_LT(s, kQuickSeconds);
}

TEST(LoaderLimits, CyclesAreFoundInLinearTimeAndNamed) {
    TempDir dir;
    GltfBuilder b = chain(50000);
    b.doc["nodes"][49999]["children"] = {1};  // nodes[1] is then the child of nodes[0] and of nodes[49999]
    expectRefused(b.writeGltf(dir, "twoparents"), "nodes[1]: has two parents");
    GltfBuilder c = chain(50000);
    c.doc["nodes"][49999]["children"] = {0};  // a ring: no root at all
    c.doc["scenes"][0]["nodes"] = json::array({c.node({{"mesh", 0}})});
    LoadOptions o;
    o.limits.maxNodeDepth = 100000;
    const double s = secondsOf([&] { expectRefused(c.writeGltf(dir, "ring"), "is part of a cycle in the node hierarchy", o); });
    EXPECT_LT(s, kQuickSeconds);
}

// --- Instancing: primitives, draws, triangles --------------------------------------------------------------

TEST(LoaderLimits, InstancingAmplificationIsRefusedBeforeConverting) {
    // 10^5 nodes instancing a 10^4-triangle mesh: 10^9 triangles from a 2 MB file.
    TempDir dir;
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    std::vector<uint16_t> idx;
    for (int i = 0; i < 10000; ++i) idx.insert(idx.end(), {0, 1, 2});
    const int mesh = b.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", b.indices(idx, kU16)}});
    std::vector<int> roots;
    for (int i = 0; i < 100000; ++i) roots.push_back(b.node({{"mesh", mesh}}));
    b.scene(roots);
    const std::string path = b.writeGltf(dir, "inst");
    const double s = secondsOf([&] { expectRefused(path, "scenes[0]: 100000 drawn primitives after instancing exceed the limit of 4096 (LAMPA_MAX_DRAWS=N raises it)"); });
    EXPECT_LT(s, kQuickSeconds);
    LoadOptions o;
    o.limits.maxDraws = 100000;
    expectRefused(path, "scenes[0]: 1000000000 triangles after instancing exceed the limit of 16777216 (LAMPA_MAX_TRIANGLES=N raises it)", o);
}

TEST(LoaderLimits, TriangleBudgetCountsEveryDrawnInstance) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = b.triangleMesh();
    std::vector<int> roots;
    for (int i = 0; i < 10; ++i) roots.push_back(b.node({{"mesh", mesh}}));
    b.scene(roots);
    const std::string path = b.writeGltf(dir, "ten");
    LoadOptions o;
    o.limits.maxTriangles = 10;
    EXPECT_EQ(loadScene(path, o).draws.size(), 10u);  // exactly at the limit
    o.limits.maxTriangles = 9;
    expectRefused(path, "scenes[0]: 10 triangles after instancing exceed the limit of 9", o);
    o = {};
    o.limits.maxInstancedVertices = 29;  // flat normals: 3 vertices per triangle per instance
    expectRefused(path, "scenes[0]: 30 vertices after instancing exceed the limit of 29 (LAMPA_MAX_INSTANCED_VERTICES=N raises it)", o);
}

TEST(LoaderLimits, MillionPrimitivesInOneMeshAreRefusedQuickly) {
    TempDir dir;
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.doc["meshes"] = json::array({{{"primitives", json::array({"@"})}}});
    b.scene({b.node({{"mesh", 0}})});
    const std::string prim = "{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}";
    const std::string path = writeSpliced(b, dir, "prims", 1000000, [&](size_t) { return prim; });
    const double s = secondsOf([&] { expectRefused(path, "meshes: 1000000 mesh primitives exceed the limit of 100000 (LAMPA_MAX_PRIMITIVES=N raises it)"); });
    EXPECT_LT(s, kQuickSeconds);
}

// --- Index fields: non-negative JSON integers, in range ----------------------------------------------------

namespace {

struct BadIndex {
    json value;
    std::string shown;  // as the message shows it
};

const std::vector<BadIndex>& badIndices() {
    static const std::vector<BadIndex> v = {
        {-1, "-1"}, {0.5, "0.5"}, {"0", "\"0\""}, {true, "true"}, {nullptr, "null"}, {1e300, "1e+300"}, {1.0, "1.0"}};
    return v;
}

// A scene with one of everything that has index fields: textured material, camera, skin, animation, light.
GltfBuilder everything() {
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const std::vector<float> uv = {0, 0, 1, 0, 0, 1};
    const int uvView = b.view(uv.data(), uv.size() * 4, 34962);
    const int tex = b.accessor({{"bufferView", uvView}, {"componentType", kF32}, {"count", 3}, {"type", "VEC2"}});
    const int ind = b.indices(std::vector<uint16_t>{0, 1, 2}, kU16);
    const std::vector<float> times = {0, 1};
    const int tView = b.view(times.data(), 8);
    const int in = b.accessor({{"bufferView", tView}, {"componentType", kF32}, {"count", 2}, {"type", "SCALAR"}, {"min", {0}}, {"max", {1}}});
    const int out = b.vec3s({{0, 0, 0}, {1, 0, 0}});
    b.doc["samplers"] = json::array({json::object()});
    b.doc["images"] = json::array({{{"uri", "data:image/png;base64,"}}});
    b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
    const int mesh = b.mesh({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", tex}}}, {"indices", ind}, {"material", 0}});
    b.use("KHR_lights_punctual");
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}}});
    const int child = b.node({{"camera", 0}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.scene({b.node({{"mesh", mesh}, {"children", {child}}})});
    json animation;
    animation["samplers"] = json::array({{{"input", in}, {"output", out}}});
    animation["channels"] = json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}});
    b.doc["animations"] = json::array({animation});
    return b;
}

// JSON pointers (into everything()) of index fields, and the object path the message names.
const std::vector<std::pair<std::string, std::string>>& indexFields() {
    static const std::vector<std::pair<std::string, std::string>> v = {
        {"/scene", "scene"},
        {"/scenes/0/nodes/0", "scenes[0].nodes[0]"},
        {"/nodes/1/mesh", "nodes[1].mesh"},
        {"/nodes/0/camera", "nodes[0].camera"},
        {"/nodes/1/children/0", "nodes[1].children[0]"},
        {"/nodes/0/extensions/KHR_lights_punctual/light", "nodes[0].extensions.KHR_lights_punctual.light"},
        {"/meshes/0/primitives/0/indices", "meshes[0].primitives[0].indices"},
        {"/meshes/0/primitives/0/material", "meshes[0].primitives[0].material"},
        {"/meshes/0/primitives/0/attributes/POSITION", "meshes[0].primitives[0].attributes.POSITION"},
        {"/accessors/0/bufferView", "accessors[0].bufferView"},
        {"/bufferViews/0/buffer", "bufferViews[0].buffer"},
        {"/textures/0/source", "textures[0].source"},
        {"/textures/0/sampler", "textures[0].sampler"},
        {"/materials/0/pbrMetallicRoughness/baseColorTexture/index", "materials[0].pbrMetallicRoughness.baseColorTexture.index"},
        {"/animations/0/samplers/0/input", "animations[0].samplers[0].input"},
        {"/animations/0/channels/0/sampler", "animations[0].channels[0].sampler"},
        {"/animations/0/channels/0/target/node", "animations[0].channels[0].target.node"},
    };
    return v;
}

}  // namespace

TEST(LoaderLimits, EveryIndexFieldMustBeANonNegativeIntegerInRange) {
    TempDir dir;
    int n = 0;
    for (const auto& [pointer, object] : indexFields()) {
        for (const BadIndex& bad : badIndices()) {
            GltfBuilder b = everything();
            b.doc[json::json_pointer(pointer)] = bad.value;
            expectRefused(b.writeEmbedded(dir, "f" + std::to_string(n++)),
                          object + ": must be a non-negative integer index (got " + bad.shown + ")");
        }
        GltfBuilder b = everything();
        b.doc[json::json_pointer(pointer)] = 7;  // every array of everything() is shorter
        expectRefused(b.writeEmbedded(dir, "f" + std::to_string(n++)), object + ": refers to ");
    }
}

TEST(LoaderLimits, NodeMeshMinusOneNoLongerDrawsNothing) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.doc["nodes"][0]["mesh"] = -1;
    expectRefused(b.writeGltf(dir, "m"), "nodes[0].mesh: must be a non-negative integer index (got -1)");
}

// --- Scene selection ---------------------------------------------------------------------------------------

TEST(LoaderLimits, NegativeSceneIndexIsRefusedAndUnsetIsTheDefault) {
    TempDir dir;
    const std::string path = triangleScene().writeGltf(dir, "s");
    EXPECT_EQ(loadScene(path).draws.size(), 1u);
    for (int i : {-1, -2, 1}) {
        LoadOptions o;
        o.sceneIndex = i;
        expectRefused(path, "scenes[" + std::to_string(i) + "]: no such scene (the file has 1", o);
    }
}

TEST(LoaderLimitsCli, NegativeSceneIsExitTwo) {
    TempDir dir;
    const std::string room = std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf";
    const std::string out = dir.file("o.png");
    const CommandResult r = runLampa("render " + room + " -o " + out + " --size 32x32 --scene -2");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("room.gltf: scenes[-2]: no such scene"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_EQ(runLampa("render " + room + " -o " + out + " --size 32x32 --scene 0 -q").status, 0);
}

TEST(LoaderLimitsCli, EnvironmentRaisesALimitAndBadValuesAreUsageErrors) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.doc["extras"] = json::parse(R"({"a":{"b":{"c":{"d":{"e":{"f":1}}}}}})");  // 7 levels with the root (the rest has 6)
    const std::string path = b.writeGltf(dir, "s");
    const std::string out = dir.file("o.png");
    const std::string cmd = std::string(LAMPA_BINARY) + " render " + path + " -o " + out + " --size 16x16 -q";
    CommandResult r = runCommand("LAMPA_MAX_JSON_DEPTH=6 " + cmd);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("extras.a.b.c...: 7 levels of JSON nesting exceed the limit of 6 (LAMPA_MAX_JSON_DEPTH=N raises it)"), std::string::npos) << r.output;
    EXPECT_EQ(runCommand("LAMPA_MAX_JSON_DEPTH=7 " + cmd).status, 0);
    for (const char* bad : {"abc", "-1", "0", "1e6", "", "99999999999999999999999", "5000"}) {
        r = runCommand(std::string("LAMPA_MAX_JSON_DEPTH='") + bad + "' " + cmd);
        EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("LAMPA_MAX_JSON_DEPTH="), std::string::npos) << r.output;
    }
    r = runCommand("LAMPA_MAX_NODES=x " + cmd);
    EXPECT_EQ(r.status, 2) << r.output;
}

// Every limit has a variable, and each default in the table is the one documented.
TEST(LoaderLimits, TableCoversEveryLimit) {
    const LoadLimits d;
    EXPECT_EQ(loadLimitTable().size(), sizeof(LoadLimits) / sizeof(uint64_t));
    for (const LimitInfo& l : loadLimitTable()) {
        EXPECT_EQ(std::string(l.env).rfind("LAMPA_MAX_", 0), 0u);
        EXPECT_GE(l.ceiling, d.*l.field) << l.env;
    }
    EXPECT_EQ(d.maxJsonDepth, 64u);
    EXPECT_EQ(d.maxNodes, 100000u);
    EXPECT_EQ(d.maxNodeDepth, 1024u);
    EXPECT_EQ(d.maxPrimitives, 100000u);
    EXPECT_EQ(d.maxDraws, 4096u);
    EXPECT_EQ(d.maxTriangles, 16u << 20);
}
