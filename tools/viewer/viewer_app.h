// `lampa view`: a GLFW window whose swapchain images (vk::WindowTarget) the same vk::Renderer as `lampa
// render` draws into, from the same frame plan (scene/frame_plan.h), with Dear ImGui panels over it. The
// viewer keeps the UI and the input; the engine owns the swapchain, the depth image and the submits.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "io/file_access.h"
#include "scene/scene.h"
#include "job/render_job.h"
#include "viewer/camera_controller.h"
#include "viewer/explain_panel.h"
#include "viewer/glfw_window.h"
#include "viewer/imgui_layer.h"
#include "viewer/panels.h"
#include "viewer/screenshot.h"
#include "viewer/self_test.h"
#include "scene/frame_plan.h"
#include "scene/frame_timing.h"
#include "vk/context.h"
#include "vk/offscreen.h"
#include "vk/renderer.h"
#include "vk/window_target.h"

namespace lampa::viewer {

struct ViewerOptions {
    int width = 1280, height = 720;  // the window's first size
    std::vector<FileId> inputFiles;  // every file the viewer read: no screenshot may replace one
    int frames = 0;              // > 0: run this many frames (drawn or unchanged), then exit (automation)
    float orbitDegrees = 0;      // != 0: the camera turns about its target by this much every frame (--orbit)
    std::string screenshotPath;  // saved (with its .json state) when the viewer exits
    std::string screenshotDir = ".";  // where F12 / P screenshots go
    std::string screenshotUiPath;     // --screenshot-ui: the window as shown (panels included) when the viewer exits
    bool selfTest = false;       // scripted resizes and every toggle (tests/viewer)
    int rssEvery = 0;            // > 0: every N frames, once the frame is done, print VmRSS to stderr (soak tests)
    bool validation = false;     // the Khronos validation layer; any message makes the run fail (the CLI: LAMPA_VALIDATION=1)
    bool timing = false;         // the mean plan+record time on stderr at the end (the CLI: LAMPA_TIMING)
    bool displayNamed = true;    // DISPLAY or WAYLAND_DISPLAY set (the CLI reads them): no hint when no window opens
};

// What one frame of the viewer drew. It draws only what changed: the scene into the kept scene image when the
// state (GL state, materials, camera, size) differs from the kept one's, the panels when their draw data
// differs from the last presented (vk/window_target.h); a frame where neither changed draws and presents
// nothing, and the window keeps showing the last one.
enum class FrameWork { Unchanged, Panels, Scene };

// Counts over a run (LAMPA_TIMING prints them; `lampa bench --viewer` reads them).
struct FrameCounts {
    int frames = 0, scene = 0, panels = 0, unchanged = 0;
};

class ViewerApp : private WindowEvents {
public:
    // `camera` is the start camera; `cameraChoice` its index in scene.cameras, kAutoCamera, or -2 (a state file's).
    ViewerApp(const GlfwLibrary& glfw, Scene& scene, const Camera& camera, int cameraChoice, const ViewerOptions& options);
    ~ViewerApp() override;

    // Runs until the window closes (or --frames are drawn). Returns the exit code; throws DeviceError when
    // validation is on and any validation message appeared.
    int run();
    // One frame: events polled, the panels built, what changed drawn and presented (`lampa bench --viewer`).
    FrameWork frame();
    // The scene alone drawn and read back as `lampa render` does, from the viewer's camera (F12's screenshot,
    // bench --viewer's scene frames).
    Image renderScene();
    const FrameCounts& counts() const { return counts_; }
    // bench --viewer's controls: the per-frame turn, a turn now, the next frame's panels redrawn, the device idle.
    void setOrbit(float degrees) { options_.orbitDegrees = degrees; }
    void turnCamera(float degrees) { controller_.spin(glm::radians(degrees)); }
    void redrawPanels() { refresh_ = true; }
    void waitIdle() { target_.wait(); }
    const vk::Context& context() const { return ctx_; }
    VkExtent2D windowExtent() const { return window_.framebufferSize(); }

    // The paths keys and the self-test share.
    void pressKey(int key, int mods);
    void pointerPress(int button, double x, double y);
    void pointerMove(double x, double y);
    void pointerRelease(int button);
    void requestSize(int width, int height) { window_.setSize(width, height); }
    // The explain panel (viewer/explain_panel.h) on the pixel under window position (x, y): X and Ctrl+click.
    void explainAt(double x, double y);
    const ExplainPanel& explainPanel() const { return explain_; }
    const Scene& scene() const { return scene_; }
    // The full state as a state file stores it (engine/scene/state_json.h), at the drawn size.
    nlohmann::json state() const;
    VkExtent2D drawnExtent() const { return target_.valid() ? target_.extent() : VkExtent2D{}; }

private:
    // WindowEvents (GLFW callbacks through the window's user pointer).
    void onKey(int key, int scancode, int action, int mods) override;
    void onChar(unsigned codepoint) override;
    void onMouseButton(int button, int action, int mods) override;
    void onCursor(double x, double y) override;
    void onScroll(double dx, double dy) override;
    void onFramebufferSize(int, int) override {}
    void onFocus(bool focused) override;
    void onCursorEnter(bool entered) override;
    void onRefresh() override { refresh_ = true; }

    bool prepareSwapchain();
    // `shownPath`: also save the window as presented (panels included) there.
    FrameWork drawFrame(const std::string& shownPath = "");
    void saveShown(const std::string& pngPath, const Image& image);
    void selectCamera(int choice);
    void flyFromKeys(float seconds);
    void reportResidentSize();
    void saveScreenshot(const std::string& pngPath);
    FrameInfo frameInfo() const;
    // Framebuffer pixels per window coordinate (a HiDPI window has more than one), for a framebuffer of size fb.
    glm::vec2 framebufferScale(VkExtent2D fb) const;

    Scene& scene_;
    ViewerOptions options_;
    Window window_;
    vk::Context ctx_;
    vk::WindowTarget target_;
    vk::Renderer renderer_;
    ExplainPanel explain_;
    ImGuiLayer imgui_;
    vk::Offscreen capture_;  // screenshots: drawn exactly as `lampa render` draws
    FramePlan plan_;  // rebuilt every frame (and for each screenshot) from the scene as the UI left it
    FrameTiming timing_{"view", FrameTiming::Report::Summary, options_.timing};
    CameraController controller_;
    Camera selectedCamera_;  // Home returns here
    UiState ui_;
    std::optional<SelfTest> selfTest_;
    std::string lastScreenshot_;
    bool screenshotRequested_ = false;
    bool shownRequested_ = false;  // U: save the window as shown at the next frame
    int dragButton_ = -1;
    double lastX_ = 0, lastY_ = 0;
    FrameCounts counts_;
    FrameWork lastWork_ = FrameWork::Scene;
    std::string keptScene_;      // the state text and area of the scene in the kept image (target_.sceneKept())
    uint64_t shownPanels_ = 0;   // the draw-data fingerprint of the panels last presented
    bool refresh_ = true;        // present the next frame whatever changed (the first one, an expose)
    std::chrono::steady_clock::time_point lastFrame_;
};

// Prepares the job (job/render_job.h: scene, --camera, --state, size), opens the window and runs. Throws
// UsageError (exit 2) when there is no display. The job's frame size is the window's first size.
struct ViewCommand {
    ViewerOptions viewer;  // width, height and inputFiles come from the job
    job::JobRequest job;
};
int runViewer(const ViewCommand& command);

}  // namespace lampa::viewer
