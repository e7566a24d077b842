// lampa render SCENE -o OUT.png: headless Vulkan render of a glTF scene to PNG.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <future>
#include <optional>

#include "core/camera.h"
#include "core/error.h"
#include "core/gltf_loader.h"
#include "core/image.h"
#include "core/output_files.h"
#include "core/state_json.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "vk/headless_renderer.h"

namespace lampa::cli {

namespace {

// LAMPA_TIMING=1 prints how long each phase took (stderr), for benchmarks and profiling.
class PhaseTimer {
public:
    PhaseTimer() : on_(std::getenv("LAMPA_TIMING") != nullptr), last_(std::chrono::steady_clock::now()) {}
    void mark(const char* phase) {
        if (!on_) return;
        const auto now = std::chrono::steady_clock::now();
        std::fprintf(stderr, "lampa: timing: %-10s %7.2f ms\n", phase,
                     std::chrono::duration<double, std::milli>(now - last_).count());
        last_ = now;
    }

private:
    bool on_;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace

int render(int argc, char** argv) {
    PhaseTimer timer;
    CLI::App app{"Render a glTF 2.0 scene headless with GL fixed-function lighting on Vulkan (lavapipe).",
                 "lampa render"};
    std::string scenePath, out, size = "1280x720", camera, background = "0,0,0,1", statePath;
    int sceneIndex = -1;
    bool quiet = false;
    app.add_option("scene", scenePath, "glTF scene (.gltf or .glb)")->required();
    app.add_option("-o,--output", out, "output PNG path")->required();
    app.add_option("--size", size, "image size WxH")->capture_default_str();
    app.add_option("--camera", camera, "camera index or name (camera or node name), or 'auto'; default: the first camera, else auto-fit");
    app.add_option("--scene", sceneIndex, "scene index in the file (default: the file's default scene)");
    app.add_option("--background", background, "clear colour R,G,B[,A] in [0,1] or #rrggbb[aa]")->capture_default_str();
    app.add_option("--state", statePath, "apply a state saved by lampa view (camera, GL state, materials; size unless --size)");
    app.add_flag("-q,--quiet", quiet, "no summary line");
    app.footer("Exit codes: 0 ok, 2 bad usage or bad input, 3 device failure, 4 output not writable.\n"
               "The output must be a regular file or a new path and no input; a failed run leaves it as it was.");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::fputs(app.help().c_str(), stdout);
        return 0;
    } catch (const CLI::ParseError& e) {
        throw UsageError(std::string("render: ") + e.what() + " (see lampa render --help)");
    }
    vk::RenderSettings settings;
    parseSize(size, settings.width, settings.height);
    settings.background = parseColor(background);
    const CliLimits limits = limitsFromEnvironment();
    if (statePath.empty() || app.count("--size"))
        checkImageBudget(settings.width, settings.height, kRenderBytesPerPixel, limits.imageMemoryBytes, "--size");
    // The output is checked before any work and written only at the end (core/output_files.h).
    OutputFiles outputs;
    outputs.addInput(scenePath);
    if (!statePath.empty()) outputs.addInput(statePath);
    outputs.declare(out);

    LoadOptions lo;
    lo.sceneIndex = sceneIndex;
    // Two cores: the scene loads (JSON, buffers, textures) while the Vulkan instance and device start.
    std::future<Scene> loading = std::async(std::launch::async, [&] { return loadScene(scenePath, lo); });
    Scene scene;  // declared before the renderer, which refers to it, so that it outlives the renderer
    std::optional<vk::HeadlessRenderer> renderer;
    std::exception_ptr deviceFailure;
    try {
        renderer.emplace(vk::ContextOptions{});
    } catch (...) {
        deviceFailure = std::current_exception();
    }
    // A bad scene is reported before a missing device, as when the two ran one after the other.
    scene = loading.get();
    if (deviceFailure) std::rethrow_exception(deviceFailure);
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "lampa: warning: %s\n", w.c_str());
    timer.mark("load+device");
    Camera cam = selectCamera(scene, camera);
    sceneFrameDefaults(scene, app.count("--size") > 0, app.count("--background") > 0, settings.width, settings.height, settings.background);
    if (!statePath.empty()) {  // docs/viewer.md: reproduces the viewer's screenshot bit for bit
        const nlohmann::json state = readStateFile(statePath);
        applyState(scene, cam, state, statePath);
        if (app.count("--size") == 0) stateSize(state, settings.width, settings.height, statePath);
    }
    checkImageBudget(settings.width, settings.height, kRenderBytesPerPixel, limits.imageMemoryBytes, "--size");
    const ViewSetup view = viewSetup(cam, settings.width, settings.height);

    renderer->setScene(scene);
    timer.mark("upload");
    const ImageView image = renderer->renderInPlace(view, settings);  // read before the renderer goes
    timer.mark("render");
    const vk::DeviceInfo dev = renderer->deviceInfo();
    if (renderer->validationMessageCount() > 0)
        throw DeviceError(std::to_string(renderer->validationMessageCount()) + " Vulkan validation message(s)");
    outputs.addInputs(scene.inputFiles);
    outputs.write(out, pngBytes(image, {{"Software", std::string("lampa ") + LAMPA_VERSION},
                                        {"Renderer", "lampa render (Vulkan)"},
                                        {"Device", dev.deviceName},
                                        {"Driver", dev.driverName + " " + dev.driverInfo},
                                        {"Source", scenePath},
                                        {"Camera", cam.name}}));
    outputs.commit();
    timer.mark("png");
    if (!quiet)
        std::printf("lampa: wrote %s (%dx%d, camera \"%s\", %s, %s)\n", out.c_str(), settings.width,
                    settings.height, cam.name.c_str(), dev.deviceName.c_str(), dev.driverInfo.c_str());
    // The PNG is written and renamed: the process may end here. The OS reclaims the device, the JIT code
    // and LLVM faster than their teardown does (measured ~5 ms of a ~70 ms run). With validation on, the
    // full teardown still runs, so that the layer keeps checking every object's lifetime.
    if (!renderer->validating()) endProcess(exit_code::kOk);
    return 0;
}

}  // namespace lampa::cli
