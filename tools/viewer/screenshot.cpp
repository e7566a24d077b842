#include "viewer/screenshot.h"

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "vk/check.h"

namespace lampa::viewer {

OffscreenCapture::OffscreenCapture(const vk::Context& ctx) : ctx_(ctx), depthFormat_(vk::pickDepthFormat(ctx)) {
    VkDevice dev = ctx.device();
    VkCommandPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                .queueFamilyIndex = ctx.queueFamily()};
    VkCommandPool p = VK_NULL_HANDLE;
    vk::check(vkCreateCommandPool(dev, &pci, nullptr, &p), "vkCreateCommandPool (screenshot)");
    pool_ = vk::UniqueCommandPool(dev, p);
    VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                   .commandPool = p,
                                   .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                   .commandBufferCount = 1};
    vk::check(vkAllocateCommandBuffers(dev, &ai, &cmd_), "vkAllocateCommandBuffers (screenshot)");
    VkFenceCreateInfo fci{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence f = VK_NULL_HANDLE;
    vk::check(vkCreateFence(dev, &fci, nullptr, &f), "vkCreateFence (screenshot)");
    fence_ = vk::UniqueFence(dev, f);
}

OffscreenCapture::Target& OffscreenCapture::targetFor(VkExtent2D e) {
    if (target_ && target_->color.extent.width == e.width && target_->color.extent.height == e.height) return *target_;
    target_.reset();
    Target t;
    // The formats `lampa render` uses (engine/vk/headless_renderer.cpp), so the pixels are the same.
    t.color = vk::createImage(ctx_, e, VK_FORMAT_R8G8B8A8_UNORM,
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT);
    t.depth = vk::createImage(ctx_, e, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    t.readback = vk::createBuffer(ctx_, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    target_ = std::move(t);
    return *target_;
}

Image OffscreenCapture::capture(vk::Renderer& renderer, const ViewSetup& view, VkExtent2D e, const glm::vec4& bg) {
    Target& t = targetFor(e);
    VkDevice dev = ctx_.device();
    vk::check(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer (screenshot)");
    VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    vk::check(vkBeginCommandBuffer(cmd_, &bi), "vkBeginCommandBuffer (screenshot)");
    const vk::RenderTarget rt{t.color.image, t.color.view, t.color.format, t.depth.image, t.depth.view,
                              t.depth.format, e, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
    renderer.record(cmd_, rt, view, bg);
    VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {e.width, e.height, 1}};
    vkCmdCopyImageToBuffer(cmd_, t.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback.buffer, 1, &region);
    VkBufferMemoryBarrier2 host{.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT,
                                .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                .buffer = t.readback.buffer,
                                .size = VK_WHOLE_SIZE};
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .bufferMemoryBarrierCount = 1,
                         .pBufferMemoryBarriers = &host};
    vkCmdPipelineBarrier2(cmd_, &dep);
    vk::check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer (screenshot)");
    VkSubmitInfo si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1, .pCommandBuffers = &cmd_};
    VkFence f = fence_;
    vk::check(vkResetFences(dev, 1, &f), "vkResetFences (screenshot)");
    vk::check(vkQueueSubmit(ctx_.queue(), 1, &si, f), "vkQueueSubmit (screenshot)");
    vk::check(vkWaitForFences(dev, 1, &f, VK_TRUE, UINT64_MAX), "vkWaitForFences (screenshot)");
    Image img;
    img.width = int(e.width);
    img.height = int(e.height);
    img.rgba.resize(size_t(e.width) * e.height * 4);
    std::memcpy(img.rgba.data(), t.readback.mapped, img.rgba.size());
    return img;
}

std::string statePathFor(const std::string& pngPath) {
    std::filesystem::path p(pngPath);
    p.replace_extension(".json");
    return p.string();
}

std::string nextScreenshotPath(const std::string& dir, const std::string& scenePath) {
    const std::string stem = std::filesystem::path(scenePath).stem().string();
    for (int i = 1; i < 100000; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "-%04d.png", i);
        const std::filesystem::path p = std::filesystem::path(dir) / ("lampa-" + stem + name);
        std::error_code ec;
        if (!std::filesystem::exists(p, ec)) return p.string();
    }
    throw OutputError(dir + ": no free screenshot name");
}

}  // namespace lampa::viewer
