// `lampa export-gl`: a scene as a standalone C program that makes the reference renderer's GL 1.x calls
// (tools/reference/gl_draw_sequence.h, gl-convention, OSMesa) from static arrays and writes the image as a
// PNG (libpng). Its image equals `lampa reference --convention gl` bit for bit (docs/export-gl.md).
#pragma once

#include <cstdint>
#include <string>

#include "scene/camera.h"
#include "scene/frame_settings.h"
#include "scene/scene.h"

namespace lampa::export_gl {

struct ExportInfo {
    std::string source;   // the scene file, as given
    std::string camera;   // the camera's name
    std::string version;  // lampa's version
};

// The size budget of the program (docs/reliability.md, "Limits"): its C text, estimated from the scene before
// anything is written. One default, here; the lampa CLI reads LAMPA_MAX_EXPORT_BYTES
// (tools/lampa/load_limits_env.cpp), the library no environment.
struct ExportLimits {
    // Measured (docs/reliability.md, "Limits"): the largest estimate of scenes/ and the corpus models is
    // AlphaBlendModeTest's, 148.7 MB (148.6 MB written); x1.8. gcc needs about 16 bytes of memory a byte of C
    // (TextureSettingsTest, 61 MB: 1 GB at -O0), so 256 MiB is about what a 4 GB machine can still build.
    uint64_t maxProgramBytes = uint64_t(256) << 20;
};
// The most LAMPA_MAX_EXPORT_BYTES may be: the program's static data (vertices, indices, texels) is at most
// 1.2 bytes per byte of its text (indices "0, 1, 2," are 10 characters for 12 bytes), so 1 GiB of text stays
// under the 2 GiB of data that x86-64's default code model links.
inline constexpr uint64_t kMaxProgramBytesCeiling = uint64_t(1) << 30;

// The program's C99 source. Throws InputError (naming the scene file and the object) for a value C cannot
// hold (a NaN or infinity) or a program over limits.maxProgramBytes (naming the scene, the estimate and the
// budget, before any text is written), UsageError for a size out of 1..16384. Every size it accepts links:
// the image buffers are allocated at run time, and only the scene's data is static.
std::string exportProgram(const Scene& scene, const ViewSetup& view, const FrameSettings& frame,
                          const ExportInfo& info, const ExportLimits& limits = {});

}  // namespace lampa::export_gl
