// `lampa compare SCENE... --out DIR`: every scene (or each of its scenes, --scene all) and camera drawn by
// lampa (Vulkan) and judged against the GL reference in one or both clip conventions, or against golden
// images (--golden DIR); written as DIR/results.json, DIR/report.html, the images of each case and, when
// asked, JUnit XML. All of the run's files are written together at the end, or none. The contract a CI
// script relies on (keys, exit codes, case names, shards) is docs/ci.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "compare/case_list.h"
#include "compare/compare_results.h"
#include "gl_import/trace_coverage.h"
#include "scene/frame_settings.h"
#include "gltf/gltf_loader.h"
#include "image/image_compare.h"
#include "gl_import/import_limits.h"
#include "reference/gl_context.h"
#include "vk/headless_renderer.h"

namespace lampa::compare {

// Fail and warn levels: a case fails when more than maxFraction of its pixels are over `tolerance`, and
// warns (still passing) when it does not fail but more than warnFraction are over warnTolerance.
struct Levels {
    int tolerance = 0, warnTolerance = 0;
    double maxFraction = 0, warnFraction = 0;
};
// "pass" | "warn" | "fail" for `d` (compared at levels.tolerance) of images a and b; `why` gets the reason.
std::string judgeLevels(const ImageDiff& d, const Image& a, const Image& b, const Levels& levels,
                        const std::string& against, std::string& why);

// Trace mode: a scene imported from a frame of an apitrace capture, with the program's own pixels.
struct TraceFrameCase {
    std::string tracePath;
    uint64_t frame = 0, lastCall = 0;
    std::string importError;   // the import was refused: the case is an error with this message
    std::string snapshotPath;  // glretrace's PNG of the frame ("" when it has none: the case is an error)
    std::optional<gl_import::FrameCoverage> coverage;  // what lampa refuses or skips in the frame
    // The imported files, copied into the case's folder: {name in the case folder, path now}.
    std::vector<std::pair<std::string, std::string>> sceneFiles;
};

struct SuiteOptions {
    std::string outDir = "compare-out";
    FrameSettings frame{.width = 512, .height = 512};
    bool sizeGiven = false, backgroundGiven = false;  // --size / --background given: they win over a 1.1 scene's
    std::string camera = "all";       // every camera (an auto-fit one when a scene has none), or --camera's choice
    std::string scene;                // --scene: "" the file's default scene, "all", or an index
    std::string convention = "both";  // which references to draw; both: judged against vulkan
    reference::GlBackend backend = reference::GlBackend::OSMesa;
    Levels levels;
    bool floatTarget = false;  // also compare RGBA32F renders bit for bit
    LoadLimits limits;         // the loader's limits for every scene
    vk::ContextOptions vulkan; // validation and timing (the CLI: LAMPA_VALIDATION, LAMPA_TIMING)
    gl_import::ImportLimits importLimits;  // trace mode: the importer's budgets for every frame
    std::string goldenDir;     // golden mode: judge against goldenDir/<case name>.png instead of the reference
    bool updateGolden = false; // golden mode: write or refresh the goldens instead of judging
    std::string junitPath;     // "" none
    Shard shard;
    // Trace mode, by imported scene path: the case is named after the trace and frame, judged against the
    // snapshot (RGB; tie-rule pixels, where the two reference conventions differ, named and allowed), and
    // the gl-convention reference must match the snapshot within the levels too (the import is exact).
    std::map<std::string, TraceFrameCase> traceFrames;
    std::string snapshotter;  // how the snapshots were taken, for results.json
    std::string coverage;     // trace mode: the coverage summary line of the frames read
    // Files copied into --out with the run's own ({name in --out, file now}): compare --program's capture.
    std::vector<std::pair<std::string, std::string>> copies;
    bool skipUnsupported = false;  // trace mode: --skip-unsupported (the imported scenes may be approximate)
    bool display = false;     // trace mode: an X display is named (the CLI: DISPLAY); else glretrace runs under xvfb-run
    bool quiet = false;       // -q: no progress line, no summary line, no line for a passing or warning case
    bool verbose = false;     // --verbose: every golden no case names (else one line saying how many)
};

// Runs this shard's cases, writes the run's files, prints one line per case (worst first) and a summary to
// stdout and progress to stderr. A scene that does not load, or a case that throws, is an "error" case, not
// an exception. Throws UsageError for a bad --scene or clashing case names, OutputError when the files
// cannot be written.
SuiteOutcome runSceneSuite(const std::vector<std::string>& scenes, const SuiteOptions& options);

}  // namespace lampa::compare
