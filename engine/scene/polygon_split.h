// A node's triangles as the split of GL quads or of a GL polygon (LAMPA_fixed_function 1.2 node
// "primitiveMode"), the way Mesa 22.3's draw module splits them when their edges are drawn
// (draw_decompose_tmp.h with GL's last provoking vertex): quad (a, b, c, d) as (a, b, d), (b, c, d); polygon
// (v0 .. vn-1) as (v[i+1], v[i+2], v0). The one place of that shape: the loader checks it, the reference
// renderer rebuilds the GL primitive from it, the geometry stage (shaders/unfilled.geom) flags its edges.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl_enums.h"

namespace lampa {

// Why `indices` (a triangle list) is not `mode`'s split; nullopt when it is (TRIANGLES: always).
std::optional<std::string> splitProblem(const std::vector<uint32_t>& indices, PrimitiveMode mode);
// The GL primitive's vertex order of a split that splitProblem accepts: quads (a, b, c, d) in turn, or the
// polygon's v0 .. vn-1; TRIANGLES: the indices as they are.
std::vector<uint32_t> unsplitIndices(const std::vector<uint32_t>& indices, PrimitiveMode mode);

}  // namespace lampa
