#include "image/image_compare.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "io/error.h"
#include "io/file_access.h"
#include "io/output_files.h"

namespace lampa {
namespace {

void checkSameSize(int aw, int ah, int bw, int bh, const std::string& what) {
    if (aw != bw || ah != bh)
        throw SizeMismatchError(what + ": sizes differ (" + std::to_string(aw) + "x" + std::to_string(ah) + " vs " +
                         std::to_string(bw) + "x" + std::to_string(bh) + ")");
}

bool samePixel(const Image& a, const Image& b, size_t i) { return std::memcmp(&a.rgba[i * 4], &b.rgba[i * 4], 4) == 0; }

// Maps a float's bits onto a line where adjacent floats are adjacent integers (both signs, +0 == -0).
int64_t orderedBits(float f) {
    int32_t i;
    std::memcpy(&i, &f, 4);
    return i < 0 ? -int64_t(i & 0x7fffffff) : int64_t(i);
}

constexpr char kFloatMagic[8] = {'L', 'A', 'M', 'P', 'A', 'F', '3', '2'};

}  // namespace

ImageDiff compareImages(const Image& a, const Image& b, int tolerance, const std::string& what) {
    checkSameSize(a.width, a.height, b.width, b.height, what);
    ImageDiff d;
    d.width = a.width;
    d.height = a.height;
    d.pixels = size_t(a.width) * size_t(a.height);
    d.tolerance = tolerance;
    double squared = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const uint8_t* pa = a.pixel(x, y);
            const uint8_t* pb = b.pixel(x, y);
            int worst = 0;
            for (int c = 0; c < 4; ++c) {
                const int delta = std::abs(int(pa[c]) - int(pb[c]));
                squared += double(delta) * delta;
                worst = std::max(worst, delta);
                if (delta > d.channel[c].delta) d.channel[c] = {delta, x, y};
            }
            if (worst > 0) ++d.differing;
            if (worst > tolerance) ++d.overTolerance;
            if (worst > d.any.delta) d.any = {worst, x, y};
        }
    }
    const double mse = d.pixels ? squared / (double(d.pixels) * 4.0) : 0.0;
    d.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return d;
}

std::vector<PixelDelta> differingPixels(const Image& a, const Image& b, size_t limit) {
    checkSameSize(a.width, a.height, b.width, b.height, "images");
    std::vector<PixelDelta> out;
    for (int y = 0; y < a.height && out.size() < limit; ++y)
        for (int x = 0; x < a.width && out.size() < limit; ++x) {
            const uint8_t* pa = a.pixel(x, y);
            const uint8_t* pb = b.pixel(x, y);
            if (std::memcmp(pa, pb, 4) == 0) continue;
            PixelDelta p{x, y, {}};
            for (int c = 0; c < 4; ++c) p.delta[c] = int(pb[c]) - int(pa[c]);
            out.push_back(p);
        }
    return out;
}

std::array<uint8_t, 3> heatColor(int delta) {
    if (delta <= 1) return {40, 90, 255};    // 1: blue
    if (delta <= 3) return {0, 220, 255};    // 2-3: cyan
    if (delta <= 7) return {0, 230, 60};     // 4-7: green
    if (delta <= 15) return {255, 240, 0};   // 8-15: yellow
    if (delta <= 63) return {255, 140, 0};   // 16-63: orange
    return {255, 0, 0};                      // 64+: red
}

Image diffHeatmap(const Image& a, const Image& b) {
    checkSameSize(a.width, a.height, b.width, b.height, "images");
    Image out;
    out.width = a.width;
    out.height = a.height;
    out.rgba.resize(a.rgba.size());
    const size_t n = size_t(a.width) * size_t(a.height);
    for (size_t i = 0; i < n; ++i) {
        const uint8_t* pa = &a.rgba[i * 4];
        const uint8_t* pb = &b.rgba[i * 4];
        uint8_t* o = &out.rgba[i * 4];
        int worst = 0;
        for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(pa[c]) - int(pb[c])));
        if (worst == 0) {
            // Dimmed luminance (Rec. 601 weights), so the scene stays recognisable behind the colours.
            const int grey = (299 * pa[0] + 587 * pa[1] + 114 * pa[2]) / 1000;
            o[0] = o[1] = o[2] = uint8_t(20 + grey * 90 / 255);
        } else {
            const auto c = heatColor(worst);
            o[0] = c[0];
            o[1] = c[1];
            o[2] = c[2];
        }
        o[3] = 255;
    }
    return out;
}

TieRuleCounts classifyTieRule(const Image& lampa, const Image& refGl, const Image& refVulkan) {
    checkSameSize(lampa.width, lampa.height, refGl.width, refGl.height, "lampa vs gl reference");
    checkSameSize(lampa.width, lampa.height, refVulkan.width, refVulkan.height, "lampa vs vulkan reference");
    TieRuleCounts t;
    const size_t n = size_t(lampa.width) * size_t(lampa.height);
    for (size_t i = 0; i < n; ++i) {
        const bool eqGl = samePixel(lampa, refGl, i);
        const bool eqVk = samePixel(lampa, refVulkan, i);
        if (!eqGl && eqVk && !samePixel(refGl, refVulkan, i))
            ++t.tieRule;
        else if (!eqGl && !eqVk)
            ++t.lighting;
        else if (eqGl && !eqVk)
            ++t.glOnlyMatch;
    }
    return t;
}

FloatDiff compareFloatImages(const ImageF& a, const ImageF& b, const std::string& what) {
    checkSameSize(a.width, a.height, b.width, b.height, what);
    FloatDiff d;
    d.pixels = size_t(a.width) * size_t(a.height);
    for (size_t i = 0; i < d.pixels; ++i) {
        bool same = true;
        for (int c = 0; c < 4; ++c) {
            const float fa = a.rgba[i * 4 + c], fb = b.rgba[i * 4 + c];
            if (std::memcmp(&fa, &fb, 4) == 0) continue;
            same = false;
            const double abs = std::fabs(double(fa) - double(fb));
            const int64_t da = orderedBits(fa), db = orderedBits(fb);
            const uint64_t ulp = uint64_t(da > db ? da - db : db - da);
            d.maxAbs = std::isnan(abs) ? std::numeric_limits<double>::infinity() : std::max(d.maxAbs, abs);
            if (ulp > d.maxUlp) {
                d.maxUlp = ulp;
                d.x = int(i % size_t(a.width));
                d.y = int(i / size_t(a.width));
            }
        }
        if (same) ++d.identical;
    }
    return d;
}

std::vector<uint8_t> floatImageBytes(const ImageF& image) {
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        throw OutputError("internal: float image has no pixels");
    std::vector<uint8_t> out(16 + image.rgba.size() * 4);
    const uint32_t size[2] = {uint32_t(image.width), uint32_t(image.height)};
    std::memcpy(out.data(), kFloatMagic, 8);
    std::memcpy(out.data() + 8, size, 8);
    std::memcpy(out.data() + 16, image.rgba.data(), image.rgba.size() * 4);
    return out;
}

void writeFloatImage(const std::string& path, const ImageF& image) { writeOutputFile(path, floatImageBytes(image)); }

ImageF readFloatImage(const std::string& path) {
    // Header (16 bytes) + at most 32768x32768 RGBA floats.
    const std::vector<unsigned char> file = readFile(path, 16 + 32768ull * 32768 * 16);
    uint32_t size[2] = {0, 0};
    if (file.size() < 16 || std::memcmp(file.data(), kFloatMagic, 8) != 0)
        throw InputError(path + ": not a lampa float image (LAMPAF32)");
    std::memcpy(size, file.data() + 8, 8);
    if (size[0] == 0 || size[1] == 0 || size[0] > 32768 || size[1] > 32768)
        throw InputError(path + ": bad float image size");
    const uint64_t floats = uint64_t(size[0]) * size[1] * 4;
    if (file.size() != 16 + floats * 4) throw InputError(path + ": float image is truncated or too long");
    ImageF img;
    img.width = int(size[0]);
    img.height = int(size[1]);
    img.rgba.resize(size_t(floats));
    std::memcpy(img.rgba.data(), file.data() + 16, size_t(floats) * 4);
    return img;
}

}  // namespace lampa
