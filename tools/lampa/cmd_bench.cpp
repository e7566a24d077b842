// lampa bench SCENE...: lampa's time per frame against the reference's, lit against unlit, and the
// start-up breakdown, in one process with interleaved frames (compare/bench_run.h). A report, never a gate.
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compare/bench_report.h"
#include "compare/bench_run.h"
#include "compare/virtual_display.h"
#include "io/error.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "lampa/env_switches.h"
#include "viewer/viewer_bench.h"

namespace lampa::cli {
namespace {

// bench --viewer: the viewer's frames against the scene's alone (viewer/viewer_bench.h), in a window; under a
// private Xvfb when no display is named.
int benchViewer(const std::string& scene, const std::string& size, const std::string& camera, int frames, int warmup,
                const std::string& jsonOut) {
    viewer::ViewCommand c;
    c.job.scenePath = scene;
    if (!camera.empty()) c.job.camera = camera;
    parseSize(size, c.job.frame.width, c.job.frame.height);
    c.job.size = glm::ivec2(c.job.frame.width, c.job.frame.height);
    c.job.limits = loadLimitsFromEnvironment();
    c.viewer.validation = validationFromEnvironment();
    std::optional<compare::VirtualDisplay> xvfb;
    if (!anyDisplayFromEnvironment()) {
        xvfb.emplace(c.job.frame.width + 64, c.job.frame.height + 64);
        ::setenv("DISPLAY", xvfb->name().c_str(), 1);
    }
    c.viewer.displayNamed = true;
    OutputFiles outputs;
    outputs.addInput(scene, "the scene");
    if (!jsonOut.empty()) outputs.declare(jsonOut, "--json");
    viewer::ViewerBenchOptions o;
    o.frames = frames;
    o.warmup = warmup;
    viewer::ViewerBenchResult r = viewer::runViewerBench(c, o);
    r.display = xvfb ? "Xvfb " + xvfb->name() : std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "");
    std::fputs(viewer::viewerBenchTable(r).c_str(), stdout);
    if (!jsonOut.empty()) {
        outputs.write(jsonOut, jsonFileText(viewer::viewerBenchJson(r), 2, jsonOut));
        outputs.commit();
    }
    return exit_code::kOk;
}

}  // namespace

int bench(int argc, char** argv) {
    CLI::App app{"Time lampa's frames against the reference's (legacy GL on OSMesa), interleaved in one run.",
                 "lampa bench"};
    std::vector<std::string> scenes;
    std::string size = "1280x720", jsonOut;
    bench::BenchOptions o;
    app.add_option("scene", scenes, "glTF scenes (.gltf / .glb)")->required();
    app.add_option("--size", size, "image size WxH")->capture_default_str();
    app.add_option("--frames", o.frames, "measured frames of each renderer per scene and camera")->capture_default_str();
    app.add_option("--warmup", o.warmup, "frames of each drawn first, not counted")->capture_default_str();
    app.add_flag("--vertex-count", o.vertexCount,
                 "also count one frame's vertex-shader invocations on both renderers (pipeline-statistics queries)");
    app.add_option("--camera", o.camera, "one camera (index or name) instead of every camera of each scene");
    app.add_option("--json", jsonOut, "also write the results as JSON (schema lampa-bench/1; lampa-bench-viewer/1)");
    bool viewerMode = false;
    app.add_flag("--viewer", viewerMode,
                 "the viewer's frames (camera moving, panels redrawn, unchanged) against the scene's alone, in a "
                 "window (a private Xvfb without a display); one scene, --frames per block");
    setFooter(app, "0 ok, 2 bad usage or bad input, 3 device failure, 4 output not writable",
              "Prints ratios first: absolute times drift on shared machines, ratios of one interleaved run hold.",
              {"lampa bench scenes/room.gltf --size 1280x720 --json bench.json",
               "lampa bench --viewer scenes/room.gltf --size 1280x720 --frames 20"});
    if (!parseArguments(app, "bench", argc, argv)) return exit_code::kOk;
    parseSize(size, o.width, o.height);
    if (o.frames < 1) throw UsageError("bench: --frames must be at least 1 (got " + std::to_string(o.frames) + ")");
    if (o.warmup < 0) throw UsageError("bench: --warmup must be 0 or more (got " + std::to_string(o.warmup) + ")");
    if (viewerMode) {
        if (scenes.size() != 1) throw UsageError("bench --viewer: one scene (got " + std::to_string(scenes.size()) + ")");
        return benchViewer(scenes.front(), size, o.camera, o.frames, o.warmup, jsonOut);
    }
    o.limits = loadLimitsFromEnvironment();
    o.vulkan = contextOptionsFromEnvironment();
    job::checkImageBudget(o.width, o.height, imageBudget(limitsFromEnvironment(), kRenderBytesPerPixel));
    OutputFiles outputs;
    for (const std::string& s : scenes) outputs.addInput(s, "the scene");
    if (!jsonOut.empty()) outputs.declare(jsonOut, "--json");

    const bench::BenchResult result = bench::runBench(scenes, o);
    std::fputs(bench::benchTable(result).c_str(), stdout);
    if (!jsonOut.empty()) {
        outputs.write(jsonOut, jsonFileText(bench::benchJson(result), 2, jsonOut));
        outputs.commit();
    }
    return exit_code::kOk;
}

}  // namespace lampa::cli
