// The fixed-function graphics pipeline: one layout, one pipeline per PipelineKey (shade model, target
// formats and the per-scene specialisation constants below).
#pragma once

#include "vk/context.h"
#include "vk/unique.h"

namespace lampa::vk {

struct PipelineKey {
    bool flat = false;
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    // Per-scene shader specialisation (constant ids 0..2 in shaders/fixed_function.*): whether any draw is
    // two-sided, any draw is textured, and GL_SEPARATE_SPECULAR_COLOR applies. All true is always correct.
    bool twoSided = true;
    bool textured = true;
    bool separateSpecular = true;
    bool operator==(const PipelineKey&) const = default;
};

class FixedFunctionPipeline {
public:
    explicit FixedFunctionPipeline(const Context& ctx);
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }
    VkDescriptorSetLayout textureSetLayout() const { return textureSetLayout_; }  // set 1: the texture
    // Created on first use; cull mode, front face, viewport and scissor are dynamic state.
    VkPipeline get(const PipelineKey& key);

private:
    const Context& ctx_;
    UniqueDescriptorSetLayout setLayout_;
    UniqueDescriptorSetLayout textureSetLayout_;
    UniquePipelineLayout layout_;
    struct Entry {
        PipelineKey key;
        UniquePipeline pipeline;
    };
    std::vector<Entry> pipelines_;
};

}  // namespace lampa::vk
