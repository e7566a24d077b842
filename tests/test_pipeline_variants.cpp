// Every compiled shader variant links (engine/vk/pipeline.cpp, shaders/CMakeLists.txt): each of the 2 x 64
// module pairs declares its own varyings, and only the validation layer, at pipeline creation, checks that
// a vertex stage writes exactly what its fragment stage reads. The scenes reach only some variants; this
// creates all of them, under validation, each with one of a lit, an unlit and the generic vertex key, blended
// or not, and the specialisations the variant's bits bring in (fog modes, texture environments, texgen, clip
// planes), so that every variant and each of those keys links.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "io/idle_cores.h"
#include "reference/reference_renderer.h"
#include "scene/camera.h"
#include "test_support.h"
#include "test_vulkan.h"
#include "gpu_state.h"
#include "vk/context.h"
#include "vk/pipeline.h"
#include "scene/frame_plan.h"
#include "vk/renderer.h"
#include "vk/offscreen.h"

namespace lampa::vk {
namespace {

VertexKey litKey() {
    // Two lights: a positional attenuated spot and a directional one; colour material on the front diffuse.
    VertexKey k{.flags = LAMPA_LIGHTING | LAMPA_EYE_SPACE | LAMPA_NORMALIZE | LAMPA_TWO_SIDE | LAMPA_SEPARATE_SPECULAR,
                .colorMaterial = LAMPA_CM_DIFFUSE,
                .lightCount = 2};
    k.light[0] = LAMPA_LIGHT_ENABLED | LAMPA_LIGHT_POSITIONAL | LAMPA_LIGHT_SPOT | LAMPA_LIGHT_ATTENUATED;
    k.light[1] = LAMPA_LIGHT_ENABLED;
    return k;
}

TEST(PipelineVariants, EveryVariantLinksWithoutValidationMessages) {
    const Context ctx(ContextCreateInfo{.validation = true});
    if (!ctx.validating()) GTEST_SKIP() << "the Vulkan validation layer is not installed";
    FixedFunctionPipeline pipelines(ctx);
    int created = 0;
    for (const bool flat : {false, true})
        for (unsigned bits = 0; bits < 64; ++bits) {
            const bool textured = (bits & 2u) != 0, fog = (bits & 16u) != 0, clip = (bits & 32u) != 0;
            const unsigned pick = bits % 3;
            VertexKey vertex = pick == 0 ? litKey() : pick == 1 ? VertexKey{} : VertexKey{.generic = true};
            if (!vertex.generic) {
                if (clip) vertex.flags |= 3 << LAMPA_CLIP_SHIFT;
                if (textured) vertex.flags |= LAMPA_TEXGEN_SPHERE << LAMPA_TEXGEN_SHIFT | LAMPA_TEXGEN_EYE << (LAMPA_TEXGEN_SHIFT + 3) |
                                              LAMPA_TEXGEN_REFLECTION << (LAMPA_TEXGEN_SHIFT + 6) |
                                              LAMPA_TEXGEN_OBJECT << (LAMPA_TEXGEN_SHIFT + 9) | LAMPA_TEXTURE_MATRIX |
                                              LAMPA_EYE_SPACE;
                if (fog) vertex.flags |= LAMPA_FOG_EYE_POSITION;
            }
            const bool blend = ((bits >> 1) & 1u) != 0;
            PipelineKey key{.shader = {.flat = flat,
                                       .twoSided = (bits & 1u) != 0,
                                       .textured = textured,
                                       .separateSpecular = (bits & 4u) != 0,
                                       .alphaTest = (bits & 8u) != 0,
                                       .fog = fog,
                                       .clip = clip},
                            .vertex = vertex,
                            .depth = sceneDepth(blend),
                            .blend = sceneBlend(blend)};
            if (fog) key.fog = FogMode(bits % 3);
            if (textured) {
                key.texEnv = TexEnvMode((bits / 4) % 5);  // MODULATE, DECAL, BLEND, REPLACE, ADD
                key.texFormat = uint8_t(1 + bits % 3);
            }
            SCOPED_TRACE("flat " + std::to_string(flat) + " bits " + std::to_string(bits));
            const VkPipeline p = pipelines.get(key);
            EXPECT_NE(p, VK_NULL_HANDLE);
            EXPECT_EQ(pipelines.get(key), p) << "an equal key gets the pipeline already made";
            ++created;
        }
    EXPECT_EQ(created, 2 * 64);
    // The texture units' variants (LAMPA_VARIANT_UNITS, always textured): a spread of their 2 x 32, each with units
    // 1 .. 7 in turn on with every environment, GL_COMBINE, GL_CLAMP, texgen, a texture matrix and a TEXCOORD set.
    for (const bool flat : {false, true})
        for (const unsigned ubits : {0u, 5u, 10u, 15u, 19u, 21u, 26u, 31u}) {
            const bool fog = (ubits & 8u) != 0, clip = (ubits & 16u) != 0;
            VertexKey vertex = ubits % 3 == 0 ? litKey() : ubits % 3 == 1 ? VertexKey{} : VertexKey{.generic = true};
            PipelineKey key{.shader = {.flat = flat,
                                       .twoSided = (ubits & 1u) != 0,
                                       .textured = true,
                                       .separateSpecular = (ubits & 2u) != 0,
                                       .alphaTest = (ubits & 4u) != 0,
                                       .fog = fog,
                                       .clip = clip,
                                       .units = true},
                            .vertex = vertex};
            if (fog) key.fog = FogMode(ubits % 3);
            for (size_t u = 0; u < key.units.size(); ++u) {
                if ((u + ubits) % 4 == 3) continue;  // some units off between units on
                UnitFunction& f = key.units[u];
                f.on = true;
                f.env = TexEnvMode((u + ubits) % 6);  // MODULATE, DECAL, BLEND, REPLACE, ADD, COMBINE
                f.format = uint8_t(1 + (u + ubits) % 3);
                f.clamp = uint8_t(u % 4);
                f.combine.rgb = CombineFunc(u % 8);
                f.combine.rgbSource = {CombineSource::Previous, CombineSource::PrimaryColor, CombineSource::Constant};
                if (!key.vertex.generic)
                    key.vertex.units[u] = LAMPA_UNIT_ON | int(u) << LAMPA_UNIT_SET_SHIFT |
                                          (u % 2 ? LAMPA_UNIT_MATRIX : 0) | (u % 3 == 0 ? LAMPA_TEXGEN_SPHERE | LAMPA_TEXGEN_SPHERE << 3 : 0);
            }
            SCOPED_TRACE("units flat " + std::to_string(flat) + " bits " + std::to_string(ubits));
            EXPECT_NE(pipelines.get(key), VK_NULL_HANDLE);
        }
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// The budget: the first kMaxVertexKeys distinct keys keep their own pipelines (asked again, still theirs),
// every later one gets the generic key.
TEST(PipelineVariants, KeysPastTheBudgetAreGeneric) {
    const Context ctx(ContextCreateInfo{.validation = test::validationFromEnvironment()});
    FixedFunctionPipeline pipelines(ctx);
    auto nth = [](size_t i) { return VertexKey{.flags = LAMPA_LIGHTING, .lightCount = 1, .light = {int(i) + 1}}; };
    for (size_t i = 0; i < kMaxVertexKeys; ++i) EXPECT_EQ(pipelines.vertexKeyFor(nth(i)), nth(i));
    EXPECT_EQ(pipelines.vertexKeyFor(nth(kMaxVertexKeys)), VertexKey{.generic = true});
    EXPECT_EQ(pipelines.vertexKeyFor(nth(0)), nth(0));
    EXPECT_EQ(pipelines.vertexKeyFor(nth(kMaxVertexKeys - 1)), nth(kMaxVertexKeys - 1));
    EXPECT_EQ(pipelines.vertexKeyFor(nth(kMaxVertexKeys + 5)), VertexKey{.generic = true});
}

// The depth and stencil tests, blending, the colour write mask and the logic op as dynamic state
// (FixedFunctionPipeline::setDrawState, one pipeline for draws that differ only in them) draw the pixels that
// pipelines holding that state draw (a device without VK_EXT_extended_dynamic_state3, ContextOptions
// dynamicOutput off) and the reference's: the blend / stencil demo with a logic op, a write mask, a blend colour
// and depth functions added to its draws, one after another.
TEST(PipelineVariants, DynamicAndPipelineHeldOutputStateDrawTheSamePixels) {
    namespace fs = std::filesystem;
    const fs::path src = fs::path(LAMPA_SOURCE_DIR) / "scenes";
    nlohmann::json doc;
    std::ifstream(src / "demo_blend_lines_stencil.gltf") >> doc;
    auto block = [&](const std::string& node) -> nlohmann::json& {
        for (nlohmann::json& n : doc["nodes"])
            if (n["name"] == node) return n["extensions"]["LAMPA_fixed_function"];
        throw std::runtime_error("no node " + node);
    };
    block("floor")["depth"] = {{"func", "LEQUAL"}};
    block("gold")["logicOp"] = {{"op", "XOR"}};
    block("behind_green")["colorMask"] = nlohmann::json::array({true, false, true, true});
    block("glow_blend_add")["blend"] = {{"src", "CONSTANT_COLOR"}, {"dst", "ONE_MINUS_SRC_COLOR"},
                                        {"equation", "FUNC_REVERSE_SUBTRACT"}, {"color", {0.25, 0.5, 0.75, 1.0}}};
    block("wire_box_lines")["depth"] = {{"func", "ALWAYS"}, {"mask", false}};
    const fs::path dir = fs::temp_directory_path() / ("lampa-dynamic-output-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(src / "demo_blend_lines_stencil.bin", dir / "demo_blend_lines_stencil.bin", fs::copy_options::overwrite_existing);
    const std::string path = (dir / "changed.gltf").string();
    std::ofstream(path) << doc.dump();
    const Scene changed = loadScene(path), original = loadScene((src / "demo_blend_lines_stencil.gltf").string());
    const int w = 160, h = 120;
    const ViewSetup view = viewSetup(changed.cameras.at(0), w, h);
    const FrameSettings frame{.width = w, .height = h};
    auto render = [&](const Scene& scene, bool dynamicOutput) {
        HeadlessRenderer r(scene, ContextOptions{.validation = test::validationFromEnvironment(), .dynamicOutput = dynamicOutput});
        const Image img = r.render(view, frame);
        EXPECT_EQ(r.validationMessageCount(), 0) << "Vulkan validation messages";
        return img;
    };
    const Image dynamic = render(changed, true), held = render(changed, false), before = render(original, true);
    reference::ReferenceRenderer ref(reference::GlBackend::OSMesa);
    const Image gl = ref.render(changed, view, frame, reference::ClipConvention::Vulkan);
    EXPECT_EQ(dynamic.rgba, held.rgba) << "dynamic state vs the pipelines' own";
    EXPECT_EQ(dynamic.rgba, gl.rgba) << "vs the reference";
    size_t changedPixels = 0;
    for (size_t i = 0; i < before.rgba.size(); i += 4)
        if (std::memcmp(&before.rgba[i], &dynamic.rgba[i], 4) != 0) ++changedPixels;
    EXPECT_GT(changedPixels, 500u) << "the added state changes the picture";
    fs::remove_all(dir);
}

// The colour image read in place (a mapped linear image, vk/offscreen.h) holds the pixels the optimal image
// copied to a readback buffer holds, 8-bit and float, and a width whose rows the device pads (161 pixels:
// lavapipe's rows are 64-byte multiples) takes the copy.
TEST(PipelineVariants, ColourReadInPlaceEqualsTheCopiedReadback) {
    const Scene scene = loadScene(LAMPA_SOURCE_DIR + "/scenes/room.gltf");
    auto renderer = [&](bool inPlace) {
        return std::make_unique<HeadlessRenderer>(scene, ContextOptions{.validation = test::validationFromEnvironment(), .readInPlace = inPlace});
    };
    const std::unique_ptr<HeadlessRenderer> inPlace = renderer(true), copied = renderer(false);
    for (const int w : {160, 161}) {
        const ViewSetup view = viewSetup(scene.cameras.at(0), w, 120);
        const FrameSettings frame{.width = w, .height = 120};
        const Image a = inPlace->render(view, frame), b = copied->render(view, frame);
        EXPECT_EQ(a.rgba, b.rgba) << w << " pixels wide";
        EXPECT_EQ(inPlace->renderFloat(view, frame).rgba, copied->renderFloat(view, frame).rgba) << w << " pixels wide, float";
        (void)inPlace->render(view, frame);
        (void)copied->render(view, frame);
        EXPECT_GT(copied->timeReadbackUs(), 0.0) << "the copy is timed";
        if (w == 160) EXPECT_EQ(inPlace->timeReadbackUs(), 0.0) << "read in place: nothing copied";
        else EXPECT_GT(inPlace->timeReadbackUs(), 0.0) << "padded rows: copied";
    }
    EXPECT_EQ(inPlace->validationMessageCount() + copied->validationMessageCount(), 0) << "Vulkan validation messages";
}

// prepare makes the missing pipelines of a key list side by side (duplicates and keys already made once), and
// get then finds each of them; under validation, with no message from the threads.
TEST(PipelineVariants, PrepareMakesEachMissingKeyOnceAndGetFindsThem) {
    const Context ctx(ContextCreateInfo{.validation = test::validationFromEnvironment()});
    FixedFunctionPipeline pipelines(ctx);
    std::vector<PipelineKey> keys;
    for (int lights = 1; lights <= 4; ++lights) {
        PipelineKey k{.vertex = litKey()};
        k.vertex.lightCount = lights;
        keys.push_back(k);
    }
    const VkPipeline first = pipelines.get(keys[0]);
    ASSERT_EQ(pipelines.size(), 1u);
    std::vector<PipelineKey> asked = keys;
    asked.push_back(keys[2]);
    asked.push_back(keys[2]);
    asked[3].blend = sceneBlend(true);  // dynamic state only: the same pipeline as keys[3] where blending is dynamic
    pipelines.prepare(asked);
    EXPECT_EQ(pipelines.size(), 4u) << "keys 1, 2 and the blended 3 made once each";
    EXPECT_EQ(pipelines.get(keys[0]), first);
    for (const PipelineKey& k : asked) EXPECT_NE(pipelines.get(k), VK_NULL_HANDLE);
    EXPECT_EQ(pipelines.size(), 4u) << "get made nothing: prepare had made every key";
    (void)pipelines.get(keys[3]);
    EXPECT_EQ(pipelines.size(), ctx.dynamicOutput() ? 4u : 5u) << "key 3 unblended: the blended one's pipeline where blending is dynamic";
    EXPECT_EQ(ctx.validationMessages(), 0);
}

// prepare's thread count: the cores less the other runnable threads /proc/loadavg counts (its own reading
// thread is one of them), at least 1; the cores where the text does not parse.
TEST(IdleCores, TheCoresLessTheOtherRunnableThreads) {
    EXPECT_EQ(idleCores("0.10 0.20 0.30 1/116 12203\n", 2), 2u);
    EXPECT_EQ(idleCores("2.41 2.45 2.45 2/116 12203\n", 2), 1u);
    EXPECT_EQ(idleCores("2.41 2.45 2.45 5/116 12203\n", 2), 1u);
    EXPECT_EQ(idleCores("1.00 1.00 1.00 2/300 99\n", 4), 3u);
    EXPECT_EQ(idleCores("1.00 1.00 1.00 0/300 99\n", 4), 4u);
    EXPECT_EQ(idleCores("garbage", 4), 4u);
    EXPECT_EQ(idleCores(nullptr, 0), 1u);
    EXPECT_GE(idleCores(), 1u);
}

// Renderer::record prepares a frame's pipelines from Renderer::drawKeys before its loop binds them: on every
// scene, the loop finds each key already made (a key it formed differently would be made again by get; a frame
// of one key is made by get alone).
TEST(PipelineVariants, TheFramesPreparedKeysAreTheKeysItsDrawsBind) {
    const Context ctx(ContextCreateInfo{.validation = test::validationFromEnvironment()});
    int multiKey = 0;
    for (const auto& entry : std::filesystem::directory_iterator(LAMPA_SOURCE_DIR + "/scenes")) {
        if (entry.path().extension() != ".gltf") continue;
        SCOPED_TRACE(entry.path().filename().string());
        const Scene scene = loadScene(entry.path().string());
        FixedFunctionPipeline pipelines(ctx);
        Renderer renderer(ctx, pipelines, scene);
        Offscreen offscreen(ctx);
        const ViewSetup view = viewSetup(scene.cameras.empty() ? autoFitCamera(scene) : scene.cameras.front(), 64, 48);
        FramePlan plan;
        planFrame(plan, scene, view, renderer.constantBlocks());
        (void)offscreen.render(renderer, plan, 64, 48, glm::vec4(0.0f));
        EXPECT_EQ(pipelines.madeByGet(), pipelines.size() == 1 ? 1u : 0u) << pipelines.size() << " pipelines";
        multiKey += pipelines.size() > 1;
    }
    EXPECT_GT(multiKey, 3) << "scenes whose first frame needs several pipelines";
    EXPECT_EQ(ctx.validationMessages(), 0);
}

}  // namespace
}  // namespace lampa::vk
