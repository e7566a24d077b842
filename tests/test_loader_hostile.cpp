// loadScene on hostile and broken files: each must be refused with an InputError that starts with the
// file path and names the offending object. Nothing outside the scene's folder may be read.
#include <sys/stat.h>

#include <cmath>
#include <limits>

#include "loader_test_support.h"

using namespace lampa;
using namespace lampa::test;

namespace {

GltfBuilder triangleScene() {
    GltfBuilder b;
    b.scene({b.node({{"mesh", b.triangleMesh()}})});
    return b;
}

// A .gltf whose only buffer has the given uri (and byteLength).
std::string withBufferUri(const TempDir& dir, const std::string& name, const std::string& uri, size_t len = 36) {
    GltfBuilder b = triangleScene();
    json d = b.doc;
    d["buffers"] = json::array({{{"uri", uri}, {"byteLength", len}}});
    dir.write(name, d.dump());
    return dir.file(name);
}

}  // namespace

TEST(LoaderHostile, PercentEncodedPathTraversalIsRefused) {
    TempDir outer;
    std::filesystem::create_directories(outer.path() / "scene");
    outer.write("secret.bin", std::string(36, 'x'));  // exists, right size, but outside the folder
    TempDir& dir = outer;
    const std::string path = withBufferUri(dir, "scene/t.gltf", "..%2Fsecret.bin");
    expectRefused(path, "buffers[0]: uri \"../secret.bin\" resolves outside the scene's folder");
    expectRefused(withBufferUri(dir, "scene/t2.gltf", "..%2F..%2F..%2F..%2F..%2Fetc%2Fpasswd"), "buffers[0]");
}

TEST(LoaderHostile, NoFallbackToTheCurrentDirectory) {
    TempDir dir;
    // tinygltf tries "./<uri>" when the scene folder lacks the file; lampa must not.
    const std::string cwdFile = "lampa_loader_cwd_probe.bin";
    { std::ofstream(cwdFile, std::ios::binary) << std::string(36, 'x'); }
    expectRefused(withBufferUri(dir, "t.gltf", cwdFile), "file not found");
    std::filesystem::remove(cwdFile);
}

TEST(LoaderHostile, UriNamingADirectoryIsRefused) {
    TempDir dir;
    std::filesystem::create_directories(dir.path() / "sub");
    expectRefused(withBufferUri(dir, "t.gltf", "sub"), "is not a regular file");
    expectRefused(withBufferUri(dir, "t2.gltf", "."), "buffers[0]");
}

TEST(LoaderHostile, AbsolutePathsAndSchemesAreRefused) {
    TempDir dir;
    expectRefused(withBufferUri(dir, "a.gltf", "/etc/passwd"), "is an absolute path");
    expectRefused(withBufferUri(dir, "b.gltf", "%2Fetc%2Fpasswd"), "is an absolute path");
    expectRefused(withBufferUri(dir, "c.gltf", "file:///etc/passwd"), "has a scheme");
    expectRefused(withBufferUri(dir, "d.gltf", "http://example.com/x.bin"), "has a scheme");
    expectRefused(withBufferUri(dir, "e.gltf", "data:text/plain;base64,AAAA", 3), "is not a buffer type");
}

TEST(LoaderHostile, SymlinkOutOfTheFolderIsRefused) {
    TempDir outer;
    std::filesystem::create_directories(outer.path() / "scene");
    outer.write("secret.bin", std::string(36, 'x'));
    std::filesystem::create_symlink(outer.path() / "secret.bin", outer.path() / "scene" / "link.bin");
    expectRefused(withBufferUri(outer, "scene/t.gltf", "link.bin"), "resolves outside the scene's folder");
}

TEST(LoaderHostile, FileSizeCapIsCheckedBeforeReading) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    const std::string path = b.writeGltf(dir, "big");
    LoadOptions o;
    o.limits.maxFileBytes = 16;
    expectRefused(path, "over the limit of 16", o);
    LoadOptions o2;
    o2.limits.maxBufferBytes = 8;
    expectRefused(path, "buffers[0]: 36 bytes of all buffers exceed the limit of 8 (LAMPA_MAX_BUFFER_BYTES=N raises it)", o2);
    LoadOptions o3;
    o3.limits.maxVertices = 2;
    expectRefused(path, "meshes[0].primitives[0]: 3 vertices: over the scene's vertex limit", o3);
}

TEST(LoaderHostile, IndexFieldsOutOfRangeAreRefused) {
    TempDir dir;
    {
        GltfBuilder b = triangleScene();
        b.doc["nodes"][0]["mesh"] = 7;
        expectRefused(b.writeGltf(dir, "mesh"), "nodes[0].mesh: refers to meshes[7], which does not exist");
    }
    {
        GltfBuilder b = triangleScene();
        b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 3;
        expectRefused(b.writeGltf(dir, "acc"), "meshes[0].primitives[0].attributes.POSITION: refers to accessors[3]");
    }
    {
        GltfBuilder b = triangleScene();
        b.doc["scenes"][0]["nodes"] = {4};
        expectRefused(b.writeGltf(dir, "scene"), "scenes[0].nodes[0]: refers to nodes[4], which does not exist");
    }
    {
        // tinygltf narrows integers to int; 2^32 would wrap to 0 and silently pass.
        GltfBuilder b = triangleScene();
        b.doc["nodes"][0]["mesh"] = 4294967296ll;
        expectRefused(b.writeGltf(dir, "wrap"), "nodes[0].mesh: integer out of range");
    }
}

TEST(LoaderHostile, IndexValueNotLessThanVertexCountIsRefused) {
    TempDir dir;
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int idx = b.indices(std::vector<uint16_t>{0, 1, 3}, kU16);
    b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}})}})});
    expectRefused(b.writeGltf(dir, "oob"), "meshes[0].primitives[0].indices: index 3 at position 2 is not less than the vertex count 3");
}

// lampa's _LAMPA_NORMAL is read as three floats a vertex: a SCALAR (or normalized) accessor of the right count
// was read past its end (found by hand with the ASan build: a heap-buffer-overflow in convertPrimitive).
TEST(LoaderHostile, LampaNormalOfAnotherFormatIsRefused) {
    TempDir dir;
    GltfBuilder b;
    const int pos = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const float three[3] = {1, 2, 3};
    const int scalar = b.accessor({{"bufferView", b.view(three, sizeof three, 34962)}, {"componentType", kF32},
                                   {"count", 3}, {"type", "SCALAR"}});
    b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", pos}, {"_LAMPA_NORMAL", scalar}}}})}})});
    expectRefused(b.writeGltf(dir, "normal"), "meshes[0].primitives[0].attributes._LAMPA_NORMAL: _LAMPA_NORMAL must be a float VEC3 accessor");
    GltfBuilder c;  // the same for _LAMPA_COLOR, four floats a vertex
    const int cpos = c.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int vec3 = c.vec3s({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
    c.scene({c.node({{"mesh", c.mesh({{"attributes", {{"POSITION", cpos}, {"_LAMPA_COLOR", vec3}}}})}})});
    expectRefused(c.writeGltf(dir, "colour"), "meshes[0].primitives[0].attributes._LAMPA_COLOR: _LAMPA_COLOR must be a float VEC4 accessor");
    GltfBuilder f;  // _LAMPA_FOG_COORD: one float a vertex, finite (as every float accessor)
    const int fpos = f.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int fvec3 = f.vec3s({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
    f.scene({f.node({{"mesh", f.mesh({{"attributes", {{"POSITION", fpos}, {"_LAMPA_FOG_COORD", fvec3}}}})}})});
    expectRefused(f.writeGltf(dir, "fogvec"), "meshes[0].primitives[0].attributes._LAMPA_FOG_COORD: _LAMPA_FOG_COORD must be a float SCALAR accessor");
    GltfBuilder n;
    const int npos = n.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const float coords[3] = {1, std::numeric_limits<float>::infinity(), 3};
    const int ncoord = n.accessor({{"bufferView", n.view(coords, sizeof coords, 34962)}, {"componentType", kF32},
                                   {"count", 3}, {"type", "SCALAR"}});
    n.scene({n.node({{"mesh", n.mesh({{"attributes", {{"POSITION", npos}, {"_LAMPA_FOG_COORD", ncoord}}}})}})});
    expectRefused(n.writeGltf(dir, "foginf"), "accessors[1]: element 1 is not a finite number");
}

TEST(LoaderHostile, AccessorOutsideItsBufferViewIsRefused) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.doc["accessors"][0]["count"] = 4;  // 4 * 12 bytes in a 36-byte view
    expectRefused(b.writeGltf(dir, "acc"), "accessors[0]: 4 elements of 12 bytes at stride 12 from byteOffset 0 do not fit in bufferViews[0] (36 bytes)");
    GltfBuilder c = triangleScene();
    c.doc["accessors"][0]["byteOffset"] = 4000000000ll;  // beyond int32: refused before tinygltf narrows it
    expectRefused(c.writeGltf(dir, "acc2"), "accessors[0].byteOffset");
    GltfBuilder d = triangleScene();
    d.doc["accessors"][0]["byteOffset"] = 8;
    expectRefused(d.writeGltf(dir, "acc3"), "accessors[0]");
}

TEST(LoaderHostile, BufferViewOutsideItsBufferIsRefused) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.doc["bufferViews"][0]["byteLength"] = 40;
    expectRefused(b.writeGltf(dir, "bv"), "bufferViews[0]: byteOffset 0 + byteLength 40 exceeds buffers[0] (36 bytes)");
    GltfBuilder c = triangleScene();
    c.doc["bufferViews"][0]["buffer"] = 2;
    expectRefused(c.writeGltf(dir, "bv2"), "bufferViews[0].buffer: refers to buffers[2]");
}

TEST(LoaderHostile, NodeCyclesAndSharedChildrenAreRefused) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.node({{"children", {2}}});
    b.node({{"children", {1}}});
    expectRefused(b.writeGltf(dir, "cycle"), "is part of a cycle in the node hierarchy");
    GltfBuilder c = triangleScene();
    c.doc["nodes"][0]["children"] = {0};
    expectRefused(c.writeGltf(dir, "self"), "nodes[0].children: a node cannot be its own child");
    GltfBuilder d = triangleScene();
    const int child = d.node(json::object());
    d.node({{"children", {child}}});
    d.node({{"children", {child}}});
    expectRefused(d.writeGltf(dir, "twoparents"), "nodes[1]: has two parents");
}

TEST(LoaderHostile, NonFiniteNumbersAreRefused) {
    TempDir dir;
    {
        GltfBuilder b;
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const std::vector<glm::vec3> p = {{0, 0, 0}, {nan, 0, 0}, {0, 1, 0}};
        const int v = b.view(p.data(), sizeof(glm::vec3) * 3, 34962);
        const int acc = b.accessor({{"bufferView", v}, {"componentType", kF32}, {"count", 3}, {"type", "VEC3"},
                                    {"min", {0, 0, 0}}, {"max", {1, 1, 0}}});
        b.scene({b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", acc}}}})}})});
        expectRefused(b.writeGltf(dir, "nan"), "accessors[0]: element 1 is not a finite number");
    }
    {
        GltfBuilder b = triangleScene();
        const std::string path = b.writeGltf(dir, "inf");
        std::string text;
        { std::ifstream in(path); text.assign(std::istreambuf_iterator<char>(in), {}); }
        const std::string from = "\"mesh\":0";
        text.replace(text.find(from), from.size(), "\"mesh\":0,\"translation\":[1e999,0,0]");
        dir.write("inf.gltf", text);
        expectRefused(path, "1e999");  // nlohmann refuses the overflow as invalid JSON
    }
}

TEST(LoaderHostile, UnsupportedRequiredExtensionIsRefused) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.use("KHR_draco_mesh_compression", true);
    expectRefused(b.writeGltf(dir, "draco"), "extensionsRequired: \"KHR_draco_mesh_compression\" is not implemented by lampa");
    GltfBuilder c = triangleScene();
    c.use("KHR_materials_sheen", true);
    expectRefused(c.writeGltf(dir, "sheen"), "\"KHR_materials_sheen\" is not implemented");
    GltfBuilder d = triangleScene();
    d.use("KHR_materials_sheen");  // used, not required: ignored with a warning
    EXPECT_FALSE(loadScene(d.writeGltf(dir, "sheen2")).warnings.empty());
    GltfBuilder e = triangleScene();  // implemented since issue 10: accepted when required
    e.use("KHR_texture_transform", true);
    e.use("KHR_materials_unlit", true);
    EXPECT_NO_THROW(loadScene(e.writeGltf(dir, "tt")));
}

TEST(LoaderHostile, VersionsAreChecked) {
    TempDir dir;
    GltfBuilder b = triangleScene();
    b.doc["asset"]["version"] = "1.0";
    expectRefused(b.writeGltf(dir, "v1"), "asset.version");
    GltfBuilder c = triangleScene();
    c.doc["asset"]["minVersion"] = "2.1";
    c.doc["asset"]["version"] = "2.1";
    expectRefused(c.writeGltf(dir, "v21"), "asset.minVersion: the file needs glTF 2.1");
}

TEST(LoaderHostile, BrokenContainersAreRefused) {
    TempDir dir;
    dir.write("empty.glb", "");
    expectRefused(dir.file("empty.glb"), "GLB: file is shorter than the 12-byte header");
    dir.write("junk.gltf", "{ not json");
    expectRefused(dir.file("junk.gltf"), "invalid JSON");
    GltfBuilder b = triangleScene();
    const std::string glb = b.writeGlb(dir, "ok");
    std::string bytes;
    { std::ifstream in(glb, std::ios::binary); bytes.assign(std::istreambuf_iterator<char>(in), {}); }
    dir.write("short.glb", bytes.substr(0, bytes.size() - 4));
    expectRefused(dir.file("short.glb"), "GLB: header length");
    EXPECT_NO_THROW(loadScene(glb));
    expectRefused(dir.file("missing.gltf"), "cannot open");
}

TEST(LoaderHostile, BadKhrLightValuesAreRefused) {
    TempDir dir;
    const std::vector<std::pair<json, std::string>> cases = {
        {{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.8}, {"outerConeAngle", 0.5}}}}, "lights[0].spot.innerConeAngle"},
        {{{"type", "spot"}, {"spot", {{"outerConeAngle", 2.0}}}}, "lights[0].spot.outerConeAngle"},
        {{{"type", "point"}, {"intensity", -1}}, "lights[0].intensity: must be >= 0"},
        {{{"type", "point"}, {"range", 0}}, "lights[0].range: must be > 0"},
        {{{"type", "spot"}}, "lights[0].spot: required"},
        {{{"type", "laser"}}, "lights[0].type"},
        {{{"type", "point"}, {"color", {2, 0, 0}}}, "lights[0].color"},
    };
    int n = 0;
    for (const auto& [light, needle] : cases) {
        GltfBuilder b = triangleScene();
        b.use("KHR_lights_punctual");
        b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({light});
        expectRefused(b.writeGltf(dir, "l" + std::to_string(n++)), needle);
    }
    GltfBuilder b = triangleScene();
    b.use("KHR_lights_punctual");
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}}});
    b.doc["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 3;
    expectRefused(b.writeGltf(dir, "lref"), "nodes[0].extensions.KHR_lights_punctual.light: refers to extensions.KHR_lights_punctual.lights[3], which does not exist");
}
