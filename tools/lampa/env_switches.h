// The switches the lampa CLI reads from the environment for the libraries: LAMPA_VALIDATION=1 (the Khronos
// validation layer, any message an error), LAMPA_TIMING (CPU timings on stderr) and whether a display is
// named (DISPLAY, WAYLAND_DISPLAY). The libraries never read them; each subcommand passes them down as
// values. (The limits' variables: lampa/load_limits_env.h.)
#pragma once

#include "vk/headless_renderer.h"

namespace lampa::cli {

bool validationFromEnvironment();  // LAMPA_VALIDATION is exactly "1"
bool timingFromEnvironment();      // LAMPA_TIMING is set, to any value
// Both, for a HeadlessRenderer (its other options left at their defaults).
vk::ContextOptions contextOptionsFromEnvironment();
bool x11DisplayFromEnvironment();  // DISPLAY is set and not empty (compare's trace mode: else xvfb-run)
bool anyDisplayFromEnvironment();  // DISPLAY or WAYLAND_DISPLAY is set (the viewer's hint when no window opens)

}  // namespace lampa::cli
