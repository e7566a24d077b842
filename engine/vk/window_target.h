// The window's render target, next to the offscreen one (vk/offscreen.h): a swapchain on the caller's
// surface (vk/swapchain.h), a depth image the size of its images, the acquire semaphore and the frame's
// commands (vk/commands.h), and where the surface allows copies into its images, a kept scene image: the scene
// is drawn there and copied into each frame's swapchain image, so a frame whose scene did not change copies it
// again instead of drawing it (the viewer's unchanged frames). One frame in flight: the Renderer writes its per-draw constants into one
// host-visible buffer at record time, so the previous frame must be finished first. The viewer keeps
// only its UI and input; the window itself (GLFW) stays outside the engine.
#pragma once

#include <optional>

#include "image/image.h"
#include "vk/buffer.h"
#include "vk/commands.h"
#include "vk/renderer.h"
#include "vk/swapchain.h"

namespace lampa::vk {

class WindowTarget {
public:
    // Takes ownership of `surface` (created by the window system on ctx's instance). `stencil`: the depth image
    // has an 8-bit stencil buffer (a scene that uses one, scene/draw_rules.h usesStencil).
    WindowTarget(const Context& ctx, VkSurfaceKHR surface, bool stencil = false);
    ~WindowTarget();
    WindowTarget(const WindowTarget&) = delete;
    WindowTarget& operator=(const WindowTarget&) = delete;

    // (Re)creates the swapchain and the depth image when the framebuffer size changed or the swapchain
    // went stale. False: nothing to draw this time (a zero size, i.e. a minimised window, or a failed
    // recreate); the caller waits for events and tries again.
    bool prepare(VkExtent2D framebufferSize);

    struct Frame {
        VkCommandBuffer cmd = VK_NULL_HANDLE;  // recording; the scene, then showScene, then any overlay
        uint32_t image = 0;                    // the swapchain image index
        // Where the scene is drawn: the kept scene image (keepsScene()), else the swapchain image itself.
        RenderTarget target;
    };
    // Waits for the previous frame, acquires the next image and begins the commands. nullopt: the
    // swapchain is out of date (prepare recreates it next time).
    std::optional<Frame> begin();
    // Puts the scene into the frame's swapchain image and leaves it COLOR_ATTACHMENT_OPTIMAL for the overlay: a
    // copy of `area` of the kept scene image (the area it was drawn in; empty: all of it), drawn this frame or an
    // earlier one; the rest of the image is undefined, for the overlay to cover. Nothing to do without a kept
    // image: the scene was drawn into the swapchain image.
    void showScene(const Frame& frame, VkRect2D area = {});
    // A scene drawn into the kept image stays there until the swapchain is recreated (a new size): sceneKept()
    // says whether the kept image holds one drawn since; markSceneKept() is called once one was recorded.
    bool keepsScene() const { return swapchain_.transferDestination(); }
    bool sceneKept() const { return keepsScene() && sceneGeneration_ == swapchain_.generation(); }
    void markSceneKept() { sceneGeneration_ = swapchain_.generation(); }
    // Submits the frame (after the acquire; signals the image's render-finished semaphore) and presents.
    // The overlay must have left the image PRESENT_SRC_KHR.
    void present(const Frame& frame);
    // The same, then the presented image read back as RGBA8, top row first: the window as shown, its overlay
    // (the viewer's panels) included (--screenshot-ui). Waits for the frame. Throws DeviceError when the
    // swapchain's images cannot be copied (no TRANSFER_SRC usage) or are not an 8-bit RGBA/BGRA format.
    Image presentAndRead(const Frame& frame);
    // Waits until the last frame has finished.
    void wait();

    const Swapchain& swapchain() const { return swapchain_; }
    bool valid() const { return swapchain_.valid(); }
    VkExtent2D extent() const { return swapchain_.extent(); }

private:
    const Context& ctx_;
    Surface surface_;
    Swapchain swapchain_;
    VkFormat depthFormat_;
    Image2D depth_;
    Image2D scene_;  // the kept scene image (keepsScene()), the swapchain's size and format
    uint64_t depthGeneration_ = 0;
    uint64_t sceneGeneration_ = 0;  // the swapchain generation the kept image's scene was drawn for (0: none)
    Buffer readback_;  // presentAndRead's, made at its first use, remade for another size
    UniqueSemaphore acquired_;
    Commands commands_;  // last: its destructor waits for the frame before anything above goes
};

}  // namespace lampa::vk
