// The frame plan (engine/core/frame_plan.h) is the one place a frame's draws are resolved and keyed: what
// it says is what the renderer records. These tests read the plan directly (no device), and drive it
// through the viewer's toggles (the lampa_viewer library), as the viewer does between frames.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/frame_plan.h"
#include "test_support.h"
#include "viewer/toggles.h"

namespace lampa {
namespace {

Scene twoDrawScene() {
    Material m = defaultMaterial();
    Scene s = test::singleSurfaceScene(test::squareGrid(2, 1.0f), m);
    DrawItem mirrored = s.draws[0];
    mirrored.world = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1));
    mirrored.mirrored = true;
    s.draws.push_back(mirrored);
    // A primitive without indices: nothing to rasterise, so not planned.
    Primitive empty;
    empty.material = 0;
    s.primitives.push_back(empty);
    DrawItem none = s.draws[0];
    none.primitive = 1;
    s.draws.push_back(none);
    return s;
}

ViewSetup frontView(const Scene& s) { return viewSetup(s.cameras[0], 64, 64); }

TEST(FramePlan, OneEntryPerDrawWithIndicesAndMirroredWindingFlipped) {
    const Scene s = twoDrawScene();
    FramePlan plan;
    planFrame(plan, s, frontView(s));
    ASSERT_EQ(plan.draws.size(), 2u);
    ASSERT_EQ(plan.constants.size(), 2u);
    EXPECT_EQ(plan.draws[0].frontFace, FrontFace::CCW);
    EXPECT_EQ(plan.draws[1].frontFace, FrontFace::CW);
    EXPECT_EQ(plan.draws[0].cull, CullMode::Back);  // glTF: single-sided material, no scene override
    EXPECT_EQ(plan.draws[0].texture, -1);
    EXPECT_FALSE(plan.shader.twoSided);
    EXPECT_FALSE(plan.shader.textured);
    EXPECT_EQ(plan.constants[0].flags.x & LAMPA_LIGHTING, LAMPA_LIGHTING);
}

TEST(FramePlan, ViewerToggleOfTwoSideReachesKeyConstantsAndShader) {
    Scene s = twoDrawScene();
    const viewer::ToggleKey* toggle = nullptr;
    for (const viewer::ToggleKey& t : viewer::toggleKeys())
        if (t.toggle == viewer::Toggle::TwoSide) toggle = &t;
    ASSERT_NE(toggle, nullptr);
    FramePlan plan;
    viewer::applyToggle(s, *toggle);  // glTF rule -> on
    planFrame(plan, s, frontView(s));
    EXPECT_TRUE(plan.shader.twoSided);
    EXPECT_EQ(plan.constants[1].flags.x & LAMPA_TWO_SIDE, LAMPA_TWO_SIDE);
    viewer::applyToggle(s, *toggle);  // on -> off
    planFrame(plan, s, frontView(s));  // the same plan object, reused
    EXPECT_FALSE(plan.shader.twoSided);
    EXPECT_EQ(plan.constants[1].flags.x & LAMPA_TWO_SIDE, 0);
    ASSERT_EQ(plan.draws.size(), 2u);
}

TEST(FramePlan, StateKeyBitsFollowGlState) {
    Scene s = twoDrawScene();
    s.gl.lighting = false;
    s.gl.shadeModel = ShadeModel::Flat;
    FramePlan plan;
    planFrame(plan, s, frontView(s));
    EXPECT_TRUE(plan.shader.flat);
    EXPECT_FALSE(plan.shader.separateSpecular);
    EXPECT_EQ(plan.constants[0].flags.x & LAMPA_LIGHTING, 0);
    EXPECT_EQ(plan.constants[0].flags.z, 0);  // no lights looped over with lighting off
}

}  // namespace
}  // namespace lampa
