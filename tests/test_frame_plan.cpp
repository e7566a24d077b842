// The frame plan (engine/scene/frame_plan.h) is the one place a frame's draws are resolved and keyed: what
// it says is what the renderer records. These tests read the plan directly (no device), and drive it
// through the viewer's toggles (the lampa_viewer library), as the viewer does between frames.
#include <cstring>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gl/mesa_matrix_ops.h"
#include "scene/frame_plan.h"
#include "gltf/gltf_loader.h"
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

// A node block's 1.2 "modelview" calls are the draw's modelview, replayed with the flags it keeps (not the
// node's world matrix loaded from scratch): its normal rows are the replay's inverse, and for beats' ball the
// inverse routine a glLoadMatrixf of the same values would get is another one.
TEST(FramePlan, ModelviewCallsReplaceTheWorldMatrix) {
    Scene s = twoDrawScene();
    using Call = mesa::MatrixCall;
    NodeState b;
    b.modelview = mesa::ModelviewCalls{0, {{Call::Kind::Translate, {-0.0f, -0.0f, -30, 0}},
                                           {Call::Kind::Scale, {0.71f, 0.71f, 0.71f, 0}},
                                           {Call::Kind::Scale, {1.1f, 1.1f, 1.1f, 0}},
                                           {Call::Kind::Rotate, {-3578.628f, 0, 0, 1}},
                                           {Call::Kind::Translate, {0, 5, 0, 0}}}};
    s.nodeStates.push_back(b);
    s.draws[0].state = 0;
    const mesa::Matrix replayed = mesa::replay(*b.modelview);
    std::memcpy(&s.draws[0].world[0][0], replayed.m, sizeof replayed.m);  // the node's matrix: their product
    ViewSetup view = frontView(s);
    view.view = glm::mat4(1.0f);  // an imported frame's camera: the calls are the whole modelview
    FramePlan plan;
    planFrame(plan, s, view);
    float rows[16];
    mesa::matrixRowsTransposed(rows, replayed.inv);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(plan.constants[0].normalRows[r][c], rows[4 * r + c]) << r << "," << c;
    EXPECT_EQ(std::memcmp(&plan.constants[0].modelview[0][0], replayed.m, sizeof replayed.m), 0);
    EXPECT_STRNE(mesa::inverseKind(replayed), mesa::inverseKind(mesa::analyse(replayed.m)));
}

// A LAMPA_fixed_function 1.1 node block reaches only its own draw: lights, switches, culling, projection.
TEST(FramePlan, NodeBlockAppliesToItsOwnDrawOnly) {
    Scene s = twoDrawScene();
    s.lightPool = {s.gl.lights[0]};
    s.gl.lights[0].enabled = true;
    s.lightPool[0].enabled = true;
    NodeState b;
    b.lights = std::vector<int>{};  // no light
    b.lighting = false;
    b.cullFace = CullMode::Front;
    b.twoSide = true;
    b.colorControl = ColorControl::SeparateSpecular;
    b.projection = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.5f, 10.0f);
    s.nodeStates.push_back(b);
    s.draws[1].state = 0;
    FramePlan plan;
    planFrame(plan, s, frontView(s));
    ASSERT_EQ(plan.draws.size(), 2u);
    EXPECT_EQ(plan.constants[0].flags.x & LAMPA_LIGHTING, LAMPA_LIGHTING);
    EXPECT_EQ(plan.constants[1].flags.x & LAMPA_LIGHTING, 0);
    EXPECT_EQ(plan.constants[1].flags.z, 0);  // no light to loop over
    EXPECT_EQ(plan.draws[0].cull, CullMode::Back);
    EXPECT_EQ(plan.draws[1].cull, CullMode::Front);
    EXPECT_EQ(plan.constants[1].flags.x & LAMPA_TWO_SIDE, LAMPA_TWO_SIDE);
    EXPECT_TRUE(plan.shader.twoSided);
    EXPECT_FALSE(plan.shader.separateSpecular);  // the block's draw is unlit: no secondary colour
    // The block's projection: clip x of the origin-free ortho differs from the camera's perspective.
    EXPECT_NE(plan.constants[0].mvp[0][0], plan.constants[1].mvp[0][0]);
    EXPECT_EQ(plan.constants[1].mvp[3][3], 1.0f);  // orthographic: w = 1
    // The scene's own draw is as without the block.
    Scene plain = twoDrawScene();
    plain.gl = s.gl;
    FramePlan ref;
    planFrame(ref, plain, frontView(plain));
    EXPECT_EQ(std::memcmp(&ref.constants[0], &plan.constants[0], sizeof(gpu::GpuDraw)), 0);
}

// The vertex stage branches on the draw's vertex key (specialisation constants), the CPU's mirror of the
// lighting (scene/lighting_breakdown, lampa explain) on the block's flags: both must be the same bits, or
// `lampa explain` would describe another shader than the one that drew. Every draw of every scene in
// scenes/, lit and unlit; an unlit draw's key keeps only what its texture coordinates, clip distances and fog
// coordinate read (the texture matrix, texgen and, for texgen from the eye, eye space with the normal's scaling).
TEST(FramePlan, VertexKeyIsTheBlocksFlags) {
    int lit = 0, unlit = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(LAMPA_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".gltf") continue;
        Scene s = loadScene(entry.path().string());
        for (const bool lighting : {true, false}) {
            s.gl.lighting = lighting;
            FramePlan plan;
            planFrame(plan, s, viewSetup(s.cameras.at(0), 64, 64));
            for (size_t i = 0; i < plan.draws.size(); ++i) {
                SCOPED_TRACE(entry.path().filename().string() + " draw " + std::to_string(i));
                const VertexKey& k = plan.draws[i].vertex;
                const gpu::GpuDraw& d = plan.constants[i];
                // Texture units past 0: the key's bits are the units' block flags, lit or not.
                std::array<int, kMaxTextureUnits - 1> units{};
                for (size_t u = 0; u < units.size(); ++u) units[u] = d.units[u].flags.x;
                EXPECT_EQ(k.units, units);
                if (!(d.flags.x & LAMPA_LIGHTING)) {
                    int keep = LAMPA_TEXTURE_MATRIX | LAMPA_TEXGEN_BITS | LAMPA_CLIP_BITS | LAMPA_FOG_COORD;
                    for (int c = 0; c < 4; ++c) {
                        const int mode = (d.flags.x >> (LAMPA_TEXGEN_SHIFT + 3 * c)) & 7;
                        int unitMode = 0;  // a unit's texgen from the eye needs eye space too
                        for (const int bits : units) unitMode |= (bits >> (3 * c)) & 7 ? ((bits >> (3 * c)) & 7) != LAMPA_TEXGEN_OBJECT : 0;
                        if ((mode != 0 && mode != LAMPA_TEXGEN_OBJECT) || unitMode) keep |= LAMPA_EYE_SPACE | LAMPA_NORMALIZE | LAMPA_RESCALE;
                    }
                    EXPECT_EQ(k, (VertexKey{.flags = d.flags.x & keep, .units = units}));
                    ++unlit;
                    continue;
                }
                ++lit;
                EXPECT_EQ(k.flags, d.flags.x);
                EXPECT_EQ(k.colorMaterial, d.flags.y);
                EXPECT_EQ(k.lightCount, d.flags.z);
                for (int l = 0; l < kMaxLights; ++l)
                    EXPECT_EQ(k.light[size_t(l)], l < d.flags.z ? d.lights[l].flags.x : 0) << "light " << l;
            }
        }
    }
    EXPECT_GT(lit, 40);  // the scenes' lit draws (node blocks may keep lighting on when the scene's is off)
    EXPECT_GT(unlit, 40);
}

}  // namespace
}  // namespace lampa
