// Every compiled shader variant links (engine/vk/pipeline.cpp, shaders/CMakeLists.txt): each of the 2 x 16
// module pairs declares its own varyings, and only the validation layer, at pipeline creation, checks that
// a vertex stage writes exactly what its fragment stage reads. The scenes reach only some variants; this
// creates all of them, blended and not, with a lit, an unlit and the generic vertex key, under validation.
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
        for (unsigned bits = 0; bits < 16; ++bits)
            for (const bool blend : {false, true})
                for (const VertexKey& vertex : {litKey(), VertexKey{}, VertexKey{.generic = true}}) {
                    PipelineKey key{.shader = {.flat = flat,
                                               .twoSided = (bits & 1u) != 0,
                                               .textured = (bits & 2u) != 0,
                                               .separateSpecular = (bits & 4u) != 0,
                                               .alphaTest = (bits & 8u) != 0},
                                    .vertex = vertex,
                                    .depth = sceneDepth(blend),
                                    .blend = sceneBlend(blend)};
                    SCOPED_TRACE("flat " + std::to_string(flat) + " bits " + std::to_string(bits));
                    const VkPipeline p = pipelines.get(key);
                    EXPECT_NE(p, VK_NULL_HANDLE);
                    EXPECT_EQ(pipelines.get(key), p) << "an equal key gets the pipeline already made";
                    ++created;
                }
    EXPECT_EQ(created, 2 * 16 * 2 * 3);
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
