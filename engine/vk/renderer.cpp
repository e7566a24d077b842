#include "vk/renderer.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "scene/frame_timing.h"
#include "scene/lighting_breakdown.h"
#include "scene/polygon_split.h"
#include "vk/barrier.h"
#include "vk/buffer.h"
#include "vk/check.h"

namespace lampa::vk {
namespace {

VkCullModeFlags toVk(CullMode m) {
    switch (m) {
        case CullMode::None: return VK_CULL_MODE_NONE;
        case CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
        case CullMode::Back: return VK_CULL_MODE_BACK_BIT;
        case CullMode::FrontAndBack: return VK_CULL_MODE_FRONT_AND_BACK;
    }
    return VK_CULL_MODE_NONE;
}

// With the negative viewport height (GL's y-up window), Vulkan's counter-clockwise is GL's.
VkFrontFace toVk(FrontFace f) {
    return f == FrontFace::CCW ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
}

// The part of a draw's line state its pipeline holds (the width is dynamic state).
LineState stippleOnly(LineState l) {
    l.width = 1;
    return l;
}

// The draw's per-fragment and rasterisation state in a pipeline key (the vertex key and formats stay `k`'s):
// the one place a PlannedDraw's fields map to the pipeline, for the frame's first bind and every later one.
// The draw's pipeline for faces drawn in `mode` (its front faces' unless a draw of two modes says).
PipelineKey withDrawState(PipelineKey k, const PlannedDraw& d, PolygonMode mode) {
    k.shader.flat = d.flat;
    k.depth = d.depth;
    k.blend = d.blend;
    k.colorMask = d.colorMask;
    k.alphaFunc = d.alphaFunc;
    k.topology = d.topology;
    k.line = stippleOnly(d.line);
    k.stencil = d.stencil;
    k.logicOp = d.logicOp;
    k.polygonMode = mode;
    // Quads or a polygon in GL_LINE / GL_POINT mode: their edges or vertices as lines or points (record draws
    // the indices scene/polygon_split.h unfilledIndices lists).
    if (mode != PolygonMode::Fill && d.primitiveMode != PrimitiveMode::Triangles) {
        k.topology = mode == PolygonMode::Line ? Topology::Lines : Topology::Points;
        k.polygonMode = PolygonMode::Fill;
    }
    k.fog = d.fog;
    k.texEnv = d.texEnv;
    k.texFormat = d.texFormat;
    k.combine = d.combine;
    k.texClamp = d.texClamp;
    k.units = d.units;
    k.smoothPoints = d.smoothPoints;
    return k;
}

// glViewport(x, y, width, height) (GL 2.1 section 2.11.1; unset: the whole target) as a Vulkan viewport: GL's
// window has y up, and a negative height keeps GL's clip convention and winding (its y is the box's bottom
// edge in Vulkan's top-down rows).
VkViewport glViewport(const std::optional<glm::ivec4>& box, VkExtent2D e, const DepthRange& depth) {
    const glm::ivec4 b = box.value_or(glm::ivec4(0, 0, int(e.width), int(e.height)));
    return VkViewport{float(b.x), float(int64_t(e.height) - b.y), float(b.z), -float(b.w), depth.near, depth.far};
}

// The viewport transform lavapipe derives from `vp` (lvp_execute.c: scale = size / 2, translate = origin +
// size / 2), pushed for fixed_function.vert's points (Raster).
std::array<float, 4> viewportTransform(const VkViewport& vp) {
    const float sx = 0.5f * vp.width, sy = 0.5f * vp.height;
    return {sx, sy, sx + vp.x, sy + vp.y};
}

// A GL window box (x, y, width, height, y from the bottom row: glScissor's) as the framebuffer rectangle it
// covers in Vulkan's top-down rows (the viewport flips y: GL row y is row H - 1 - y), clipped to the
// framebuffer; an empty box is {0, 0, 0, 0}.
VkRect2D windowRect(const glm::ivec4& b, VkExtent2D e) {
    const int64_t W = e.width, H = e.height;
    const int64_t x0 = std::clamp<int64_t>(b.x, 0, W), x1 = std::clamp<int64_t>(int64_t(b.x) + b.z, 0, W);
    const int64_t y0 = std::clamp<int64_t>(b.y, 0, H), y1 = std::clamp<int64_t>(int64_t(b.y) + b.w, 0, H);
    if (x1 <= x0 || y1 <= y0) return VkRect2D{{0, 0}, {0, 0}};
    return VkRect2D{{int32_t(x0), int32_t(H - y1)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

// `r` cut to `area` ({0, 0, 0, 0} when they do not meet).
VkRect2D within(const VkRect2D& r, const VkRect2D& area) {
    const int64_t x0 = std::max<int64_t>(r.offset.x, area.offset.x), y0 = std::max<int64_t>(r.offset.y, area.offset.y);
    const int64_t x1 = std::min<int64_t>(int64_t(r.offset.x) + r.extent.width, int64_t(area.offset.x) + area.extent.width);
    const int64_t y1 = std::min<int64_t>(int64_t(r.offset.y) + r.extent.height, int64_t(area.offset.y) + area.extent.height);
    if (x1 <= x0 || y1 <= y0) return VkRect2D{{0, 0}, {0, 0}};
    return VkRect2D{{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

// The draws with texture units past 0 (GL 1.3 multitexture): each may name its own textures, plus the set of white
// ones a draw with texturing off binds.
size_t unitSetsNeeded(const Scene& scene) {
    bool any = !scene.gl.textureUnits.empty();
    for (const NodeState& b : scene.nodeStates) any = any || (b.textureUnits && !b.textureUnits->empty());
    if (!any) return 0;
    size_t n = 1;
    for (const DrawItem& d : scene.draws) n += drawGlState(scene, d).textureUnits.empty() ? 0 : 1;
    return n;
}

}  // namespace

Renderer::Renderer(const Context& ctx, const Scene& scene) : Renderer(ctx, nullptr, scene) {}

Renderer::Renderer(const Context& ctx, FixedFunctionPipeline& pipelines, const Scene& scene)
    : Renderer(ctx, &pipelines, scene) {}

Renderer::Renderer(const Context& ctx, FixedFunctionPipeline* shared, const Scene& scene)
    : ctx_(ctx), ownPipeline_(shared ? nullptr : std::make_unique<FixedFunctionPipeline>(ctx)),
      pipeline_(shared ? *shared : *ownPipeline_), textures_(ctx, scene.textures, pipeline_.textureSetLayout(), pipeline_.unitsSetLayout(), unitSetsNeeded(scene)) {
    // Geometry: all primitives in one vertex and one index buffer, uploaded once; after them a copy of the
    // vertices of each primitive a draw shows as quads or a polygon in GL_LINE / GL_POINT mode (the vertex stage
    // gives a copy the back colours: fixed_function.vert backFrom).
    size_t vcount = 0, icount = 0;
    for (const Primitive& p : scene.primitives) {
        vcount += p.vertices.size();
        icount += p.indices.size();
    }
    unfilled_.assign(scene.primitives.size(), -1);
    for (const DrawItem& d : scene.draws) {
        if (d.primitive < 0 || size_t(d.primitive) >= scene.primitives.size()) continue;
        const GlState gl = drawGlState(scene, d);
        const bool mixed = gl.polygonMode != gl.backPolygonMode;
        const bool unfilled = gl.polygonMode != PolygonMode::Fill || gl.backPolygonMode != PolygonMode::Fill;
        if (!mixed && !(unfilled && d.primitiveMode != PrimitiveMode::Triangles)) continue;
        const Primitive& p = scene.primitives[size_t(d.primitive)];
        edgeCapacity_ += p.indices.size() * 2;  // at most three edges (six indices) per triangle
        if (unfilled_[size_t(d.primitive)] >= 0) continue;
        unfilled_[size_t(d.primitive)] = int(unfilledSources_.size());
        unfilledSources_.push_back({p.vertices, p.indices, uint32_t(vcount)});
        vcount += p.vertices.size();
    }
    if (edgeCapacity_ > 0) edges_ = createBuffer(ctx, edgeCapacity_ * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    vertices_ = createBuffer(ctx, std::max<size_t>(vcount, 1) * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    indices_ = createBuffer(ctx, std::max<size_t>(icount, 1) * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    auto* vdst = static_cast<Vertex*>(vertices_.mapped);
    auto* idst = static_cast<uint32_t*>(indices_.mapped);
    size_t vo = 0, io = 0;
    for (const Primitive& p : scene.primitives) {
        ranges_.push_back({uint32_t(io), uint32_t(p.indices.size()), int32_t(vo)});
        std::copy(p.vertices.begin(), p.vertices.end(), vdst + vo);
        std::copy(p.indices.begin(), p.indices.end(), idst + io);
        vo += p.vertices.size();
        io += p.indices.size();
    }
    for (const UnfilledSource& u : unfilledSources_) std::copy(u.vertices.begin(), u.vertices.end(), vdst + u.backBase);
    // Texture units past 0: every vertex's TEXCOORD_0 .. 7 sets beside the vertex buffer (binding 1, the same
    // indices), zero where a primitive has no such set; only for a scene that has such units.
    if (textures_.hasUnits()) {
        using Sets = std::array<glm::vec2, kMaxTextureUnits>;
        unitCoords_ = createBuffer(ctx, std::max<size_t>(vcount, 1) * sizeof(Sets), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        auto* sdst = static_cast<Sets*>(unitCoords_.mapped);
        std::fill(sdst, sdst + std::max<size_t>(vcount, 1), Sets{});
        auto fill = [&](const Primitive& p, size_t base) {
            for (size_t n = 0; n < p.texCoordSets.size() && n < size_t(kMaxTextureUnits); ++n)
                for (size_t v = 0; v < p.texCoordSets[n].size() && v < p.vertices.size(); ++v) sdst[base + v][n] = p.texCoordSets[n][v];
        };
        for (size_t i = 0; i < scene.primitives.size(); ++i) fill(scene.primitives[i], size_t(ranges_[i].vertexOffset));
        for (size_t i = 0; i < scene.primitives.size(); ++i)
            if (unfilled_[i] >= 0) fill(scene.primitives[i], unfilledSources_[size_t(unfilled_[i])].backBase);
    }

    // One GpuDraw per draw item, at the device's dynamic-offset alignment, in one buffer seen twice: a uniform
    // block (its values decide no branch) and, for the generic pipeline's key, a storage buffer
    // (shaders/fixed_function.vert).
    if (sizeof(gpu::GpuDraw) > ctx.limits().maxUniformBufferRange)
        throw DeviceError("the device's uniform blocks are smaller than one draw's constants");
    const VkDeviceSize align = std::max<VkDeviceSize>(
        {ctx.limits().minUniformBufferOffsetAlignment, ctx.limits().minStorageBufferOffsetAlignment, 16});
    drawStride_ = (sizeof(gpu::GpuDraw) + align - 1) / align * align;
    drawCapacity_ = scene.draws.size();
    drawData_ = createBuffer(ctx, drawStride_ * std::max<size_t>(drawCapacity_, 1), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

    VkDevice dev = ctx.device();
    const VkDescriptorPoolSize sizes[2] = {{.type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, .descriptorCount = 1},
                                           {.type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, .descriptorCount = 1}};
    VkDescriptorPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                   .maxSets = 1,
                                   .poolSizeCount = 2,
                                   .pPoolSizes = sizes};
    pool_ = createUnique<UniqueDescriptorPool>(dev, vkCreateDescriptorPool, pci, "vkCreateDescriptorPool");
    VkDescriptorSetLayout dsl = pipeline_.setLayout();
    VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                   .descriptorPool = pool_,
                                   .descriptorSetCount = 1,
                                   .pSetLayouts = &dsl};
    check(vkAllocateDescriptorSets(dev, &ai, &set_), "vkAllocateDescriptorSets");
    VkDescriptorBufferInfo bi{.buffer = drawData_.buffer, .offset = 0, .range = sizeof(gpu::GpuDraw)};
    const VkWriteDescriptorSet w[2] = {{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                        .dstSet = set_,
                                        .dstBinding = 0,
                                        .descriptorCount = 1,
                                        .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                                        .pBufferInfo = &bi},
                                       {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                        .dstSet = set_,
                                        .dstBinding = 1,
                                        .descriptorCount = 1,
                                        .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC,
                                        .pBufferInfo = &bi}};
    vkUpdateDescriptorSets(dev, 2, w, 0, nullptr);
}

void Renderer::record(VkCommandBuffer cmd, const RenderTarget& t, const FramePlan& plan, const glm::vec4& bg) {
    const Stopwatch clock;
    double pipelineUs = 0;
    if (plan.draws.size() > drawCapacity_ || plan.constants.size() != plan.draws.size())
        throw DeviceError("internal: Renderer::record got a plan of another scene");
    // Upload: nothing when the plan wrote into this renderer's buffer; else its blocks, copied.
    if (plan.constants.base != drawData_.mapped) {
        auto* base = static_cast<uint8_t*>(drawData_.mapped);
        for (size_t i = 0; i < plan.constants.size(); ++i)
            std::memcpy(base + i * drawStride_, &plan.constants[i], sizeof(gpu::GpuDraw));
    } else if (plan.constants.stride != drawStride_) {
        throw DeviceError("internal: a plan written into the per-draw buffer at another stride");
    }

    const VkRect2D area = drawnArea(t);  // every scissor and clear below is cut to it
    imageBarrier(cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    // The depth buffer and, where the format has one, the 8-bit stencil buffer (GL_STENCIL_TEST), both cleared
    // at the frame's start (depth 1, stencil 0: the scene's start).
    const bool stencil = hasStencil(t.depthFormat);
    const VkImageLayout depthLayout =
        stencil ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    imageBarrier(cmd, t.depth, depthAspects(t.depthFormat), 1, VK_IMAGE_LAYOUT_UNDEFINED, depthLayout,
            VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, 0,
            VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

    VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = t.colorView,
                                    .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.color = {{bg.r, bg.g, bg.b, bg.a}}}};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = t.depthView,
                                    .imageLayout = depthLayout,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    // kept where the rendering ends and resumes around a framebuffer copy
                                    .storeOp = plan.copies ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                    .clearValue = {.depthStencil = {1.0f, 0}}};
    VkRenderingInfo ri{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                       .renderArea = area,
                       .layerCount = 1,
                       .colorAttachmentCount = 1,
                       .pColorAttachments = &color,
                       .pDepthAttachment = &depth,
                       .pStencilAttachment = stencil ? &depth : nullptr};
    if (statistics_ != VK_NULL_HANDLE) {
        vkCmdResetQueryPool(cmd, statistics_, 0, 1);
        vkCmdBeginQuery(cmd, statistics_, 0, 0);
    }
    const size_t pipelinesBefore = pipeline_.size();
    if (prepare_ && !plan.draws.empty()) {
        const Stopwatch creation;
        pipeline_.prepare(drawKeys(plan, t));
        pipelineUs += creation.elapsedUs();
    }
    vkCmdBeginRendering(cmd, &ri);
    if (!plan.draws.empty()) {
        // glShadeModel may differ per draw (a material's LAMPA_fixed_function 1.1 shadeModel), glTF BLEND
        // draws blend, and each draw's vertex key specialises the vertex stage: the pipeline is bound again
        // only when one of these differs from the previous draw's (the draw order stays the plan's).
        const Stopwatch creation;  // a new variant compiles its shaders: not part of a frame's CPU cost
        PipelineKey key = withDrawState(
            PipelineKey{.shader = plan.shader, .colorFormat = t.colorFormat, .depthFormat = t.depthFormat},
            plan.draws.front(), plan.draws.front().polygonMode);
        VertexKey planned = plan.draws.front().vertex;  // the last draw's key as planned, before the budget
        key.vertex = pipeline_.vertexKeyFor(planned);
        VkPipeline bound = pipeline_.get(key);
        pipelineUs += creation.elapsedUs();
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound);
        pipeline_.setDrawState(cmd, key);
        // The first draw's viewport (set again below wherever a draw's differs).
        VkViewport vp = glViewport(plan.draws.front().viewport, t.extent, plan.draws.front().depthRange);
        VkRect2D scissor = area;
        vkCmdSetViewport(cmd, 0, 1, &vp);
        std::array<float, 4> raster = viewportTransform(vp);  // fixed_function.vert Raster
        vkCmdPushConstants(cmd, pipeline_.layout(), kPushStages, 0, sizeof raster, raster.data());
        vkCmdPushConstants(cmd, pipeline_.layout(), kPushStages, kBackFromOffset, sizeof kNoBackFrom, &kNoBackFrom);
        size_t edgesUsed = 0;
        std::vector<uint32_t> edgeIndices;
        std::vector<glm::vec4> clip;
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        VkDeviceSize zero = 0;
        VkBuffer vb = vertices_.buffer;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
        if (plan.shader.units) {
            if (!unitCoords_.buffer) throw DeviceError("internal: a plan with texture units past 0 for a scene without them");
            VkBuffer ub = unitCoords_.buffer;
            vkCmdBindVertexBuffers(cmd, 1, 1, &ub, &zero);
        }
        vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        for (size_t i = 0; i < plan.draws.size(); ++i) {
            const PlannedDraw& d = plan.draws[i];
            const PrimitiveRange& r = ranges_.at(size_t(d.primitive));
            bool rebind = false;
            if (!(d.vertex == planned)) {
                planned = d.vertex;
                const VertexKey v = pipeline_.vertexKeyFor(planned);
                if (!(v == key.vertex)) {
                    key.vertex = v;
                    rebind = true;
                }
            }
            const PipelineKey want = withDrawState(key, d, d.polygonMode);
            if (!(want == key) || rebind) {
                key = want;
                const Stopwatch more;
                const VkPipeline p = pipeline_.get(key);
                pipelineUs += more.elapsedUs();
                if (p != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = p);
                pipeline_.setDrawState(cmd, key);
            }
            // glViewport and glDepthRange (GL 2.1 section 2.11.1) as the dynamic viewport: with depth clip
            // control's [-1, 1] lavapipe hands llvmpipe the same scale (f - n) / 2 and translate (n + f) / 2 GL's
            // does.
            const VkViewport viewport = glViewport(d.viewport, t.extent, d.depthRange);
            if (std::memcmp(&viewport, &vp, sizeof vp) != 0) {
                vp = viewport;
                vkCmdSetViewport(cmd, 0, 1, &vp);
                const std::array<float, 4> r = viewportTransform(vp);
                if (r != raster) {
                    raster = r;
                    vkCmdPushConstants(cmd, pipeline_.layout(), kPushStages, 0, sizeof raster, raster.data());
                }
            }
            // GL_SCISSOR_TEST (GL 2.1 section 4.1.2) as the dynamic scissor: the framebuffer without the test.
            const VkRect2D box = within(d.scissor.enabled ? windowRect(d.scissor.box, t.extent) : VkRect2D{{0, 0}, t.extent}, area);
            if (std::memcmp(&box, &scissor, sizeof box) != 0) {
                scissor = box;
                vkCmdSetScissor(cmd, 0, 1, &scissor);
            }
            vkCmdSetCullMode(cmd, toVk(d.cull));
            vkCmdSetFrontFace(cmd, toVk(d.frontFace));
            vkCmdSetLineWidth(cmd, ctx_.wideLines() ? d.line.width : 1.0f);  // glLineWidth, clamped (draw_rules.cpp)
            // GL 2.1 section 3.5.5, glPolygonOffset(factor, units): Vulkan's slope factor and constant factor,
            // the same equation (lavapipe hands both to llvmpipe's offset code as GL's offset_scale/_units).
            // Set where it changes (dynamic state must be set before the frame's first draw).
            if (i == 0 || d.polygonOffset != plan.draws[i - 1].polygonOffset) {
                vkCmdSetDepthBiasEnable(cmd, d.polygonOffset.any() ? VK_TRUE : VK_FALSE);
                vkCmdSetDepthBias(cmd, d.polygonOffset.units, 0.0f, d.polygonOffset.factor);
            }
            if (!d.copies.empty()) {
                // glCopyTexSubImage2D before this draw and its clear (1.2 node "copies"): the rendering resumes
                // after the copies with every buffer as it was (bound pipeline and dynamic state are the command
                // buffer's and stay).
                vkCmdEndRendering(cmd);
                copyToTextures(cmd, t, d.copies);
                VkRenderingAttachmentInfo loadColor = color, loadDepth = depth;
                loadColor.loadOp = loadDepth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                VkRenderingInfo resume = ri;
                resume.pColorAttachments = &loadColor;
                resume.pDepthAttachment = &loadDepth;
                resume.pStencilAttachment = stencil ? &loadDepth : nullptr;
                vkCmdBeginRendering(cmd, &resume);
            }
            const VkRect2D clearBox = within(d.clear && d.clear->scissor ? windowRect(*d.clear->scissor, t.extent)
                                                                          : VkRect2D{{0, 0}, t.extent}, area);
            if (d.clear && clearBox.extent.width > 0) {
                // glClear before this draw, after its dynamic state is set (GL 2.1 section 4.2.3: within the
                // scissor box when the test is on; an empty box clears nothing): lavapipe clears with the packing
                // llvmpipe's glClear uses (util_pack_color), as the frame's first clear. Vulkan's clears ignore
                // write masks: a buffer cleared under glColorMask or a partial glStencilMask is the masked
                // clear's quad instead (clear_pipeline.cpp).
                const ClearState& c = *d.clear;
                const bool quadColor = c.color && c.colorMask != kAllChannels;
                const bool quadStencil = c.stencil && stencil && c.stencilMask != 0xFFu;
                VkClearAttachment att[2];
                uint32_t n = 0;
                if (c.color && !quadColor) {
                    att[n++] = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .colorAttachment = 0,
                                .clearValue = {.color = {{c.color->r, c.color->g, c.color->b, c.color->a}}}};
                }
                const bool clearStencil = c.stencil && stencil && !quadStencil;
                if (c.depth || clearStencil) {
                    const VkImageAspectFlags aspects = (c.depth ? VK_IMAGE_ASPECT_DEPTH_BIT : 0u) |
                                                       (clearStencil ? VK_IMAGE_ASPECT_STENCIL_BIT : 0u);
                    att[n++] = {.aspectMask = aspects,
                                .clearValue = {.depthStencil = {c.depth.value_or(1.0f), uint32_t(c.stencil.value_or(0))}}};
                }
                const VkClearRect rect{.rect = clearBox, .baseArrayLayer = 0, .layerCount = 1};
                if (n > 0) vkCmdClearAttachments(cmd, n, att, 1, &rect);
                if (quadColor || quadStencil) {
                    const ClearKey ck{.colorMask = quadColor ? c.colorMask : ColorMask{},
                                      .stencilMask = quadStencil ? c.stencilMask : 0u,
                                      .stencil = uint32_t(c.stencil.value_or(0)),
                                      .colorFormat = t.colorFormat,
                                      .depthFormat = t.depthFormat};
                    const Stopwatch more;
                    VkPipeline clearPipeline = pipeline_.clear(ck);
                    pipelineUs += more.elapsedUs();
                    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clearPipeline);
                    const glm::vec4 colour = c.color.value_or(glm::vec4(0.0f));
                    vkCmdPushConstants(cmd, pipeline_.layout(), kPushStages, kClearColorOffset,
                                       sizeof colour, &colour);
                    vkCmdSetScissor(cmd, 0, 1, &clearBox);
                    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
                    vkCmdSetDepthBiasEnable(cmd, VK_FALSE);
                    // glClear ignores the viewport (GL 2.1 section 4.2.3): the quad covers the whole target.
                    const VkViewport whole = glViewport(std::nullopt, t.extent, DepthRange{});
                    vkCmdSetViewport(cmd, 0, 1, &whole);
                    vkCmdDraw(cmd, 3, 1, 0, 0);
                    // The draw's own pipeline and dynamic state again.
                    vkCmdSetViewport(cmd, 0, 1, &vp);
                    vkCmdSetScissor(cmd, 0, 1, &scissor);
                    vkCmdSetCullMode(cmd, toVk(d.cull));
                    vkCmdSetDepthBiasEnable(cmd, d.polygonOffset.any() ? VK_TRUE : VK_FALSE);
                    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound);
                    pipeline_.setDrawState(cmd, key);  // the clear's pipeline held its own
                }
            }
            const uint32_t offset = uint32_t(i * drawStride_);
            const uint32_t offsets[2] = {offset, offset};  // the uniform and the storage view of block i
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout(), 0, 1, &set_, 2, offsets);
            // GL_MODULATE with the material's base colour texture; untextured draws get the 1x1 white one.
            const VkDescriptorSet tex = textures_.set(d.texture);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout(), 1, 1, &tex, 0, nullptr);
            if (plan.shader.units) {  // units 1 .. 7: their textures, white where a unit is off
                const VkDescriptorSet units = textures_.unitsSet(d.unitTextures);
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout(), 2, 1, &units, 0, nullptr);
            }
            const bool mixed = d.polygonMode != d.backPolygonMode;
            const bool unfilled = d.polygonMode != PolygonMode::Fill || d.backPolygonMode != PolygonMode::Fill;
            const int source = mixed || (unfilled && d.primitiveMode != PrimitiveMode::Triangles) ? unfilled_.at(size_t(d.primitive)) : -1;
            if (source < 0) {
                vkCmdDrawIndexed(cmd, r.indexCount, 1, r.firstIndex, r.vertexOffset, 0);
                continue;
            }
            // Quads or a polygon in GL_LINE / GL_POINT mode, or faces in two modes (glPolygonMode(GL_FRONT, ...)
            // and (GL_BACK, ...) without culling): this frame's indices from the clip positions the vertex stage
            // computes (scene/lighting_breakdown.h clipPosition), indexed from the vertex buffer's start, in
            // runs of consecutive triangles of one mode, each drawn in GL's order with that mode's pipeline and
            // offset: a filled run or a run of triangles as Vulkan's polygon mode draws them, or a quads or
            // polygon run's edges or points (unfilledIndices), a back face's into the copy whose vertices get the
            // back colours.
            const UnfilledSource& u = unfilledSources_[size_t(source)];
            clip.resize(u.vertices.size());
            for (size_t v = 0; v < u.vertices.size(); ++v) clip[v] = clipPosition(plan.constants[i], u.vertices[v]);
            const WindowMapping window{raster[0], raster[1], raster[2], raster[3]};
            const bool ccw = d.frontFace == FrontFace::CCW;
            const size_t triangles = u.triangles.size() / 3;
            size_t first = 0;
            int face = 1;
            while (first < triangles) {
                // The run: the faces of `face`'s mode from `first` on (a zero-area triangle, which no mode draws,
                // joins the run it is in).
                size_t end = first;
                if (mixed) {
                    for (; end < triangles; ++end) {
                        const int f = triangleFace(clip, u.triangles, end, window, ccw);
                        if (end == first && f != 0) face = f;
                        else if (f != 0 && f != face) break;
                    }
                } else {
                    end = triangles;
                }
                const PolygonMode mode = face > 0 ? d.polygonMode : d.backPolygonMode;
                edgeIndices.clear();
                const bool edgesOfQuads = mode != PolygonMode::Fill && d.primitiveMode != PrimitiveMode::Triangles;
                if (edgesOfQuads) {
                    unfilledIndices(edgeIndices, clip, u.triangles, d.primitiveMode, mode == PolygonMode::Line, window,
                                    d.cull == CullMode::Front || d.cull == CullMode::FrontAndBack,
                                    d.cull == CullMode::Back || d.cull == CullMode::FrontAndBack, ccw, uint32_t(r.vertexOffset),
                                    u.backBase, first, end - first);
                } else {
                    for (size_t k = 3 * first; k < 3 * end; ++k) edgeIndices.push_back(uint32_t(r.vertexOffset) + u.triangles[k]);
                }
                first = end;
                if (edgeIndices.empty()) continue;
                if (edgesUsed + edgeIndices.size() > edgeCapacity_)
                    throw DeviceError("internal: more edge indices than the renderer reserved");
                std::copy(edgeIndices.begin(), edgeIndices.end(), static_cast<uint32_t*>(edges_.mapped) + edgesUsed);
                const PipelineKey runKey = withDrawState(key, d, mode);
                if (!(runKey == key)) {
                    key = runKey;
                    const Stopwatch more;
                    const VkPipeline p = pipeline_.get(key);
                    pipelineUs += more.elapsedUs();
                    if (p != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = p);
                    pipeline_.setDrawState(cmd, key);
                }
                if (mixed) vkCmdSetDepthBiasEnable(cmd, d.polygonOffset.enabledFor(mode) ? VK_TRUE : VK_FALSE);
                const int32_t backFrom = edgesOfQuads ? int32_t(u.backBase) : kNoBackFrom;
                vkCmdPushConstants(cmd, pipeline_.layout(), kPushStages, kBackFromOffset, sizeof backFrom, &backFrom);
                vkCmdBindIndexBuffer(cmd, edges_.buffer, 0, VK_INDEX_TYPE_UINT32);
                vkCmdDrawIndexed(cmd, uint32_t(edgeIndices.size()), 1, uint32_t(edgesUsed), 0, 0);
                edgesUsed += edgeIndices.size();
            }
            vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
            vkCmdPushConstants(cmd, pipeline_.layout(), kPushStages, kBackFromOffset, sizeof kNoBackFrom, &kNoBackFrom);
            if (mixed) vkCmdSetDepthBiasEnable(cmd, d.polygonOffset.any() ? VK_TRUE : VK_FALSE);
        }
    }
    vkCmdEndRendering(cmd);
    if (statistics_ != VK_NULL_HANDLE) vkCmdEndQuery(cmd, statistics_, 0);

    if (t.finalLayout != VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL) {
        const bool transfer = t.finalLayout == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        const bool host = t.finalLayout == VK_IMAGE_LAYOUT_GENERAL;
        imageBarrier(cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, t.finalLayout,
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                transfer ? VK_PIPELINE_STAGE_2_COPY_BIT : host ? VK_PIPELINE_STAGE_2_HOST_BIT : VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT,
                transfer ? VK_ACCESS_2_TRANSFER_READ_BIT : host ? VK_ACCESS_2_HOST_READ_BIT : 0);
    }
    lastRecordUs_ = clock.elapsedUs() - pipelineUs;
    lastPipelineUs_ = pipelineUs;
    prepare_ = pipeline_.size() != pipelinesBefore;
}

std::vector<PipelineKey> Renderer::drawKeys(const FramePlan& plan, const RenderTarget& t) {
    std::vector<PipelineKey> keys;
    keys.reserve(plan.draws.size());
    PipelineKey base{.shader = plan.shader, .colorFormat = t.colorFormat, .depthFormat = t.depthFormat};
    for (const PlannedDraw& d : plan.draws) {
        base.vertex = pipeline_.vertexKeyFor(d.vertex);  // in draw order, as the loop asks: the same budget
        keys.push_back(withDrawState(base, d, d.polygonMode));
    }
    return keys;
}

// GL 2.1 section 3.8.2 glCopyTexSubImage2D: each box of the colour buffer (window pixels from the lower left) into
// level 0 of its texture at the offset, row for row (texture row 0 is the box's lowest row, the image's rows run
// top down: the blit flips them), the part of the box inside the framebuffer (GL leaves the rest undefined: its
// texels are kept). A blit of equal sizes with the nearest filter moves each 8-bit value unchanged (and from
// B8G8R8A8 to R8G8B8A8 by channel); the texture's view reads it through its base format (textures.cpp).
void Renderer::copyToTextures(VkCommandBuffer cmd, const RenderTarget& t, const std::vector<TextureCopy>& copies) {
    imageBarrier(cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    const int64_t w = t.extent.width, h = t.extent.height;
    for (const TextureCopy& c : copies) {
        const int64_t x0 = std::max<int64_t>(c.box.x, 0), y0 = std::max<int64_t>(c.box.y, 0);
        const int64_t x1 = std::min<int64_t>(int64_t(c.box.x) + c.box.z, w), y1 = std::min<int64_t>(int64_t(c.box.y) + c.box.w, h);
        const VkExtent2D size = textures_.extent(c.texture);
        const int64_t tx = c.offset.x + (x0 - c.box.x), ty = c.offset.y + (y0 - c.box.y);
        if (x1 <= x0 || y1 <= y0 || tx + (x1 - x0) > int64_t(size.width) || ty + (y1 - y0) > int64_t(size.height)) continue;
        const VkImage image = textures_.image(c.texture);
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkImageBlit blit{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                         .srcOffsets = {{int32_t(x0), int32_t(h - y0), 0}, {int32_t(x1), int32_t(h - y1), 1}},
                         .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                         .dstOffsets = {{int32_t(tx), int32_t(ty), 0}, {int32_t(tx + (x1 - x0)), int32_t(ty + (y1 - y0)), 1}}};
        vkCmdBlitImage(cmd, t.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                       &blit, VK_FILTER_NEAREST);
        imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    imageBarrier(cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

}  // namespace lampa::vk
