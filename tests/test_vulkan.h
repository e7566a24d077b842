// The test harness's Vulkan switches. tests/CMakeLists.txt runs every test with LAMPA_VALIDATION=1; the
// library reads no environment (docs/architecture.md), so the in-process tests that start a Vulkan context
// without asking for validation themselves read it here and pass it down, as tools/lampa does for the CLI.
#pragma once

#include <cstdlib>
#include <string_view>

#include "vk/context.h"
#include "vk/headless_renderer.h"

namespace lampa::test {

// LAMPA_VALIDATION is exactly "1" (the CLI's rule: tools/lampa/env_switches.cpp).
inline bool validationFromEnvironment() {
    const char* v = std::getenv("LAMPA_VALIDATION");
    return v && std::string_view(v) == "1";
}

// A HeadlessRenderer's options with the harness's validation.
inline vk::ContextOptions contextOptions() { return vk::ContextOptions{.validation = validationFromEnvironment()}; }

}  // namespace lampa::test
