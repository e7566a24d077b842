// GL's initial state (glGet tables, GL 2.1 section 6.2), including the lecture-note errata.
#include <gtest/gtest.h>

#include "gl/gl_state.h"

namespace lampa {

TEST(GlDefaults, LightZeroDiffersFromLightsOneToSeven) {
    const GlState s;
    for (int i = 0; i < kMaxLights; ++i) {
        const GlLight& l = s.lights[size_t(i)];
        const glm::vec4 expect = i == 0 ? glm::vec4(1, 1, 1, 1) : glm::vec4(0, 0, 0, 1);
        EXPECT_EQ(l.diffuse, expect) << "light " << i;
        EXPECT_EQ(l.specular, expect) << "light " << i;
        EXPECT_EQ(l.ambient, glm::vec4(0, 0, 0, 1));
        EXPECT_EQ(l.position, glm::vec4(0, 0, 1, 0));
        EXPECT_EQ(l.spotDirection, glm::vec3(0, 0, -1));
        EXPECT_EQ(l.spotExponent, 0.0f);
        EXPECT_EQ(l.spotCutoff, 180.0f);
        EXPECT_FALSE(l.enabled);
    }
}

TEST(GlDefaults, AttenuationIsOneZeroZeroNotTheLectureNotesOnes) {
    const GlLight l;
    EXPECT_EQ(l.constantAttenuation, 1.0f);
    EXPECT_EQ(l.linearAttenuation, 0.0f);
    EXPECT_EQ(l.quadraticAttenuation, 0.0f);
}

TEST(GlDefaults, MaterialLightModelAndSwitches) {
    const GlMaterialFace m;
    EXPECT_EQ(m.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_EQ(m.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
    EXPECT_EQ(m.specular, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(m.emission, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(m.shininess, 0.0f);
    const GlMaterial mat;
    EXPECT_EQ(mat.front, mat.back);
    EXPECT_EQ(mat.colorMaterialMode, ColorMaterialMode::None);
    EXPECT_EQ(mat.colorMaterialFace, Face::FrontAndBack);  // glColorMaterial's default face
    const GlState s;
    EXPECT_EQ(s.lightModel.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_FALSE(s.lightModel.localViewer);
    EXPECT_FALSE(s.lightModel.twoSide.has_value());  // unset: glTF per material; GL's own default is false
    EXPECT_EQ(s.lightModel.colorControl, ColorControl::SingleColor);
    EXPECT_FALSE(s.lighting);
    EXPECT_FALSE(s.normalize);
    EXPECT_FALSE(s.rescaleNormal);
    EXPECT_EQ(s.frontFace, FrontFace::CCW);
    EXPECT_FALSE(s.cullFace.has_value());  // unset: glTF per material; GL's own default is disabled
    EXPECT_EQ(s.shadeModel, ShadeModel::Smooth);
}

}  // namespace lampa
