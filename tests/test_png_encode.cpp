// The banded PNG encoder (engine/image/png_encode): any band count decodes (libpng) to the same pixels and
// text chunks, including band cuts that fall on odd rows and images too small to split.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "image/image.h"
#include "image/png_encode.h"
#include "loader_test_support.h"

namespace lampa {
namespace {

Image noise(int w, int h, unsigned seed) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * h * 4);
    std::mt19937 rng(seed);
    // Runs and noise: both the RLE matches and the literals of the deflate stream are exercised.
    for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i / 997) % 3 == 0 ? uint8_t(rng()) : uint8_t(i / 4096);
    return img;
}

TEST(PngEncode, BandsDecodeToTheSamePixelsAndText) {
    const test::TempDir dir;
    const TextChunks text = {{"Software", "lampa test"}, {"Source", "a/b.gltf"}};
    for (const auto& [w, h] : {std::pair{1, 1}, {3, 63}, {1280, 720}, {7, 201}, {64, 1000}}) {
        const Image img = noise(w, h, unsigned(w * 31 + h));
        for (int bands : {1, 2, 3, 8}) {
            const std::vector<uint8_t> bytes = encodePng(ImageView{img.width, img.height, img.rgba.data()}, text, bands);
            const std::string f = dir.file("p.png");
            std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
            TextChunks back;
            const Image got = readPng(f, &back);
            EXPECT_EQ(got.width, w);
            EXPECT_EQ(got.height, h);
            EXPECT_TRUE(got.rgba == img.rgba) << w << "x" << h << ", " << bands << " bands";
            EXPECT_EQ(back, text);
        }
    }
}

TEST(PngEncode, WritePngRoundTrips) {
    const test::TempDir dir;
    const Image img = noise(320, 240, 7);
    writePng(dir.file("w.png"), img, {{"Camera", "door"}});
    TextChunks back;
    EXPECT_TRUE(readPng(dir.file("w.png"), &back).rgba == img.rgba);
    EXPECT_EQ(back, (TextChunks{{"Camera", "door"}}));
}

// PNG text takes any bytes (docs/reliability.md, "PNG text"): a value that is not UTF-8 (a path on Linux)
// goes in iTXt as valid UTF-8, each ill-formed subpart and each control character one U+FFFD, and no valid
// character after a bad byte is lost (a truncated sequence before "AB" once took the AB with it).
TEST(PngEncode, TextThatIsNotUtf8ReadsBackAsValidUtf8) {
    const test::TempDir dir;
    const std::string r = "\xEF\xBF\xBD";
    const TextChunks text = {{"Source", "dir/\xFF" "a\xE2" "AB\xED\xA0\x80" "z\x01" "K\xC3\xBC" "che.gltf"}};
    const Image img = noise(2, 2, 1);
    const std::vector<uint8_t> bytes = encodePng(ImageView{img.width, img.height, img.rgba.data()}, text, 1);
    const std::string f = dir.file("t.png");
    std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    TextChunks back;
    ASSERT_NO_THROW(readPng(f, &back));
    EXPECT_EQ(back, (TextChunks{{"Source", "dir/" + r + "a" + r + "AB" + r + r + r + "z" + r + "K\xC3\xBC" "che.gltf"}}));
}

}  // namespace
}  // namespace lampa
