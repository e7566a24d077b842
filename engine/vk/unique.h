// Move-only owners of Vulkan handles, destroyed on scope exit: Unique<> for device children, UniqueRoot<>
// for the instance and the device themselves, UniqueMessenger for the debug messenger (an extension
// function). createUnique() is the one place of the create-then-wrap pattern (vkCreateX, check, own).
#pragma once

#include <utility>

#include <vulkan/vulkan.h>

#include "vk/check.h"

namespace lampa::vk {

template <typename T, void (*Destroy)(VkDevice, T, const VkAllocationCallbacks*)>
class Unique {
public:
    using Handle = T;
    Unique() = default;
    Unique(VkDevice device, T handle) : device_(device), handle_(handle) {}
    ~Unique() { reset(); }
    Unique(Unique&& o) noexcept : device_(o.device_), handle_(std::exchange(o.handle_, T(VK_NULL_HANDLE))) {}
    Unique& operator=(Unique&& o) noexcept {
        if (this != &o) {
            reset();
            device_ = o.device_;
            handle_ = std::exchange(o.handle_, T(VK_NULL_HANDLE));
        }
        return *this;
    }
    Unique(const Unique&) = delete;
    Unique& operator=(const Unique&) = delete;

    T get() const { return handle_; }
    operator T() const { return handle_; }  // NOLINT: handles are passed to the C API everywhere
    void reset() {
        if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
        handle_ = VK_NULL_HANDLE;
    }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    T handle_ = VK_NULL_HANDLE;
};

// VkInstance and VkDevice: destroyed with the allocation callbacks they were created with.
template <typename T, void (*Destroy)(T, const VkAllocationCallbacks*)>
class UniqueRoot {
public:
    UniqueRoot() = default;
    UniqueRoot(T handle, const VkAllocationCallbacks* allocator) : handle_(handle), allocator_(allocator) {}
    ~UniqueRoot() { reset(); }
    UniqueRoot(UniqueRoot&& o) noexcept
        : handle_(std::exchange(o.handle_, T(VK_NULL_HANDLE))), allocator_(o.allocator_) {}
    UniqueRoot& operator=(UniqueRoot&& o) noexcept {
        if (this != &o) {
            reset();
            handle_ = std::exchange(o.handle_, T(VK_NULL_HANDLE));
            allocator_ = o.allocator_;
        }
        return *this;
    }
    UniqueRoot(const UniqueRoot&) = delete;
    UniqueRoot& operator=(const UniqueRoot&) = delete;

    T get() const { return handle_; }
    operator T() const { return handle_; }  // NOLINT
    void reset() {
        if (handle_ != VK_NULL_HANDLE) Destroy(handle_, allocator_);
        handle_ = VK_NULL_HANDLE;
    }

private:
    T handle_ = VK_NULL_HANDLE;
    const VkAllocationCallbacks* allocator_ = nullptr;
};

using UniqueInstance = UniqueRoot<VkInstance, vkDestroyInstance>;
using UniqueDevice = UniqueRoot<VkDevice, vkDestroyDevice>;

// VK_EXT_debug_utils' messenger (its destroy function is looked up through the instance).
class UniqueMessenger {
public:
    UniqueMessenger() = default;
    UniqueMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger, const VkAllocationCallbacks* allocator)
        : instance_(instance), handle_(messenger), allocator_(allocator) {}
    ~UniqueMessenger() { reset(); }
    UniqueMessenger(UniqueMessenger&& o) noexcept
        : instance_(o.instance_), handle_(std::exchange(o.handle_, VK_NULL_HANDLE)), allocator_(o.allocator_) {}
    UniqueMessenger& operator=(UniqueMessenger&& o) noexcept {
        if (this != &o) {
            reset();
            instance_ = o.instance_;
            handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
            allocator_ = o.allocator_;
        }
        return *this;
    }
    UniqueMessenger(const UniqueMessenger&) = delete;
    UniqueMessenger& operator=(const UniqueMessenger&) = delete;
    void reset() {
        if (handle_ == VK_NULL_HANDLE) return;
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, handle_, allocator_);
        handle_ = VK_NULL_HANDLE;
    }

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT handle_ = VK_NULL_HANDLE;
    const VkAllocationCallbacks* allocator_ = nullptr;
};

using UniqueBuffer = Unique<VkBuffer, vkDestroyBuffer>;
using UniqueMemory = Unique<VkDeviceMemory, vkFreeMemory>;
using UniqueImage = Unique<VkImage, vkDestroyImage>;
using UniqueImageView = Unique<VkImageView, vkDestroyImageView>;
using UniqueShaderModule = Unique<VkShaderModule, vkDestroyShaderModule>;
using UniquePipeline = Unique<VkPipeline, vkDestroyPipeline>;
using UniquePipelineLayout = Unique<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipelineCache = Unique<VkPipelineCache, vkDestroyPipelineCache>;
using UniqueDescriptorSetLayout = Unique<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueDescriptorPool = Unique<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniqueCommandPool = Unique<VkCommandPool, vkDestroyCommandPool>;
using UniqueFence = Unique<VkFence, vkDestroyFence>;
using UniqueSemaphore = Unique<VkSemaphore, vkDestroySemaphore>;
using UniqueRenderPass = Unique<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = Unique<VkFramebuffer, vkDestroyFramebuffer>;
using UniqueSampler = Unique<VkSampler, vkDestroySampler>;
using UniqueQueryPool = Unique<VkQueryPool, vkDestroyQueryPool>;

// The create-then-wrap pattern: createUnique<UniqueFence>(dev, vkCreateFence, info, "vkCreateFence (frame)").
// Throws DeviceError naming `what` when the call fails; nothing is owned then.
template <typename U, typename Info>
U createUnique(VkDevice device,
               VkResult (*create)(VkDevice, const Info*, const VkAllocationCallbacks*, typename U::Handle*),
               const Info& info, const char* what) {
    typename U::Handle handle = VK_NULL_HANDLE;
    check(create(device, &info, nullptr, &handle), what);
    return U(device, handle);
}

}  // namespace lampa::vk
