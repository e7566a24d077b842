// The viewer's state files (engine/scene/state_json.h): exact round trips, validation that names the file
// and the field, and a state applied to a freshly loaded scene rendering the same pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "test_vulkan.h"
#include "scene/camera.h"
#include "io/error.h"
#include "gltf/gltf_loader.h"
#include "scene/state_json.h"
#include "test_support.h"
#include "vk/headless_renderer.h"

namespace lampa {
namespace {

using nlohmann::json;

Scene editedScene() {
    Material m = defaultMaterial();
    m.name = "probe";
    Scene s = test::singleSurfaceScene(test::squareGrid(2, 1.0f), m);
    s.materials.push_back(defaultMaterial());
    s.materials.back().name = "second";
    s.lightNames = {"key"};
    // Values that do not survive a naive float print: thirds, tenths, tiny and huge magnitudes.
    GlLight& l = s.gl.lights[3];
    l.enabled = true;
    l.ambient = {1.0f / 3.0f, 0.1f, std::nextafter(0.5f, 1.0f), 1};
    l.diffuse = {2.5f, 1e-30f, 3.0e38f, 0.7f};
    l.position = {0.1f, -7.741018e-09f, 2.25f, 1};
    l.spotDirection = {0, -1, 0.2f};
    l.spotCutoff = 33.3f;
    l.spotExponent = 127.9f;
    l.linearAttenuation = 0.15f;
    l.quadraticAttenuation = 0.06f;
    s.gl.lightModel.ambient = {0.12f, 0.12f, 0.13f, 1};
    s.gl.lightModel.colorControl = ColorControl::SeparateSpecular;
    s.gl.lightModel.localViewer = true;
    s.gl.shadeModel = ShadeModel::Flat;
    s.gl.frontFace = FrontFace::CW;
    s.gl.normalize = true;
    s.gl.cullFace = CullMode::FrontAndBack;
    s.gl.lightModel.twoSide = std::nullopt;
    s.materials[0].gl.front.shininess = 24.7f;
    s.materials[0].gl.back.emission = {0.01f, 0.02f, 0.03f, 1};
    s.materials[0].gl.colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
    s.materials[0].gl.colorMaterialFace = Face::Back;
    s.materials[1].doubleSided = true;
    return s;
}

Camera oddCamera() {
    Camera c;
    c.name = "shot";
    c.yfov = 1.0122909f;
    c.znear = 0.05f;
    c.zfar = std::nullopt;
    c.aspect = 1.7777778f;
    c.world = glm::mat4(glm::vec4(0.787228f, -7.741018e-09f, -0.616662f, 0), glm::vec4(-0.134246f, 0.976016f, -0.171378f, 0),
                        glm::vec4(0.601872f, 0.217698f, 0.768347f, 0), glm::vec4(1.9f, 1.7f, 2.25f, 1));
    return c;
}

bool sameBits(const glm::mat4& a, const glm::mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A saved state, printed and parsed again, as a file would carry it.
json throughText(const json& j) { return json::parse(j.dump(2)); }

TEST(StateJson, RoundTripIsExact) {
    const Scene edited = editedScene();
    const Camera cam = oddCamera();
    const json state = throughText(saveState(edited, cam, 333, 277));
    EXPECT_EQ(state["lampa_state"], kStateVersion);

    Material m = defaultMaterial();
    m.name = "probe";
    Scene fresh = test::singleSurfaceScene(test::squareGrid(2, 1.0f), m);
    fresh.materials.push_back(defaultMaterial());
    fresh.materials.back().name = "second";
    Camera freshCam;
    applyState(fresh, freshCam, state, "shot.json");
    EXPECT_TRUE(fresh.gl == edited.gl);
    ASSERT_EQ(fresh.materials.size(), edited.materials.size());
    for (size_t i = 0; i < fresh.materials.size(); ++i) {
        EXPECT_TRUE(fresh.materials[i].gl == edited.materials[i].gl) << i;
        EXPECT_EQ(fresh.materials[i].doubleSided, edited.materials[i].doubleSided) << i;
    }
    EXPECT_EQ(fresh.gl.cullFace, edited.gl.cullFace);
    EXPECT_EQ(fresh.gl.lightModel.twoSide, edited.gl.lightModel.twoSide);
    EXPECT_EQ(freshCam.name, cam.name);
    EXPECT_EQ(freshCam.yfov, cam.yfov);
    EXPECT_EQ(freshCam.znear, cam.znear);
    EXPECT_EQ(freshCam.zfar, cam.zfar);
    EXPECT_EQ(freshCam.aspect, cam.aspect);
    EXPECT_TRUE(sameBits(freshCam.world, cam.world));
    int w = 0, h = 0;
    stateSize(state, w, h, "shot.json");
    EXPECT_EQ(w, 333);
    EXPECT_EQ(h, 277);
    // Saving again gives the same document: nothing drifts through a second round.
    json again = saveState(fresh, freshCam, 333, 277), first = state;
    again.erase("info");  // informational (scene path, light names), not applied
    first.erase("info");
    EXPECT_EQ(again, first);
}

// The state file does not carry LAMPA_fixed_function 1.2's per-fragment state: applying one keeps the scene's.
TEST(StateJson, ApplyingAStateKeepsTheScenesDepthBlendAndColorMask) {
    const Scene edited = editedScene();
    const json state = throughText(saveState(edited, oddCamera(), 64, 64));
    Material m = defaultMaterial();
    m.name = "probe";
    Scene fresh = test::singleSurfaceScene(test::squareGrid(2, 1.0f), m);
    fresh.materials.push_back(defaultMaterial());
    fresh.materials.back().name = "second";
    fresh.gl.depth = DepthState{true, CompareFunc::LessEqual, false};
    fresh.gl.blend = sceneBlend(true);
    fresh.gl.colorMask = ColorMask{true, false, true, true};
    Camera cam;
    applyState(fresh, cam, state, "shot.json");
    EXPECT_EQ(fresh.gl.depth, (DepthState{true, CompareFunc::LessEqual, false}));
    EXPECT_EQ(fresh.gl.blend, sceneBlend(true));
    EXPECT_EQ(fresh.gl.colorMask, (ColorMask{true, false, true, true}));
    EXPECT_EQ(fresh.gl.lighting, edited.gl.lighting);  // the rest is the state file's
}

TEST(StateJson, WritesShortDecimals) {
    const json state = saveState(editedScene(), oddCamera(), 10, 10);
    const std::string text = state.dump();
    EXPECT_NE(text.find("0.12"), std::string::npos);
    EXPECT_EQ(text.find("0.11999999"), std::string::npos) << "floats are written as their shortest decimal";
}

// Applies `state` to the edited scene and expects an InputError naming the file and `field`.
void expectRejected(const json& state, const std::string& field) {
    Scene s = editedScene();
    const GlState before = s.gl;
    Camera c = oddCamera();
    try {
        applyState(s, c, state, "shot.json");
        ADD_FAILURE() << "accepted a state with a bad " << field;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind("shot.json: ", 0), 0u) << msg;
        EXPECT_NE(msg.find(field), std::string::npos) << msg;
    }
    EXPECT_TRUE(s.gl == before) << "a rejected state must change nothing";
}

TEST(StateJson, ValidationNamesTheField) {
    const json good = saveState(editedScene(), oddCamera(), 64, 48);
    json j = good;
    j["lampa_state"] = kStateVersion + 1;
    expectRejected(j, "lampa_state");
    j = good;
    j.erase("lampa_state");
    expectRejected(j, "lampa_state");
    j = good;
    j["gl"]["lights"][2]["spotCutoff"] = 120;
    expectRejected(j, "gl.lights[2].spotCutoff");
    j = good;
    j["gl"]["lights"][5]["linearAttenuation"] = -1;
    expectRejected(j, "gl.lights[5].linearAttenuation");
    j = good;
    j["gl"]["lights"][0]["diffuse"] = json::array({1, 1, 1});
    expectRejected(j, "gl.lights[0].diffuse");
    j = good;
    j["gl"]["lights"][0]["ambient"][1] = "x";
    expectRejected(j, "gl.lights[0].ambient[1]");
    j = good;
    j["gl"]["lights"].erase(7);
    expectRejected(j, "gl.lights");
    j = good;
    j["gl"]["shadeModel"] = "PHONG";
    expectRejected(j, "gl.shadeModel");
    j = good;
    j["gl"]["lightModel"].erase("localViewer");
    expectRejected(j, "gl.lightModel.localViewer");
    j = good;
    j["gl"]["lighting"] = 1;
    expectRejected(j, "gl.lighting");
    j = good;
    j["gl"]["fog"] = true;
    expectRejected(j, "gl.fog");
    j = good;
    j["gl"]["cullFace"] = "SIDEWAYS";
    expectRejected(j, "gl.cullFace");
    j = good;
    // Issue 8: the extension refused attenuation (0, 0, 0) and the state file accepted it; lampa then drew
    // 1877 of 3072 pixels black where OSMesa drew them white. One rule now (gl/gl_limits.h).
    j["gl"]["lights"][0]["constantAttenuation"] = 0;
    j["gl"]["lights"][0]["linearAttenuation"] = 0;
    j["gl"]["lights"][0]["quadraticAttenuation"] = 0;
    expectRejected(j, "gl.lights[0].attenuation: (0, 0, 0): the attenuation factors must not all be 0");
    j = good;
    j["gl"]["lights"][3]["spotDirection"] = {0, 0, 0};
    expectRejected(j, "gl.lights[3].spotDirection: must not be zero");
    j = good;
    j["materials"][0]["front"]["shininess"] = 129;
    expectRejected(j, "materials[0].front.shininess");
    j = good;
    j["materials"][1]["name"] = "other";
    expectRejected(j, "materials[1].name");
    j = good;
    j["materials"].erase(1);
    expectRejected(j, "materials");
    j = good;
    j["camera"]["world"].erase(0);
    expectRejected(j, "camera.world");
    j = good;
    j["camera"]["znear"] = 0;
    expectRejected(j, "camera.znear");
    j = good;
    j["size"] = json::array({0, 48});
    expectRejected(j, "size[0]");
    expectRejected(json::array(), "expected a JSON object");
}

TEST(StateJson, FilesRoundTripAndNameThePath) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("lampa-state-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "shot.json").string();
    const json state = saveState(editedScene(), oddCamera(), 64, 48);
    writeStateFile(path, state);
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    EXPECT_EQ(readStateFile(path), state);
    {
        std::ofstream(path) << "{ \"lampa_state\": 1, ";
    }
    try {
        readStateFile(path);
        ADD_FAILURE() << "parsed a truncated file";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_THROW(readStateFile((dir / "missing.json").string()), InputError);
    std::ofstream(dir / "file") << "a file, not a folder";
    EXPECT_THROW(writeStateFile((dir / "file" / "dir.json").string(), state), OutputError);
    std::filesystem::remove_all(dir);
}

// The point of the file: a state saved from an edited scene, applied to the scene loaded afresh,
// renders exactly the same pixels.
TEST(StateJson, AppliedStateRendersTheSamePixels) {
    const std::string room = std::string(LAMPA_SOURCE_DIR) + "/scenes/room.gltf";
    Scene edited = loadScene(room);
    Camera cam = selectCamera(edited, "");
    edited.gl.lights[0].diffuse = {0.3f, 0.9f, 1.0f / 3.0f, 1};
    edited.gl.lights[1].enabled = false;
    edited.gl.lightModel.twoSide = true;
    edited.gl.cullFace = CullMode::None;
    ASSERT_FALSE(edited.materials.empty());
    edited.materials[0].gl.front.diffuse = {0.9f, 0.1f, 0.2f, 1};
    cam.world[3] += glm::vec4(0.123f, -0.05f, 0.01f, 0);
    const json state = throughText(saveState(edited, cam, 96, 54));

    Scene fresh = loadScene(room);
    Camera freshCam;
    applyState(fresh, freshCam, state, "room-state.json");

    const FrameSettings settings{.width = 96, .height = 54};
    vk::HeadlessRenderer a(edited, test::contextOptions());
    const Image expected = a.render(viewSetup(cam, 96, 54), settings);
    vk::HeadlessRenderer b(fresh, test::contextOptions());
    const Image actual = b.render(viewSetup(freshCam, 96, 54), settings);
    EXPECT_EQ(a.validationMessageCount() + b.validationMessageCount(), 0);
    ASSERT_EQ(actual.rgba.size(), expected.rgba.size());
    EXPECT_TRUE(actual.rgba == expected.rgba);
    Scene unedited = loadScene(room);
    vk::HeadlessRenderer c(unedited, test::contextOptions());
    EXPECT_FALSE(c.render(viewSetup(selectCamera(unedited, ""), 96, 54), settings).rgba == expected.rgba)
        << "the edits must show, or the test proves nothing";
}

}  // namespace
}  // namespace lampa
