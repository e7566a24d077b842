// Every compiled shader variant links (engine/vk/pipeline.cpp, shaders/CMakeLists.txt): each of the 2 x 64
// module pairs declares its own varyings, and only the validation layer, at pipeline creation, checks that
// a vertex stage writes exactly what its fragment stage reads. The scenes reach only some variants; this
// creates all of them, under validation, each with one of a lit, an unlit and the generic vertex key, blended
// or not, and the specialisations the variant's bits bring in (fog modes, texture environments, texgen, clip
// planes), so that every variant and each of those keys links.
#include <gtest/gtest.h>

#include "test_vulkan.h"
#include "gpu_state.h"
#include "vk/context.h"
#include "vk/pipeline.h"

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

}  // namespace
}  // namespace lampa::vk
