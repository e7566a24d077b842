#include "gl_import/primitive_assembly.h"

#include "gltf/gltf_primitive.h"

namespace lampa::gl_import {

std::optional<PrimitiveMode> primitiveMode(uint64_t v) { return enumFromGl<PrimitiveMode>(v); }

std::string modeName(PrimitiveMode mode) { return std::string("GL_") + toString(mode); }

bool isLineOrPoint(PrimitiveMode mode) {
    return mode == PrimitiveMode::Points || mode == PrimitiveMode::Lines || mode == PrimitiveMode::LineStrip ||
           mode == PrimitiveMode::LineLoop;
}

std::vector<uint32_t> drawIndices(PrimitiveMode mode, uint32_t count, bool immediateSmooth,
                                  const std::vector<bool>& clippedSegments) {
    if (!isLineOrPoint(mode)) return triangleIndices(mode, count, immediateSmooth, clippedSegments);
    uint32_t n = count;
    if (mode == PrimitiveMode::Lines) n = count / 2 * 2;
    else if (mode != PrimitiveMode::Points && count < 2) n = 0;
    std::vector<uint32_t> out(n);
    for (uint32_t i = 0; i < n; ++i) out[i] = i;
    return out;
}

namespace {

// One quad (a, b, c, d) in GL's vertex order, d its provoking vertex (GL 2.1 table 2.12): Mesa splits it
// into (a, b, d), (b, c, d). Measured on glxgears' flat-shaded quads (../shared/docs/trace-notes.md):
// (a, b, c), (a, c, d) is off in 2,698 pixels, (a, b, d), (c, d, b) in 2,082; this split in 0.
void quad(std::vector<uint32_t>& out, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    out.insert(out.end(), {a, b, d, b, c, d});
}

}  // namespace

std::vector<bool> outsideViewVolume(const std::vector<glm::vec3>& positions, mesa::Matrix modelview, mesa::Matrix projection) {
    const mesa::Matrix mvp = mesa::modelProject(projection, modelview);
    std::vector<bool> out(positions.size(), false);
    for (size_t i = 0; i < positions.size(); ++i) {
        const float p[4] = {positions[i].x, positions[i].y, positions[i].z, 1.0f};
        float c[4];
        mesa::transformPoint(c, mvp.m, p);
        out[i] = !(c[0] >= -c[3] && c[0] <= c[3] && c[1] >= -c[3] && c[1] <= c[3] && c[2] >= -c[3] && c[2] <= c[3]);
    }
    return out;
}

void markOutsideClipPlanes(std::vector<bool>& outside, const std::vector<glm::vec3>& positions, mesa::Matrix modelview,
                           const std::vector<glm::vec4>& eyePlanes) {
    for (size_t i = 0; i < positions.size() && !eyePlanes.empty(); ++i) {
        const float p[4] = {positions[i].x, positions[i].y, positions[i].z, 1.0f};
        float e[4];
        mesa::transformPoint(e, modelview.m, p);
        for (const glm::vec4& q : eyePlanes)
            if (q.x * e[0] + q.y * e[1] + q.z * e[2] + q.w * e[3] < 0) outside[i] = true;
    }
}

std::vector<bool> quadSegmentsClipped(const std::vector<bool>& outside) {
    std::vector<bool> out((outside.size() + kQuadSegment - 1) / kQuadSegment, false);
    for (size_t i = 0; i < outside.size(); ++i)
        if (outside[i]) out[i / kQuadSegment] = true;
    return out;
}

std::vector<uint32_t> mergedQuadIndices(uint32_t offset, uint32_t count, const std::vector<bool>& clippedSegments) {
    std::vector<uint32_t> out;
    out.reserve(size_t(count / 4) * 6);
    for (uint32_t i = 0; i + 3 < count; i += 4) {
        const size_t segment = (size_t(offset) + i) / kQuadSegment;
        if (segment < clippedSegments.size() && clippedSegments[segment]) quad(out, i, i + 1, i + 2, i + 3);
        else out.insert(out.end(), {i, i + 1, i + 2, i, i + 2, i + 3});
    }
    return out;
}

std::vector<uint32_t> triangleIndices(PrimitiveMode mode, uint32_t count, bool immediateSmooth,
                                      const std::vector<bool>& clippedSegments) {
    std::vector<uint32_t> out;
    switch (mode) {
        // Triangles, strips and fans: the same rules as glTF's modes of the same numbers (gltf/gltf_primitive).
        case PrimitiveMode::Triangles:
        case PrimitiveMode::TriangleStrip:
        case PrimitiveMode::TriangleFan: return gltf::triangulate(int(toGl(mode)), count);
        case PrimitiveMode::Quads:
            out.reserve(size_t(count / 4) * 6);
            // Executed immediately under GL_SMOOTH, Mesa splits (a, b, c, d) into (a, b, c), (a, c, d) instead
            // (measured, trace_primitives.c row 2: (a, b, d), (b, c, d) is off in 1,475 pixels, (a, b, c),
            // (c, d, a) in 1); glDrawArrays the same (trace_arrays.c rows 0 and 3); in display lists (Mesa
            // compiles quads to triangles), in glDrawElements (trace_arrays.c row 2: (a, b, c), (a, c, d) is off
            // in 1,279 pixels) and under GL_FLAT the split above is exact. Immediate smooth quads take the split
            // above too in each run of 4096 vertices (from the primitive's first) that holds a vertex outside
            // the view volume: Mesa's draw module shades a draw in such runs and sends a run that needs clipping
            // through its pipeline, which splits quads as above (measured on OSMesa with 24 x 24 and 48 x 48
            // grids of lit specular quads crossing the window's edge: each run follows its own clipping, one
            // vertex 3 pixels outside suffices; trace_matrices flags: 1,313 pixels off before).
            if (immediateSmooth) return mergedQuadIndices(0, count, clippedSegments);
            for (uint32_t i = 0; i + 3 < count; i += 4) quad(out, i, i + 1, i + 2, i + 3);
            return out;
        case PrimitiveMode::QuadStrip:
            // Quad i of a strip is, in GL's order, (v[2i+2], v[2i], v[2i+1], v[2i+3]), provoking v[2i+3]
            // (trace-notes: this is the order Mesa's split sees; measured exact on glxgears).
            if (count >= 4) out.reserve(size_t((count - 2) / 2) * 6);
            for (uint32_t i = 0; 2 * i + 3 < count; ++i) quad(out, 2 * i + 2, 2 * i, 2 * i + 1, 2 * i + 3);
            return out;
        case PrimitiveMode::Polygon:
            // Polygon (v0 .. vn-1), provoking vertex v0 (GL 2.1 table 2.12): triangle i is (v[i+1], v[i+2], v0),
            // v0 last. Measured (tests/trace_programs/trace_primitives.c, smooth and flat, immediate and in a
            // display list): exact; the fan order (v0, v[i+1], v[i+2]) is off (docs/trace-import.md).
            if (count >= 3) out.reserve(size_t(count - 2) * 3);
            for (uint32_t i = 0; i + 2 < count; ++i) out.insert(out.end(), {i + 1, i + 2, 0u});
            return out;
        default: return out;
    }
}

}  // namespace lampa::gl_import
