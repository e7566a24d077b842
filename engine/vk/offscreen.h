// Draws a Renderer's frame plan into an offscreen colour + depth target and reads the pixels back: one
// submit and wait, no frames in flight. Used by `lampa render` (HeadlessRenderer) and by the viewer's
// screenshots, so both produce the same pixels (same formats, same depth, same constants). The window
// target (vk/window_target.h) is its on-screen sibling.
#pragma once

#include <optional>

#include "core/frame_plan.h"
#include "core/image.h"
#include "vk/buffer.h"
#include "vk/commands.h"
#include "vk/renderer.h"

namespace lampa::vk {

class Offscreen {
public:
    explicit Offscreen(const Context& ctx);

    // RGBA8 (what PNGs hold) and RGBA32F (the float drift detector). Throws UsageError for a bad size.
    Image render(Renderer& renderer, const FramePlan& plan, int width, int height, const glm::vec4& background);
    // RGBA8 pixels left in the mapped readback buffer: valid until the next render or the Offscreen's end.
    ImageView renderInPlace(Renderer& renderer, const FramePlan& plan, int width, int height,
                            const glm::vec4& background);
    ImageF renderFloat(Renderer& renderer, const FramePlan& plan, int width, int height, const glm::vec4& background);

private:
    struct Target {
        Image2D color, depth;
        Buffer readback;
    };
    Target& targetFor(int width, int height, VkFormat format);
    // Records the draw and the copy to the readback buffer, submits, waits; returns the mapped pixels.
    const void* draw(Renderer& renderer, const FramePlan& plan, int width, int height, const glm::vec4& background,
                     VkFormat format);

    const Context& ctx_;
    VkFormat depthFormat_;
    std::optional<Target> target_;
    Commands commands_;  // after the target: its destructor waits for a submit that may still use it
};

}  // namespace lampa::vk
