// VkResult -> exception with context (Debian 12 has no vk_enum_string_helper.h).
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "io/error.h"

namespace lampa::vk {

const char* resultName(VkResult r);

inline void check(VkResult r, const char* what) {
    if (r != VK_SUCCESS) throw DeviceError(std::string(what) + " failed: " + resultName(r));
}

}  // namespace lampa::vk
