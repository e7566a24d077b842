// What a renderer needs to know about one frame besides the scene and the view: the image size and the
// clear colour. Both renderers take this one type (vk::HeadlessRenderer and reference::ReferenceRenderer);
// the reference's clip convention is its own argument, since only the reference has a choice of it.
#pragma once

#include <glm/glm.hpp>

namespace lampa {

struct FrameSettings {
    int width = 1280, height = 720;    // pixels; `lampa render`'s default size
    glm::vec4 background{0, 0, 0, 1};  // glClearColor / VkClearColorValue, RGBA in [0,1]
};

}  // namespace lampa
