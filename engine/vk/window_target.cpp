#include "vk/window_target.h"

#include <string>

#include "io/error.h"
#include "vk/barrier.h"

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
        if (keepsScene())  // the same format as the swapchain's: the same pipelines, a plain copy
            scene_ = createImage(ctx_, swapchain_.extent(), swapchain_.format(),
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_IMAGE_ASPECT_COLOR_BIT);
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
    if (keepsScene())
        f.target = RenderTarget{scene_.image, scene_.view, scene_.format, depth_.image, depth_.view, depth_.format,
                                swapchain_.extent(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
    else
        f.target = RenderTarget{swapchain_.image(*index), swapchain_.view(*index), swapchain_.format(), depth_.image,
                                depth_.view, depth_.format, swapchain_.extent(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    f.cmd = commands_.begin();
    return f;
}

void WindowTarget::showScene(const Frame& f, VkRect2D area) {
    if (!keepsScene()) return;
    // The kept image is TRANSFER_SRC since the Renderer's record that drew it, this frame or an earlier one, whose
    // final barrier orders its colour writes before every later copy on the queue.
    const VkImage image = swapchain_.image(f.image);
    imageBarrier(f.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkRect2D a = drawnArea(swapchain_.extent(), area);
    const VkImageCopy region{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .srcOffset = {a.offset.x, a.offset.y, 0},
                             .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .dstOffset = {a.offset.x, a.offset.y, 0},
                             .extent = {a.extent.width, a.extent.height, 1}};
    vkCmdCopyImage(f.cmd, scene_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   1, &region);
    imageBarrier(f.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

Image WindowTarget::presentAndRead(const Frame& f) {
    const VkFormat format = swapchain_.format();
    const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
    if (!bgra && format != VK_FORMAT_R8G8B8A8_UNORM && format != VK_FORMAT_R8G8B8A8_SRGB)
        throw DeviceError("screenshot of the window: swapchain format " + std::to_string(int(format)) + " is not 8-bit RGBA");
    if (!swapchain_.transferSource())
        throw DeviceError("screenshot of the window: its swapchain images cannot be copied (no TRANSFER_SRC usage)");
    const VkExtent2D e = swapchain_.extent();
    const VkDeviceSize bytes = VkDeviceSize(e.width) * e.height * 4;
    if (readback_.size != bytes)
        readback_ = createBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    // The overlay left the image PRESENT_SRC_KHR: copied from TRANSFER_SRC, then back for the present.
    const VkImage image = swapchain_.image(f.image);
    imageBarrier(f.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                   .imageExtent = {e.width, e.height, 1}};
    vkCmdCopyImageToBuffer(f.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &region);
    imageBarrier(f.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                 VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
    bufferBarrier(f.cmd, readback_.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    present(f);
    commands_.wait();
    Image out{int(e.width), int(e.height), std::vector<uint8_t>(size_t(bytes))};
    const auto* src = static_cast<const uint8_t*>(readback_.mapped);
    for (size_t i = 0; i < size_t(bytes); i += 4) {
        out.rgba[i + 0] = src[i + (bgra ? 2 : 0)];
        out.rgba[i + 1] = src[i + 1];
        out.rgba[i + 2] = src[i + (bgra ? 0 : 2)];
        out.rgba[i + 3] = 255;  // the window as shown: opaque
    }
    return out;
}

void WindowTarget::present(const Frame& f) {
    // ALL_COMMANDS: the Renderer's first barrier (from TOP_OF_PIPE) must wait for the acquire too.
    commands_.submit(SubmitSync{.wait = acquired_,
                                .waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                                .signal = swapchain_.renderFinished(f.image)});
    swapchain_.present(f.image);
}

}  // namespace lampa::vk
