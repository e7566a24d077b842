// Instance, physical device, device and graphics queue. The only owner of VkInstance and VkDevice, held
// (with the debug messenger) by move-only members, so a constructor that throws part way destroys what it
// had created, in reverse order, and leaks nothing (tests/test_context_ownership.cpp proves it).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/headless_renderer.h"
#include "vk/unique.h"

namespace lampa::vk {

// The steps of Context's constructor, in order (ContextCreateInfo::failAfter).
enum class ContextStep { None, Instance, Messenger, PhysicalDevice, Device };

struct ContextCreateInfo {
    bool validation = false;                     // the Khronos layer (the CLI and the tests: LAMPA_VALIDATION=1)
    std::vector<const char*> instanceExtensions; // e.g. from glfwGetRequiredInstanceExtensions
    bool swapchain = false;                      // enable VK_KHR_swapchain on the device
    bool pipelineStatistics = false;             // enable pipelineStatisticsQuery (lampa bench --vertex-count)
    bool dynamicOutput = true;                   // blending etc. as dynamic state where the device has it (tests: off)
    // For tests: host allocation callbacks for the instance, messenger and device (a leak counter), and a
    // step after which the constructor throws DeviceError as if the next step had failed.
    const VkAllocationCallbacks* allocator = nullptr;
    ContextStep failAfter = ContextStep::None;
};

class Context {
public:
    explicit Context(const ContextCreateInfo& info);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_.get(); }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_.get(); }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const DeviceInfo& info() const { return info_; }
    const VkPhysicalDeviceLimits& limits() const { return limits_; }
    bool provokingVertexLast() const { return provokingLast_; }
    // Whether pipeline-statistics queries were asked for and the device has them.
    bool pipelineStatistics() const { return pipelineStatistics_; }
    bool depthClipNegativeOneToOne() const { return depthClipControl_; }
    bool bresenhamLines() const { return bresenhamLines_; }  // VK_EXT_line_rasterization's Bresenham mode
    bool wideLines() const { return wideLines_; }
    bool smoothLines() const { return smoothLines_; }  // its smooth mode, stippled too (GL_LINE_SMOOTH)
    bool logicOp() const { return logicOp_; }  // the logicOp feature (GL_COLOR_LOGIC_OP)
    bool fillModeNonSolid() const { return fillModeNonSolid_; }  // glPolygonMode GL_LINE
    // Blending, the colour write mask and the logic op as dynamic state (VK_EXT_extended_dynamic_state3's
    // colour blend enable, equation and write mask and logic op enable, _state2's logic op, with the logicOp
    // feature): null where the device lacks any of them, and the pipelines then hold that state themselves.
    struct DynamicOutput {
        PFN_vkCmdSetColorBlendEnableEXT setBlendEnable = nullptr;
        PFN_vkCmdSetColorBlendEquationEXT setBlendEquation = nullptr;
        PFN_vkCmdSetColorWriteMaskEXT setWriteMask = nullptr;
        PFN_vkCmdSetLogicOpEnableEXT setLogicOpEnable = nullptr;
        PFN_vkCmdSetLogicOpEXT setLogicOp = nullptr;
    };
    const DynamicOutput* dynamicOutput() const { return dynamicOutput_.setLogicOp ? &dynamicOutput_ : nullptr; }

    // A memory type with `required` properties among `typeBits`: nullopt where there is none, or (memoryType)
    // DeviceError.
    std::optional<uint32_t> findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;

    // Validation messages seen (warnings and errors; each is also printed to stderr).
    int validationMessages() const { return messages_.load(); }
    // Whether the validation layer is on (ContextCreateInfo::validation).
    bool validating() const { return validating_; }
    // How long the constructor took: the instance (with the loader and the ICD), then the physical
    // device pick and the device (lampa bench's start-up breakdown).
    struct StartupTimes {
        double instanceUs = 0, deviceUs = 0;
    };
    const StartupTimes& startupTimes() const { return startup_; }

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                    VkDebugUtilsMessageTypeFlagsEXT,
                                                    const VkDebugUtilsMessengerCallbackDataEXT*, void*);

    void pickPhysicalDevice();
    void createDevice(const ContextCreateInfo& info);

    // Destroyed in reverse: the device, then the messenger, then the instance.
    UniqueInstance instance_;
    UniqueMessenger messenger_;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    UniqueDevice device_;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkPhysicalDeviceMemoryProperties memory_{};
    VkPhysicalDeviceLimits limits_{};
    DeviceInfo info_;
    bool provokingLast_ = false;
    bool pipelineStatistics_ = false;
    bool depthClipControl_ = false;
    bool bresenhamLines_ = false;
    bool wideLines_ = false;
    bool smoothLines_ = false;
    bool logicOp_ = false;
    bool fillModeNonSolid_ = false;
    DynamicOutput dynamicOutput_;
    std::atomic<int> messages_{0};
    bool validating_ = false;
    StartupTimes startup_;
};

}  // namespace lampa::vk
