// A node's triangles as the split of GL quads or of a GL polygon (LAMPA_fixed_function 1.2 node
// "primitiveMode"), the way Mesa 22.3's draw module splits them when their edges are drawn
// (draw_decompose_tmp.h with GL's last provoking vertex): quad (a, b, c, d) as (a, b, d), (b, c, d); polygon
// (v0 .. vn-1) as (v[i+1], v[i+2], v0). The one place of that shape and of what GL draws of it in GL_LINE and
// GL_POINT mode: the loader checks it, the reference renderer rebuilds the GL primitive from it, the Vulkan
// renderer draws the edges unfilledIndices lists.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/gl_enums.h"

namespace lampa {

// Why `indices` (a triangle list) is not `mode`'s split; nullopt when it is (TRIANGLES: always).
std::optional<std::string> splitProblem(const std::vector<uint32_t>& indices, PrimitiveMode mode);
// The GL primitive's vertex order of a split that splitProblem accepts: quads (a, b, c, d) in turn, or the
// polygon's v0 .. vn-1; TRIANGLES: the indices as they are.
std::vector<uint32_t> unsplitIndices(const std::vector<uint32_t>& indices, PrimitiveMode mode);

// The window mapping of a draw (the viewport transform the rasteriser applies: window = ndc * scale + translate,
// rows from the top as in Mesa's draw module for a GL window and in lampa's Vulkan viewport).
struct WindowMapping {
    float scaleX = 1, scaleY = 1, translateX = 0, translateY = 0;
};
// What a draw of `mode`'s split (QUADS or POLYGON) shows in glPolygonMode GL_LINE (`lines`) or GL_POINT, as
// Mesa 22.3's draw module makes it (draw_pipe_cull.c, draw_pipe_twoside.c, draw_pipe_unfilled.c): per
// triangle in order, dropped when its window determinant is zero or its face is culled (`cullFront`,
// `cullBack`; `frontCcw`: glFrontFace(GL_CCW)), else its flagged edges (the split's own: not a quad's b-d, not
// a fan's inner ones) as index pairs in the order (v2 v0), (v0 v1), (v1 v2), or the first vertex of each as a
// point index. `clip` holds the vertices' clip positions as the vertex stage computes them; an index is
// `base + i`, or `backBase + i` for a back face's vertex (its back colours: the renderer's copies), appended to
// `out`.
void unfilledIndices(std::vector<uint32_t>& out, const std::vector<glm::vec4>& clip, const std::vector<uint32_t>& triangles,
                     PrimitiveMode mode, bool lines, const WindowMapping& window, bool cullFront, bool cullBack,
                     bool frontCcw, uint32_t base, uint32_t backBase, size_t first = 0, size_t count = SIZE_MAX);
// Triangle t's face as the draw module decides it (draw_pipe_cull.c): +1 front, -1 back, 0 none (a zero or
// not-a-number window determinant: GL draws nothing of it in GL_LINE / GL_POINT mode, nor filled).
int triangleFace(const std::vector<glm::vec4>& clip, const std::vector<uint32_t>& triangles, size_t t,
                 const WindowMapping& window, bool frontCcw);

}  // namespace lampa
