// Where the viewer's scene can be seen: the smallest rectangle of the framebuffer outside which every pixel is
// under an opaque panel, so that the scene is drawn (and copied to the window) only there (issue 24 item 1).
#pragma once

#include <vector>

#include <glm/vec4.hpp>
#include <vulkan/vulkan.h>

namespace lampa::viewer {

// `opaque`: rectangles (x0, y0, x1, y1, in framebuffer pixels, x1 and y1 exclusive) whose every pixel the panels
// paint opaquely. Strips along the box's edges that one rectangle covers wholly are cut off, until none is; a
// rectangle loses one pixel on each side that is inside the framebuffer (its position is a float), and an edge at
// or beyond the framebuffer's edge covers everything beyond. Never empty: at least one pixel.
VkRect2D uncoveredBox(VkExtent2D extent, const std::vector<glm::vec4>& opaque);

}  // namespace lampa::viewer
