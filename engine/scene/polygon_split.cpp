#include "scene/polygon_split.h"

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

}  // namespace lampa
