// An imported frame as glTF 2.0 + LAMPA_fixed_function 1.1, in eye space: every draw a node whose matrix is
// the program's modelview at the draw (Mesa's floats), the lights where glLight stored them (eye space), and
// a camera at the identity carrying the program's exact projection matrix. Numbers are written so that they
// read back as the same floats (doubles of floats, printed round-trip).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl_import/gl_machine.h"

namespace lampa::gl_import {

struct ExportInfo {
    std::string tracePath;
    uint64_t frame = 0;     // apitrace's frame number
    uint64_t lastCall = 0;  // the last call executed
    // Calls skipped by --skip-unsupported: the frame is approximate (asset.extras.lampa.approximate).
    std::vector<SkippedCall> skipped;
    uint64_t skippedCount = 0;
};

struct GltfFiles {
    std::string json;            // the .gltf text
    std::vector<uint8_t> buffer;  // the .bin
};

// gltfPath: where the .gltf will be written (for the note of io/json_text.h when a string, such as the
// trace's path, is not UTF-8). binName: the .bin's file name beside the .gltf, written as its URI
// (percent-encoded, io/uri_text.h: any bytes name that file). Throws InputError (naming the draw's call)
// for what glTF + LAMPA_fixed_function 1.1 cannot carry yet.
GltfFiles exportGltf(const ImportedFrame& frame, const ExportInfo& info, const std::string& gltfPath,
                     const std::string& binName);

}  // namespace lampa::gl_import
