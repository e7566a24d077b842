#include "viewer/scene_area.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lampa::viewer {

VkRect2D uncoveredBox(VkExtent2D e, const std::vector<glm::vec4>& opaque) {
    constexpr double kFar = std::numeric_limits<double>::infinity();
    const double W = e.width, H = e.height;
    double bx0 = 0, by0 = 0, bx1 = W, by1 = H;
    struct Cover {
        double x0, y0, x1, y1;
    };
    std::vector<Cover> covers;
    for (const glm::vec4& r : opaque) {
        Cover c{r.x <= 0 ? -kFar : std::ceil(r.x) + 1, r.y <= 0 ? -kFar : std::ceil(r.y) + 1,
                r.z >= W ? kFar : std::floor(r.z) - 1, r.w >= H ? kFar : std::floor(r.w) - 1};
        if (c.x1 > c.x0 && c.y1 > c.y0) covers.push_back(c);
    }
    for (bool cut = true; cut;) {
        cut = false;
        for (const Cover& c : covers) {
            if (c.y0 <= by0 && c.y1 >= by1) {  // spans the box's height: cut its columns from either side
                if (c.x0 <= bx0 && c.x1 > bx0) bx0 = std::min(c.x1, bx1), cut = true;
                if (c.x1 >= bx1 && c.x0 < bx1) bx1 = std::max(c.x0, bx0), cut = true;
            }
            if (c.x0 <= bx0 && c.x1 >= bx1) {  // spans its width: cut its rows
                if (c.y0 <= by0 && c.y1 > by0) by0 = std::min(c.y1, by1), cut = true;
                if (c.y1 >= by1 && c.y0 < by1) by1 = std::max(c.y0, by0), cut = true;
            }
            if (bx1 <= bx0 || by1 <= by0) break;
        }
        if (bx1 <= bx0 || by1 <= by0) break;
    }
    // Everything covered: one pixel (nothing of the scene shows, but a frame has a render area).
    const int32_t x0 = int32_t(std::clamp(bx0, 0.0, W - 1)), y0 = int32_t(std::clamp(by0, 0.0, H - 1));
    const int32_t x1 = std::max(x0 + 1, int32_t(std::clamp(bx1, 0.0, W)));
    const int32_t y1 = std::max(y0 + 1, int32_t(std::clamp(by1, 0.0, H)));
    return VkRect2D{{x0, y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

}  // namespace lampa::viewer
