// `lampa export-gl`: a scene as a standalone C program that makes the reference renderer's GL 1.x calls
// (tools/reference/gl_draw_sequence.h, gl-convention, OSMesa) from static arrays and writes the image as a
// PNG (libpng). Its image equals `lampa reference --convention gl` bit for bit (docs/export-gl.md).
#pragma once

#include <string>

#include "core/camera.h"
#include "core/frame_settings.h"
#include "core/scene.h"

namespace lampa::export_gl {

struct ExportInfo {
    std::string source;   // the scene file, as given
    std::string camera;   // the camera's name
    std::string version;  // lampa's version
};

// The program's C99 source. Throws InputError (naming the scene file and the object) for a value C cannot
// hold (a NaN or infinity), UsageError for a size out of 1..16384.
std::string exportProgram(const Scene& scene, const ViewSetup& view, const FrameSettings& frame,
                          const ExportInfo& info);

}  // namespace lampa::export_gl
