// RGBA8 / RGBA32F images and PNG files (top row first, as Vulkan and PNG store them).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lampa {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width*height*4, top row first
    // False when read from a PNG with no alpha channel (RGB or grey without tRNS; its alpha here is 255): what
    // compare's --channels default looks at. True for every image lampa makes.
    bool fileAlpha = true;
    uint8_t* pixel(int x, int y) { return rgba.data() + (size_t(y) * width + x) * 4; }
    const uint8_t* pixel(int x, int y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
};

// The image with every alpha 255, its colours as they are: an RGB comparison (a snapshot has no alpha; compare's
// --channels rgb; trace mode).
inline Image opaque(Image img) {
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

struct ImageF {
    int width = 0, height = 0;
    std::vector<float> rgba;  // width*height*4, top row first
};

// Borrowed RGBA8 pixels (width*height*4, top row first), e.g. a mapped readback buffer: what writePng needs,
// without copying the pixels into an Image first.
struct ImageView {
    int width = 0, height = 0;
    const uint8_t* rgba = nullptr;
    bool alpha = true;  // false: written as an RGB PNG (the image read from one, Image::fileAlpha)
};

using TextChunks = std::vector<std::pair<std::string, std::string>>;

// The bytes of a PNG file of the image (8-bit RGBA, or RGB for an image read from an RGB file; text in tEXt, or iTXt when not plain ASCII), encoded
// on every core. Throws OutputError. Defined in png_encode.cpp with writePng (png_encode.h includes this
// header, never the other way round).
std::vector<uint8_t> pngBytes(const ImageView& image, const TextChunks& text = {});
std::vector<uint8_t> pngBytes(const Image& image, const TextChunks& text = {});

// One PNG file written all or nothing (io/output_files.h). Throws OutputError.
void writePng(const std::string& path, const Image& image, const TextChunks& text = {});
void writePng(const std::string& path, const ImageView& image, const TextChunks& text = {});

// What readPng accepts before it allocates pixels (docs/reliability.md, "Limits").
struct PngReadLimits {
    uint64_t maxFileBytes = 1ull << 30;          // the PNG file itself
    uint64_t maxPixels = 16384ull * 16384;       // width * height from the header
};
// Throws InputError (names the file) when the file is missing, not a regular file, not a PNG, over a
// limit, or claims more pixels than its compressed data can hold.
Image readPng(const std::string& path, TextChunks* text = nullptr, const PngReadLimits& limits = {});
// The same from the file's bytes (messages start with `name`).
Image decodePng(const std::vector<unsigned char>& file, const std::string& name, TextChunks* text = nullptr,
                const PngReadLimits& limits = {});

}  // namespace lampa
