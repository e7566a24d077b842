// PNG encoding on several cores: the image is cut into bands of rows, each band filtered (SUB) and
// deflated on its own thread, and the bands' raw deflate streams joined into one zlib stream.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace lampa {

// The whole PNG file (signature, IHDR, tEXt chunks, IDAT, IEND) for an 8-bit RGBA image. `bands` is the
// number of threads to use (1: no thread). Throws OutputError when zlib fails.
std::vector<uint8_t> encodePng(const ImageView& image, const TextChunks& text, int bands);

}  // namespace lampa
