// Exactness as a measured property: every scene in scenes/ and every corpus model, at each of its cameras,
// rendered by lampa (Vulkan, lavapipe) and by the GL reference (OSMesa, llvmpipe) in both clip conventions.
// Required: RGBA8 bit-identical to the vulkan-convention reference, only tie-rule pixels against the gl
// convention, RGBA32F bit-identical, zero validation messages -- or, where a residual is measured and
// explained (docs/exactness.md), no worse than the pinned residual below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "test_vulkan.h"
#include "scene/camera.h"
#include "scene/frame_plan.h"
#include "io/error.h"
#include "gltf/gltf_loader.h"
#include "image/image_compare.h"
#include "reference/reference_renderer.h"
#include "test_support.h"
#include "vk/headless_renderer.h"
#include "vk/pipeline.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 256, kHeight = 192;

// A measured residual: the most a case may differ. Cases not listed must agree exactly.
struct Pin {
    const char* scene;   // file stem
    const char* camera;  // camera name ("auto" for the auto-fit camera)
    size_t vsVulkanPixels;
    int vsVulkanMaxDelta;
    size_t lightingPixels;       // differing from both references
    size_t floatDifferingPixels;  // RGBA32F pixels not bit-identical
    const char* why;             // docs/exactness.md section
};
// Measured at 256x192 with: lampa_tests --gtest_filter='*Agreement*' (the table is printed per case);
// explained in docs/exactness.md, "Measured agreement".
// None at present: every case is exact (RGBA8 against the vulkan convention, RGBA32F bit for bit). The last
// one, a float pixel of demo_diffuse a few ULP below 0, went with the fragment clamp (docs/exactness.md).
const std::vector<Pin> kPins = {};

Pin pinFor(const std::string& scene, const std::string& camera) {
    for (const Pin& p : kPins)
        if (scene == p.scene && camera == p.camera) return p;
    return {"", "", 0, 0, 0, 0, "exact"};
}

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

void saveFailure(const std::string& scene, const std::string& camera, const Image& lampaImg, const Image& ref) {
    const fs::path dir = fs::path("agreement-failures") / stem(scene) / camera;
    fs::create_directories(dir);
    writePng((dir / "actual-lampa.png").string(), lampaImg);
    writePng((dir / "expected-reference-vulkan.png").string(), ref);
    writePng((dir / "diff.png").string(), diffHeatmap(ref, lampaImg));
    std::printf("    images: %s/{actual-lampa,expected-reference-vulkan,diff}.png\n", fs::absolute(dir).c_str());
}

void checkScene(const std::string& path, const Scene& scene) {
    std::vector<Camera> cameras = scene.cameras;
    if (cameras.empty()) cameras.push_back(autoFitCamera(scene));
    vk::HeadlessRenderer lampaRenderer(scene, test::contextOptions());
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    const FrameSettings frame{.width = kWidth, .height = kHeight};
    constexpr auto kGl = reference::ClipConvention::Gl, kVulkan = reference::ClipConvention::Vulkan;
    for (const Camera& cam : cameras) {
        SCOPED_TRACE(path + " camera " + cam.name);
        const ViewSetup view = viewSetup(cam, kWidth, kHeight);
        const Image lampaImg = lampaRenderer.render(view, frame);
        const Image refGl = ref.render(scene, view, frame, kGl);
        const Image refVk = ref.render(scene, view, frame, kVulkan);
        const FloatDiff f =
            compareFloatImages(ref.renderFloat(scene, view, frame, kVulkan), lampaRenderer.renderFloat(view, frame));
        const ImageDiff vsVk = compareImages(refVk, lampaImg), vsGl = compareImages(refGl, lampaImg);
        const TieRuleCounts tie = classifyTieRule(lampaImg, refGl, refVk);
        std::printf("| %-34s | %-14s | %6zu | %5zu (%zu tie, %zu lighting) | %5zu | %3d | %8.4f%% |\n",
                    stem(path).c_str(), cam.name.c_str(), vsVk.pixels, vsGl.differing, tie.tieRule, tie.lighting,
                    vsVk.differing, std::max(vsVk.any.delta, vsGl.any.delta), f.percentIdentical());
        const Pin pin = pinFor(stem(path), cam.name);
        EXPECT_LE(vsVk.differing, pin.vsVulkanPixels) << "vs vulkan convention: first at (" << vsVk.any.x << ","
                                                      << vsVk.any.y << ") max " << vsVk.any.delta;
        EXPECT_LE(vsVk.any.delta, pin.vsVulkanMaxDelta);
        EXPECT_LE(tie.lighting, pin.lightingPixels) << "pixels differing from both references";
        const size_t floatDiffering = f.pixels - f.identical;
        EXPECT_LE(floatDiffering, pin.floatDifferingPixels) << "RGBA32F, max " << f.maxUlp << " ULP";
        if (vsVk.differing > pin.vsVulkanPixels || tie.lighting > pin.lightingPixels) saveFailure(path, cam.name, lampaImg, refVk);
        if (vsVk.differing < pin.vsVulkanPixels || floatDiffering < pin.floatDifferingPixels)
            std::printf("    better than pinned (%zu px, %zu float px): tighten the pin in test_agreement.cpp\n",
                        pin.vsVulkanPixels, pin.floatDifferingPixels);
    }
    EXPECT_EQ(lampaRenderer.validationMessageCount(), 0) << "Vulkan validation messages";
}

std::vector<std::string> projectScenes() {
    std::vector<std::string> out;
    const fs::path dir = fs::path(LAMPA_SOURCE_DIR) / "scenes";
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".gltf") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

// The `main` column of corpus/valid/MANIFEST.tsv, as paths.
std::vector<std::string> corpusModels() {
    std::vector<std::string> out;
    std::ifstream in(test::corpusDir() + "/valid/MANIFEST.tsv");
    std::string line;
    int mainColumn = -1;
    while (std::getline(in, line)) {
        std::vector<std::string> cols;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, '\t')) cols.push_back(c);
        if (mainColumn < 0) {
            for (size_t i = 0; i < cols.size(); ++i)
                if (cols[i] == "main") mainColumn = int(i);
            if (mainColumn < 0) break;
            continue;
        }
        if (size_t(mainColumn) < cols.size() && !cols[size_t(mainColumn)].empty())
            out.push_back(test::corpusDir() + "/" + cols[size_t(mainColumn)]);
    }
    return out;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
    std::string s = stem(info.param);
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s + "_" + std::to_string(info.index);
}

class SceneAgreement : public ::testing::TestWithParam<std::string> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SceneAgreement);

TEST(SceneAgreementSet, ProjectHasScenes) { EXPECT_FALSE(projectScenes().empty()) << "no scenes/*.gltf"; }

// How many glTF scenes a .gltf file holds (demo_cull keeps one per cull mode): each is compared.
int gltfSceneCount(const std::string& path) {
    std::ifstream in(path);
    const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
    if (doc.is_discarded() || !doc.contains("scenes") || !doc["scenes"].is_array()) return 1;
    return std::max<int>(1, int(doc["scenes"].size()));
}

TEST_P(SceneAgreement, MatchesTheReference) {
    const int count = gltfSceneCount(GetParam());
    for (int i = 0; i < count; ++i) {
        SCOPED_TRACE("glTF scene " + std::to_string(i));
        LoadOptions options;
        options.sceneIndex = i;
        const Scene scene = loadScene(GetParam(), options);
        EXPECT_GE(scene.cameras.size(), 1u) << "project scenes bring their own cameras";
        checkScene(count > 1 ? GetParam() + "#" + std::to_string(i) : GetParam(), scene);
    }
}
INSTANTIATE_TEST_SUITE_P(Scenes, SceneAgreement, ::testing::ValuesIn(projectScenes()), testName);

// Past the renderer's budget of specialised vertex keys (vk::kMaxVertexKeys) draws use the generic pipeline,
// which decides the key per vertex: the same pixels. 96 small spheres, each with a node state block of its
// own (1..8 lights, local viewer, GL_NORMALIZE, two-sided lighting, GL_RESCALE_NORMAL), over the eight-light
// demo: 96 distinct keys, so the later ones are drawn by the generic pipeline.
TEST(SceneAgreementSet, DrawsPastTheVertexKeyBudgetMatchTheReference) {
    Scene scene = loadScene((fs::path(LAMPA_SOURCE_DIR) / "scenes" / "demo_eight_lights.gltf").string());
    const auto sphere = std::find_if(scene.draws.begin(), scene.draws.end(), [](const DrawItem& d) { return d.nodeName == "sphere"; });
    ASSERT_NE(sphere, scene.draws.end());
    const DrawItem base = *sphere;
    for (int k = 0; k < 96; ++k) {
        NodeState b;
        b.lights = std::vector<int>();
        for (int l = 0; l <= k % 8; ++l) b.lights->push_back(l);
        b.localViewer = ((k >> 3) & 1) != 0;
        b.normalize = ((k >> 4) & 1) != 0;
        b.twoSide = ((k >> 5) & 1) != 0;
        b.rescaleNormal = k >= 64;
        scene.nodeStates.push_back(b);
        DrawItem d = base;
        d.nodeName = "sphere_" + std::to_string(k);
        d.world = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-1.8f + 0.4f * float(k % 10), 0.15f, -1.8f + 0.4f * float(k / 10))),
                             glm::vec3(0.12f));
        d.state = int(scene.nodeStates.size()) - 1;
        scene.draws.push_back(d);
    }
    FramePlan plan;
    planFrame(plan, scene, viewSetup(scene.cameras.at(0), kWidth, kHeight));
    std::set<std::vector<int>> keys;
    for (const PlannedDraw& d : plan.draws) {
        std::vector<int> k{d.vertex.flags, d.vertex.colorMaterial, d.vertex.lightCount};
        k.insert(k.end(), d.vertex.light.begin(), d.vertex.light.end());
        keys.insert(k);
    }
    EXPECT_GT(keys.size(), vk::kMaxVertexKeys) << "the scene must reach past the budget";
    checkScene("many_vertex_keys", scene);
}

class CorpusAgreement : public ::testing::TestWithParam<std::string> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CorpusAgreement);

TEST(CorpusAgreementSet, CorpusPresent) {
    if (!test::haveCorpus()) GTEST_SKIP() << "skipped: corpus not found (" << test::corpusDir() << ")";
    EXPECT_FALSE(corpusModels().empty()) << "MANIFEST.tsv lists no models";
}

TEST_P(CorpusAgreement, MatchesTheReference) {
    std::optional<Scene> scene;
    try {
        scene = loadScene(GetParam());
    } catch (const InputError& e) {
        GTEST_SKIP() << "refused by the loader: " << e.what();
    }
    checkScene(GetParam(), *scene);
}
INSTANTIATE_TEST_SUITE_P(Corpus, CorpusAgreement, ::testing::ValuesIn(corpusModels()), testName);

}  // namespace
}  // namespace lampa
