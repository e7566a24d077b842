#include "vk/window_target.h"

namespace lampa::vk {

WindowTarget::WindowTarget(const Context& ctx, VkSurfaceKHR surface, bool stencil)
    : ctx_(ctx),
      surface_(ctx.instance(), surface),
      swapchain_(ctx, surface),
      depthFormat_(pickDepthFormat(ctx, stencil)),  // a stencil buffer for a scene that uses one (usesStencil)
      acquired_(createUnique<UniqueSemaphore>(ctx.device(), vkCreateSemaphore,
                                              VkSemaphoreCreateInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO},
                                              "vkCreateSemaphore (acquire)")),
      commands_(ctx, "frame") {}

WindowTarget::~WindowTarget() = default;

void WindowTarget::wait() { commands_.wait(); }

bool WindowTarget::prepare(VkExtent2D fb) {
    if (fb.width == 0 || fb.height == 0) {
        if (swapchain_.valid()) {
            wait();
            swapchain_.recreate(fb);  // destroys it
        }
        return false;
    }
    const VkExtent2D cur = swapchain_.extent();
    if (!swapchain_.valid() || swapchain_.needsRecreate() || cur.width != fb.width || cur.height != fb.height) {
        wait();
        if (!swapchain_.recreate(fb)) return false;
    }
    if (depthGeneration_ != swapchain_.generation()) {
        depth_ = createImage(ctx_, swapchain_.extent(), depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                             depthAspects(depthFormat_));
        depthGeneration_ = swapchain_.generation();
    }
    return true;
}

std::optional<WindowTarget::Frame> WindowTarget::begin() {
    wait();  // one frame in flight: the Renderer's constants buffer is free again
    const std::optional<uint32_t> index = swapchain_.acquire(acquired_);
    if (!index) return std::nullopt;
    Frame f;
    f.image = *index;
    f.target = RenderTarget{swapchain_.image(*index), swapchain_.view(*index), swapchain_.format(), depth_.image,
                            depth_.view, depth_.format, swapchain_.extent(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    f.cmd = commands_.begin();
    return f;
}

void WindowTarget::present(const Frame& f) {
    // ALL_COMMANDS: the Renderer's first barrier (from TOP_OF_PIPE) must wait for the acquire too.
    commands_.submit(SubmitSync{.wait = acquired_,
                                .waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                                .signal = swapchain_.renderFinished(f.image)});
    swapchain_.present(f.image);
}

}  // namespace lampa::vk
