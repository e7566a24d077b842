// The masked clear's pipeline: glClear under glColorMask or a partial glStencilMask (GL 2.1 section 4.2.3:
// the clear honours the write masks). Vulkan's clears write every channel and bit, so lampa draws such a clear
// as Mesa's state tracker does for llvmpipe (st_cb_clear.c clear_with_quad): a quad of the clear colour with
// the colour mask as the write mask, and for the stencil buffer the ALWAYS function, REPLACE with the clear
// value and the stencil mask as the write mask; depth is neither tested nor written.
#include <cstdint>

#include "vk/buffer.h"
#include "vk/pipeline.h"

// The embedded SPIR-V (shaders/CMakeLists.txt), after <cstdint>: the generated headers include nothing.
#include "clear_frag.h"
#include "clear_vert.h"

namespace lampa::vk {

VkPipeline FixedFunctionPipeline::clear(const ClearKey& key) {
    for (const ClearEntry& e : clears_)
        if (e.key == key) return e.pipeline;
    VkDevice dev = ctx_.device();
    UniqueShaderModule vert = makeModule(dev, spirv_clear_vert, sizeof spirv_clear_vert);
    UniqueShaderModule frag = makeModule(dev, spirv_clear_frag, sizeof spirv_clear_frag);
    const VkPipelineShaderStageCreateInfo stages[2] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT, .module = vert, .pName = "main"},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_FRAGMENT_BIT, .module = frag, .pName = "main"}};
    const VkPipelineVertexInputStateCreateInfo vi{.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    const VkPipelineInputAssemblyStateCreateInfo ia{.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
                                                    .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    const VkPipelineViewportStateCreateInfo vp{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                               .viewportCount = 1,
                                               .scissorCount = 1};
    const VkPipelineRasterizationStateCreateInfo rs{.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
                                                    .polygonMode = VK_POLYGON_MODE_FILL,
                                                    .cullMode = VK_CULL_MODE_NONE,
                                                    .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
                                                    .lineWidth = 1.0f};
    const VkPipelineMultisampleStateCreateInfo ms{.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
                                                  .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    const bool stencil = key.stencilMask != 0 && hasStencil(key.depthFormat);
    const VkStencilOpState face{.failOp = VK_STENCIL_OP_KEEP,
                                .passOp = VK_STENCIL_OP_REPLACE,
                                .depthFailOp = VK_STENCIL_OP_REPLACE,
                                .compareOp = VK_COMPARE_OP_ALWAYS,
                                .compareMask = 0xFFu,
                                .writeMask = key.stencilMask,
                                .reference = key.stencil};
    const VkPipelineDepthStencilStateCreateInfo ds{.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
                                                   .depthTestEnable = VK_FALSE,
                                                   .depthWriteEnable = VK_FALSE,
                                                   .depthCompareOp = VK_COMPARE_OP_ALWAYS,
                                                   .stencilTestEnable = stencil ? VK_TRUE : VK_FALSE,
                                                   .front = face,
                                                   .back = face};
    const VkPipelineColorBlendAttachmentState blend{.blendEnable = VK_FALSE, .colorWriteMask = colorWriteMask(key.colorMask)};
    const VkPipelineColorBlendStateCreateInfo cb{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                 .attachmentCount = 1,
                                                 .pAttachments = &blend};
    const VkPipeline p = createPipeline(dev,
                                        {.stageCount = 2,
                                         .pStages = stages,
                                         .pVertexInputState = &vi,
                                         .pInputAssemblyState = &ia,
                                         .pViewportState = &vp,
                                         .pRasterizationState = &rs,
                                         .pMultisampleState = &ms,
                                         .pDepthStencilState = &ds,
                                         .pColorBlendState = &cb,
                                         .layout = layout_},
                                        std::vector<VkDynamicState>(kDynamicStates.begin(), kDynamicStates.end()),
                                        key.colorFormat, key.depthFormat, "vkCreateGraphicsPipelines (clear)");
    clears_.push_back({key, UniquePipeline(dev, p)});
    return p;
}

}  // namespace lampa::vk
