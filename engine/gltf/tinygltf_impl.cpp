// The one translation unit that compiles tinygltf (the system header /usr/include/tiny_gltf.h), with the
// configuration of tinygltf_config.h. We do not link Debian's libtinygltf.so: its compile-time switches
// would not apply, and it could not be built with the sanitizers. Images are never decoded (no stb_image
// at all: lampa does not texture; the loader checks image headers itself), external images are never read,
// and file access goes only through lampa's own FsCallbacks (gltf_files.cpp).
#define TINYGLTF_IMPLEMENTATION
#include "gltf/tinygltf_config.h"
