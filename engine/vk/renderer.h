// Draws a Scene into any RenderTarget (an offscreen image or a swapchain image); it does not know
// whether a window exists. Geometry is uploaded once; per-draw constants go to one dynamic, read-only
// storage buffer (not a UBO: shaders/fixed_function.vert says why).
#pragma once

#include <vector>

#include "core/camera.h"
#include "core/scene.h"
#include "vk/buffer.h"
#include "vk/pipeline.h"
#include "vk/textures.h"

namespace lampa::vk {

struct RenderTarget {
    VkImage color = VK_NULL_HANDLE;
    VkImageView colorView = VK_NULL_HANDLE;
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkImage depth = VK_NULL_HANDLE;
    VkImageView depthView = VK_NULL_HANDLE;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    VkExtent2D extent{};
    // Layout the colour image is left in (TRANSFER_SRC for readback, COLOR_ATTACHMENT for an overlay pass).
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
};

class Renderer {
public:
    Renderer(const Context& ctx, const Scene& scene);

    // Writes the per-draw constants for `view` (from the scene's current GL state and materials) and
    // records the draw of the whole scene. The caller submits and waits before calling again.
    void record(VkCommandBuffer cmd, const RenderTarget& target, const ViewSetup& view, const glm::vec4& background);

private:
    struct PrimitiveRange {
        uint32_t firstIndex = 0, indexCount = 0;
        int32_t vertexOffset = 0;
    };
    // The shader variant this frame needs (one-sided / untextured scenes get a cheaper one).
    PipelineKey pipelineKey(const RenderTarget& target) const;

    const Context& ctx_;
    const Scene& scene_;
    FixedFunctionPipeline pipeline_;
    TextureSet textures_;
    Buffer vertices_, indices_, drawData_;  // drawData_: one GpuDraw per draw (storage buffer)
    std::vector<PrimitiveRange> ranges_;
    VkDeviceSize drawStride_ = 0;
    UniqueDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace lampa::vk
