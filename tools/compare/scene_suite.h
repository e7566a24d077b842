// `lampa compare SCENE... --out DIR`: every scene and camera drawn by lampa (Vulkan) and by the GL reference
// in one or both clip conventions, compared, and written as DIR/results.json, DIR/report.html and the
// images of each case (compare_results.h). All of the run's files are written together at the end, or none.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/frame_settings.h"
#include "core/gltf_loader.h"
#include "reference/gl_context.h"

namespace lampa::compare {

struct SuiteOptions {
    std::string outDir = "compare-out";
    FrameSettings frame{.width = 512, .height = 512};
    std::string camera = "all";       // every camera (an auto-fit one when a scene has none), or --camera's choice
    std::string convention = "both";  // which references to draw; both: judged against vulkan
    reference::GlBackend backend = reference::GlBackend::OSMesa;
    int tolerance = 0;
    double maxFraction = 0;
    bool floatTarget = false;  // also compare RGBA32F renders bit for bit
    LoadLimits limits;         // the loader's limits for every scene
};

// Runs every case, writes the run's files, prints one line per case (worst first) and a summary to stdout
// and progress to stderr. A scene that does not load, or a case that throws, is an "error" case, not an
// exception. Returns the number of cases that did not pass. Throws OutputError when the files cannot be written.
size_t runSceneSuite(const std::vector<std::string>& scenes, const SuiteOptions& options);

}  // namespace lampa::compare
