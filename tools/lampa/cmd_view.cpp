// lampa view SCENE: the interactive viewer (tools/viewer, docs/viewer.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "io/error.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "lampa/env_switches.h"
#include "viewer/viewer_app.h"

namespace lampa::cli {

int view(int argc, char** argv) {
    CLI::App app{"Open a glTF 2.0 scene in a window, drawn by the same Vulkan renderer as lampa render, with "
                 "panels for the GL fixed-function state.",
                 "lampa view"};
    viewer::ViewCommand c;
    std::string size;
    app.add_option("scene", c.job.scenePath, "glTF scene (.gltf or .glb)")->required();
    app.add_option("--size", size, "window size WxH (default 1280x720, or the state file's)");
    app.add_option("--camera", c.job.camera, "camera index or name, or 'auto'; default: the first camera, else auto-fit");
    int sceneIndex = -1;
    app.add_option("--scene", sceneIndex, "scene index in the file (default: the file's default scene)");
    app.add_option("--state", c.job.statePath, "start from a saved state (camera, GL state, materials, size)");
    CLI::Option* frames = app.add_option("--frames", c.viewer.frames,
                                         "run this many frames, then exit (automation; a frame where nothing changed "
                                         "draws nothing)");
    app.add_option("--orbit", c.viewer.orbitDegrees,
                   "turn the camera about its target by this many degrees every frame (a camera move without input)");
    app.add_option("--rss-every", c.viewer.rssEvery, "print the resident size to stderr every N frames (soak tests)")
        ->check(CLI::PositiveNumber);
    app.add_option("--screenshot", c.viewer.screenshotPath,
                   "on exit, save the last frame without the UI as PNG, and its state beside it as .json");
    app.add_option("--screenshot-dir", c.viewer.screenshotDir, "folder for F12 / P / U screenshots")->capture_default_str();
    app.add_option("--screenshot-ui", c.viewer.screenshotUiPath,
                   "on exit, save the window as shown, its panels included, as PNG (one more frame is drawn for it)");
    app.add_flag("--self-test", c.viewer.selfTest, "scripted resizes and every toggle (for tests)")->group("");
    setFooter(app,
              "0 ok, 2 bad usage or bad input or no display, 3 device failure (or any Vulkan validation\n"
              "message when LAMPA_VALIDATION=1), 4 output not writable",
              "Controls: docs/viewer.md, or H in the window.",
              {"lampa view scenes/room.gltf --camera door",
               "tools/with_xvfb.sh lampa view scenes/room.gltf --frames 3 --screenshot shot.png   # headless"});
    if (!parseArguments(app, "view", argc, argv)) return exit_code::kOk;
    if (app.count("--scene")) c.job.sceneIndex = sceneIndex;  // absent: the default scene; a negative one is refused
    c.job.limits = loadLimitsFromEnvironment();
    c.viewer.validation = validationFromEnvironment();
    c.viewer.timing = timingFromEnvironment();
    c.viewer.displayNamed = anyDisplayFromEnvironment();
    if (!size.empty()) {
        parseSize(size, c.job.frame.width, c.job.frame.height);
        c.job.size = glm::ivec2(c.job.frame.width, c.job.frame.height);
    }
    // Usage error (exit 2): an explicit --frames 0 would mean "no limit" to ViewerOptions (its unset value),
    // so it is refused like a negative count rather than running forever.
    if (frames->count() > 0 && c.viewer.frames <= 0)
        throw UsageError("view: --frames must be positive (got " + std::to_string(c.viewer.frames) + ")");
    return viewer::runViewer(c);
}

}  // namespace lampa::cli
