// A scripted viewer session for tests (`lampa view --self-test --frames N`): resizes the window, presses
// every toggle key until it is back at its start value, switches cameras, drags the camera and returns
// to the start camera and size, one action per frame. Actions go through the same entry points as the
// GLFW callbacks (ViewerApp::pressKey / pointer*), so the keys are what is tested. Ending in the start
// state, the final screenshot must equal `lampa render` of the same scene, camera and size.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vulkan/vulkan.h>

namespace lampa::viewer {

class ViewerApp;

class SelfTest {
public:
    // `cameraCount`: the scene's cameras; `startCamera`: the start choice (index, -1 auto, -2 other).
    SelfTest(int width, int height, int cameraCount, int startCamera);

    // Runs the next action (or keeps waiting for a resize to land). Returns false once the script is done.
    // Throws std::logic_error when a key did not change its switch, or the state did not come back.
    bool step(ViewerApp& app);
    bool done() const { return next_ >= actions_.size(); }

private:
    void finish(const ViewerApp& app) const;
    struct Action {
        enum class Kind { Key, Resize, WaitSize, Press, Move, Release, Explain, Frame } kind;
        int a = 0, b = 0;  // key + mods, width + height, button, x + y (Press, Move, Explain)
    };
    std::vector<Action> actions_;
    size_t next_ = 0;
    int waited_ = 0;
    nlohmann::json startState_;
    std::string sizesSeen_;
    int togglesChecked_ = 0;
};

}  // namespace lampa::viewer
