#include "image/image.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "io/error.h"
#include "io/file_access.h"

namespace lampa {
namespace {

// libpng reports errors by longjmp. The functions that call setjmp below hold no C++ objects of their own
// and modify no locals after setjmp, so the jump skips no destructor and clobbers nothing.
void pngError(png_structp png, png_const_charp msg) {
    auto* what = static_cast<std::string*>(png_get_error_ptr(png));
    *what = msg;
    png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

// Every chunk's declared length fits in the file (PNG spec 5.3: length, type, data, CRC). libpng allocates
// an ancillary chunk's declared length before reading its data, and its own cap (8 MB) is a "benign" error,
// a warning on read: a 319-byte file whose tEXt declared 2 GB made png_read_end allocate 2 GB.
void checkChunkLengths(const std::vector<unsigned char>& file, const std::string& path) {
    for (size_t at = 8; at + 8 <= file.size();) {
        const uint64_t length = uint64_t(file[at]) << 24 | uint64_t(file[at + 1]) << 16 | uint64_t(file[at + 2]) << 8 | file[at + 3];
        const std::string type(reinterpret_cast<const char*>(&file[at + 4]), 4);
        if (length + 12 > file.size() - at)
            throw InputError(path + ": bad PNG: chunk " + type + " at byte " + std::to_string(at) + " declares " +
                             std::to_string(length) + " bytes, past the end of the file");
        if (type == "IEND") return;
        at += 12 + size_t(length);
    }
}

// The PNG file in memory, handed to libpng piece by piece.
struct MemoryReader {
    const unsigned char* data;
    size_t size, pos;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t n) {
    auto* r = static_cast<MemoryReader*>(png_get_io_ptr(png));
    if (n > r->size - r->pos) png_error(png, "file is truncated");
    std::memcpy(out, r->data + r->pos, n);
    r->pos += n;
}

// Reads the header and sets up the conversion to 8-bit RGBA.
// `rawBytes` receives the size of the filtered image data the header promises (before any transform).
bool decodeHeader(png_structp png, png_infop info, MemoryReader* source, png_uint_32* width, png_uint_32* height,
                  uint64_t* rawBytes, bool* alpha) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_read_fn(png, source, readFromMemory);
    png_set_sig_bytes(png, 8);
    png_set_user_limits(png, 32768, 32768);
    png_read_info(png, info);
    *rawBytes = (uint64_t(png_get_rowbytes(png, info)) + 1) * png_get_image_height(png, info);
    int depth = 0, type = 0;
    png_get_IHDR(png, info, width, height, &depth, &type, nullptr, nullptr, nullptr);
    if (depth == 16) png_set_strip_16(png);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    *alpha = (type & PNG_COLOR_MASK_ALPHA) || png_get_valid(png, info, PNG_INFO_tRNS);
    if (!*alpha) png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return true;
}

bool decodePixels(png_structp png, png_infop info, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

}  // namespace

Image readPng(const std::string& path, TextChunks* text, const PngReadLimits& limits) {
    return decodePng(readFile(path, limits.maxFileBytes), path, text, limits);
}

Image decodePng(const std::vector<unsigned char>& file, const std::string& path, TextChunks* text,
                const PngReadLimits& limits) {
    if (file.size() > limits.maxFileBytes)
        throw InputError(path + ": file is " + std::to_string(file.size()) + " bytes, over the limit of " +
                         std::to_string(limits.maxFileBytes) + " bytes");
    if (file.size() < 8 || png_sig_cmp(file.data(), 0, 8) != 0) throw InputError(path + ": not a PNG file");
    checkChunkLengths(file, path);
    MemoryReader source{file.data(), file.size(), 8};
    std::string what;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &what, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw InputError(path + ": out of memory");
    }
    Image img;
    png_uint_32 w = 0, h = 0;
    uint64_t rawBytes = 0;
    bool ok = decodeHeader(png, info, &source, &w, &h, &rawBytes, &img.fileAlpha);
    std::string refusal;
    // Checked before the pixels are allocated: the header alone must not make us allocate gigabytes.
    // Deflate expands at most 1032:1 (RFC 1951: a 258-byte match costs at least 2 bits), so a file of N
    // bytes holds at most ~1032 N bytes of filtered image data.
    if (ok && uint64_t(w) * h > limits.maxPixels)
        refusal = std::to_string(w) + "x" + std::to_string(h) + " is over the limit of " +
                  std::to_string(limits.maxPixels) + " pixels (LAMPA_MAX_IMAGE_PIXELS raises it)";
    else if (ok && rawBytes > 1032 * uint64_t(file.size()) + 4096)
        refusal = "header claims " + std::to_string(w) + "x" + std::to_string(h) + " but the file's " +
                  std::to_string(file.size()) + " bytes cannot hold that much image data";
    if (ok && refusal.empty()) {
        img.width = int(w);
        img.height = int(h);
        img.rgba.resize(size_t(w) * h * 4);
        std::vector<png_bytep> rows(h);
        for (png_uint_32 y = 0; y < h; ++y) rows[y] = img.rgba.data() + size_t(y) * w * 4;
        ok = decodePixels(png, info, rows.data());
    }
    if (ok && refusal.empty() && text) {
        png_textp t = nullptr;
        const int n = png_get_text(png, info, &t, nullptr);
        for (int i = 0; i < n; ++i) {
            const size_t len = t[i].compression >= PNG_ITXT_COMPRESSION_NONE ? t[i].itxt_length : t[i].text_length;
            text->emplace_back(t[i].key, std::string(t[i].text, len));
        }
    }
    png_destroy_read_struct(&png, &info, nullptr);
    if (!refusal.empty()) throw InputError(path + ": " + refusal);
    if (!ok) throw InputError(path + ": bad PNG: " + what);
    return img;
}

}  // namespace lampa
