#include "viewer/viewer_app.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <imgui.h>

#include "scene/camera.h"
#include "scene/draw_rules.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "io/sha256.h"
#include "scene/state_json.h"
#include "job/provenance.h"
#include "viewer/scene_area.h"
#include "viewer/toggles.h"
#include "vk/check.h"

namespace lampa::viewer {
namespace {

// The clear colour `lampa render` uses without --background, so screenshots compare: the scene's own (the
// LAMPA_fixed_function 1.1 clearColor, e.g. a fog scene's or an imported program's glClearColor), else black.
glm::vec4 background(const Scene& s) { return s.clearColor.value_or(glm::vec4{0, 0, 0, 1}); }

std::string windowTitle(const Scene& s) {
    return "lampa view - " + std::filesystem::path(s.sourcePath).filename().string();
}

vk::ContextCreateInfo contextInfo(const GlfwLibrary& glfw, const ViewerOptions& o) {
    return vk::ContextCreateInfo{
        .validation = o.validation, .instanceExtensions = glfw.requiredInstanceExtensions(), .swapchain = true};
}

}  // namespace

ViewerApp::ViewerApp(const GlfwLibrary& glfw, Scene& scene, const Camera& camera, int cameraChoice,
                     const ViewerOptions& o)
    : scene_(scene),
      options_(o),
      window_(glfw, o.width, o.height, windowTitle(scene), *this),
      ctx_(contextInfo(glfw, o)),
      target_(ctx_, window_.createSurface(ctx_.instance()), usesStencil(scene)),  // the scene's depth buffer
      renderer_(ctx_, scene),
      explain_(ctx_, scene),
      imgui_(ctx_, window_, target_.swapchain()),
      capture_(ctx_),
      controller_(scene, camera),
      selectedCamera_(camera) {
    ui_.camera = cameraChoice;
    if (o.selfTest) selfTest_.emplace(o.width, o.height, int(scene.cameras.size()), cameraChoice);
    lastFrame_ = std::chrono::steady_clock::now();
}

ViewerApp::~ViewerApp() { vkDeviceWaitIdle(ctx_.device()); }

// A minimised window (0x0 framebuffer) has no swapchain: wait for events until it has a size again.
bool ViewerApp::prepareSwapchain() {
    const VkExtent2D fb = window_.framebufferSize();
    if (target_.prepare(fb)) return true;
    if (fb.width == 0 || fb.height == 0) glfwWaitEvents();
    return false;
}

FrameInfo ViewerApp::frameInfo() const {
    FrameInfo fi;
    fi.width = int(target_.extent().width);
    fi.height = int(target_.extent().height);
    fi.cameraName = controller_.camera().name;
    fi.deviceName = ctx_.info().deviceName;
    fi.lastScreenshot = lastScreenshot_;
    fi.eye = glm::vec3(controller_.camera().world[3]);
    fi.target = controller_.target();
    return fi;
}

FrameWork ViewerApp::drawFrame(const std::string& shownPath) {
    const auto now = std::chrono::steady_clock::now();
    const float seconds = std::chrono::duration<float>(now - lastFrame_).count();
    lastFrame_ = now;
    // The time shown is that of frames drawing the scene back to back (a camera move, an edit): after a frame
    // that drew less, the time since says how long the viewer waited for input.
    if (lastWork_ == FrameWork::Scene)
        ui_.frameMs = ui_.frameMs == 0 ? seconds * 1000.0f : 0.9f * ui_.frameMs + 0.1f * seconds * 1000.0f;
    flyFromKeys(std::min(seconds, 0.1f));
    if (options_.orbitDegrees != 0) controller_.spin(glm::radians(options_.orbitDegrees));

    imgui_.newFrame();
    const PanelRequests req = drawPanels(scene_, ui_, frameInfo());
    const glm::vec2 scale = framebufferScale(target_.extent());
    explain_.draw(scale.x, scale.y);
    ImGui::Render();
    if (req.selectCamera) selectCamera(req.camera);
    if (req.screenshot) screenshotRequested_ = true;

    target_.wait();  // one frame in flight: the Renderer's constants buffer is free again
    if (screenshotRequested_) {
        screenshotRequested_ = false;
        saveScreenshot(nextScreenshotPath(options_.screenshotDir, scene_.sourcePath));
    }
    // What the scene image shows is a function of the full state (a state file reproduces it through `lampa
    // render --state`), so equal state text means an equal scene.
    const std::string sceneState = jsonText(state(), -1).text;
    if (explain_.active()) {  // the device is idle here, as for a screenshot
        const VkExtent2D x = target_.extent();
        explain_.update(renderer_, viewSetup(controller_.camera(), int(x.width), int(x.height)),
                        FrameSettings{.width = int(x.width), .height = int(x.height), .background = background(scene_)},
                        sceneState);  // the key of what was explained: any scene path
    }
    std::string shown = shownPath;
    if (shownRequested_ && shown.empty()) shown = nextScreenshotPath(options_.screenshotDir, scene_.sourcePath, "-ui");
    shownRequested_ = false;
    // The scene is drawn only where the opaque panels leave it visible; the area is part of what the kept image holds.
    std::vector<glm::vec4> opaque;  // in framebuffer pixels
    for (const glm::vec4& r : req.opaque) opaque.push_back(r * glm::vec4(scale, scale));
    const VkRect2D area = uncoveredBox(target_.extent(), opaque);
    const std::string sceneKey = sceneState + " area " + std::to_string(area.offset.x) + "," +
                                 std::to_string(area.offset.y) + "," + std::to_string(area.extent.width) + "," +
                                 std::to_string(area.extent.height);
    const uint64_t panels = ImGuiLayer::drawDataFingerprint();
    const bool sceneChanged = !target_.sceneKept() || sceneKey != keptScene_;
    if (!sceneChanged && panels == shownPanels_ && shown.empty() && !refresh_) return FrameWork::Unchanged;

    const std::optional<vk::WindowTarget::Frame> frame = target_.begin();
    if (!frame) return FrameWork::Unchanged;  // out of date: recreated on the next frame

    if (sceneChanged) {
        const VkExtent2D e = target_.extent();
        const Stopwatch clock;
        planFrame(plan_, scene_, viewSetup(controller_.camera(), int(e.width), int(e.height)), renderer_.constantBlocks());
        const double planUs = clock.elapsedUs();
        vk::RenderTarget target = frame->target;
        target.area = area;
        renderer_.record(frame->cmd, target, plan_, background(scene_));
        timing_.add(planUs, renderer_.lastRecordUs());
        target_.markSceneKept();
        keptScene_ = sceneKey;
    }
    target_.showScene(*frame, area);
    imgui_.record(frame->cmd, frame->image);
    if (shown.empty())
        target_.present(*frame);
    else
        saveShown(shown, target_.presentAndRead(*frame));
    shownPanels_ = panels;
    refresh_ = false;
    return sceneChanged ? FrameWork::Scene : FrameWork::Panels;
}

FrameWork ViewerApp::frame() {
    // Waiting for input when the last frame drew nothing keeps the window responsive (an event ends the wait;
    // a frame at least every 1/60 s for ImGui's timed effects) without spinning a core. Automation (--frames)
    // never waits.
    constexpr double kIdleSeconds = 1.0 / 60.0;
    if (lastWork_ == FrameWork::Unchanged && options_.frames == 0)
        glfwWaitEventsTimeout(kIdleSeconds);
    else
        glfwPollEvents();
    if (!prepareSwapchain()) return lastWork_ = FrameWork::Unchanged;
    lastWork_ = drawFrame();
    ++counts_.frames;
    switch (lastWork_) {
        case FrameWork::Scene: ++counts_.scene; break;
        case FrameWork::Panels: ++counts_.panels; break;
        case FrameWork::Unchanged: ++counts_.unchanged; break;
    }
    return lastWork_;
}

Image ViewerApp::renderScene() {
    target_.wait();
    const VkExtent2D e = target_.extent();
    planFrame(plan_, scene_, viewSetup(controller_.camera(), int(e.width), int(e.height)), renderer_.constantBlocks());
    return capture_.render(renderer_, plan_, int(e.width), int(e.height), background(scene_));
}

// Soak tests read the resident size at the same point of every reported frame (after the device finished
// it), which a sampler outside the process cannot: RSS swings by megabytes within a frame.
void ViewerApp::reportResidentSize() {
    target_.wait();
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0) {
            std::fprintf(stderr, "lampa: view: frame %d VmRSS %ld KiB\n", counts_.frames, std::stol(line.substr(6)));
            break;
        }
}

int ViewerApp::run() {
    while (!window_.shouldClose()) {
        const int before = counts_.frames;
        frame();
        if (counts_.frames == before) continue;  // no swapchain (a minimised window)
        const bool scripted = selfTest_ && selfTest_->step(*this);
        if (options_.rssEvery > 0 && counts_.frames % options_.rssEvery == 0) reportResidentSize();
        if (options_.frames > 0 && counts_.frames >= options_.frames && !scripted) break;
    }
    target_.wait();
    if (!options_.screenshotPath.empty()) {
        if (!target_.valid()) throw OutputError(options_.screenshotPath + ": the window has no size (minimised)");
        saveScreenshot(options_.screenshotPath);
    }
    if (!options_.screenshotUiPath.empty()) {  // one frame more, read back as presented
        if (!target_.valid()) throw OutputError(options_.screenshotUiPath + ": the window has no size (minimised)");
        drawFrame(options_.screenshotUiPath);
    }
    if (options_.timing)
        std::fprintf(stderr, "lampa: view: %d frames: %d drew the scene, %d the panels alone, %d unchanged (nothing drawn)\n",
                     counts_.frames, counts_.scene, counts_.panels, counts_.unchanged);
    if (ctx_.validationMessages() > 0)
        throw DeviceError("view: " + std::to_string(ctx_.validationMessages()) + " Vulkan validation message(s)");
    return 0;
}

nlohmann::json ViewerApp::state() const {
    const VkExtent2D e = drawnExtent();
    return saveState(scene_, controller_.camera(), int(e.width), int(e.height));
}

void ViewerApp::saveScreenshot(const std::string& pngPath) {
    const VkExtent2D e = target_.extent();
    const Camera& cam = controller_.camera();
    const Image image = renderScene();
    const std::string statePath = statePathFor(pngPath);
    // The PNG and its state file together or neither; neither may replace a file the viewer read.
    OutputFiles out;
    out.addInputs(options_.inputFiles);
    out.declare(pngPath, "the screenshot");
    out.declare(statePath, "its state file");
    const std::string stateText = stateFileText(saveState(scene_, cam, int(e.width), int(e.height)), statePath);
    out.write(statePath, stateText);
    // The one provenance set (docs/ci.md); the state file is the one written beside the screenshot.
    const FrameSettings shot{.width = int(e.width), .height = int(e.height), .background = background(scene_)};
    job::Provenance p = job::sceneProvenance(scene_, scene_.sourcePath, cam.name, shot);
    p.renderer = "lampa view (Vulkan)";
    p.device = ctx_.info().deviceName;
    p.driver = ctx_.info().driverName + " " + ctx_.info().driverInfo;
    p.stateFile = statePath;
    p.stateSha256 = sha256Hex(stateText);
    out.write(pngPath, job::provenancePng(image, p));
    out.commit();
    lastScreenshot_ = pngPath;
    std::printf("lampa: wrote %s and %s (%ux%u)\n", pngPath.c_str(), statePath.c_str(), e.width, e.height);
    std::fflush(stdout);
}

// The window as shown, its panels included (U, --screenshot-ui): a picture of the viewer, not of the scene, so no
// state file (F12's screenshot is the one `lampa render --state` reproduces).
void ViewerApp::saveShown(const std::string& pngPath, const Image& image) {
    OutputFiles out;
    out.addInputs(options_.inputFiles);
    out.declare(pngPath, "the window's screenshot");
    const FrameSettings shot{.width = image.width, .height = image.height, .background = background(scene_)};
    job::Provenance p = job::sceneProvenance(scene_, scene_.sourcePath, controller_.camera().name, shot);
    p.renderer = "lampa view (the window as shown, panels included)";
    p.device = ctx_.info().deviceName;
    p.driver = ctx_.info().driverName + " " + ctx_.info().driverInfo;
    out.write(pngPath, job::provenancePng(image, p));
    out.commit();
    lastScreenshot_ = pngPath;
    std::printf("lampa: wrote %s (the window as shown, %dx%d)\n", pngPath.c_str(), image.width, image.height);
    std::fflush(stdout);
}

void ViewerApp::selectCamera(int choice) {
    if (choice != kAutoCamera && (choice < 0 || size_t(choice) >= scene_.cameras.size())) return;
    selectedCamera_ = choice == kAutoCamera ? autoFitCamera(scene_) : scene_.cameras[size_t(choice)];
    ui_.camera = choice;
    controller_.reset(selectedCamera_);
}

void ViewerApp::pressKey(int key, int mods) {
    const bool modifier = (mods & (GLFW_MOD_SHIFT | GLFW_MOD_CONTROL)) != 0;
    if (const ToggleKey* t = findToggle(key, modifier)) {
        applyToggle(scene_, *t);
        return;
    }
    if (modifier) return;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) selectCamera(key - GLFW_KEY_1);
    else if (key == GLFW_KEY_0) selectCamera(kAutoCamera);
    else if (key == GLFW_KEY_HOME) controller_.reset(selectedCamera_);
    else if (key == GLFW_KEY_H || key == GLFW_KEY_F1) ui_.showHelp = !ui_.showHelp;
    else if (key == GLFW_KEY_TAB) ui_.showPanels = !ui_.showPanels;
    else if (key == GLFW_KEY_M) {  // fold every panel to its title bar, or unfold them (explain's too)
        ui_.collapsed = !ui_.collapsed;
        ui_.collapseChanged = true;
        explain_.fold(ui_.collapsed);
    }
    else if (key == GLFW_KEY_F12 || key == GLFW_KEY_P) screenshotRequested_ = true;
    else if (key == GLFW_KEY_U) shownRequested_ = true;
    else if (key == GLFW_KEY_X) {
        double x = 0, y = 0;
        glfwGetCursorPos(window_.handle(), &x, &y);
        explainAt(x, y);
    }
    else if (key == GLFW_KEY_ESCAPE) window_.requestClose();
}

glm::vec2 ViewerApp::framebufferScale(VkExtent2D fb) const {
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    return {ww > 0 ? float(fb.width) / float(ww) : 1.0f, wh > 0 ? float(fb.height) / float(wh) : 1.0f};
}

void ViewerApp::explainAt(double x, double y) {
    const VkExtent2D fb = window_.framebufferSize();
    const glm::vec2 scale = framebufferScale(fb);
    const int px = int(x * double(scale.x)), py = int(y * double(scale.y));
    if (px >= 0 && py >= 0 && px < int(fb.width) && py < int(fb.height)) explain_.pick(px, py);
}

void ViewerApp::flyFromKeys(float seconds) {
    if (imgui_.wantsKeyboard()) return;
    GLFWwindow* w = window_.handle();
    auto held = [w](int key) { return glfwGetKey(w, key) == GLFW_PRESS ? 1.0f : 0.0f; };
    if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS) return;
    controller_.fly(held(GLFW_KEY_D) - held(GLFW_KEY_A), held(GLFW_KEY_E) - held(GLFW_KEY_Q),
                    held(GLFW_KEY_S) - held(GLFW_KEY_W), seconds);
}

void ViewerApp::pointerPress(int button, double x, double y) {
    dragButton_ = button;
    lastX_ = x;
    lastY_ = y;
}

void ViewerApp::pointerMove(double x, double y) {
    const float dx = float(x - lastX_), dy = float(y - lastY_);
    lastX_ = x;
    lastY_ = y;
    if (dragButton_ == GLFW_MOUSE_BUTTON_LEFT) controller_.orbit(dx, dy);
    else if (dragButton_ == GLFW_MOUSE_BUTTON_RIGHT || dragButton_ == GLFW_MOUSE_BUTTON_MIDDLE) controller_.pan(dx, dy);
}

void ViewerApp::pointerRelease(int button) {
    if (button == dragButton_) dragButton_ = -1;
}

void ViewerApp::onKey(int key, int scancode, int action, int mods) {
    imgui_.onKey(key, scancode, action, mods);
    if (action != GLFW_PRESS) return;
    if (imgui_.wantsKeyboard() && key != GLFW_KEY_F12 && key != GLFW_KEY_ESCAPE) return;
    pressKey(key, mods);
}

void ViewerApp::onChar(unsigned c) { imgui_.onChar(c); }

void ViewerApp::onMouseButton(int button, int action, int mods) {
    imgui_.onMouseButton(button, action, mods);
    if (action == GLFW_RELEASE) {
        pointerRelease(button);
        return;
    }
    if (imgui_.wantsMouse()) return;
    double x = 0, y = 0;
    glfwGetCursorPos(window_.handle(), &x, &y);
    if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_CONTROL)) {
        explainAt(x, y);  // Ctrl+click: explain, no orbit
        return;
    }
    pointerPress(button, x, y);
}

void ViewerApp::onCursor(double x, double y) { pointerMove(x, y); }

void ViewerApp::onScroll(double dx, double dy) {
    imgui_.onScroll(dx, dy);
    if (!imgui_.wantsMouse()) controller_.zoom(float(dy));
}

void ViewerApp::onFocus(bool focused) { imgui_.onFocus(focused); }
void ViewerApp::onCursorEnter(bool entered) { imgui_.onCursorEnter(entered); }

int runViewer(const ViewCommand& c) {
    job::Job job = job::prepareJob(c.job);
    ViewerOptions o = c.viewer;
    o.width = job.frame.width;
    o.height = job.frame.height;
    o.inputFiles = job.inputFiles;
    // The panel's camera choice is the job's: a scene camera, the auto-fit one, or the state file's.
    static_assert(kAutoCamera == kAutoFitCamera);
    const int choice = job.cameraIndex;
    if (!o.screenshotPath.empty()) {  // checked before the window opens (io/output_files.h)
        OutputFiles check;
        check.addInputs(o.inputFiles);
        check.declare(o.screenshotPath, "--screenshot");
        check.declare(statePathFor(o.screenshotPath), "its state file");
    }
    if (!o.screenshotUiPath.empty()) {
        OutputFiles check;
        check.addInputs(o.inputFiles);
        check.declare(o.screenshotUiPath, "--screenshot-ui");
    }
    GlfwLibrary glfw(o.displayNamed);  // throws UsageError without a display
    ViewerApp app(glfw, job.scene, job.camera, choice, o);
    return app.run();
}

}  // namespace lampa::viewer
