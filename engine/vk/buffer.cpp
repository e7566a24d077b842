#include "vk/buffer.h"

#include <cstdint>
#include <string>

#include "vk/check.h"

namespace lampa::vk {
namespace {

// A buffer's or an image's own memory: its requirements, one allocation with `properties`, bound at 0.
template <typename Handle>
UniqueMemory memoryFor(const Context& ctx, Handle handle, VkMemoryPropertyFlags properties,
                       void (*requirements)(VkDevice, Handle, VkMemoryRequirements*),
                       VkResult (*bind)(VkDevice, Handle, VkDeviceMemory, VkDeviceSize), const char* what) {
    VkDevice dev = ctx.device();
    VkMemoryRequirements req;
    requirements(dev, handle, &req);
    const VkMemoryAllocateInfo mai{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                   .allocationSize = req.size,
                                   .memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, properties)};
    VkDeviceMemory mem = VK_NULL_HANDLE;
    check(vkAllocateMemory(dev, &mai, nullptr, &mem), (std::string("vkAllocateMemory (") + what + ")").c_str());
    UniqueMemory memory(dev, mem);
    check(bind(dev, handle, mem, 0), (std::string("vkBind memory (") + what + ")").c_str());
    return memory;
}

}  // namespace

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage) {
    VkDevice dev = ctx.device();
    Buffer b;
    b.size = size;
    VkBufferCreateInfo bci{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                           .size = size,
                           .usage = usage,
                           .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    b.buffer = createUnique<UniqueBuffer>(dev, vkCreateBuffer, bci, "vkCreateBuffer");
    b.memory = memoryFor(ctx, b.buffer.get(), VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                         vkGetBufferMemoryRequirements, vkBindBufferMemory, "buffer");
    check(vkMapMemory(dev, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
    return b;
}

namespace {

VkImageCreateInfo imageInfo(VkExtent2D extent, VkFormat format, VkImageUsageFlags usage, uint32_t mipLevels,
                            VkImageTiling tiling) {
    return {.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
            .imageType = VK_IMAGE_TYPE_2D,
            .format = format,
            .extent = {extent.width, extent.height, 1},
            .mipLevels = mipLevels,
            .arrayLayers = 1,
            .samples = VK_SAMPLE_COUNT_1_BIT,
            .tiling = tiling,
            .usage = usage,
            .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
            .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
}

void addView(VkDevice dev, Image2D& img, VkImageAspectFlags aspect, uint32_t mipLevels, VkComponentMapping swizzle) {
    VkImageViewCreateInfo vci{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                              .image = img.image,
                              .viewType = VK_IMAGE_VIEW_TYPE_2D,
                              .format = img.format,
                              .components = swizzle,
                              .subresourceRange = {aspect, 0, mipLevels, 0, 1}};
    img.view = createUnique<UniqueImageView>(dev, vkCreateImageView, vci, "vkCreateImageView");
}

// The format features an image of `usage` needs.
VkFormatFeatureFlags featuresFor(VkImageUsageFlags usage) {
    VkFormatFeatureFlags f = 0;
    if (usage & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) f |= VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
    if (usage & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) f |= VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_BLIT_SRC_BIT;
    if (usage & VK_IMAGE_USAGE_TRANSFER_DST_BIT) f |= VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    return f;
}

}  // namespace

Image2D createImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkImageAspectFlags aspect, uint32_t mipLevels, VkComponentMapping swizzle) {
    VkDevice dev = ctx.device();
    Image2D img;
    img.format = format;
    img.extent = extent;
    const VkImageCreateInfo ici = imageInfo(extent, format, usage, mipLevels, VK_IMAGE_TILING_OPTIMAL);
    img.image = createUnique<UniqueImage>(dev, vkCreateImage, ici, "vkCreateImage");
    img.memory = memoryFor(ctx, img.image.get(), 0, vkGetImageMemoryRequirements, vkBindImageMemory, "image");
    addView(dev, img, aspect, mipLevels, swizzle);
    return img;
}

std::optional<Image2D> createHostImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                                       VkDeviceSize texelBytes) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), format, &props);
    const VkFormatFeatureFlags needed = featuresFor(usage);
    if ((props.linearTilingFeatures & needed) != needed) return std::nullopt;
    const VkImageCreateInfo ici = imageInfo(extent, format, usage, 1, VK_IMAGE_TILING_LINEAR);
    VkImageFormatProperties limits;
    if (vkGetPhysicalDeviceImageFormatProperties(ctx.physicalDevice(), format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_LINEAR,
                                                 usage, 0, &limits) != VK_SUCCESS ||
        extent.width > limits.maxExtent.width || extent.height > limits.maxExtent.height)
        return std::nullopt;
    VkDevice dev = ctx.device();
    Image2D img;
    img.format = format;
    img.extent = extent;
    img.image = createUnique<UniqueImage>(dev, vkCreateImage, ici, "vkCreateImage (host-read)");
    const VkImageSubresource sub{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0};
    VkSubresourceLayout layout;
    vkGetImageSubresourceLayout(dev, img.image, &sub, &layout);
    if (layout.rowPitch != VkDeviceSize(extent.width) * texelBytes) return std::nullopt;
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, img.image, &req);
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    if (!ctx.findMemoryType(req.memoryTypeBits, host)) return std::nullopt;
    img.memory = memoryFor(ctx, img.image.get(), host, vkGetImageMemoryRequirements, vkBindImageMemory, "host-read image");
    void* mapped = nullptr;
    check(vkMapMemory(dev, img.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory (host-read image)");
    img.mapped = static_cast<const uint8_t*>(mapped) + layout.offset;
    addView(dev, img, VK_IMAGE_ASPECT_COLOR_BIT, 1, {});
    return img;
}

bool hasStencil(VkFormat f) {
    return f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_D16_UNORM_S8_UINT;
}

VkImageAspectFlags depthAspects(VkFormat f) {
    return VK_IMAGE_ASPECT_DEPTH_BIT | (hasStencil(f) ? VK_IMAGE_ASPECT_STENCIL_BIT : 0u);
}

VkFormat pickDepthFormat(const Context& ctx, bool stencil) {
    const VkFormat first = stencil ? VK_FORMAT_D24_UNORM_S8_UINT : VK_FORMAT_X8_D24_UNORM_PACK32;
    const VkFormat second = stencil ? VK_FORMAT_X8_D24_UNORM_PACK32 : VK_FORMAT_D24_UNORM_S8_UINT;
    for (VkFormat f : {first, second, VK_FORMAT_D32_SFLOAT}) {
        VkFormatProperties p;
        vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), f, &p);
        if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return f;
    }
    throw DeviceError("no depth format for a depth attachment");
}

}  // namespace lampa::vk
