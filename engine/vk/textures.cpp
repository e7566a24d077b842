#include "vk/textures.h"

#include <cstring>

#include "vk/barrier.h"
#include "vk/check.h"

namespace lampa::vk {
namespace {

VkSamplerAddressMode toVk(TexWrap w) {
    switch (w) {
        case TexWrap::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        case TexWrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case TexWrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        // GL_CLAMP: the coordinate clamped to [0, 1] by the fragment stage (fixed_function.frag TEX_CLAMP), then
        // the border blended in as GL's linear filter does at s = 0 and 1 (gl/texture.h clampProblem).
        case TexWrap::Clamp: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        case TexWrap::ClampToBorder: break;  // never in a Texture
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter toVk(TexFilter f) { return f == TexFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

// A copy target's view (Texture::copyTarget): its texels are the framebuffer's RGBA, read through the base
// format as GL 2.1 table 3.15 takes RGBA into it and section 3.8.13 expands it back (ALPHA (1, 1, 1, A),
// LUMINANCE (R, R, R, 1), LUMINANCE_ALPHA (R, R, R, A), INTENSITY (R, R, R, R), RGB (R, G, B, 1)). Filtering is per
// component, so the swizzle after it equals the texture GL holds.
VkComponentMapping baseFormatSwizzle(InternalFormat f) {
    constexpr VkComponentSwizzle R = VK_COMPONENT_SWIZZLE_R, G = VK_COMPONENT_SWIZZLE_G, B = VK_COMPONENT_SWIZZLE_B,
                                 A = VK_COMPONENT_SWIZZLE_A, one = VK_COMPONENT_SWIZZLE_ONE;
    switch (f) {
        case InternalFormat::Alpha: return {one, one, one, A};
        case InternalFormat::Luminance: return {R, R, R, one};
        case InternalFormat::LuminanceAlpha: return {R, R, R, A};
        case InternalFormat::Intensity: return {R, R, R, R};
        case InternalFormat::Rgb: return {R, G, B, one};
        default: return {R, G, B, A};
    }
}

Texture whiteTexture() {
    Texture t;
    t.name = "white";
    t.sampler.mipmapped = false;
    t.sampler.min = t.sampler.mag = TexFilter::Nearest;
    t.levels.push_back(TexLevel{1, 1, {255, 255, 255, 255}});
    return t;
}


}  // namespace

TextureSet::TextureSet(const Context& ctx, const std::vector<Texture>& textures, VkDescriptorSetLayout layout,
                       VkDescriptorSetLayout unitsLayout, size_t unitSets)
    : ctx_(ctx), commands_(ctx, "textures"), unitsLayout_(unitsLayout), unitSetCapacity_(unitSets) {
    VkDevice dev = ctx.device();
    textures_.push_back(upload(whiteTexture()));
    for (const Texture& t : textures) textures_.push_back(upload(t));

    const uint32_t n = uint32_t(textures_.size());
    VkDescriptorPoolSize size{.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, .descriptorCount = n};
    VkDescriptorPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                   .maxSets = n,
                                   .poolSizeCount = 1,
                                   .pPoolSizes = &size};
    pool_ = createUnique<UniqueDescriptorPool>(dev, vkCreateDescriptorPool, pci, "vkCreateDescriptorPool (textures)");
    std::vector<VkDescriptorSetLayout> layouts(n, layout);
    sets_.resize(n);
    VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                   .descriptorPool = pool_,
                                   .descriptorSetCount = n,
                                   .pSetLayouts = layouts.data()};
    check(vkAllocateDescriptorSets(dev, &ai, sets_.data()), "vkAllocateDescriptorSets (textures)");
    for (uint32_t i = 0; i < n; ++i) {
        VkDescriptorImageInfo ii{.sampler = textures_[i].sampler,
                                 .imageView = textures_[i].image.view,
                                 .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = sets_[i],
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                               .pImageInfo = &ii};
        vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
    }
}

VkDescriptorSet TextureSet::unitsSet(const UnitTextures& textures) {
    if (const auto it = unitSets_.find(textures); it != unitSets_.end()) return it->second;
    if (unitSets_.size() >= unitSetCapacity_) throw DeviceError("internal: more texture-unit sets than the scene has draws");
    VkDevice dev = ctx_.device();
    if (!unitsPool_) {
        const uint32_t n = uint32_t(unitSetCapacity_);
        VkDescriptorPoolSize size{.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, .descriptorCount = n * uint32_t(textures.size())};
        VkDescriptorPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                       .maxSets = n,
                                       .poolSizeCount = 1,
                                       .pPoolSizes = &size};
        unitsPool_ = createUnique<UniqueDescriptorPool>(dev, vkCreateDescriptorPool, pci, "vkCreateDescriptorPool (texture units)");
    }
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkDescriptorSetAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                   .descriptorPool = unitsPool_,
                                   .descriptorSetCount = 1,
                                   .pSetLayouts = &unitsLayout_};
    check(vkAllocateDescriptorSets(dev, &ai, &set), "vkAllocateDescriptorSets (texture units)");
    std::array<VkDescriptorImageInfo, kMaxTextureUnits - 1> ii{};
    for (size_t u = 0; u < ii.size(); ++u) {
        const GpuTexture& t = textures_.at(size_t(textures[u] + 1));
        ii[u] = {.sampler = t.sampler, .imageView = t.image.view, .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    }
    VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                           .dstSet = set,
                           .dstBinding = 0,
                           .descriptorCount = uint32_t(ii.size()),
                           .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                           .pImageInfo = ii.data()};
    vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
    unitSets_.emplace(textures, set);
    return set;
}

TextureSet::GpuTexture TextureSet::upload(const Texture& t) {
    VkDevice dev = ctx_.device();
    const uint32_t levels = uint32_t(t.levels.size());
    if (levels == 0) throw DeviceError("texture " + t.name + " has no levels");
    GpuTexture g;
    g.image = createImage(ctx_, {t.levels[0].width, t.levels[0].height}, VK_FORMAT_R8G8B8A8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT, levels,
                          t.copyTarget ? baseFormatSwizzle(t.baseFormat) : VkComponentMapping{});
    VkImage img = g.image.image;

    // Staging: every level, tightly packed, one after the other.
    VkDeviceSize total = 0;
    for (const TexLevel& l : t.levels) total += l.pixels.size();
    Buffer staging = createBuffer(ctx_, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize offset = 0;
    for (uint32_t i = 0; i < levels; ++i) {
        const TexLevel& l = t.levels[i];
        std::memcpy(static_cast<uint8_t*>(staging.mapped) + offset, l.pixels.data(), l.pixels.size());
        copies.push_back(VkBufferImageCopy{.bufferOffset = offset,
                                           .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, 1},
                                           .imageExtent = {l.width, l.height, 1}});
        offset += l.pixels.size();
    }
    commands_.runOnce([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, img, VK_IMAGE_ASPECT_COLOR_BIT, levels, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, 0,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        vkCmdCopyBufferToImage(cmd, staging.buffer, img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(copies.size()),
                               copies.data());
        imageBarrier(cmd, img, VK_IMAGE_ASPECT_COLOR_BIT, levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });

    const TexSampler& s = t.sampler;
    VkSamplerCreateInfo sci{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                            .magFilter = toVk(s.mag),
                            .minFilter = toVk(s.min),
                            .mipmapMode = s.mipmapped && s.mip == TexFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                                                    : VK_SAMPLER_MIPMAP_MODE_NEAREST,
                            .addressModeU = toVk(s.wrapS),
                            .addressModeV = toVk(s.wrapT),
                            .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                            .mipLodBias = samplerLodBias(s),  // GL_TEXTURE_LOD_BIAS as Mesa hands it on
                            // GL_TEXTURE_MAX_ANISOTROPY_EXT: llvmpipe filters anisotropically, and so does lavapipe
                            .anisotropyEnable = s.maxAnisotropy > 1 ? VK_TRUE : VK_FALSE,
                            .maxAnisotropy = s.maxAnisotropy > 1 ? s.maxAnisotropy : 1.0f,
                            .compareEnable = VK_FALSE,
                            // GL_TEXTURE_MIN_LOD / MAX_LOD as Mesa's state tracker hands them to llvmpipe
                            // (st_convert_sampler: the minimum at least 0). GL's default maximum clamps nothing:
                            // the level count then, not 0 for a single level, since Vulkan picks mag or min from
                            // the clamped lod and maxLod 0 would always magnify (measured: non-mipmapped textures
                            // with min != mag differed until this was levels).
                            .minLod = std::max(s.minLod, 0.0f),  // the loader refuses a maximum below it
                            .maxLod = s.maxLod >= 1000 ? float(levels) : s.maxLod,
                            // GL_CLAMP's border: GL's default (0, 0, 0, 0) in the base format (RGB and LUMINANCE
                            // have no alpha: 1), as the texels are stored (gl/texture.h Texture).
                            .borderColor = hasAlpha(t.baseFormat) ? VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK
                                                                  : VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK,
                            .unnormalizedCoordinates = VK_FALSE};
    g.sampler = createUnique<UniqueSampler>(dev, vkCreateSampler, sci, "vkCreateSampler");
    return g;
}

}  // namespace lampa::vk
