// The scene's textures on the GPU: one VkImage (R8G8B8A8_UNORM, never sRGB) per Scene::texture with every
// CPU-built mip level uploaded, one VkSampler per texture's sampler state, one descriptor set (set 1,
// binding 0, combined image sampler) each, plus a 1x1 white texture for untextured draws (the fragment
// shader multiplies by it: x * 1.0 is exact, so one shader path serves both).
#pragma once

#include <vector>

#include "scene/scene.h"
#include "vk/buffer.h"
#include "vk/commands.h"

namespace lampa::vk {

class TextureSet {
public:
    TextureSet(const Context& ctx, const std::vector<Texture>& textures, VkDescriptorSetLayout layout);
    // The set for Scene::textures[index]; index -1 gives the white texture.
    VkDescriptorSet set(int index) const { return sets_[size_t(index + 1)]; }
    // Scene::textures[index]'s image and its level 0's size (a framebuffer copy's destination, renderer.cpp).
    VkImage image(int index) const { return textures_.at(size_t(index + 1)).image.image; }
    VkExtent2D extent(int index) const { return textures_.at(size_t(index + 1)).image.extent; }

private:
    struct GpuTexture {
        Image2D image;  // every mip level, viewed whole
        UniqueSampler sampler;
    };
    GpuTexture upload(const Texture& t);

    const Context& ctx_;
    Commands commands_;  // the uploads: one submit and wait each
    std::vector<GpuTexture> textures_;  // [0] white, then the scene's
    UniqueDescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;
};

}  // namespace lampa::vk
