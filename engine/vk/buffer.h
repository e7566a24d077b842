// Buffers and images with their memory. lavapipe's memory is host-visible, so buffers are mapped once
// and written directly (no staging copies).
#pragma once

#include <optional>

#include "vk/context.h"
#include "vk/unique.h"

namespace lampa::vk {

struct Buffer {
    UniqueBuffer buffer;
    UniqueMemory memory;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

// A host-visible, coherent, persistently mapped buffer.
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage);

struct Image2D {
    UniqueImage image;
    UniqueMemory memory;
    UniqueImageView view;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    const void* mapped = nullptr;  // createHostImage: its first texel, rows tightly packed
};

// A device-local 2D image with `mipLevels` levels and a view of all of them.
// `swizzle`: the view's component mapping (identity by default).
Image2D createImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkImageAspectFlags aspect, uint32_t mipLevels = 1, VkComponentMapping swizzle = {});

// A linear colour image in host-visible memory, mapped, its rows tightly packed (width x texel bytes): the host
// reads what was rendered into it in place, no copy to a readback buffer (lavapipe's images are host memory
// either way, so the pixels are the same). `usage` must hold COLOR_ATTACHMENT. nullopt where the device cannot
// render into a linear image of the format, has no host-visible memory for it, or pads its rows.
std::optional<Image2D> createHostImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                                       VkDeviceSize texelBytes);

// The depth format closest to the reference's 24-bit depth buffer that the device supports; with `stencil`,
// one with an 8-bit stencil buffer too where the device has one (else the stencil test has no buffer).
VkFormat pickDepthFormat(const Context& ctx, bool stencil = false);
// Whether a depth format has a stencil aspect, and the aspects an attachment of it covers.
bool hasStencil(VkFormat depthFormat);
VkImageAspectFlags depthAspects(VkFormat depthFormat);

}  // namespace lampa::vk
