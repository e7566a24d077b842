// Draws a Renderer's frame plan into an offscreen colour + depth target and reads the pixels back: one
// submit and wait, no frames in flight. Used by `lampa render` (HeadlessRenderer) and by the viewer's
// screenshots, so both produce the same pixels (same formats, same depth, same constants). The window
// target (vk/window_target.h) is its on-screen sibling.
#pragma once

#include <optional>

#include "scene/frame_plan.h"
#include "image/image.h"
#include "vk/buffer.h"
#include "vk/commands.h"
#include "vk/renderer.h"

namespace lampa::vk {

class Offscreen {
public:
    // readInPlace false: always an optimal image and a readback buffer (tests compare the two ways).
    explicit Offscreen(const Context& ctx, bool readInPlace = true);

    // RGBA8 (what PNGs hold) and RGBA32F (the float drift detector). Throws UsageError for a bad size.
    Image render(Renderer& renderer, const FramePlan& plan, int width, int height, const glm::vec4& background);
    // RGBA8 pixels left in the mapped colour image or readback buffer: valid until the next render or the Offscreen's end.
    ImageView renderInPlace(Renderer& renderer, const FramePlan& plan, int width, int height,
                            const glm::vec4& background);
    ImageF renderFloat(Renderer& renderer, const FramePlan& plan, int width, int height, const glm::vec4& background);

    // The last render's submit-to-fence time in microseconds: the device's draw and copy (lavapipe runs
    // them on its queue and rasterizer threads while this thread waits).
    double lastSubmitWaitUs() const { return lastSubmitWaitUs_; }
    // Copies the last render's image to the readback buffer again, alone in one submit, and returns how
    // long that took in microseconds (lampa bench's "readback"); 0 where the host reads the image in place
    // (nothing is copied). The pixels stay the same.
    double timeReadbackUs();
    // Waits until the last render's submit has finished (before what it read is replaced).
    void wait() { commands_.wait(); }

private:
    // The colour image is a mapped linear one, read in place (color.mapped), where the device can render into
    // one of the size (lavapipe can); else an optimal one copied to `readback` after each frame.
    struct Target {
        Image2D color, depth;
        Buffer readback;
        const void* pixels() const { return color.mapped ? color.mapped : readback.mapped; }
    };
    Target& targetFor(int width, int height, VkFormat format, VkFormat depthFormat);
    // The copy of the colour image (TRANSFER_SRC) to the readback buffer, visible to the host after the submit.
    static void recordReadback(VkCommandBuffer cmd, const Target& t);
    // Records the draw (and the copy to the readback buffer), submits, waits; returns the mapped pixels.
    const void* draw(Renderer& renderer, const FramePlan& plan, int width, int height, const glm::vec4& background,
                     VkFormat format);

    const Context& ctx_;
    bool readInPlace_;
    VkFormat depthFormat_, stencilFormat_;  // without and with a stencil buffer (FramePlan::stencil)
    std::optional<Target> target_;
    double lastSubmitWaitUs_ = 0;
    Commands commands_;  // after the target: its destructor waits for a submit that may still use it
};

}  // namespace lampa::vk
