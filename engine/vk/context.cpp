#include "vk/context.h"

#include <cstdio>
#include <cstring>

#include "scene/frame_timing.h"
#include "vk/check.h"

namespace lampa::vk {
namespace {

bool hasExtension(const std::vector<VkExtensionProperties>& list, const char* name) {
    for (const auto& e : list)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

bool layerAvailable(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

// An optional device feature behind an extension: when the device has both, the extension is enabled and
// `features` (with `member` set) is chained for vkCreateDevice.
template <typename Features>
bool enableFeature(VkPhysicalDevice physical, const std::vector<VkExtensionProperties>& available, const char* extension,
                   Features& features, VkBool32 Features::*member, std::vector<const char*>& extensions, void*& chain) {
    if (!hasExtension(available, extension)) return false;
    Features query{.sType = features.sType};
    VkPhysicalDeviceFeatures2 f2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &query};
    vkGetPhysicalDeviceFeatures2(physical, &f2);
    if (!(query.*member)) return false;
    extensions.push_back(extension);
    features.*member = VK_TRUE;
    features.pNext = chain;
    chain = &features;
    return true;
}

std::string versionString(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* user) {
    auto* self = static_cast<Context*>(user);
    self->messages_.fetch_add(1);
    std::fprintf(stderr, "lampa: vulkan validation (%s): %s\n",
                 (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning",
                 data && data->pMessage ? data->pMessage : "");
    return VK_FALSE;
}

namespace {

// ContextCreateInfo::failAfter: the failure a test injects after `done`.
void failAfter(const ContextCreateInfo& ci, ContextStep done) {
    if (ci.failAfter == done) throw DeviceError("injected failure (ContextCreateInfo::failAfter)");
}

}  // namespace

Context::Context(const ContextCreateInfo& ci) {
    const Stopwatch clock;
    const bool validation = ci.validation;  // the library reads no environment: callers decide
    validating_ = validation;
    const char* kLayer = "VK_LAYER_KHRONOS_validation";
    if (validation && !layerAvailable(kLayer))
        throw DeviceError("Vulkan validation requested but VK_LAYER_KHRONOS_validation is not installed "
                          "(apt-get install vulkan-validationlayers)");

    std::vector<const char*> exts = ci.instanceExtensions;
    if (validation) exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

    VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                          .pApplicationName = "lampa",
                          .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
                          .pEngineName = "lampa",
                          .apiVersion = VK_API_VERSION_1_3};
    VkDebugUtilsMessengerCreateInfoEXT dbg{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = &Context::onMessage,
        .pUserData = this};
    VkInstanceCreateInfo ici{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                             .pNext = validation ? &dbg : nullptr,
                             .pApplicationInfo = &app,
                             .enabledLayerCount = validation ? 1u : 0u,
                             .ppEnabledLayerNames = &kLayer,
                             .enabledExtensionCount = uint32_t(exts.size()),
                             .ppEnabledExtensionNames = exts.data()};
    VkInstance instance = VK_NULL_HANDLE;
    const VkResult r = vkCreateInstance(&ici, ci.allocator, &instance);
    if (r != VK_SUCCESS)
        throw DeviceError(std::string("no Vulkan 1.3 driver (vkCreateInstance: ") + resultName(r) +
                          "); install mesa-vulkan-drivers for lavapipe");
    // From here on every handle has its owner: a throw below destroys them in reverse order.
    instance_ = UniqueInstance(instance, ci.allocator);
    startup_.instanceUs = clock.elapsedUs();
    failAfter(ci, ContextStep::Instance);
    if (validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        if (create) {
            VkDebugUtilsMessengerEXT m = VK_NULL_HANDLE;
            check(create(instance, &dbg, ci.allocator, &m), "vkCreateDebugUtilsMessengerEXT");
            messenger_ = UniqueMessenger(instance, m, ci.allocator);
        }
    }
    failAfter(ci, ContextStep::Messenger);
    pickPhysicalDevice();
    failAfter(ci, ContextStep::PhysicalDevice);
    createDevice(ci);
    startup_.deviceUs = clock.elapsedUs() - startup_.instanceUs;
    failAfter(ci, ContextStep::Device);
}

void Context::pickPhysicalDevice() {
    uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance_.get(), &n, nullptr);
    std::vector<VkPhysicalDevice> devices(n);
    vkEnumeratePhysicalDevices(instance_.get(), &n, devices.data());
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        uint32_t qn = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, nullptr);
        std::vector<VkQueueFamilyProperties> qs(qn);
        vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, qs.data());
        for (uint32_t q = 0; q < qn; ++q) {
            if (qs[q].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
                physical_ = d;
                queueFamily_ = q;
                break;
            }
        }
        if (physical_) break;
    }
    if (!physical_) throw DeviceError("no Vulkan 1.3 device with a graphics queue (lavapipe: mesa-vulkan-drivers)");

    VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
    vkGetPhysicalDeviceProperties2(physical_, &props);
    limits_ = props.properties.limits;
    info_.deviceName = props.properties.deviceName;
    info_.driverName = driver.driverName;
    info_.driverInfo = driver.driverInfo;
    info_.apiVersion = versionString(props.properties.apiVersion);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

}

void Context::createDevice(const ContextCreateInfo& ci) {
    uint32_t en = 0;
    vkEnumerateDeviceExtensionProperties(physical_, nullptr, &en, nullptr);
    std::vector<VkExtensionProperties> available(en);
    vkEnumerateDeviceExtensionProperties(physical_, nullptr, &en, available.data());

    std::vector<const char*> deviceExts;
    VkPhysicalDeviceProvokingVertexFeaturesEXT provoking{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROVOKING_VERTEX_FEATURES_EXT};
    VkPhysicalDeviceDepthClipControlFeaturesEXT clip{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    VkPhysicalDeviceLineRasterizationFeaturesEXT line{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT};
    VkPhysicalDeviceVulkan13Features f13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    void* chain = nullptr;
    // GL's provoking vertex is the last vertex (flat shading, and the clipper's vertex order).
    provokingLast_ = enableFeature(physical_, available, VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME, provoking,
                                   &VkPhysicalDeviceProvokingVertexFeaturesEXT::provokingVertexLast, deviceExts, chain);
    // GL's depth range: z in [-1,1] mapped by the viewport, as OSMesa does.
    depthClipControl_ = enableFeature(physical_, available, VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME, clip,
                                      &VkPhysicalDeviceDepthClipControlFeaturesEXT::depthClipControl, deviceExts, chain);
    // GL's aliased lines, stippled or not (GL 2.1 section 3.4): Bresenham lines (engine/vk/pipeline.cpp).
    bresenhamLines_ = enableFeature(physical_, available, VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME, line,
                                    &VkPhysicalDeviceLineRasterizationFeaturesEXT::bresenhamLines, deviceExts, chain);
    if (bresenhamLines_) {
        VkPhysicalDeviceLineRasterizationFeaturesEXT query{.sType = line.sType};
        VkPhysicalDeviceFeatures2 f2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &query};
        vkGetPhysicalDeviceFeatures2(physical_, &f2);
        line.stippledBresenhamLines = query.stippledBresenhamLines;
        // GL_LINE_SMOOTH: lavapipe's smooth lines are llvmpipe's antialiased GL lines (pipeline.cpp).
        smoothLines_ = query.smoothLines && query.stippledSmoothLines;
        line.smoothLines = line.stippledSmoothLines = smoothLines_ ? VK_TRUE : VK_FALSE;
    }
    // Blending, the write mask and the logic op as dynamic state (pipeline.h FixedFunctionPipeline): the
    // draws of a frame that differ only in them share a pipeline (lavapipe compiles each pipeline's shaders
    // anew: ~10 ms each, measured), as GL's programs change that state between draws.
    VkPhysicalDeviceExtendedDynamicState3FeaturesEXT eds3{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTENDED_DYNAMIC_STATE_3_FEATURES_EXT};
    VkPhysicalDeviceExtendedDynamicState2FeaturesEXT eds2{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTENDED_DYNAMIC_STATE_2_FEATURES_EXT};
    bool dynamicOutput = false;
    if (ci.dynamicOutput && hasExtension(available, VK_EXT_EXTENDED_DYNAMIC_STATE_3_EXTENSION_NAME) &&
        hasExtension(available, VK_EXT_EXTENDED_DYNAMIC_STATE_2_EXTENSION_NAME)) {
        VkPhysicalDeviceExtendedDynamicState3FeaturesEXT q3{.sType = eds3.sType};
        VkPhysicalDeviceExtendedDynamicState2FeaturesEXT q2{.sType = eds2.sType, .pNext = &q3};
        VkPhysicalDeviceFeatures2 f2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &q2};
        vkGetPhysicalDeviceFeatures2(physical_, &f2);
        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physical_, &supported);
        dynamicOutput = q3.extendedDynamicState3ColorBlendEnable && q3.extendedDynamicState3ColorBlendEquation &&
                        q3.extendedDynamicState3ColorWriteMask && q3.extendedDynamicState3LogicOpEnable &&
                        q2.extendedDynamicState2LogicOp && supported.logicOp;
    }
    if (dynamicOutput) {
        eds3.extendedDynamicState3ColorBlendEnable = eds3.extendedDynamicState3ColorBlendEquation = VK_TRUE;
        eds3.extendedDynamicState3ColorWriteMask = eds3.extendedDynamicState3LogicOpEnable = VK_TRUE;
        eds2.extendedDynamicState2LogicOp = VK_TRUE;
        eds3.pNext = chain;
        eds2.pNext = &eds3;
        chain = &eds2;
        deviceExts.push_back(VK_EXT_EXTENDED_DYNAMIC_STATE_3_EXTENSION_NAME);
        deviceExts.push_back(VK_EXT_EXTENDED_DYNAMIC_STATE_2_EXTENSION_NAME);
    }
    if (ci.swapchain) {
        if (!hasExtension(available, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
            throw DeviceError(info_.deviceName + " cannot present (no VK_KHR_swapchain)");
        deviceExts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    f13.pNext = chain;

    VkPhysicalDeviceFeatures core{};
    {
        // glLineWidth and glPointSize beyond 1 (GL 2.1 sections 3.3, 3.4).
        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physical_, &supported);
        core.wideLines = supported.wideLines;
        core.largePoints = supported.largePoints;
        wideLines_ = supported.wideLines;
        core.logicOp = supported.logicOp;  // GL_COLOR_LOGIC_OP (pipeline.cpp)
        logicOp_ = supported.logicOp;
        core.fillModeNonSolid = supported.fillModeNonSolid;  // glPolygonMode GL_LINE
        fillModeNonSolid_ = supported.fillModeNonSolid;
        core.shaderClipDistance = supported.shaderClipDistance;  // user clip planes (fixed_function.vert)
        core.samplerAnisotropy = supported.samplerAnisotropy;    // GL_TEXTURE_MAX_ANISOTROPY_EXT (textures.cpp)
        // llvmpipe's fused multiply-adds (shaders/mesa_fma.glsl: in double), which every fragment stage holds.
        if (!supported.shaderFloat64) throw DeviceError(info_.deviceName + " has no shaderFloat64 (shaders/mesa_fma.glsl)");
        core.shaderFloat64 = VK_TRUE;
    }
    if (ci.pipelineStatistics) {  // only lampa bench asks: counting vertex-shader invocations
        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physical_, &supported);
        pipelineStatistics_ = core.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
    }

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                .queueFamilyIndex = queueFamily_,
                                .queueCount = 1,
                                .pQueuePriorities = &priority};
    VkDeviceCreateInfo dci{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                           .pNext = &f13,
                           .queueCreateInfoCount = 1,
                           .pQueueCreateInfos = &qci,
                           .enabledExtensionCount = uint32_t(deviceExts.size()),
                           .ppEnabledExtensionNames = deviceExts.data(),
                           .pEnabledFeatures = &core};
    VkDevice device = VK_NULL_HANDLE;
    check(vkCreateDevice(physical_, &dci, ci.allocator, &device), "vkCreateDevice");
    device_ = UniqueDevice(device, ci.allocator);
    vkGetDeviceQueue(device, queueFamily_, 0, &queue_);
    if (dynamicOutput) {
        auto fn = [&](const char* name) { return vkGetDeviceProcAddr(device, name); };
        DynamicOutput d;
        d.setBlendEnable = reinterpret_cast<PFN_vkCmdSetColorBlendEnableEXT>(fn("vkCmdSetColorBlendEnableEXT"));
        d.setBlendEquation = reinterpret_cast<PFN_vkCmdSetColorBlendEquationEXT>(fn("vkCmdSetColorBlendEquationEXT"));
        d.setWriteMask = reinterpret_cast<PFN_vkCmdSetColorWriteMaskEXT>(fn("vkCmdSetColorWriteMaskEXT"));
        d.setLogicOpEnable = reinterpret_cast<PFN_vkCmdSetLogicOpEnableEXT>(fn("vkCmdSetLogicOpEnableEXT"));
        d.setLogicOp = reinterpret_cast<PFN_vkCmdSetLogicOpEXT>(fn("vkCmdSetLogicOpEXT"));
        if (d.setBlendEnable && d.setBlendEquation && d.setWriteMask && d.setLogicOpEnable && d.setLogicOp) dynamicOutput_ = d;
    }
}

Context::~Context() {
    if (device_.get()) vkDeviceWaitIdle(device_.get());  // then the members go: device, messenger, instance
}

std::optional<uint32_t> Context::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required) return i;
    return std::nullopt;
}

uint32_t Context::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    if (const std::optional<uint32_t> i = findMemoryType(typeBits, required)) return *i;
    throw DeviceError("no Vulkan memory type with the required properties");
}

}  // namespace lampa::vk
