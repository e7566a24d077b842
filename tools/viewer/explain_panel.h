// The viewer's explain panel (docs/viewer.md, docs/explain.md): X (or Ctrl + left click) picks the pixel
// under the cursor, and a window shows the same breakdown as `lampa explain` (tools/explain), re-computed
// whenever the scene state, camera or size changes, so it follows a slider while it is dragged.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "scene/camera.h"
#include "scene/frame_settings.h"
#include "scene/scene.h"
#include "explain/pixel_explainer.h"
#include "vk/context.h"
#include "vk/renderer.h"

namespace lampa::viewer {

class ExplainPanel {
public:
    ExplainPanel(const vk::Context& ctx, const Scene& scene) : ctx_(ctx), scene_(scene) {}

    // Explain this framebuffer pixel from the next update on (and show the panel).
    void pick(int x, int y);
    bool active() const { return pixel_.has_value(); }
    // With the device idle (after the previous frame's fence): re-explains when `fingerprint` (the full
    // state, camera and size) changed since the last explanation or the pixel was just picked. Returns true
    // when it explained; the panel's text is then new.
    bool update(vk::Renderer& sceneRenderer, const ViewSetup& view, const FrameSettings& frame,
                const std::string& fingerprint);
    // The ImGui window (inside the frame's ImGui::NewFrame/Render) and a marker on the picked pixel.
    void draw(float windowScaleX, float windowScaleY);
    // M: folded to its title bar with the other panels, or unfolded (from the next draw).
    void fold(bool folded) {
        folded_ = folded;
        foldChanged_ = true;
    }
    const std::optional<explain::PixelExplanation>& last() const { return last_; }

private:
    const vk::Context& ctx_;
    const Scene& scene_;
    std::unique_ptr<explain::PixelExplainer> explainer_;  // built on the first pick (the ID scene)
    std::optional<glm::ivec2> pixel_;
    std::optional<explain::PixelExplanation> last_;
    std::string text_, fingerprint_, error_;
    bool open_ = true;
    bool place_ = true;  // move the window beside the newly picked pixel
    bool folded_ = false, foldChanged_ = false;
    int updates_ = 0;
};

}  // namespace lampa::viewer
