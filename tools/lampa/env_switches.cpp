#include "lampa/env_switches.h"

#include <cstdlib>
#include <string_view>

namespace lampa::cli {

bool validationFromEnvironment() {
    const char* v = std::getenv("LAMPA_VALIDATION");
    return v && std::string_view(v) == "1";
}

bool timingFromEnvironment() { return std::getenv("LAMPA_TIMING") != nullptr; }

bool x11DisplayFromEnvironment() {
    const char* display = std::getenv("DISPLAY");
    return display && *display;
}

bool anyDisplayFromEnvironment() { return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY"); }

vk::ContextOptions contextOptionsFromEnvironment() {
    return vk::ContextOptions{.validation = validationFromEnvironment(), .timing = timingFromEnvironment()};
}

}  // namespace lampa::cli
