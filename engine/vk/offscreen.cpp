#include "vk/offscreen.h"

#include <cstring>
#include <string>

#include "scene/frame_timing.h"
#include "vk/barrier.h"
#include "vk/check.h"

namespace lampa::vk {
namespace {

// The mapped readback pixels as an owned image; row 0 is the top row (negative viewport height).
template <typename ImageT>
ImageT copied(const void* pixels, int w, int h) {
    ImageT img;
    img.width = w;
    img.height = h;
    img.rgba.resize(size_t(w) * h * 4);
    std::memcpy(img.rgba.data(), pixels, img.rgba.size() * sizeof(img.rgba[0]));
    return img;
}

}  // namespace

Offscreen::Offscreen(const Context& ctx, bool readInPlace)
    : ctx_(ctx), readInPlace_(readInPlace), depthFormat_(pickDepthFormat(ctx)), stencilFormat_(pickDepthFormat(ctx, true)), commands_(ctx, "offscreen") {}

Offscreen::Target& Offscreen::targetFor(int w, int h, VkFormat format, VkFormat depthFormat) {
    if (target_ && target_->color.extent.width == uint32_t(w) && target_->color.extent.height == uint32_t(h) &&
        target_->color.format == format && target_->depth.format == depthFormat)
        return *target_;
    target_.reset();  // the previous target's memory goes before the new one is allocated
    Target t;
    const VkExtent2D e{uint32_t(w), uint32_t(h)};
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    const VkDeviceSize texel = format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
    std::optional<Image2D> host = readInPlace_ ? createHostImage(ctx_, e, format, usage, texel) : std::nullopt;
    if (host) {
        t.color = std::move(*host);
    } else {
        t.color = createImage(ctx_, e, format, usage, VK_IMAGE_ASPECT_COLOR_BIT);
        t.readback = createBuffer(ctx_, VkDeviceSize(w) * h * texel, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }
    t.depth = createImage(ctx_, e, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, depthAspects(depthFormat));
    target_ = std::move(t);
    return *target_;
}

const void* Offscreen::draw(Renderer& renderer, const FramePlan& plan, int w, int h, const glm::vec4& bg,
                            VkFormat format) {
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw UsageError("size " + std::to_string(w) + "x" + std::to_string(h) + ": width and height must be 1..16384");
    commands_.wait();  // a target about to be replaced may not be in use
    Target& t = targetFor(w, h, format, plan.stencil ? stencilFormat_ : depthFormat_);  // the scene's buffers
    const VkCommandBuffer cmd = commands_.begin();
    const bool inPlace = t.color.mapped != nullptr;
    const RenderTarget rt{t.color.image, t.color.view, t.color.format, t.depth.image, t.depth.view, t.depth.format,
                          t.color.extent, inPlace ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
    renderer.record(cmd, rt, plan, bg);  // a mapped image's writes are made visible to the host there
    if (!inPlace) recordReadback(cmd, t);
    const Stopwatch device;
    commands_.submit();
    commands_.wait();
    lastSubmitWaitUs_ = device.elapsedUs();
    return t.pixels();
}

void Offscreen::recordReadback(VkCommandBuffer cmd, const Target& t) {
    VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .imageExtent = {t.color.extent.width, t.color.extent.height, 1}};
    vkCmdCopyImageToBuffer(cmd, t.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback.buffer, 1, &region);
    // The copy's writes become visible to the host's reads of the mapped buffer.
    bufferBarrier(cmd, t.readback.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

double Offscreen::timeReadbackUs() {
    if (!target_) throw DeviceError("internal: Offscreen::timeReadbackUs before a render");
    if (target_->color.mapped) return 0;  // read in place: nothing to copy
    const Stopwatch clock;
    commands_.runOnce([&](VkCommandBuffer cmd) { recordReadback(cmd, *target_); });
    return clock.elapsedUs();
}

ImageView Offscreen::renderInPlace(Renderer& renderer, const FramePlan& plan, int w, int h, const glm::vec4& bg) {
    return {w, h, static_cast<const uint8_t*>(draw(renderer, plan, w, h, bg, VK_FORMAT_R8G8B8A8_UNORM))};
}

Image Offscreen::render(Renderer& renderer, const FramePlan& plan, int w, int h, const glm::vec4& bg) {
    return copied<Image>(draw(renderer, plan, w, h, bg, VK_FORMAT_R8G8B8A8_UNORM), w, h);
}

ImageF Offscreen::renderFloat(Renderer& renderer, const FramePlan& plan, int w, int h, const glm::vec4& bg) {
    return copied<ImageF>(draw(renderer, plan, w, h, bg, VK_FORMAT_R32G32B32A32_SFLOAT), w, h);
}

}  // namespace lampa::vk
