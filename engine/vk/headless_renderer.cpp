#include "vk/headless_renderer.h"

#include <cstring>
#include <optional>

#include "vk/buffer.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/renderer.h"

namespace lampa::vk {

// An offscreen colour + depth target and its readback buffer.
struct OffscreenTarget {
    Image2D color, depth;
    Buffer readback;
    RenderTarget target() const {
        return {color.image, color.view, color.format, depth.image, depth.view, depth.format, color.extent,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
    }
};

struct HeadlessRenderer::Impl {
    Context ctx;
    Renderer renderer;
    UniqueCommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    UniqueFence fence;
    std::optional<OffscreenTarget> target;
    VkFormat depthFormat;

    Impl(const Scene& scene, const ContextOptions& o)
        : ctx(ContextCreateInfo{.validation = o.validation}), renderer(ctx, scene), depthFormat(pickDepthFormat(ctx)) {
        VkDevice dev = ctx.device();
        VkCommandPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                    .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                    .queueFamilyIndex = ctx.queueFamily()};
        VkCommandPool p = VK_NULL_HANDLE;
        check(vkCreateCommandPool(dev, &pci, nullptr, &p), "vkCreateCommandPool");
        pool = UniqueCommandPool(dev, p);
        VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                       .commandPool = p,
                                       .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                       .commandBufferCount = 1};
        check(vkAllocateCommandBuffers(dev, &ai, &cmd), "vkAllocateCommandBuffers");
        VkFenceCreateInfo fci{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence f = VK_NULL_HANDLE;
        check(vkCreateFence(dev, &fci, nullptr, &f), "vkCreateFence");
        fence = UniqueFence(dev, f);
    }

    OffscreenTarget& targetFor(int w, int h, VkFormat format) {
        if (target && target->color.extent.width == uint32_t(w) && target->color.extent.height == uint32_t(h) &&
            target->color.format == format)
            return *target;
        target.reset();
        OffscreenTarget t;
        const VkExtent2D e{uint32_t(w), uint32_t(h)};
        t.color = createImage(ctx, e, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT);
        t.depth = createImage(ctx, e, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
        const VkDeviceSize texel = format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
        t.readback = createBuffer(ctx, VkDeviceSize(w) * h * texel, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        target = std::move(t);
        return *target;
    }

    // Records the scene and a copy to the readback buffer, submits, waits. Returns the mapped pixels.
    const void* draw(const ViewSetup& view, const RenderSettings& s, VkFormat format) {
        if (s.width <= 0 || s.height <= 0 || s.width > 16384 || s.height > 16384)
            throw UsageError("--size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                             ": width and height must be 1..16384");
        OffscreenTarget& t = targetFor(s.width, s.height, format);
        VkDevice dev = ctx.device();
        check(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer");
        VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                    .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
        renderer.record(cmd, t.target(), view, s.background);
        VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                 .imageExtent = {uint32_t(s.width), uint32_t(s.height), 1}};
        vkCmdCopyImageToBuffer(cmd, t.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback.buffer, 1, &region);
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
        vkCmdPipelineBarrier2(cmd, &dep);
        check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
        VkSubmitInfo si{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1, .pCommandBuffers = &cmd};
        VkFence f = fence;
        check(vkResetFences(dev, 1, &f), "vkResetFences");
        check(vkQueueSubmit(ctx.queue(), 1, &si, f), "vkQueueSubmit");
        check(vkWaitForFences(dev, 1, &f, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        return t.readback.mapped;
    }
};

HeadlessRenderer::HeadlessRenderer(const Scene& scene, const ContextOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}

HeadlessRenderer::~HeadlessRenderer() = default;

Image HeadlessRenderer::render(const ViewSetup& view, const RenderSettings& s) {
    const void* px = impl_->draw(view, s, VK_FORMAT_R8G8B8A8_UNORM);
    Image img;
    img.width = s.width;
    img.height = s.height;
    img.rgba.resize(size_t(s.width) * s.height * 4);
    std::memcpy(img.rgba.data(), px, img.rgba.size());  // row 0 is the top row (negative viewport height)
    return img;
}

ImageF HeadlessRenderer::renderFloat(const ViewSetup& view, const RenderSettings& s) {
    const void* px = impl_->draw(view, s, VK_FORMAT_R32G32B32A32_SFLOAT);
    ImageF img;
    img.width = s.width;
    img.height = s.height;
    img.rgba.resize(size_t(s.width) * s.height * 4);
    std::memcpy(img.rgba.data(), px, img.rgba.size() * sizeof(float));
    return img;
}

DeviceInfo HeadlessRenderer::deviceInfo() const { return impl_->ctx.info(); }

int HeadlessRenderer::validationMessageCount() const { return impl_->ctx.validationMessages(); }

}  // namespace lampa::vk
