// Pipeline barriers (synchronization2), in one place: an image layout transition and a buffer's writes
// made visible to a later stage (the host's read of a readback buffer). The only shapes lampa needs.
#pragma once

#include <vulkan/vulkan.h>

namespace lampa::vk {

inline void pipelineBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2* image, const VkBufferMemoryBarrier2* buffer) {
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                         .bufferMemoryBarrierCount = buffer ? 1u : 0u,
                         .pBufferMemoryBarriers = buffer,
                         .imageMemoryBarrierCount = image ? 1u : 0u,
                         .pImageMemoryBarriers = image};
    vkCmdPipelineBarrier2(cmd, &dep);
}

// The part every barrier shares: stages, accesses, no queue family transfer.
template <typename Barrier>
Barrier barrierOf(VkStructureType type, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    Barrier b{};
    b.sType = type;
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    return b;
}

inline void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t levels,
                         VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                         VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    auto b = barrierOf<VkImageMemoryBarrier2>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2, srcStage, srcAccess, dstStage,
                                              dstAccess);
    b.oldLayout = from;
    b.newLayout = to;
    b.image = image;
    b.subresourceRange = {aspect, 0, levels, 0, 1};
    pipelineBarrier(cmd, &b, nullptr);
}

// The whole of `buffer`.
inline void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                          VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    auto b = barrierOf<VkBufferMemoryBarrier2>(VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2, srcStage, srcAccess, dstStage,
                                               dstAccess);
    b.buffer = buffer;
    b.size = VK_WHOLE_SIZE;
    pipelineBarrier(cmd, nullptr, &b);
}

}  // namespace lampa::vk
