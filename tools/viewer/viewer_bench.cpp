#include "viewer/viewer_bench.h"

#include <cstdio>
#include <functional>

#include "io/error.h"
#include "job/render_job.h"
#include "scene/frame_timing.h"

namespace lampa::viewer {
namespace {

// Mean ms per frame of `frames` calls of `one`, the device idle at both ends.
double timeBlock(ViewerApp& app, int frames, const std::function<void()>& one) {
    app.waitIdle();
    const Stopwatch clock;
    for (int i = 0; i < frames; ++i) one();
    app.waitIdle();
    return clock.elapsedUs() / 1000.0 / frames;
}

std::string ms(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%8.2f ms", v);
    return b;
}

}  // namespace

ViewerBenchResult runViewerBench(const ViewCommand& c, const ViewerBenchOptions& bo) {
    job::Job job = job::prepareJob(c.job);
    ViewerOptions o = c.viewer;
    o.width = job.frame.width;
    o.height = job.frame.height;
    o.inputFiles = job.inputFiles;
    o.frames = 1;  // automation: the viewer never waits for input between frames
    GlfwLibrary glfw(o.displayNamed);
    ViewerApp app(glfw, job.scene, job.camera, job.cameraIndex, o);

    auto sceneFrame = [&] {
        app.turnCamera(bo.orbitDegrees);
        (void)app.renderScene();
    };
    auto moveFrame = [&] {
        app.setOrbit(bo.orbitDegrees);
        app.frame();
    };
    auto panelsFrame = [&] {
        app.setOrbit(0);
        app.redrawPanels();
        app.frame();
    };
    auto stillFrame = [&] {
        app.setOrbit(0);
        app.frame();
    };
    // Warm-up: the window mapped at its size, every pipeline and the first frame's JIT behind us.
    for (int i = 0; i < bo.warmup; ++i) {
        moveFrame();
        sceneFrame();
        panelsFrame();
    }
    ViewerBenchResult r;
    r.scene = c.job.scenePath;
    r.device = app.context().info().deviceName;
    r.frames = bo.frames;
    r.blocks = bo.blocks;
    const VkExtent2D e = app.drawnExtent();
    r.width = int(e.width);
    r.height = int(e.height);
    if (r.width != o.width || r.height != o.height)
        throw DeviceError("bench --viewer: the window is " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                          ", not the " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                          " asked for (a screen too small?)");
    std::vector<double> moveRatio, panelsRatio;
    for (int b = 0; b < bo.blocks; ++b) {
        // The order rotates per block, as lampa bench's does per iteration.
        const int first = b % 3;
        double sceneMs = 0, moveMs = 0, panelsMs = 0;
        for (int k = 0; k < 3; ++k) {
            switch ((first + k) % 3) {
                case 0: sceneMs = timeBlock(app, bo.frames, sceneFrame); break;
                case 1: moveMs = timeBlock(app, bo.frames, moveFrame); break;
                case 2: panelsMs = timeBlock(app, bo.frames, panelsFrame); break;
            }
        }
        // Still frames after a move: the first draws the panels once (the frame time shown changed), then nothing.
        stillFrame();
        stillFrame();
        const FrameCounts before = app.counts();
        const double stillMs = timeBlock(app, bo.frames, stillFrame);
        const FrameCounts& after = app.counts();
        r.stillCounts.frames += after.frames - before.frames;
        r.stillCounts.scene += after.scene - before.scene;
        r.stillCounts.panels += after.panels - before.panels;
        r.stillCounts.unchanged += after.unchanged - before.unchanged;
        r.sceneOnly.blockMs.push_back(sceneMs);
        r.move.blockMs.push_back(moveMs);
        r.panels.blockMs.push_back(panelsMs);
        r.still.blockMs.push_back(stillMs);
        moveRatio.push_back(moveMs / sceneMs);
        panelsRatio.push_back(panelsMs / sceneMs);
        std::fprintf(stderr, "lampa: bench --viewer: block %d of %d: scene %.2f, move %.2f, panels %.2f, still %.2f ms\n",
                     b + 1, bo.blocks, sceneMs, moveMs, panelsMs, stillMs);
    }
    for (ViewerBenchKind* k : {&r.sceneOnly, &r.move, &r.panels, &r.still}) k->medianMs = median(k->blockMs);
    r.moveOverScene = median(moveRatio);
    r.panelsOverScene = median(panelsRatio);
    app.waitIdle();
    if (app.context().validationMessages() > 0)
        throw DeviceError("bench --viewer: " + std::to_string(app.context().validationMessages()) +
                          " Vulkan validation message(s)");
    return r;
}

std::string viewerBenchTable(const ViewerBenchResult& r) {
    char head[512];
    std::snprintf(head, sizeof head,
                  "lampa bench --viewer: %s at %dx%d, panels open, %d blocks of %d frames of each kind (%s%s%s)\n",
                  r.scene.c_str(), r.width, r.height, r.blocks, r.frames, r.device.c_str(),
                  r.display.empty() ? "" : ", display ", r.display.c_str());
    std::string out = head;
    char line[256];
    std::snprintf(line, sizeof line, "  move/scene    %5.2f   a viewer frame while the camera turns, over the scene alone\n",
                  r.moveOverScene);
    out += line;
    std::snprintf(line, sizeof line, "  panels/scene  %5.2f   a frame that redraws only the panels, over the scene alone\n",
                  r.panelsOverScene);
    out += line;
    out += "  scene   " + ms(r.sceneOnly.medianMs) + "   the scene drawn and read back, as lampa render and lampa bench\n";
    out += "  move    " + ms(r.move.medianMs) + "   the whole viewer frame: the scene, the panels, the present\n";
    out += "  panels  " + ms(r.panels.medianMs) + "   the kept scene copied, the panels drawn, the present\n";
    std::snprintf(line, sizeof line, "   (%.0f frames/s; in %d still frames the scene was drawn %d times, the panels %d)\n",
                  r.still.medianMs > 0 ? 1000.0 / r.still.medianMs : 0.0, r.stillCounts.frames, r.stillCounts.scene,
                  r.stillCounts.panels);
    out += "  still   " + ms(r.still.medianMs) + "   no input, no animation: nothing drawn or presented" + line;
    out += "(medians over the blocks; each ratio is the median of one block's over the scene block beside it)\n";
    return out;
}

nlohmann::json viewerBenchJson(const ViewerBenchResult& r) {
    auto kind = [](const ViewerBenchKind& k) { return nlohmann::json{{"median_ms", k.medianMs}, {"block_ms", k.blockMs}}; };
    return nlohmann::json{{"schema", "lampa-bench-viewer/1"},
                          {"scene", r.scene},
                          {"width", r.width},
                          {"height", r.height},
                          {"device", r.device},
                          {"display", r.display},
                          {"frames_per_block", r.frames},
                          {"blocks", r.blocks},
                          {"move_over_scene", r.moveOverScene},
                          {"panels_over_scene", r.panelsOverScene},
                          {"scene_only", kind(r.sceneOnly)},
                          {"move", kind(r.move)},
                          {"panels", kind(r.panels)},
                          {"still", kind(r.still)},
                          {"still_draws", {{"frames", r.stillCounts.frames},
                                           {"scene", r.stillCounts.scene},
                                           {"panels", r.stillCounts.panels},
                                           {"unchanged", r.stillCounts.unchanged}}}};
}

}  // namespace lampa::viewer
