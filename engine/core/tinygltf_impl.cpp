// The one translation unit that compiles tinygltf (the system header /usr/include/tiny_gltf.h).
// We do not link Debian's libtinygltf.so: its compile-time switches would not apply, and it could not be
// built with the sanitizers. Images are never decoded (no stb_image at all): lampa does not texture, and
// the loader checks image headers itself (gltf_files.cpp). External images are never read either.
// File access goes only through lampa's own FsCallbacks (gltf_files.cpp).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS  // no default file access at all: only lampa's callbacks exist
#include <fstream>  // tinygltf's (unused) writer needs it when TINYGLTF_NO_FS is set

#include <tiny_gltf.h>
