// The viewer's Dear ImGui panels. They edit the Scene in place: its GlState, the cull / two-side
// overrides and the selected draw's Material; the Renderer reads them at the next frame.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace lampa::viewer {

inline constexpr int kAutoCamera = -1;  // camera choice "auto" (the auto-fit camera)

struct UiState {
    bool showPanels = true;
    bool showHelp = false;
    bool collapsed = false;       // M: every panel folded to its title bar (a narrow strip)
    bool collapseChanged = false; // M was pressed: the panels take `collapsed` at the next frame
    int placedForWidth = 0, placedForHeight = 0;  // the window size the side panels were last placed for
    int selectedDraw = 0;
    int camera = kAutoCamera;  // index into Scene::cameras, or kAutoCamera
    float frameMs = 0;         // smoothed CPU frame time
};

// What the user asked for in the panels this frame (applied by the app, through the same paths as keys).
struct PanelRequests {
    bool screenshot = false;
    bool selectCamera = false;
    int camera = kAutoCamera;
    // The panels drawn opaquely this frame, (x0, y0, x1, y1) in window coordinates: the scene under them is hidden
    // (viewer/scene_area.h).
    std::vector<glm::vec4> opaque;
};

struct FrameInfo {
    int width = 0, height = 0;
    std::string cameraName;
    std::string deviceName;
    std::string lastScreenshot;
    glm::vec3 eye{0}, target{0};
};

PanelRequests drawPanels(Scene& scene, UiState& ui, const FrameInfo& info);

}  // namespace lampa::viewer
