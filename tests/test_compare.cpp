// Image comparison: the metrics library and the `lampa compare A.png B.png` command's exit codes and reports.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/error.h"
#include "image/image_compare.h"
#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;

Image solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
    Image img;
    img.width = w;
    img.height = h;
    for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
    return img;
}

Image gradient(int w, int h) {
    Image img = solid(w, h, 0, 0, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            img.pixel(x, y)[0] = uint8_t(x * 7);
            img.pixel(x, y)[1] = uint8_t(y * 5);
        }
    return img;
}

using test::runLampa;
using CliRun = test::CommandResult;

class CompareCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("lampa_test_compare_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const char* name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

TEST(ImageCompare, OnePixelDifferenceIsReportedExactly) {
    const Image a = gradient(40, 30);
    Image b = a;
    b.pixel(17, 23)[1] = uint8_t(b.pixel(17, 23)[1] + 9);
    b.pixel(17, 23)[2] = 3;
    const ImageDiff d = compareImages(a, b);
    EXPECT_EQ(d.pixels, 1200u);
    EXPECT_EQ(d.differing, 1u);
    EXPECT_EQ(d.overTolerance, 1u);
    EXPECT_EQ(d.channel[0].delta, 0);
    EXPECT_EQ(d.channel[1].delta, 9);
    EXPECT_EQ(d.channel[1].x, 17);
    EXPECT_EQ(d.channel[1].y, 23);
    EXPECT_EQ(d.channel[2].delta, 3);
    EXPECT_EQ(d.channel[3].delta, 0);
    EXPECT_EQ(d.any.delta, 9);
    EXPECT_EQ(d.any.x, 17);
    EXPECT_EQ(d.any.y, 23);
    // MSE = (81 + 9) / (1200 * 4)
    EXPECT_NEAR(d.psnr, 10.0 * std::log10(255.0 * 255.0 / (90.0 / 4800.0)), 1e-9);
    EXPECT_FALSE(d.within(0.0));
    EXPECT_TRUE(d.within(1.0 / 1200.0));
    const auto first = differingPixels(a, b, 10);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].x, 17);
    EXPECT_EQ(first[0].y, 23);
    EXPECT_EQ(first[0].delta, (std::array<int, 4>{0, 9, 3, 0}));
    // Tolerance 9 accepts it; 8 does not.
    EXPECT_EQ(compareImages(a, b, 9).overTolerance, 0u);
    EXPECT_EQ(compareImages(a, b, 8).overTolerance, 1u);
}

TEST(ImageCompare, IdenticalImagesHaveInfinitePsnr) {
    const ImageDiff d = compareImages(gradient(8, 8), gradient(8, 8));
    EXPECT_EQ(d.differing, 0u);
    EXPECT_TRUE(std::isinf(d.psnr));
    EXPECT_EQ(d.any.x, -1);
    EXPECT_TRUE(d.within(0.0));
}

TEST(ImageCompare, SizeMismatchIsAnInputError) {
    EXPECT_THROW(compareImages(solid(4, 4, 0, 0, 0), solid(4, 5, 0, 0, 0)), InputError);
}

TEST(ImageCompare, HeatmapColoursDifferingPixelsByMagnitude) {
    const Image a = solid(3, 1, 200, 200, 200);
    Image b = a;
    b.pixel(1, 0)[0] = 201;  // delta 1
    b.pixel(2, 0)[2] = 0;    // delta 200
    const Image h = diffHeatmap(a, b);
    EXPECT_EQ(h.pixel(0, 0)[0], h.pixel(0, 0)[2]);  // grey
    EXPECT_LT(h.pixel(0, 0)[0], 128);               // dimmed
    EXPECT_EQ(h.pixel(1, 0)[2], heatColor(1)[2]);
    EXPECT_EQ(h.pixel(2, 0)[0], 255);  // red for large deltas
    EXPECT_EQ(h.pixel(2, 0)[1], 0);
}

TEST(ImageCompare, TieRuleClassification) {
    const Image gl = solid(4, 1, 10, 10, 10);
    Image vk = gl, lampa = gl;
    vk.pixel(0, 0)[0] = 50;     // the references disagree on pixel 0 (a tie) ...
    lampa.pixel(0, 0)[0] = 50;  // ... and lampa sides with the vulkan convention: tie-rule pixel
    lampa.pixel(1, 0)[1] = 11;  // differs from both references: lighting
    vk.pixel(2, 0)[2] = 99;     // lampa equals gl, not vulkan: a tie that fell GL's way
    const TieRuleCounts t = classifyTieRule(lampa, gl, vk);
    EXPECT_EQ(t.tieRule, 1u);
    EXPECT_EQ(t.lighting, 1u);
    EXPECT_EQ(t.glOnlyMatch, 1u);
}

TEST(ImageCompare, FloatComparisonCountsBitIdenticalPixelsAndUlps) {
    ImageF a;
    a.width = 2;
    a.height = 1;
    a.rgba = {0.5f, 0.25f, 1.0f, 1.0f, 0.1f, 0.2f, 0.3f, 1.0f};
    ImageF b = a;
    b.rgba[5] = std::nextafter(std::nextafter(0.2f, 1.0f), 1.0f);  // 2 ULP
    const FloatDiff d = compareFloatImages(a, b);
    EXPECT_EQ(d.pixels, 2u);
    EXPECT_EQ(d.identical, 1u);
    EXPECT_EQ(d.maxUlp, 2u);
    EXPECT_EQ(d.x, 1);
    EXPECT_DOUBLE_EQ(d.percentIdentical(), 50.0);
    b.rgba[0] = -0.0f;
    a.rgba[0] = 0.0f;
    EXPECT_EQ(compareFloatImages(a, b).maxUlp, 2u);  // +0 and -0 are 0 ULP apart (but not bit-identical)
    EXPECT_EQ(compareFloatImages(a, b).identical, 0u);
}

TEST_F(CompareCli, FloatImageRoundTrip) {
    ImageF a;
    a.width = 3;
    a.height = 2;
    for (int i = 0; i < 24; ++i) a.rgba.push_back(float(i) / 7.0f);
    writeFloatImage(path("a.f32"), a);
    const ImageF b = readFloatImage(path("a.f32"));
    EXPECT_EQ(b.width, 3);
    EXPECT_EQ(b.height, 2);
    EXPECT_EQ(b.rgba, a.rgba);
    EXPECT_THROW(readFloatImage(path("missing.f32")), InputError);
}

TEST_F(CompareCli, OnePixelDifferenceExitsOneAndNamesThePixel) {
    const Image a = gradient(32, 16);
    Image b = a;
    b.pixel(5, 11)[0] = uint8_t(a.pixel(5, 11)[0] + 4);
    b.pixel(5, 11)[3] = 250;
    writePng(path("a.png"), a);
    writePng(path("b.png"), b);
    const CliRun r = runLampa("compare " + path("a.png") + " " + path("b.png") + " --json " + path("r.json") +
                           " --diff " + path("d.png"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("1 of 512 pixels differ"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(5,11)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("+4,+0,+0,-5"), std::string::npos) << r.output;
    std::ifstream in(path("r.json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["differing"], 1);
    EXPECT_EQ(j["pass"], false);
    EXPECT_EQ(j["maxDelta"]["r"]["delta"], 4);
    EXPECT_EQ(j["maxDelta"]["a"]["delta"], 5);
    EXPECT_EQ(j["maxDelta"]["any"]["x"], 5);
    EXPECT_EQ(j["maxDelta"]["any"]["y"], 11);
    EXPECT_EQ(j["firstDiffering"][0]["delta"], nlohmann::json({4, 0, 0, -5}));
    const Image d = readPng(path("d.png"));
    EXPECT_EQ(d.width, 32);
    EXPECT_EQ(d.pixel(5, 11)[0], heatColor(5)[0]);
    EXPECT_EQ(d.pixel(5, 11)[1], heatColor(5)[1]);

    // Within an explicit tolerance: exit 0.
    EXPECT_EQ(runLampa("compare " + path("a.png") + " " + path("b.png") + " --tolerance 5").status, 0);
    EXPECT_EQ(runLampa("compare " + path("a.png") + " " + path("b.png") + " --max-fraction 0.002").status, 0);
    EXPECT_EQ(runLampa("compare " + path("a.png") + " " + path("b.png") + " --tolerance 4").status, 1);
}

TEST_F(CompareCli, IdenticalExitsZero) {
    writePng(path("a.png"), gradient(16, 16));
    writePng(path("b.png"), gradient(16, 16));
    const CliRun r = runLampa("compare " + path("a.png") + " " + path("b.png") + " --json " + path("r.json"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("identical"), std::string::npos) << r.output;
    std::ifstream in(path("r.json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j["psnr"].is_null());
    EXPECT_EQ(j["pass"], true);
}

TEST_F(CompareCli, BadInputExitsTwo) {
    writePng(path("a.png"), gradient(16, 16));
    writePng(path("b.png"), gradient(16, 17));
    { std::ofstream(path("c.png")) << "not a png at all"; }
    CliRun r = runLampa("compare " + path("a.png") + " " + path("b.png"));
    EXPECT_EQ(r.status, 5) << r.output;  // size mismatch has its own code (docs/ci.md)
    EXPECT_NE(r.output.find("sizes differ"), std::string::npos) << r.output;
    r = runLampa("compare " + path("a.png") + " " + path("missing.png"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("missing.png"), std::string::npos) << r.output;
    r = runLampa("compare " + path("a.png") + " " + path("c.png") + " --json " + path("r.json"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("not a PNG"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("r.json")));
    EXPECT_EQ(runLampa("compare " + path("a.png")).status, 2);
}

}  // namespace
}  // namespace lampa
