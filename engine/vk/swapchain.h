// A presentable swapchain on a surface the caller created (the viewer: glfwCreateWindowSurface). The
// engine never sees the window: the caller passes the framebuffer size and reacts to `needsRecreate`.
// FIFO present, a UNORM colour format (GL draws without sRGB encoding), one render-finished semaphore
// per image (a present may still hold the previous one of the same image).
#pragma once

#include <optional>
#include <vector>

#include "vk/context.h"
#include "vk/unique.h"

namespace lampa::vk {

// Owns a VkSurfaceKHR (an instance-level handle, so not a Unique<>).
class Surface {
public:
    Surface(VkInstance instance, VkSurfaceKHR surface) : instance_(instance), surface_(surface) {}
    ~Surface() {
        if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    }
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR get() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_;
};

class Swapchain {
public:
    // Checks that the context's queue can present to `surface` and picks the format. Throws DeviceError.
    // No swapchain exists until the first recreate().
    Swapchain(const Context& ctx, VkSurfaceKHR surface);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // (Re)creates the swapchain for the window's framebuffer size (waits for the device first). A zero
    // size (a minimised window) destroys it and returns false: draw nothing until the size is non-zero.
    bool recreate(VkExtent2D framebufferSize);
    bool valid() const { return swapchain_ != VK_NULL_HANDLE; }

    // The next image, signalling `acquired`; nullopt when the swapchain is out of date (recreate, then
    // try again; `acquired` is then not signalled). A suboptimal image is returned and flags needsRecreate.
    std::optional<uint32_t> acquire(VkSemaphore acquired);
    // Presents `index` after its renderFinished semaphore; out-of-date / suboptimal flag needsRecreate.
    void present(uint32_t index);
    bool needsRecreate() const { return needsRecreate_; }

    VkFormat format() const { return format_.format; }
    VkExtent2D extent() const { return extent_; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    uint32_t minImageCount() const { return minImageCount_; }
    VkImage image(uint32_t i) const { return images_[i]; }
    // The images can be copied from (TRANSFER_SRC usage, when the surface allows it): a screenshot with the UI.
    bool transferSource() const { return transferSource_; }
    // The images can be copied into (TRANSFER_DST usage, when the surface allows it): the viewer's kept scene image.
    bool transferDestination() const { return transferDestination_; }
    VkImageView view(uint32_t i) const { return views_[i]; }
    VkSemaphore renderFinished(uint32_t i) const { return renderFinished_[i]; }
    // Increments on every recreate, so owners of per-image objects (framebuffers, depth) know to rebuild.
    uint64_t generation() const { return generation_; }

private:
    void destroyImages();

    const Context& ctx_;
    VkSurfaceKHR surface_;
    VkSurfaceFormatKHR format_{};
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{};
    uint32_t minImageCount_ = 2;
    std::vector<VkImage> images_;
    std::vector<UniqueImageView> views_;
    std::vector<UniqueSemaphore> renderFinished_;
    bool needsRecreate_ = false;
    bool transferSource_ = false;
    bool transferDestination_ = false;
    uint64_t generation_ = 0;
};

}  // namespace lampa::vk
