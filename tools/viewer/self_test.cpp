#include "viewer/self_test.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "io/error.h"
#include "io/json_text.h"
#include "viewer/toggles.h"
#include "viewer/viewer_app.h"

namespace lampa::viewer {
namespace {
constexpr int kMaxResizeWaitFrames = 240;
}

SelfTest::SelfTest(int width, int height, int cameraCount, int startCamera) {
    using K = Action::Kind;
    auto resize = [&](int w, int h) {
        actions_.push_back({K::Resize, w, h});
        actions_.push_back({K::WaitSize, w, h});
    };
    // Resizes, including a small odd size and a size larger than the start.
    resize(512, 300);
    resize(333, 277);
    resize(width + 160, height + 90);
    // Every switch, pressed until it is back at its start value.
    for (const ToggleKey& t : toggleKeys())
        for (int i = 0; i < t.cycle; ++i) actions_.push_back({K::Key, t.key, t.withModifier ? GLFW_MOD_SHIFT : 0});
    // UI keys: help on and off, panels off and on, folded and unfolded.
    for (int key : {GLFW_KEY_H, GLFW_KEY_H, GLFW_KEY_F1, GLFW_KEY_F1, GLFW_KEY_TAB, GLFW_KEY_TAB, GLFW_KEY_M, GLFW_KEY_M})
        actions_.push_back({K::Key, key, 0});
    // Cameras: auto and the file's (1..9), then back to the start choice.
    if (startCamera >= -1) {
        actions_.push_back({K::Key, GLFW_KEY_0, 0});
        for (int i = 0; i < cameraCount && i < 9; ++i) actions_.push_back({K::Key, GLFW_KEY_1 + i, 0});
        actions_.push_back({K::Key, startCamera == -1 ? GLFW_KEY_0 : GLFW_KEY_1 + startCamera, 0});
    }
    // Orbit, pan, fly; then Home returns to the selected camera exactly.
    actions_.push_back({K::Press, GLFW_MOUSE_BUTTON_LEFT, 0});
    actions_.push_back({K::Move, 40, 25});
    actions_.push_back({K::Release, GLFW_MOUSE_BUTTON_LEFT, 0});
    actions_.push_back({K::Press, GLFW_MOUSE_BUTTON_RIGHT, 0});
    actions_.push_back({K::Move, -30, 10});
    actions_.push_back({K::Release, GLFW_MOUSE_BUTTON_RIGHT, 0});
    actions_.push_back({K::Key, GLFW_KEY_HOME, 0});
    resize(width, height);
    // The explain panel on the centre pixel, kept up to date while the state changes (lighting off and on).
    actions_.push_back({K::Explain, width / 2, height / 2});
    actions_.push_back({K::Frame, 0, 0});
    actions_.push_back({K::Key, GLFW_KEY_L, 0});
    actions_.push_back({K::Frame, 0, 0});
    actions_.push_back({K::Key, GLFW_KEY_L, 0});
    actions_.push_back({K::Frame, 0, 0});
}

bool SelfTest::step(ViewerApp& app) {
    if (done()) return false;
    if (next_ == 0 && waited_ == 0) startState_ = app.state();
    const Action& a = actions_[next_];
    switch (a.kind) {
        case Action::Kind::Key: {
            const ToggleKey* t = findToggle(a.a, a.b != 0);
            const std::string before = t ? toggleValue(app.scene(), *t) : "";
            app.pressKey(a.a, a.b);
            if (t && toggleValue(app.scene(), *t) == before)
                throw std::logic_error(std::string("view --self-test: key ") + t->keyName + " did not change " + t->label);
            if (t) ++togglesChecked_;
            break;
        }
        case Action::Kind::Resize: app.requestSize(a.a, a.b); break;
        case Action::Kind::WaitSize: {
            const VkExtent2D e = app.drawnExtent();
            if (e.width != uint32_t(a.a) || e.height != uint32_t(a.b)) {
                if (++waited_ > kMaxResizeWaitFrames)
                    throw DeviceError("view --self-test: the window did not resize to " + std::to_string(a.a) + "x" +
                                      std::to_string(a.b) + " (drawing " + std::to_string(e.width) + "x" +
                                      std::to_string(e.height) + ")");
                return true;  // wait for the framebuffer to follow
            }
            waited_ = 0;
            sizesSeen_ += (sizesSeen_.empty() ? "" : ", ") + std::to_string(e.width) + "x" + std::to_string(e.height);
            break;
        }
        case Action::Kind::Press: app.pointerPress(a.a, 200, 200); break;
        case Action::Kind::Move: app.pointerMove(200 + a.a, 200 + a.b); break;
        case Action::Kind::Release: app.pointerRelease(a.a); break;
        case Action::Kind::Explain: app.explainAt(a.a, a.b); break;
        case Action::Kind::Frame: break;  // one more frame drawn (the explain panel updates in it)
    }
    ++next_;
    if (done()) finish(app);
    return !done();
}

void SelfTest::finish(const ViewerApp& app) const {
    if (app.state() != startState_)
        throw std::logic_error("view --self-test: the GL state, materials or camera did not return to the start:\n" +
                               jsonText(nlohmann::json::diff(startState_, app.state()), -1).text);
    if (!app.explainPanel().last())
        throw std::logic_error("view --self-test: the explain panel explained nothing");
    std::fprintf(stderr, "lampa: view self-test: %zu actions, %d switch presses checked, drew %s\n", actions_.size(),
                 togglesChecked_, sizesSeen_.c_str());
}

}  // namespace lampa::viewer
