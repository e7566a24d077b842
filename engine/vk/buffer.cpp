#include "vk/buffer.h"

#include "vk/check.h"

namespace lampa::vk {

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage) {
    VkDevice dev = ctx.device();
    Buffer b;
    b.size = size;
    VkBufferCreateInfo bci{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                           .size = size,
                           .usage = usage,
                           .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    b.buffer = createUnique<UniqueBuffer>(dev, vkCreateBuffer, bci, "vkCreateBuffer");
    VkBuffer raw = b.buffer;
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev, raw, &req);
    VkMemoryAllocateInfo mai{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                             .allocationSize = req.size,
                             .memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                                       VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)};
    VkDeviceMemory mem = VK_NULL_HANDLE;
    check(vkAllocateMemory(dev, &mai, nullptr, &mem), "vkAllocateMemory (buffer)");
    b.memory = UniqueMemory(dev, mem);
    check(vkBindBufferMemory(dev, raw, mem, 0), "vkBindBufferMemory");
    check(vkMapMemory(dev, mem, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
    return b;
}

Image2D createImage(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    VkImageAspectFlags aspect, uint32_t mipLevels) {
    VkDevice dev = ctx.device();
    Image2D img;
    img.format = format;
    img.extent = extent;
    VkImageCreateInfo ici{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                          .imageType = VK_IMAGE_TYPE_2D,
                          .format = format,
                          .extent = {extent.width, extent.height, 1},
                          .mipLevels = mipLevels,
                          .arrayLayers = 1,
                          .samples = VK_SAMPLE_COUNT_1_BIT,
                          .tiling = VK_IMAGE_TILING_OPTIMAL,
                          .usage = usage,
                          .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                          .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    img.image = createUnique<UniqueImage>(dev, vkCreateImage, ici, "vkCreateImage");
    VkImage raw = img.image;
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, raw, &req);
    VkMemoryAllocateInfo mai{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                             .allocationSize = req.size,
                             .memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, 0)};
    VkDeviceMemory mem = VK_NULL_HANDLE;
    check(vkAllocateMemory(dev, &mai, nullptr, &mem), "vkAllocateMemory (image)");
    img.memory = UniqueMemory(dev, mem);
    check(vkBindImageMemory(dev, raw, mem, 0), "vkBindImageMemory");
    VkImageViewCreateInfo vci{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                              .image = raw,
                              .viewType = VK_IMAGE_VIEW_TYPE_2D,
                              .format = format,
                              .subresourceRange = {aspect, 0, mipLevels, 0, 1}};
    img.view = createUnique<UniqueImageView>(dev, vkCreateImageView, vci, "vkCreateImageView");
    return img;
}

VkFormat pickDepthFormat(const Context& ctx) {
    for (VkFormat f : {VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT}) {
        VkFormatProperties p;
        vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), f, &p);
        if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return f;
    }
    throw DeviceError("no depth format for a depth attachment");
}

}  // namespace lampa::vk
