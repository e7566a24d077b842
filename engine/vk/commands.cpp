#include "vk/commands.h"

namespace lampa::vk {

Commands::Commands(const Context& ctx, std::string purpose) : ctx_(ctx), purpose_(std::move(purpose)) {
    VkDevice dev = ctx.device();
    pool_ = createUnique<UniqueCommandPool>(
        dev, vkCreateCommandPool,
        VkCommandPoolCreateInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                .queueFamilyIndex = ctx.queueFamily()},
        ("vkCreateCommandPool (" + purpose_ + ")").c_str());
    VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                   .commandPool = pool_,
                                   .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                   .commandBufferCount = 1};
    check(vkAllocateCommandBuffers(dev, &ai, &cmd_), "vkAllocateCommandBuffers");
    fence_ = createUnique<UniqueFence>(dev, vkCreateFence, VkFenceCreateInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO},
                                       ("vkCreateFence (" + purpose_ + ")").c_str());
}

Commands::~Commands() {
    if (pending_) {
        VkFence f = fence_;
        vkWaitForFences(ctx_.device(), 1, &f, VK_TRUE, UINT64_MAX);  // a destructor cannot report a failure
    }
}

void Commands::check(VkResult r, const char* call) const {
    if (r != VK_SUCCESS) vk::check(r, (std::string(call) + " (" + purpose_ + ")").c_str());
}

VkCommandBuffer Commands::begin() {
    wait();
    check(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(cmd_, &bi), "vkBeginCommandBuffer");
    return cmd_;
}

void Commands::submit(const SubmitSync& sync) {
    check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
    VkSubmitInfo si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                    .waitSemaphoreCount = sync.wait ? 1u : 0u,
                    .pWaitSemaphores = &sync.wait,
                    .pWaitDstStageMask = &sync.waitStage,
                    .commandBufferCount = 1,
                    .pCommandBuffers = &cmd_,
                    .signalSemaphoreCount = sync.signal ? 1u : 0u,
                    .pSignalSemaphores = &sync.signal};
    VkFence f = fence_;
    check(vkResetFences(ctx_.device(), 1, &f), "vkResetFences");
    check(vkQueueSubmit(ctx_.queue(), 1, &si, f), "vkQueueSubmit");
    pending_ = true;
}

void Commands::wait() {
    if (!pending_) return;
    VkFence f = fence_;
    check(vkWaitForFences(ctx_.device(), 1, &f, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    pending_ = false;
}

}  // namespace lampa::vk
