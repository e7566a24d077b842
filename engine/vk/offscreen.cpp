#include "vk/offscreen.h"

#include <cstring>
#include <string>

#include "vk/check.h"

namespace lampa::vk {

Offscreen::Offscreen(const Context& ctx) : ctx_(ctx), depthFormat_(pickDepthFormat(ctx)) {
    VkDevice dev = ctx.device();
    VkCommandPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                .queueFamilyIndex = ctx.queueFamily()};
    VkCommandPool p = VK_NULL_HANDLE;
    check(vkCreateCommandPool(dev, &pci, nullptr, &p), "vkCreateCommandPool");
    pool_ = UniqueCommandPool(dev, p);
    VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                   .commandPool = p,
                                   .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                   .commandBufferCount = 1};
    check(vkAllocateCommandBuffers(dev, &ai, &cmd_), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fci{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence f = VK_NULL_HANDLE;
    check(vkCreateFence(dev, &fci, nullptr, &f), "vkCreateFence");
    fence_ = UniqueFence(dev, f);
}

Offscreen::Target& Offscreen::targetFor(int w, int h, VkFormat format) {
    if (target_ && target_->color.extent.width == uint32_t(w) && target_->color.extent.height == uint32_t(h) &&
        target_->color.format == format)
        return *target_;
    target_.reset();  // the previous target's memory goes before the new one is allocated
    Target t;
    const VkExtent2D e{uint32_t(w), uint32_t(h)};
    t.color = createImage(ctx_, e, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                          VK_IMAGE_ASPECT_COLOR_BIT);
    t.depth = createImage(ctx_, e, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    const VkDeviceSize texel = format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
    t.readback = createBuffer(ctx_, VkDeviceSize(w) * h * texel, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    target_ = std::move(t);
    return *target_;
}

const void* Offscreen::draw(Renderer& renderer, const ViewSetup& view, int w, int h, const glm::vec4& bg,
                            VkFormat format) {
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw UsageError("size " + std::to_string(w) + "x" + std::to_string(h) + ": width and height must be 1..16384");
    Target& t = targetFor(w, h, format);
    VkDevice dev = ctx_.device();
    check(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(cmd_, &bi), "vkBeginCommandBuffer");
    const RenderTarget rt{t.color.image, t.color.view, t.color.format, t.depth.image, t.depth.view, t.depth.format,
                          t.color.extent, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
    renderer.record(cmd_, rt, view, bg);
    VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .imageExtent = {uint32_t(w), uint32_t(h), 1}};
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
    check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
    VkSubmitInfo si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1, .pCommandBuffers = &cmd_};
    VkFence f = fence_;
    check(vkResetFences(dev, 1, &f), "vkResetFences");
    check(vkQueueSubmit(ctx_.queue(), 1, &si, f), "vkQueueSubmit");
    check(vkWaitForFences(dev, 1, &f, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    return t.readback.mapped;
}

ImageView Offscreen::renderInPlace(Renderer& renderer, const ViewSetup& view, int w, int h, const glm::vec4& bg) {
    return {w, h, static_cast<const uint8_t*>(draw(renderer, view, w, h, bg, VK_FORMAT_R8G8B8A8_UNORM))};
}

Image Offscreen::render(Renderer& renderer, const ViewSetup& view, int w, int h, const glm::vec4& bg) {
    const void* px = draw(renderer, view, w, h, bg, VK_FORMAT_R8G8B8A8_UNORM);
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * h * 4);
    std::memcpy(img.rgba.data(), px, img.rgba.size());  // row 0 is the top row (negative viewport height)
    return img;
}

ImageF Offscreen::renderFloat(Renderer& renderer, const ViewSetup& view, int w, int h, const glm::vec4& bg) {
    const void* px = draw(renderer, view, w, h, bg, VK_FORMAT_R32G32B32A32_SFLOAT);
    ImageF img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * h * 4);
    std::memcpy(img.rgba.data(), px, img.rgba.size() * sizeof(float));
    return img;
}

}  // namespace lampa::vk
