// One truth per value (issue 23 item 2; docs/LAMPA_fixed_function.md, "glTF and the extension"): a light or
// material value given both by glTF and by LAMPA_fixed_function agrees, or the loader warns naming both fields
// and which one is drawn; the scenes in scenes/ carry no such pair.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

size_t truthWarnings(const Scene& s, std::string* all = nullptr) {
    size_t n = 0;
    for (const std::string& w : s.warnings)
        if (w.find("one truth per value") != std::string::npos) {
            ++n;
            if (all) *all += w + "\n";
        }
    return n;
}

TEST(ValueAgreement, TheProjectsScenesHaveNoContradictingPair) {
    size_t scenes = 0;
    for (const auto& e : fs::directory_iterator(fs::path(LAMPA_SOURCE_DIR) / "scenes")) {
        if (e.path().extension() != ".gltf") continue;
        ++scenes;
        std::string said;
        EXPECT_EQ(truthWarnings(loadScene(e.path().string()), &said), 0u) << said;
    }
    EXPECT_GE(scenes, 30u);
}

class RoomEdit : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lampa-value-agreement-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        fs::copy_file(fs::path(LAMPA_SOURCE_DIR) / "scenes" / "room.bin", dir_ / "room.bin",
                      fs::copy_options::overwrite_existing);
        std::ifstream in(fs::path(LAMPA_SOURCE_DIR) / "scenes" / "room.gltf");
        doc_ = json::parse(in);
    }
    void TearDown() override { fs::remove_all(dir_); }
    Scene load() {
        const fs::path p = dir_ / "room.gltf";
        std::ofstream(p) << doc_.dump();
        return loadScene(p.string());
    }
    json& light(int i) { return doc_["extensions"]["KHR_lights_punctual"]["lights"][size_t(i)]; }
    fs::path dir_;
    json doc_;
};

// The edit the issue saw ignored: a KHR light colour changed while the extension's diffuse stays.
TEST_F(RoomEdit, AChangedLightColourThatTheExtensionOverridesIsSaid) {
    EXPECT_EQ(truthWarnings(load()), 0u);
    light(0)["color"] = json::array({0.2, 0.4, 1.0});
    std::string said;
    EXPECT_EQ(truthWarnings(load(), &said), 1u) << said;
    EXPECT_NE(said.find("lights[0].color gives GL_DIFFUSE (0.2,0.4,1)"), std::string::npos) << said;
    EXPECT_NE(said.find("lights[0].extensions.LAMPA_fixed_function.diffuse gives"), std::string::npos) << said;
    EXPECT_NE(said.find("the extension's value is drawn"), std::string::npos) << said;
    // Without the extension's diffuse the glTF colour is drawn (L3: point and spot lights take color) and agrees.
    light(0)["extensions"]["LAMPA_fixed_function"].erase("diffuse");
    const Scene s = load();
    EXPECT_EQ(truthWarnings(s), 0u);
    EXPECT_FLOAT_EQ(s.lightPool[0].diffuse.b, 1.0f);
}

TEST_F(RoomEdit, SpotConesIntensityAndMaterialColoursAreCompared) {
    light(1)["spot"]["outerConeAngle"] = 0.5;  // spotCutoff says otherwise (and the exponent from the cones too)
    light(1)["intensity"] = 3.0;               // the extension's attenuation (1,0,1) says otherwise
    json& m = doc_["materials"][0];
    m["pbrMetallicRoughness"]["baseColorFactor"] = json::array({0.0, 0.0, 0.0, 1.0});
    std::string said;
    const size_t n = truthWarnings(load(), &said);
    EXPECT_NE(said.find("spot.outerConeAngle gives GL_SPOT_CUTOFF"), std::string::npos) << said;
    EXPECT_NE(said.find("spot.innerConeAngle gives GL_SPOT_EXPONENT"), std::string::npos) << said;
    EXPECT_NE(said.find("lights[1].intensity gives the attenuation (1,0,0.333333)"), std::string::npos) << said;
    const bool tracks = m["extensions"]["LAMPA_fixed_function"].contains("colorMaterial");
    EXPECT_EQ(said.find("materials[0].pbrMetallicRoughness.baseColorFactor gives GL_DIFFUSE") != std::string::npos, !tracks)
        << said;
    EXPECT_EQ(n, tracks ? 3u : 4u) << said;
}

}  // namespace
}  // namespace lampa
