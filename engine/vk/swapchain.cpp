#include "vk/swapchain.h"

#include <algorithm>

#include "vk/check.h"

namespace lampa::vk {
namespace {

// GL writes colour values as they are (no sRGB encoding), so the window must not encode either.
VkSurfaceFormatKHR pickFormat(VkPhysicalDevice physical, VkSurfaceKHR surface) {
    uint32_t n = 0;
    check(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, nullptr), "vkGetPhysicalDeviceSurfaceFormatsKHR");
    std::vector<VkSurfaceFormatKHR> formats(n);
    check(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, formats.data()), "vkGetPhysicalDeviceSurfaceFormatsKHR");
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    throw DeviceError("the window surface offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM format");
}

}  // namespace

Swapchain::Swapchain(const Context& ctx, VkSurfaceKHR surface) : ctx_(ctx), surface_(surface) {
    VkBool32 supported = VK_FALSE;
    check(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice(), ctx.queueFamily(), surface, &supported),
          "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!supported) throw DeviceError(ctx.info().deviceName + ": the graphics queue cannot present to this window");
    format_ = pickFormat(ctx.physicalDevice(), surface);
}

Swapchain::~Swapchain() {
    if (ctx_.device()) vkDeviceWaitIdle(ctx_.device());
    destroyImages();
    if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
}

void Swapchain::destroyImages() {
    views_.clear();
    renderFinished_.clear();
    images_.clear();
}

bool Swapchain::recreate(VkExtent2D size) {
    VkDevice dev = ctx_.device();
    check(vkDeviceWaitIdle(dev), "vkDeviceWaitIdle");
    destroyImages();
    ++generation_;
    needsRecreate_ = false;

    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice(), surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    // The surface decides the size when it states one; otherwise the framebuffer size, clamped.
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {
        extent.width = std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (size.width == 0 || size.height == 0 || extent.width == 0 || extent.height == 0) {
        if (swapchain_) vkDestroySwapchainKHR(dev, swapchain_, nullptr);
        swapchain_ = VK_NULL_HANDLE;
        extent_ = {};
        return false;
    }
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT))
        throw DeviceError("the window surface cannot be a colour attachment");

    minImageCount_ = std::max(2u, caps.minImageCount);
    uint32_t count = std::max(minImageCount_, caps.minImageCount + 1);
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
    VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    transferSource_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    if (transferSource_) usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    transferDestination_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
    if (transferDestination_) usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if (!(caps.supportedCompositeAlpha & alpha)) alpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;

    const VkSwapchainKHR old = swapchain_;
    VkSwapchainCreateInfoKHR sci{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                                 .surface = surface_,
                                 .minImageCount = count,
                                 .imageFormat = format_.format,
                                 .imageColorSpace = format_.colorSpace,
                                 .imageExtent = extent,
                                 .imageArrayLayers = 1,
                                 .imageUsage = usage,
                                 .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                 .preTransform = caps.currentTransform,
                                 .compositeAlpha = alpha,
                                 .presentMode = VK_PRESENT_MODE_FIFO_KHR,  // always supported; no tearing
                                 .clipped = VK_TRUE,
                                 .oldSwapchain = old};
    VkSwapchainKHR created = VK_NULL_HANDLE;
    const VkResult r = vkCreateSwapchainKHR(dev, &sci, nullptr, &created);
    if (old) vkDestroySwapchainKHR(dev, old, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    check(r, "vkCreateSwapchainKHR");
    swapchain_ = created;
    extent_ = extent;

    uint32_t n = 0;
    check(vkGetSwapchainImagesKHR(dev, swapchain_, &n, nullptr), "vkGetSwapchainImagesKHR");
    images_.resize(n);
    check(vkGetSwapchainImagesKHR(dev, swapchain_, &n, images_.data()), "vkGetSwapchainImagesKHR");
    for (VkImage image : images_) {
        VkImageViewCreateInfo vci{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                  .image = image,
                                  .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                  .format = format_.format,
                                  .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        views_.push_back(createUnique<UniqueImageView>(dev, vkCreateImageView, vci, "vkCreateImageView (swapchain)"));
        renderFinished_.push_back(createUnique<UniqueSemaphore>(
            dev, vkCreateSemaphore, VkSemaphoreCreateInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO},
            "vkCreateSemaphore (render finished)"));
    }
    return true;
}

std::optional<uint32_t> Swapchain::acquire(VkSemaphore acquired) {
    if (!swapchain_) return std::nullopt;
    uint32_t index = 0;
    const VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        needsRecreate_ = true;
        return std::nullopt;
    }
    if (r == VK_SUBOPTIMAL_KHR) needsRecreate_ = true;
    else check(r, "vkAcquireNextImageKHR");
    return index;
}

void Swapchain::present(uint32_t index) {
    VkSemaphore wait = renderFinished_[index];
    VkPresentInfoKHR pi{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                        .waitSemaphoreCount = 1,
                        .pWaitSemaphores = &wait,
                        .swapchainCount = 1,
                        .pSwapchains = &swapchain_,
                        .pImageIndices = &index};
    const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) needsRecreate_ = true;
    else check(r, "vkQueuePresentKHR");
}

}  // namespace lampa::vk
