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
    uint8_t* pixel(int x, int y) { return rgba.data() + (size_t(y) * width + x) * 4; }
    const uint8_t* pixel(int x, int y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
};

struct ImageF {
    int width = 0, height = 0;
    std::vector<float> rgba;  // width*height*4, top row first
};

// Borrowed RGBA8 pixels (width*height*4, top row first), e.g. a mapped readback buffer: what writePng needs,
// without copying the pixels into an Image first.
struct ImageView {
    int width = 0, height = 0;
    const uint8_t* rgba = nullptr;
};

using TextChunks = std::vector<std::pair<std::string, std::string>>;

// Writes atomically: to a temporary file beside `path`, renamed over it only when complete, so a failed
// run never leaves a partial or stale file. Throws OutputError.
void writePng(const std::string& path, const Image& image, const TextChunks& text = {});
void writePng(const std::string& path, const ImageView& image, const TextChunks& text = {});
// Throws InputError (names the file) when the file is missing or not a PNG.
Image readPng(const std::string& path, TextChunks* text = nullptr);

// Removes a stale file at `path` (before a run that will write it); ignores a missing file.
void removeStale(const std::string& path);

}  // namespace lampa
