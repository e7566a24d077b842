// Screenshot file names. The pixels come from engine/vk/offscreen.h (exactly as `lampa render` draws them)
// and are saved as PNG beside the full state as JSON (engine/scene/state_json.h), so `lampa render --state`
// reproduces them.
#pragma once

#include <string>

#include "image/image.h"

namespace lampa::viewer {

// "<stem>.png" + "<stem>.json" from a PNG path (shot.png -> shot.json).
std::string statePathFor(const std::string& pngPath);

// A fresh name in `dir`: lampa-<scene stem>-0001.png, -0002.png, ... (the first that does not exist).
// `suffix` after the number: "-ui" for the window as shown (lampa-room-0001-ui.png).
std::string nextScreenshotPath(const std::string& dir, const std::string& scenePath, const std::string& suffix = "");

}  // namespace lampa::viewer
