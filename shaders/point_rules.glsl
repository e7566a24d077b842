// Aliased points as GL rasterises them: shared by the vertex stage (point draws) and the geometry stage
// (shaders/unfilled.geom: the vertices of quads and polygons in glPolygonMode GL_POINT). Both declare
// gl_Position and the Raster push constant.

// GL 2.1 section 3.3.1, aliased points, as Mesa 22.3's llvmpipe rasterises them for GL (lp_setup_point.c,
// "legacy" points): the width is glPointSize rounded to a whole number (halves down, at least 1, the draw's
// d.flags.w, scene/fixed_function_constants.cpp) and the square of that width sits on the pixel grid by the
// position's 1/256-pixel framebuffer coordinate: odd widths around the pixel holding it, even widths around the
// nearest pixel corner. lavapipe draws a point as a square around its exact position (quad rasterisation), so
// this moves the position to the centre of GL's square; the square's edges then lie half-way between pixel
// centres and cover exactly GL's pixels. Branch-free on `d` (see DrawBlock).
// GL 2.1 section 2.17: a point is clipped by its vertex alone, where lavapipe clips a wide point by its square
// (drawing the part of a point whose centre lies off the viewport, and points behind the eye). A vertex
// outside the view volume (Mesa's draw_cliptest: w - x < 0 or x + w < 0, the same for y and for z, which
// depth clip control keeps in GL's [-w, w]) goes 50 viewports away instead: nothing drawn, as GL draws
// nothing (measured: xscreensaver cubicgrid's 2.5-pixel points at the edges and behind the eye).
bool clipPoint() {
    const vec4 c = gl_Position;
    if (c.w - c.x < 0.0 || c.x + c.w < 0.0 || c.w - c.y < 0.0 || c.y + c.w < 0.0 || c.w - c.z < 0.0 || c.z + c.w < 0.0) {
        gl_Position = vec4(100.0, 100.0, 0.5, 1.0);
        return true;
    }
    return false;
}

// The point's window position as the draw module computes it (draw_llvm.c generate_viewport: 1 / w kept as the
// position's w, x times it, then a fused multiply-add with the viewport's scale and translation: mesa_fma), in
// the target's rows from the top (y flipped: the negative viewport height, engine/vk/renderer.cpp). Separately
// rounded, one of xscreensaver cubicgrid's 2.5-pixel points landed a pixel off at a 1/256 tie.
vec2 pointWindowPosition(float invW) {
    precise vec2 ndc = gl_Position.xy * invW;
    return vec2(mesa_fma(ndc.x, raster.scale.x, raster.translate.x), mesa_fma(ndc.y, raster.scale.y, raster.translate.y));
}

void glPoint(int width) {
    gl_PointSize = float(width);
    if (clipPoint()) return;
    const float invW = 1.0 / gl_Position.w;
    const vec2 window = pointWindowPosition(invW);
    // No 1/256 y adjustment: with lavapipe's fixed top-left triangle rule lampa breaks every edge tie as Mesa
    // does for an upper-left origin (the vulkan-convention reference, docs/exactness.md); a GL window's
    // bottom-left rule moves a point whose framebuffer y is a whole (even widths: half) pixel one row (a
    // tie-rule pixel against the program, measured: docs/trace-import.md "Lines and points").
    const ivec2 fixedPos = ivec2(roundEven(window * 256.0));
    const int even = 1 - (width & 1);
    const ivec2 first = ((fixedPos + 128 * even) >> 8) - (width - 1 + even) / 2;  // GL's lowest pixel
    const vec2 centre = vec2(first) + 0.5 * float(width);
    gl_Position.xy = (centre - raster.translate) / raster.scale * gl_Position.w;
}
