// `lampa bench --viewer SCENE`: what the viewer costs beyond its scene (issue 24). In one window and one process,
// blocks of frames of four kinds alternate, so that the machine's drift cancels in each block's ratio:
//   scene    the scene alone, drawn and read back as `lampa render` and `lampa bench` draw a frame;
//   move     whole viewer frames while the camera turns (--orbit): the scene, the panels, the present;
//   panels   viewer frames that redraw the panels over the kept scene image (what a hover costs);
//   still    viewer frames with no input and no animation: nothing drawn, nothing presented.
// The camera turns by the same angle in the scene blocks, so both see the same views.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "viewer/viewer_app.h"

namespace lampa::viewer {

struct ViewerBenchOptions {
    int frames = 20;   // frames per block
    int blocks = 5;    // blocks of each kind, interleaved
    int warmup = 10;   // frames of each kind first, not counted
    float orbitDegrees = 0.5f;
};

struct ViewerBenchKind {
    std::vector<double> blockMs;  // per block: mean ms per frame
    double medianMs = 0;
};

struct ViewerBenchResult {
    std::string scene, device, display;
    int width = 0, height = 0, frames = 0, blocks = 0;
    ViewerBenchKind sceneOnly, move, panels, still;
    double moveOverScene = 0;    // median over blocks of move / scene of the same block pair
    double panelsOverScene = 0;  // the same for panels
    FrameCounts stillCounts;     // what the still blocks drew (the scene: 0)
};

// Runs in the window `command` opens (a display is needed: the CLI starts a private Xvfb without one).
ViewerBenchResult runViewerBench(const ViewCommand& command, const ViewerBenchOptions& options);
std::string viewerBenchTable(const ViewerBenchResult& r);
nlohmann::json viewerBenchJson(const ViewerBenchResult& r);  // schema lampa-bench-viewer/1

}  // namespace lampa::viewer
