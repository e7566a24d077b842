// Headless rendering of a Scene on a Vulkan device (lavapipe): one submit and wait, readback to memory.
#pragma once

#include <cstdint>
#include <optional>

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/frame_settings.h"
#include "image/image.h"
#include "scene/scene.h"

namespace lampa::vk {

struct ContextOptions {
    bool validation = false;  // Khronos validation layer + debug messenger (the CLI: LAMPA_VALIDATION=1)
    bool needSurface = false; // instance extensions for a GLFW window (viewer)
    bool pipelineStatistics = false;  // allow vertexInvocations (lampa bench --vertex-count)
    bool timing = false;      // each frame's plan+record time on stderr (scene/frame_timing.h; the CLI: LAMPA_TIMING)
    bool dynamicOutput = true;  // blending etc. as dynamic state where the device has it (vk/context.h; tests: off)
    bool readInPlace = true;    // pixels read from a mapped linear colour image where the device can (vk/offscreen.h; tests: off)
};

struct DeviceInfo {
    std::string deviceName;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driverName;  // e.g. "llvmpipe"
    std::string driverInfo;  // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    std::string apiVersion;  // e.g. "1.3.230"
};

// Where the time of start-up and of the last frame went, in microseconds (lampa bench).
struct StartupTimes {
    double instanceUs = 0;  // vkCreateInstance (loader, ICD)
    double deviceUs = 0;    // physical device pick and vkCreateDevice
    double uploadUs = 0;    // setScene: geometry, textures, pipeline layout (pipelines come at first use)
};
struct FrameTimes {
    double planUs = 0;        // scene/frame_plan: the per-draw constants
    double recordUs = 0;      // command recording, pipeline creation left out
    double pipelineUs = 0;    // pipeline creation (the first frame of each shader variant; 0 after)
    double submitWaitUs = 0;  // submit to fence: the device's draw and the readback copy
};

class HeadlessRenderer {
public:
    // Creates the instance, device and pipelines; uploads the scene's geometry once.
    HeadlessRenderer(const Scene& scene, const ContextOptions& options = {});
    // Creates only the instance and device, so that a caller can load its scene meanwhile (on another
    // thread) and hand it over with setScene before the first render.
    explicit HeadlessRenderer(const ContextOptions& options);
    ~HeadlessRenderer();
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    // Uploads `scene` (kept by reference, as by the first constructor) before render. Called again, it
    // replaces the scene: the device and the pipelines stay (batch rendering, lampa render --views).
    void setScene(const Scene& scene);

    // Draws the scene (its current GL state and materials) from `view` into an RGBA8 target.
    Image render(const ViewSetup& view, const FrameSettings& settings);
    // Same, the pixels left in the mapped colour image or readback buffer (no copy): valid until the next render call or
    // the renderer's end. `lampa render` encodes its PNG straight from there.
    ImageView renderInPlace(const ViewSetup& view, const FrameSettings& settings);
    // Same into an RGBA32F target (the sensitive detector for float drift).
    ImageF renderFloat(const ViewSetup& view, const FrameSettings& settings);

    // One more frame, counting the vertex-shader invocations it ran (a pipeline-statistics query); null
    // when the options did not ask for pipelineStatistics or the device has no such queries.
    std::optional<uint64_t> vertexInvocations(const ViewSetup& view, const FrameSettings& settings);

    StartupTimes startupTimes() const;
    FrameTimes lastFrameTimes() const;
    // The last render's image copied to the readback buffer again, alone, timed (microseconds); 0 where it is read
    // in place (vk/offscreen.h).
    double timeReadbackUs();

    DeviceInfo deviceInfo() const;
    // Validation messages seen so far (only counted when validation is on).
    int validationMessageCount() const;
    // Whether the Khronos validation layer is on.
    bool validating() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lampa::vk
