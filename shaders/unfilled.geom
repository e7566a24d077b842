#version 450
// glPolygonMode GL_LINE / GL_POINT of quads, quad strips and polygons (GL 2.1 section 3.5.4), as Mesa 22.3's
// llvmpipe draws them for GL: its draw module splits each quad (a, b, c, d) into (a, b, d), (b, c, d) and a
// polygon (v0 .. vn-1) into (v[i+1], v[i+2], v0) (draw_decompose_tmp.h, GL's last provoking vertex), with edge
// flags that leave out the split's inner edges; its pipeline then culls and drops zero-area triangles
// (draw_pipe_cull.c, the determinant of the window positions), picks the back colours of a back face
// (draw_pipe_twoside.c), copies the provoking vertex's colours to all three under GL_FLAT
// (draw_pipe_flatshade.c) and draws the flagged edges as lines, edge 2 (v2 v0), then 0 (v0 v1), then 1 (v1 v2),
// or the flagged edges' first vertices as points, 0, 1, 2 (draw_pipe_unfilled.c). Vulkan's polygon modes draw
// every edge of a triangle, so lampa's triangles of such a primitive come here (engine/vk/pipeline.cpp), one
// triangle at a time in the draw's order (gl_PrimitiveIDIn counts them from the primitive's first), and this
// stage does the same with the same arithmetic. Lines and points then take the rest of the path GL's take.
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_state.h"
#include "mesa_fma.glsl"
layout(triangles) in;
#if LAMPA_UNFILLED_POINTS
layout(points, max_vertices = 3) out;
#else
layout(line_strip, max_vertices = 6) out;
#endif

#ifdef LAMPA_FLAT
#define SHADE flat
#else
#define SHADE
#endif

// The vertex stage's outputs for the variant (fixed_function.vert, the same locations and qualifiers), passed on.
layout(location = 0) SHADE in vec4 inFrontPrimary[];
layout(location = 0) SHADE out vec4 frontPrimary;
#if LAMPA_VARIANT_SEPARATE_SPECULAR
layout(location = 1) SHADE in vec4 inFrontSecondary[];
layout(location = 1) SHADE out vec4 frontSecondary;
#endif
#if LAMPA_VARIANT_TWO_SIDED
layout(location = 2) SHADE in vec4 inBackPrimary[];
layout(location = 2) SHADE out vec4 backPrimary;
#if LAMPA_VARIANT_SEPARATE_SPECULAR
layout(location = 3) SHADE in vec4 inBackSecondary[];
layout(location = 3) SHADE out vec4 backSecondary;
#endif
#endif
#if LAMPA_VARIANT_TEXTURED
layout(location = 4) in vec4 inTexCoord[];
layout(location = 4) out vec4 texCoord;
#endif
#if LAMPA_VARIANT_ALPHA_TEST
layout(location = 5) flat in float inAlphaRef[];
layout(location = 5) flat out float alphaRef;
#endif
#if LAMPA_VARIANT_FOG
layout(location = 6) in float inFogCoord[];
layout(location = 6) out float fogCoord;
#endif
layout(location = 7) flat in vec4 inPointWindow[];
layout(location = 7) flat out vec4 pointWindow;

// gl_in as the vertex stage's built-in block is (position, point size, clip and cull distances: the validation
// layer compares the members), the clip distances sized as it writes them.
in gl_PerVertex {
    vec4 gl_Position;
    float gl_PointSize;
#if LAMPA_VARIANT_CLIP
    float gl_ClipDistance[6];
#else
    float gl_ClipDistance[1];
#endif
    float gl_CullDistance[1];
} gl_in[];
out gl_PerVertex {
    vec4 gl_Position;
#if LAMPA_UNFILLED_POINTS
    float gl_PointSize;
#endif
#if LAMPA_VARIANT_CLIP
    float gl_ClipDistance[6];
#endif
};

// The vertex stage's viewport transform (fixed_function.vert Raster; one push-constant range for all stages,
// engine/vk/pipeline.cpp) and, from offset 32, the draw's edges:
// which faces are culled (bit 0 front, bit 1 back; CullMode), whether counter-clockwise is front (glFrontFace,
// already flipped for a mirrored node), the split (1: quads, pairs of triangles; 2: one polygon of `triangles`
// triangles) and the points' width (d.flags.w's: glPointSize as GL rounds it): gpu_state.h GpuEdges, pushed by
// engine/vk/renderer.cpp.
layout(push_constant) uniform Raster {
    vec2 scale, translate;
    layout(offset = LAMPA_PUSH_EDGES_OFFSET) uint cull;
    uint frontCcw;
    uint split;
    uint triangles;
    int pointWidth;
} raster;

#if LAMPA_UNFILLED_POINTS
#include "point_rules.glsl"
#endif

// The flags of the edges that are the primitive's (bit k: edge k, from vertex k to vertex k + 1 mod 3).
uint edgeFlags() {
    const uint id = uint(gl_PrimitiveIDIn);
    if (raster.split == 1u) return (id & 1u) == 0u ? 5u : 3u;  // (a, b, d): ab, da; (b, c, d): bc, cd
    uint f = 1u;                                               // (v[i+1], v[i+2], v0): v[i+1] v[i+2]
    if (id == 0u) f |= 4u;                                     // the first: v0 v1
    if (id + 1u == raster.triangles) f |= 2u;                  // the last: v[n-1] v0
    return f;
}

// The draw module's window position: x times 1 / w, then a fused multiply-add with the viewport's scale and
// translation (draw_llvm.c generate_viewport; fixed_function.vert pointWindowPosition).
vec2 windowOf(vec4 c) {
    const float invW = 1.0 / c.w;
    precise vec2 ndc = c.xy * invW;
    return vec2(mesa_fma(ndc.x, raster.scale.x, raster.translate.x), mesa_fma(ndc.y, raster.scale.y, raster.translate.y));
}

// Which vertex's colours a vertex of the triangle takes: its own, or the provoking (last) one's under GL_FLAT.
int colourOf(int i) {
#ifdef LAMPA_FLAT
    return 2;
#else
    return i;
#endif
}

void emit(int i, bool back) {
    const int c = colourOf(i);
    gl_Position = gl_in[i].gl_Position;
#if LAMPA_VARIANT_CLIP
    for (int k = 0; k < 6; ++k) gl_ClipDistance[k] = gl_in[i].gl_ClipDistance[k];
#endif
#if LAMPA_VARIANT_TWO_SIDED
    // A back face's back colours (draw_pipe_twoside.c), in both slots: the fragment stage picks by
    // gl_FrontFacing, which a line or point does not have as the triangle's.
    frontPrimary = back ? inBackPrimary[c] : inFrontPrimary[c];
    backPrimary = frontPrimary;
#if LAMPA_VARIANT_SEPARATE_SPECULAR
    frontSecondary = back ? inBackSecondary[c] : inFrontSecondary[c];
    backSecondary = frontSecondary;
#endif
#else
    frontPrimary = inFrontPrimary[c];
#if LAMPA_VARIANT_SEPARATE_SPECULAR
    frontSecondary = inFrontSecondary[c];
#endif
#endif
#if LAMPA_VARIANT_TEXTURED
    texCoord = inTexCoord[i];
#endif
#if LAMPA_VARIANT_ALPHA_TEST
    alphaRef = inAlphaRef[i];
#endif
#if LAMPA_VARIANT_FOG
    fogCoord = inFogCoord[i];
#endif
    pointWindow = inPointWindow[i];
#if LAMPA_UNFILLED_POINTS
    glPoint(raster.pointWidth);  // places gl_Position as GL's point (point_rules.glsl), sets gl_PointSize
#endif
    EmitVertex();
}

void main() {
    // draw_pipe_cull.c: det = ex * fy - ey * fx of the window positions, e = v0 - v2, f = v1 - v2; zero (or
    // not a number) drops the triangle; det < 0 is counter-clockwise in GL's terms (the window's rows run
    // from the top here as in Mesa's draw module for a GL window).
    const vec2 w0 = windowOf(gl_in[0].gl_Position), w1 = windowOf(gl_in[1].gl_Position), w2 = windowOf(gl_in[2].gl_Position);
    precise float ex = w0.x - w2.x, ey = w0.y - w2.y, fx = w1.x - w2.x, fy = w1.y - w2.y;
    precise float det = ex * fy - ey * fx;
    if (!(det < 0.0 || det > 0.0)) return;
    const bool front = (det < 0.0) == (raster.frontCcw != 0u);
    if ((raster.cull & (front ? 1u : 2u)) != 0u) return;
    const bool back = !front;
    const uint flags = edgeFlags();
#if LAMPA_UNFILLED_POINTS
    for (int k = 0; k < 3; ++k)
        if ((flags & (1u << k)) != 0u) {
            emit(k, back);
            EndPrimitive();
        }
#else
    const int order[3] = int[3](2, 0, 1);
    for (int n = 0; n < 3; ++n) {
        const int k = order[n];
        if ((flags & (1u << k)) == 0u) continue;
        emit(k, back);
        emit((k + 1) % 3, back);
        EndPrimitive();
    }
#endif
}
