// lampa render SCENE -o OUT.png: headless Vulkan render of a glTF scene to PNG.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "io/error.h"
#include "scene/frame_timing.h"
#include "image/image.h"
#include "io/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "lampa/render_batch.h"
#include "lampa/views_file.h"
#include "lampa/env_switches.h"
#include "job/render_job.h"
#include "vk/headless_renderer.h"

namespace lampa::cli {

namespace {

// LAMPA_TIMING=1 prints how long each phase took (stderr), for benchmarks and profiling; the clock is
// scene/frame_timing.h's Stopwatch, the one timer of LAMPA_TIMING.
class PhaseTimer {
public:
    PhaseTimer() : on_(timingFromEnvironment()) {}
    void mark(const char* phase) {
        if (!on_) return;
        std::fprintf(stderr, "lampa: timing: %-10s %7.2f ms\n", phase, lap_.elapsedUs() / 1000.0);
        lap_ = Stopwatch();
    }

private:
    bool on_;
    Stopwatch lap_;
};

}  // namespace

int render(int argc, char** argv) {
    PhaseTimer timer;
    CLI::App app{"Render a glTF 2.0 scene headless with GL fixed-function lighting on Vulkan (lavapipe).",
                 "lampa render"};
    std::string out;
    JobOptions options;
    job::JobRequest& request = options.request;
    std::string viewsPath;
    app.add_option("scene", request.scenePath, "glTF scene (.gltf or .glb); not with --views");
    app.add_option("-o,--output", out, "output PNG path (with --camera all: a pattern, {camera} and {index} replaced)");
    app.add_option("--views", viewsPath, "render every view of a JSON list ({scene, camera or state, size, output}) with one device");
    addJobOptions(app, options, ", or 'all' (one image per camera)");
    setFooter(app, "0 ok, 2 bad usage or bad input, 3 device failure, 4 output not writable",
              "The output must be a regular file or a new path and no input; a failed run leaves it as it was. Its\n"
              "missing folders are made. --size defaults to 1280x720 (the viewer's window; a 1.1 scene's own viewport\n"
              "wins unless --size is given).",
              {"lampa render scenes/room.gltf -o room.png --camera door",
               "lampa render scenes/room.gltf --camera all -o shots/room.png   # shots/room-door.png, ..."});
    if (!parseArguments(app, "render", argc, argv)) return exit_code::kOk;
    fillJobRequest(app, options);
    request.budget = imageBudget(limitsFromEnvironment(), kRenderBytesPerPixel);
    if (!viewsPath.empty()) {
        if (!request.scenePath.empty() || !out.empty() || app.count("--camera") || app.count("--state") || app.count("--scene"))
            throw UsageError("render: --views takes no SCENE, -o, --camera, --state or --scene: each view names its own "
                             "(--size and --background are the views' defaults)");
        renderViews(readViewsFile(viewsPath, request), options.quiet, nullptr, viewsPath);
        endProcess(exit_code::kOk);
    }
    if (request.scenePath.empty()) throw UsageError("render: SCENE is required (or --views VIEWS.json)");
    if (out.empty()) throw UsageError("render: -o OUT.png is required");
    if (request.camera == "all") {
        if (!request.statePath.empty()) throw UsageError("render: --camera all with --state: a state holds one camera");
        OutputFiles inputsOnly;
        job::declareInputs(request, inputsOnly);  // the budget, before the load
        job::JobRequest first = request;
        first.camera = "";
        job::Job job = job::prepareJob(first);
        renderViews(cameraViews(job.scene, request, out), options.quiet, &job);
        endProcess(exit_code::kOk);
    }
    // The output is checked before any work and written only at the end (io/output_files.h).
    OutputFiles outputs;
    job::declareInputs(request, outputs);
    outputs.declare(out, "-o");
    warnIfNotPng(out);

    // The scene loads while the Vulkan instance and device start (job/render_job.h).
    job::Job job;  // declared before the renderer, which refers to its scene, so that it outlives the renderer
    std::optional<vk::HeadlessRenderer> renderer;
    job = job::prepareJob(request, [&] { renderer.emplace(contextOptionsFromEnvironment()); });
    timer.mark("load+device");
    const Camera& cam = job.camera;

    renderer->setScene(job.scene);
    timer.mark("upload");
    const ImageView image = renderer->renderInPlace(job.view, job.frame);  // read before the renderer goes
    timer.mark("render");
    const vk::DeviceInfo dev = renderer->deviceInfo();
    if (renderer->validationMessageCount() > 0)
        throw DeviceError(std::to_string(renderer->validationMessageCount()) + " Vulkan validation message(s)");
    outputs.addInputs(job.inputFiles);
    outputs.write(out, job::provenancePng(image, renderProvenance(dev, request, job)));
    outputs.commit();
    timer.mark("png");
    if (!options.quiet)
        std::printf("lampa: wrote %s (%dx%d, camera \"%s\", %s, %s)\n", out.c_str(), job.frame.width,
                    job.frame.height, cam.name.c_str(), dev.deviceName.c_str(), dev.driverInfo.c_str());
    noteApproximate(job.scene, request.scenePath);
    // The PNG is written and renamed: the process may end here. The OS reclaims the device, the JIT code
    // and LLVM faster than their teardown does (measured ~5 ms of a ~70 ms run). With validation on, the
    // full teardown still runs, so that the layer keeps checking every object's lifetime.
    if (!renderer->validating()) endProcess(exit_code::kOk);
    return 0;
}

}  // namespace lampa::cli
