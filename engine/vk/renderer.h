// Draws a Scene into any RenderTarget (an offscreen image or a swapchain image); it does not know
// whether a window exists. Geometry and textures are uploaded once; each frame, the frame plan's
// per-draw constants (scene/frame_plan.h, built before and outside this class) are written into one
// dynamic uniform buffer (read for values only: shaders/fixed_function.vert says why) and its draws
// recorded, each with the pipeline of its vertex key. It resolves no GL rule itself.
#pragma once

#include <memory>
#include <vector>

#include "scene/frame_plan.h"
#include "scene/scene.h"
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
    // Layout the colour image is left in: TRANSFER_SRC for a copy to a readback buffer, GENERAL for the host's
    // reads of a mapped linear image (its writes made visible to the host), COLOR_ATTACHMENT for an overlay pass.
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    // The part of the image drawn (the render area; every scissor and clear is cut to it): its pixels are those of
    // the whole image drawn, the rest is left undefined. An empty extent: the whole image. The viewer's scene
    // leaves out what its opaque panels cover.
    VkRect2D area{};
};

// An area as drawn in an image of `extent`: `area`, or the whole extent when it is empty.
inline VkRect2D drawnArea(VkExtent2D extent, const VkRect2D& area) {
    return area.extent.width == 0 || area.extent.height == 0 ? VkRect2D{{0, 0}, extent} : area;
}
inline VkRect2D drawnArea(const RenderTarget& t) { return drawnArea(t.extent, t.area); }

class Renderer {
public:
    Renderer(const Context& ctx, const Scene& scene);
    // The same drawing with `pipelines` shared (batch rendering: one pipeline set for every scene of a
    // list); `pipelines` must outlive the renderer.
    Renderer(const Context& ctx, FixedFunctionPipeline& pipelines, const Scene& scene);

    // Uploads `plan`'s constants (a plan of this renderer's scene; nothing to copy when it was planned
    // into constantBlocks()) and records its draws. The caller submits and waits before calling again.
    void record(VkCommandBuffer cmd, const RenderTarget& target, const FramePlan& plan, const glm::vec4& background);
    // This renderer's per-draw buffer, for planFrame to write the constants into (then record copies
    // nothing). Free once the previous submit that used it has finished.
    ConstantBlocks constantBlocks() const { return {drawData_.mapped, size_t(drawStride_), drawCapacity_, 0}; }
    // The CPU time of the last record in microseconds, pipeline creation left out (scene/frame_timing.h).
    double lastRecordUs() const { return lastRecordUs_; }
    // The pipeline creation of the last record in microseconds (0 once every variant it needs exists).
    double lastPipelineUs() const { return lastPipelineUs_; }
    // A pipeline-statistics query pool (one query) that the next records begin before the draws and end
    // after them; VK_NULL_HANDLE: none (the default). lampa bench counts vertex-shader invocations with it.
    void setStatisticsQuery(VkQueryPool pool) { statistics_ = pool; }

private:
    struct PrimitiveRange {
        uint32_t firstIndex = 0, indexCount = 0;
        int32_t vertexOffset = 0;
    };
    // A primitive some draw shows as quads or a polygon in GL_LINE / GL_POINT mode (DrawItem::primitiveMode):
    // its positions and triangles for the edges of each frame (scene/polygon_split.h unfilledIndices), and
    // where a copy of its vertices starts in the vertex buffer (a back face's vertices: the back colours).
    struct UnfilledSource {
        std::vector<Vertex> vertices;
        std::vector<uint32_t> triangles;
        uint32_t backBase = 0;
    };
    Renderer(const Context& ctx, FixedFunctionPipeline* shared, const Scene& scene);
    // glCopyTexSubImage2D of each copy from the colour image (outside a rendering) into its texture.
    void copyToTextures(VkCommandBuffer cmd, const RenderTarget& t, const std::vector<TextureCopy>& copies);
    // The pipeline keys of the plan's draws as record's loop forms them (each draw's faces in its own mode; a
    // two-mode draw's other mode is left to FixedFunctionPipeline::get), for FixedFunctionPipeline::prepare.
    std::vector<PipelineKey> drawKeys(const FramePlan& plan, const RenderTarget& t);
    const Context& ctx_;
    std::unique_ptr<FixedFunctionPipeline> ownPipeline_;  // null when shared
    FixedFunctionPipeline& pipeline_;
    TextureSet textures_;
    Buffer vertices_, indices_, drawData_;  // drawData_: one GpuDraw per draw (uniform buffer)
    Buffer unitCoords_;  // per vertex its TEXCOORD_0 .. 7 sets (binding 1), for scenes with texture units past 0
    std::vector<PrimitiveRange> ranges_;
    std::vector<int> unfilled_;             // per primitive: its unfilledSources_ index, -1 none
    std::vector<UnfilledSource> unfilledSources_;
    Buffer edges_;                          // the frame's edge indices of such draws (host-visible, rewritten each record)
    size_t edgeCapacity_ = 0;               // indices edges_ holds
    size_t drawCapacity_ = 0;  // GpuDraw blocks drawData_ holds (one per scene draw)
    VkDeviceSize drawStride_ = 0;
    double lastRecordUs_ = 0, lastPipelineUs_ = 0;
    // Whether record first makes the plan's missing pipelines side by side: on the first record and after one
    // that made pipelines (a new state); a frame like the last one makes none and skips that walk.
    bool prepare_ = true;
    VkQueryPool statistics_ = VK_NULL_HANDLE;
    UniqueDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace lampa::vk
