#include "image/png_encode.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <future>
#include <string>
#include <string_view>
#include <thread>

#include "io/error.h"
#include "io/output_files.h"
#include "io/utf8_text.h"

namespace lampa {
namespace {

// One band of rows, deflated as a raw stream. Every band but the last ends with a sync flush (byte
// aligned, no final block), so the bands concatenate into one valid deflate stream, as pigz does it.
struct Band {
    std::vector<uint8_t> deflated;
    uLong adler = 1;     // of the filtered bytes, combined below into the zlib trailer
    size_t filtered = 0; // filtered byte count (adler32_combine needs it)
};

Band deflateBand(const ImageView& image, int firstRow, int endRow, bool last) {
    // Same settings as before (measured on the room at 1280x720): zlib level 1, run-length strategy, the
    // SUB filter on every row; lossless either way.
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_RLE) != Z_OK) throw OutputError("PNG: deflateInit2 failed");
    const size_t bpp = image.alpha ? 4 : 3;  // bytes a pixel: RGBA, or RGB (colour type 6 or 2)
    const size_t rowBytes = size_t(image.width) * bpp;
    std::vector<uint8_t> row(rowBytes + 1), packed(image.alpha ? 0 : rowBytes);
    Band b;
    // The output grows as it fills, from a sixteenth of zlib's worst case (a frame's PNG is far smaller than
    // its pixels): the worst case for every band at once was 3.7 MB of a 1280x720 render's peak memory.
    const size_t bound = deflateBound(&z, uLong((rowBytes + 1) * size_t(endRow - firstRow))) + 16;
    b.deflated.resize(std::max<size_t>(size_t(64) << 10, bound / 16));
    size_t used = 0;
    // deflate until it has room left over: then all the output this call owes is written.
    const auto deflateAll = [&](int flush) {
        for (;;) {
            z.next_out = b.deflated.data() + used;
            z.avail_out = uInt(b.deflated.size() - used);
            const int r = deflate(&z, flush);
            used = b.deflated.size() - z.avail_out;
            if (r == Z_STREAM_ERROR || z.avail_out != 0) return r;
            b.deflated.resize(b.deflated.size() * 2);
        }
    };
    for (int y = firstRow; y < endRow; ++y) {
        const uint8_t* src = image.rgba + size_t(y) * size_t(image.width) * 4;
        if (!image.alpha) {
            for (size_t x = 0; x < size_t(image.width); ++x) std::memcpy(packed.data() + 3 * x, src + 4 * x, 3);
            src = packed.data();
        }
        row[0] = 1;  // PNG filter type 1 (Sub): each byte minus the same channel of the pixel to its left
        std::memcpy(row.data() + 1, src, std::min<size_t>(bpp, rowBytes));
        for (size_t i = bpp; i < rowBytes; ++i) row[i + 1] = uint8_t(src[i] - src[i - bpp]);
        b.adler = adler32(b.adler, row.data(), uInt(row.size()));
        b.filtered += row.size();
        z.next_in = row.data();
        z.avail_in = uInt(row.size());
        const int flush = y + 1 < endRow ? Z_NO_FLUSH : (last ? Z_FINISH : Z_SYNC_FLUSH);
        const int r = deflateAll(flush);
        if (r == Z_STREAM_ERROR || z.avail_in != 0 || (flush == Z_FINISH && r != Z_STREAM_END)) {
            deflateEnd(&z);
            throw OutputError("PNG: deflate failed");
        }
    }
    b.deflated.resize(used);
    deflateEnd(&z);
    return b;
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
    const uint8_t be[4] = {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)};
    out.insert(out.end(), be, be + 4);
}

// A chunk: length, type, data, CRC of type and data. `data` may be split in two parts (IDAT's header + band).
void chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* a, size_t na, const uint8_t* b = nullptr,
           size_t nb = 0) {
    put32(out, uint32_t(na + nb));
    const auto* t = reinterpret_cast<const uint8_t*>(type);
    out.insert(out.end(), t, t + 4);
    uLong crc = crc32(0, t, 4);
    if (na) {
        out.insert(out.end(), a, a + na);
        crc = crc32(crc, a, uInt(na));
    }
    if (nb) {
        out.insert(out.end(), b, b + nb);
        crc = crc32(crc, b, uInt(nb));
    }
    put32(out, uint32_t(crc));
}

// PNG text (ISO/IEC 15948 §11.3.4): a tEXt value is Latin-1 without NUL, an iTXt value UTF-8. Values
// that are plain printable ASCII go in tEXt, as every reader shows them; anything else (a camera name in
// UTF-8 from a glTF file, a NUL in a name) goes in iTXt as valid UTF-8, each invalid sequence or control
// character replaced by U+FFFD, so that no name can make the file invalid.
bool plainAscii(const std::string& v) {
    for (unsigned char c : v)
        if ((c < 0x20 && c != '\n') || c > 0x7e) return false;
    return true;
}

// iTXt text: a control character (but LF) or DEL is not text (§11.3.4.2); the rest of Unicode is.
bool pngTextChar(char32_t c) { return (c >= 0x20 || c == '\n') && c != 0x7f; }

}  // namespace

std::vector<uint8_t> encodePng(const ImageView& image, const TextChunks& text, int bands) {
    // Bands of at least 64 rows: below that a thread costs more than it saves.
    bands = std::clamp(std::min(bands, image.height / 64), 1, 8);
    std::vector<std::future<Band>> others;
    const auto rowOf = [&](int i) { return int(int64_t(image.height) * i / bands); };
    for (int i = 1; i < bands; ++i)
        others.push_back(std::async(std::launch::async, deflateBand, std::cref(image), rowOf(i), rowOf(i + 1),
                                    i + 1 == bands));
    std::vector<Band> done;
    done.push_back(deflateBand(image, 0, rowOf(1), bands == 1));
    for (auto& f : others) done.push_back(f.get());

    static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<uint8_t> out(kSignature, kSignature + 8);
    size_t total = 0;
    for (const Band& b : done) total += b.deflated.size() + 12;
    out.reserve(total + 256);
    const uint32_t w = uint32_t(image.width), h = uint32_t(image.height);
    // Width, height, then 8 bits, RGBA, deflate, adaptive filtering, no interlace.
    const uint8_t ihdr[13] = {uint8_t(w >> 24), uint8_t(w >> 16), uint8_t(w >> 8), uint8_t(w),
                              uint8_t(h >> 24), uint8_t(h >> 16), uint8_t(h >> 8), uint8_t(h), 8,
                              uint8_t(image.alpha ? 6 : 2), 0, 0, 0};
    chunk(out, "IHDR", ihdr, sizeof ihdr);
    for (const auto& [key, value] : text) {
        if (key.empty() || key.size() > 79 || !plainAscii(key) || key.find('\n') != std::string::npos)
            throw OutputError("PNG: bad text keyword '" + key + "'");
        std::vector<uint8_t> t(key.begin(), key.end());
        t.push_back(0);
        if (plainAscii(value)) {
            t.insert(t.end(), value.begin(), value.end());
            chunk(out, "tEXt", t.data(), t.size());
        } else {
            // iTXt: keyword NUL, compression flag 0, method 0, empty language tag NUL, empty translated keyword NUL.
            const uint8_t header[4] = {0, 0, 0, 0};
            t.insert(t.end(), header, header + 4);
            const std::string utf8 = toValidUtf8(value, pngTextChar);
            t.insert(t.end(), utf8.begin(), utf8.end());
            chunk(out, "iTXt", t.data(), t.size());
        }
    }
    // zlib stream: header (deflate, 32K window, fastest level), the bands, the Adler-32 of all filtered bytes.
    static constexpr uint8_t kZlibHeader[2] = {0x78, 0x01};
    uLong adler = done[0].adler;
    for (size_t i = 1; i < done.size(); ++i) adler = adler32_combine(adler, done[i].adler, z_off_t(done[i].filtered));
    for (size_t i = 0; i < done.size(); ++i) {
        std::vector<uint8_t>& d = done[i].deflated;
        if (i + 1 == done.size()) put32(d, uint32_t(adler));
        if (i == 0)
            chunk(out, "IDAT", kZlibHeader, 2, d.data(), d.size());
        else
            chunk(out, "IDAT", d.data(), d.size());
    }
    chunk(out, "IEND", nullptr, 0);
    return out;
}

// image.h's PNG writers live here, beside the encoder, so that image.cpp (reading) does not include
// png_encode.h: the dependency is one-way, png_encode -> image.
std::vector<uint8_t> pngBytes(const ImageView& image, const TextChunks& text) {
    if (image.width <= 0 || image.height <= 0 || !image.rgba) throw OutputError("internal: image has no pixels");
    // All cores: at 1280x720 the encoding was a fifth of `lampa render`'s time (engine/image/png_encode).
    return encodePng(image, text, int(std::max(1u, std::thread::hardware_concurrency())));
}

std::vector<uint8_t> pngBytes(const Image& image, const TextChunks& text) {
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        throw OutputError("internal: image has no pixels");
    return pngBytes(ImageView{image.width, image.height, image.rgba.data(), image.fileAlpha}, text);
}

void writePng(const std::string& path, const Image& image, const TextChunks& text) {
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        throw OutputError(path + ": internal: image has no pixels");
    writePng(path, ImageView{image.width, image.height, image.rgba.data(), image.fileAlpha}, text);
}

void writePng(const std::string& path, const ImageView& image, const TextChunks& text) {
    try {
        writeOutputFile(path, pngBytes(image, text));
    } catch (const OutputError& e) {
        if (std::string_view(e.what()).starts_with(path)) throw;
        throw OutputError(path + ": " + e.what());
    }
}

}  // namespace lampa
