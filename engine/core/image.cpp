#include "core/image.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include "core/error.h"
#include "core/png_encode.h"

namespace lampa {
namespace {

struct FileCloser {
    void operator()(FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;

// libpng reports errors by longjmp. The functions that call setjmp below hold no C++ objects of their own
// and modify no locals after setjmp, so the jump skips no destructor and clobbers nothing.
void pngError(png_structp png, png_const_charp msg) {
    auto* what = static_cast<std::string*>(png_get_error_ptr(png));
    *what = msg;
    png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

// Reads the header and sets up the conversion to 8-bit RGBA.
bool decodeHeader(png_structp png, png_infop info, FILE* f, png_uint_32* width, png_uint_32* height) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, f);
    png_set_sig_bytes(png, 8);
    png_set_user_limits(png, 32768, 32768);
    png_read_info(png, info);
    int depth = 0, type = 0;
    png_get_IHDR(png, info, width, height, &depth, &type, nullptr, nullptr, nullptr);
    if (depth == 16) png_set_strip_16(png);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!(type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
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

void removeStale(const std::string& path) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
}

void writePng(const std::string& path, const Image& image, const TextChunks& text) {
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        throw OutputError(path + ": internal: image has no pixels");
    writePng(path, ImageView{image.width, image.height, image.rgba.data()}, text);
}

void writePng(const std::string& path, const ImageView& image, const TextChunks& text) {
    if (image.width <= 0 || image.height <= 0 || !image.rgba) throw OutputError(path + ": internal: image has no pixels");
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    // Encoded before the file is opened, so that a failed encoding leaves nothing behind. All cores: at
    // 1280x720 the encoding was a fifth of `lampa render`'s time (engine/core/png_encode).
    std::vector<uint8_t> bytes;
    try {
        bytes = encodePng(image, text, int(std::max(1u, std::thread::hardware_concurrency())));
    } catch (const OutputError& e) {
        throw OutputError(path + ": " + e.what());
    }
    {
        FilePtr f(std::fopen(tmp.c_str(), "wb"));
        if (!f) throw OutputError(path + ": cannot write: " + std::strerror(errno));
        if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fflush(f.get()) != 0) {
            const std::string err = std::strerror(errno);
            f.reset();
            std::remove(tmp.c_str());
            throw OutputError(path + ": cannot write PNG: " + err);
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        std::remove(tmp.c_str());
        throw OutputError(path + ": cannot write: " + err);
    }
}

Image readPng(const std::string& path, TextChunks* text) {
    FilePtr f(std::fopen(path.c_str(), "rb"));
    if (!f) throw InputError(path + ": cannot open: " + std::strerror(errno));
    unsigned char sig[8];
    if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
        throw InputError(path + ": not a PNG file");
    std::string what;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &what, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw InputError(path + ": out of memory");
    }
    Image img;
    png_uint_32 w = 0, h = 0;
    bool ok = decodeHeader(png, info, f.get(), &w, &h);
    if (ok) {
        img.width = int(w);
        img.height = int(h);
        img.rgba.resize(size_t(w) * h * 4);
        std::vector<png_bytep> rows(h);
        for (png_uint_32 y = 0; y < h; ++y) rows[y] = img.rgba.data() + size_t(y) * w * 4;
        ok = decodePixels(png, info, rows.data());
    }
    if (ok && text) {
        png_textp t = nullptr;
        const int n = png_get_text(png, info, &t, nullptr);
        for (int i = 0; i < n; ++i) text->emplace_back(t[i].key, std::string(t[i].text, t[i].text_length));
    }
    png_destroy_read_struct(&png, &info, nullptr);
    if (!ok) throw InputError(path + ": bad PNG: " + what);
    return img;
}

}  // namespace lampa
