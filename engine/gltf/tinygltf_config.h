// Every lampa file that includes tinygltf includes it through this header, so all translation units see the
// same configuration (tinygltf's inline constructor depends on it): no stb_image (images are never decoded),
// no image writer, no external image reads, no default file-system callbacks (only lampa's, gltf_files.h).
#pragma once

#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#ifndef TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#endif
#ifndef TINYGLTF_NO_FS
#define TINYGLTF_NO_FS
#endif

#include <fstream>  // tinygltf's (unused) writer needs it when TINYGLTF_NO_FS is set

#include <tiny_gltf.h>
