#include "scene/polygon_split.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lampa {

std::optional<std::string> splitProblem(const std::vector<uint32_t>& indices, PrimitiveMode mode) {
    const size_t n = indices.size();
    if (mode == PrimitiveMode::Quads) {
        if (n % 6 != 0) return "QUADS needs pairs of triangles (" + std::to_string(n) + " indices)";
        for (size_t i = 0; i < n; i += 6)
            if (indices[i + 1] != indices[i + 3] || indices[i + 2] != indices[i + 5])
                return "triangles " + std::to_string(i / 3) + " and " + std::to_string(i / 3 + 1) +
                       " are not a quad (a, b, d), (b, c, d)";
        return std::nullopt;
    }
    if (mode == PrimitiveMode::Polygon) {
        if (n < 3 || n % 3 != 0) return "POLYGON needs at least one triangle (" + std::to_string(n) + " indices)";
        for (size_t i = 0; i < n; i += 3) {
            if (indices[i + 2] != indices[2]) return "triangle " + std::to_string(i / 3) + " does not end at the polygon's first vertex";
            if (i > 0 && indices[i] != indices[i - 2])
                return "triangle " + std::to_string(i / 3) + " does not start at the previous one's second vertex";
        }
        return std::nullopt;
    }
    return std::nullopt;
}

std::vector<uint32_t> unsplitIndices(const std::vector<uint32_t>& indices, PrimitiveMode mode) {
    std::vector<uint32_t> out;
    if (mode == PrimitiveMode::Quads) {
        out.reserve(indices.size() / 6 * 4);
        for (size_t i = 0; i + 5 < indices.size(); i += 6)
            out.insert(out.end(), {indices[i], indices[i + 1], indices[i + 4], indices[i + 2]});
        return out;
    }
    if (mode == PrimitiveMode::Polygon && indices.size() >= 3) {
        out.push_back(indices[2]);
        for (size_t i = 0; i < indices.size(); i += 3) out.push_back(indices[i]);
        out.push_back(indices[indices.size() - 2]);
        return out;
    }
    return indices;
}

// The draw module's window position (draw_llvm.c generate_viewport: x times 1 / w, then one fused multiply-add).
static float windowCoordinate(float c, float invW, float scale, float translate) {
    return std::fma(c * invW, scale, translate);
}

int triangleFace(const std::vector<glm::vec4>& clip, const std::vector<uint32_t>& triangles, size_t t,
                 const WindowMapping& window, bool frontCcw) {
    float x[3], y[3];
    for (int k = 0; k < 3; ++k) {
        const glm::vec4& c = clip.at(triangles[3 * t + size_t(k)]);
        const float invW = 1.0f / c.w;
        x[k] = windowCoordinate(c.x, invW, window.scaleX, window.translateX);
        y[k] = windowCoordinate(c.y, invW, window.scaleY, window.translateY);
    }
    // det = ex * fy - ey * fx, e = v0 - v2, f = v1 - v2 (each product rounded: no contraction in this build);
    // det < 0 is counter-clockwise.
    const float ex = x[0] - x[2], ey = y[0] - y[2], fx = x[1] - x[2], fy = y[1] - y[2];
    const float a = ex * fy, b = ey * fx;
    const float det = a - b;
    if (!(det < 0.0f || det > 0.0f)) return 0;
    return (det < 0.0f) == frontCcw ? 1 : -1;
}

void unfilledIndices(std::vector<uint32_t>& out, const std::vector<glm::vec4>& clip, const std::vector<uint32_t>& triangles,
                     PrimitiveMode mode, bool lines, const WindowMapping& window, bool cullFront, bool cullBack,
                     bool frontCcw, uint32_t base, uint32_t backBase, size_t first, size_t count) {
    const size_t total = triangles.size() / 3, end = count > total - std::min(first, total) ? total : first + count;
    for (size_t t = first; t < end; ++t) {
        const uint32_t v[3] = {triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]};
        const int face = triangleFace(clip, triangles, t, window, frontCcw);
        if (face == 0 || (face > 0 ? cullFront : cullBack)) continue;
        // The edges that are the primitive's (bit k: from vertex k to k + 1 mod 3): draw_decompose_tmp.h.
        unsigned flags = 7;
        if (mode == PrimitiveMode::Quads) flags = t % 2 == 0 ? 5u : 3u;  // (a, b, d): ab, da; (b, c, d): bc, cd
        else if (mode == PrimitiveMode::Polygon) flags = 1u | (t == 0 ? 4u : 0u) | (t + 1 == total ? 2u : 0u);
        const uint32_t at = face > 0 ? base : backBase;
        if (lines) {
            for (const int k : {2, 0, 1})
                if ((flags >> k) & 1u) out.insert(out.end(), {at + v[k], at + v[(k + 1) % 3]});
        } else {
            for (int k = 0; k < 3; ++k)
                if ((flags >> k) & 1u) out.push_back(at + v[k]);
        }
    }
}

}  // namespace lampa
