// Image comparison: per-channel maxima and where they occur, differing-pixel counts, PSNR, a heatmap,
// the tie-rule classification of lampa-vs-reference differences, and float-target comparison. No GL, no Vulkan.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"

namespace lampa {

struct MaxDelta {
    int delta = 0;      // |a - b| in 1/255 units
    int x = -1, y = -1; // first pixel (row-major, top row first) with that delta; -1 when delta is 0
};

struct ImageDiff {
    int width = 0, height = 0;
    size_t pixels = 0;         // pixels compared
    size_t differing = 0;      // pixels with any channel delta > 0
    size_t overTolerance = 0;  // pixels with any channel delta > tolerance
    int tolerance = 0;
    std::array<MaxDelta, 4> channel{};  // R, G, B, A
    MaxDelta any;                       // largest delta of any channel
    double psnr = 0;                    // dB over RGBA; +infinity when identical

    double fractionDiffering() const { return pixels ? double(differing) / double(pixels) : 0.0; }
    double fractionOverTolerance() const { return pixels ? double(overTolerance) / double(pixels) : 0.0; }
    // Within tolerance: at most maxFraction of the pixels have a channel delta above `tolerance`.
    bool within(double maxFraction) const { return double(overTolerance) <= maxFraction * double(pixels); }
};

// Throws InputError when the sizes differ (`what` names the pair in the message).
ImageDiff compareImages(const Image& a, const Image& b, int tolerance = 0, const std::string& what = "images");

struct PixelDelta {
    int x = 0, y = 0;
    std::array<int, 4> delta{};  // b - a per channel
};
// The first `limit` differing pixels in row-major order (sizes must match).
std::vector<PixelDelta> differingPixels(const Image& a, const Image& b, size_t limit);

// A diff picture readable at a glance: `a` as dimmed greyscale, each differing pixel coloured by its largest
// channel delta on a log scale: 1 blue, 2-3 cyan, 4-15 green to yellow, 16-63 orange, 64+ red.
Image diffHeatmap(const Image& a, const Image& b);
std::array<uint8_t, 3> heatColor(int delta);  // the palette above (delta >= 1)

// Differences of lampa from the two reference conventions, pixel by pixel.
struct TieRuleCounts {
    size_t tieRule = 0;     // lampa != gl-ref, lampa == vulkan-ref, gl-ref != vulkan-ref: an edge tie
    size_t lighting = 0;    // lampa differs from both references
    size_t glOnlyMatch = 0; // lampa == gl-ref but != vulkan-ref (a tie that fell GL's way)
};
TieRuleCounts classifyTieRule(const Image& lampa, const Image& refGl, const Image& refVulkan);

// RGBA32F comparison, bit for bit.
struct FloatDiff {
    size_t pixels = 0;
    size_t identical = 0;      // pixels whose four floats are bit-identical
    double maxAbs = 0;         // largest |a - b| of any channel
    uint64_t maxUlp = 0;       // largest distance in units in the last place of any channel
    int x = -1, y = -1;        // where maxUlp first occurs
    double percentIdentical() const { return pixels ? 100.0 * double(identical) / double(pixels) : 100.0; }
};
FloatDiff compareFloatImages(const ImageF& a, const ImageF& b, const std::string& what = "float images");

// Float images on disk ("LAMPAF32", uint32 width, uint32 height, little endian, then RGBA32F top row first).
// Written atomically like writePng (OutputError); read with InputError naming the file.
std::vector<uint8_t> floatImageBytes(const ImageF& image);  // the LAMPAF32 file
void writeFloatImage(const std::string& path, const ImageF& image);  // all or nothing (io/output_files.h)
ImageF readFloatImage(const std::string& path);

}  // namespace lampa
