// Known disagreements with Mesa 22.3 that lampa deliberately does not copy, pinned so that a change on
// either side (a lampa regression, or a Mesa that fixes the bug) fails here. docs/exactness.md explains.
#include <gtest/gtest.h>

#include "reference/reference_renderer.h"
#include "test_support.h"
#include "vk/headless_renderer.h"

namespace lampa {

// glColorMaterial(GL_BACK, GL_DIFFUSE) with two-sided lighting: Mesa 22.3's program forms the back diffuse
// light product as (light.x * colour.x, undefined, undefined): the NIR `undefined` value is whatever the
// register holds (0 in demo scenes, which made the back face red-only; large here, clamped to 255).
// GL's rule (and lampa) multiply all three channels by the vertex colour.
TEST(MesaQuirks, BackOnlyColourMaterialKeepsGlsRuleNotMesasUndefinedChannels) {
    Material m;
    m.gl.front.ambient = m.gl.back.ambient = {0, 0, 0, 1};
    m.gl.front.diffuse = m.gl.back.diffuse = {0.5f, 0.5f, 0.5f, 1};
    m.gl.colorMaterialFace = Face::Back;
    m.gl.colorMaterialMode = ColorMaterialMode::Diffuse;
    m.doubleSided = true;  // no culling, two-sided lighting
    glm::mat4 turned(1);   // rotated 180 degrees about y: the camera sees the back face
    turned[0][0] = -1;
    turned[2][2] = -1;
    Scene s = test::singleSurfaceScene(test::squareGrid(2, 1.0f, {0.25f, 0.75f, 1.0f, 1.0f}), m, turned);
    s.primitives[0].hasColors = true;  // the colour is COLOR_0, a colour array (the quirk shows with one)
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    s.gl.lights[0].enabled = true;  // white, directional along +z: -N.L = 1 on the back face
    const ViewSetup view = viewSetup(s.cameras[0], 32, 32);

    vk::HeadlessRenderer lampa(s, {.validation = true});
    const glm::ivec4 ours = test::centre(lampa.render(view, {.width = 32, .height = 32}));
    EXPECT_EQ(ours, glm::ivec4(test::toByte(0.25f), test::toByte(0.75f), 255, 255)) << "GL: back diffuse = colour";
    EXPECT_EQ(lampa.validationMessageCount(), 0);

    reference::ReferenceRenderer gl;
    const glm::ivec4 mesa = test::centre(gl.render(s, view, {.width = 32, .height = 32}));
    EXPECT_EQ(mesa.x, ours.x) << "x is a real product in Mesa too";
    EXPECT_NE(mesa.y, ours.y) << "Mesa 22.3 leaves y undefined; if this fails, Mesa got fixed: drop this quirk";
}

}  // namespace lampa
