// The scene's textures on the GPU: one VkImage (R8G8B8A8_UNORM, never sRGB) per Scene::texture with every
// CPU-built mip level uploaded, one VkSampler per texture's sampler state, one descriptor set (set 1,
// binding 0, combined image sampler) each, plus a 1x1 white texture for untextured draws (the fragment
// shader multiplies by it: x * 1.0 is exact, so one shader path serves both).
#pragma once

#include <array>
#include <map>
#include <vector>

#include "scene/scene.h"
#include "vk/buffer.h"
#include "vk/commands.h"

namespace lampa::vk {

// The textures of texture units 1 .. 7 of a draw (GL 1.3 multitexture): Scene::textures indices, -1 the white one.
using UnitTextures = std::array<int, kMaxTextureUnits - 1>;

class TextureSet {
public:
    // unitsLayout: set 2's (kMaxTextureUnits - 1 combined image samplers); unitSets: the most distinct UnitTextures
    // unitsSet is asked for (0: the scene has no unit past 0).
    TextureSet(const Context& ctx, const std::vector<Texture>& textures, VkDescriptorSetLayout layout,
               VkDescriptorSetLayout unitsLayout, size_t unitSets);
    // The set for Scene::textures[index]; index -1 gives the white texture.
    VkDescriptorSet set(int index) const { return sets_[size_t(index + 1)]; }
    // Set 2 for units 1 .. 7 sampling `textures`, written on first use.
    VkDescriptorSet unitsSet(const UnitTextures& textures);
    bool hasUnits() const { return unitSetCapacity_ > 0; }  // the scene has texture units past 0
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
    VkDescriptorSetLayout unitsLayout_ = VK_NULL_HANDLE;
    size_t unitSetCapacity_ = 0;
    UniqueDescriptorPool unitsPool_;
    std::map<UnitTextures, VkDescriptorSet> unitSets_;  // looked up per draw per frame
};

}  // namespace lampa::vk
