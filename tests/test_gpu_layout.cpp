// The one GPU struct (shaders/shared/gpu_state.h) has the std140 layout the shader reads.
#include <gtest/gtest.h>

#include <cstddef>

#include "gpu_state.h"

namespace lampa::gpu {

TEST(GpuLayout, LightIsStd140) {
    EXPECT_EQ(offsetof(GpuLight, position), 0u);
    EXPECT_EQ(offsetof(GpuLight, halfVector), 16u);
    EXPECT_EQ(offsetof(GpuLight, spotDirection), 32u);
    EXPECT_EQ(offsetof(GpuLight, attenuation), 48u);
    EXPECT_EQ(offsetof(GpuLight, ambient), 64u);
    EXPECT_EQ(offsetof(GpuLight, diffuse), 80u);
    EXPECT_EQ(offsetof(GpuLight, specular), 96u);
    EXPECT_EQ(offsetof(GpuLight, flags), 112u);
    EXPECT_EQ(sizeof(GpuLight), 128u);
}

TEST(GpuLayout, DrawIsStd140) {
    EXPECT_EQ(offsetof(GpuDraw, mvp), 0u);
    EXPECT_EQ(offsetof(GpuDraw, modelview), 64u);
    EXPECT_EQ(offsetof(GpuDraw, normalRows), 128u);
    EXPECT_EQ(offsetof(GpuDraw, materialAmbient), 192u);
    EXPECT_EQ(offsetof(GpuDraw, materialDiffuse), 224u);
    EXPECT_EQ(offsetof(GpuDraw, materialSpecular), 256u);
    EXPECT_EQ(offsetof(GpuDraw, materialEmission), 288u);
    EXPECT_EQ(offsetof(GpuDraw, lightModelAmbient), 320u);
    EXPECT_EQ(offsetof(GpuDraw, params), 336u);
    EXPECT_EQ(offsetof(GpuDraw, flags), 352u);
    EXPECT_EQ(offsetof(GpuDraw, lights), 368u);
    EXPECT_EQ(offsetof(GpuDraw, textureMatrix), 368u + LAMPA_MAX_LIGHTS * 128u);
    EXPECT_EQ(offsetof(GpuDraw, fogParams), 368u + LAMPA_MAX_LIGHTS * 128u + 64u);
    EXPECT_EQ(offsetof(GpuDraw, fogColor), 368u + LAMPA_MAX_LIGHTS * 128u + 80u);
    EXPECT_EQ(offsetof(GpuDraw, texGenPlanes), 368u + LAMPA_MAX_LIGHTS * 128u + 96u);
    EXPECT_EQ(offsetof(GpuDraw, texEnvColor), 368u + LAMPA_MAX_LIGHTS * 128u + 160u);
    EXPECT_EQ(offsetof(GpuDraw, clipPlanes), 368u + LAMPA_MAX_LIGHTS * 128u + 176u);
    EXPECT_EQ(offsetof(GpuDraw, smoothPoint), 368u + LAMPA_MAX_LIGHTS * 128u + 272u);
    EXPECT_EQ(offsetof(GpuDraw, units), 368u + LAMPA_MAX_LIGHTS * 128u + 288u);
    EXPECT_EQ(offsetof(GpuUnit, texGenPlanes), 64u);
    EXPECT_EQ(offsetof(GpuUnit, texEnvColor), 128u);
    EXPECT_EQ(offsetof(GpuUnit, flags), 144u);
    EXPECT_EQ(sizeof(GpuDraw), 368u + LAMPA_MAX_LIGHTS * 128u + 288u + (LAMPA_MAX_UNITS - 1) * 160u);
}

}  // namespace lampa::gpu
