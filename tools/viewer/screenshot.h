// Screenshots without the UI: the same Renderer draws the current view into an offscreen RGBA8 target
// exactly as `lampa render` does (same formats, same depth, same constants), and the pixels are saved as
// PNG beside the full state as JSON (engine/core/state_json.h), so `lampa render --state` reproduces it.
#pragma once

#include <optional>
#include <string>

#include "core/image.h"
#include "vk/buffer.h"
#include "vk/renderer.h"

namespace lampa::viewer {

class OffscreenCapture {
public:
    explicit OffscreenCapture(const vk::Context& ctx);

    // Records, submits and waits (the caller has no frame in flight: the Renderer's constants are shared).
    Image capture(vk::Renderer& renderer, const ViewSetup& view, VkExtent2D extent, const glm::vec4& background);

private:
    struct Target {
        vk::Image2D color, depth;
        vk::Buffer readback;
    };
    Target& targetFor(VkExtent2D extent);

    const vk::Context& ctx_;
    VkFormat depthFormat_;
    vk::UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    vk::UniqueFence fence_;
    std::optional<Target> target_;
};

// "<stem>.png" + "<stem>.json" from a PNG path (shot.png -> shot.json).
std::string statePathFor(const std::string& pngPath);

// A fresh name in `dir`: lampa-<scene stem>-0001.png, -0002.png, ... (the first that does not exist).
std::string nextScreenshotPath(const std::string& dir, const std::string& scenePath);

}  // namespace lampa::viewer
