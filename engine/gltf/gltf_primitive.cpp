#include "gltf/gltf_primitive.h"

#include <cmath>

#include "gl/gl_enums.h"
#include "io/error.h"
#include "gltf/gltf_accessor.h"
#include "gltf/gltf_limits.h"

namespace lampa::gltf {
namespace {

// Attribute values as floats, normalized integers converted by glTF's rules (section 3.11).
std::vector<float> readFloats(const tinygltf::Model& model, int accessor) {
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    const std::vector<double> raw = readAccessorRaw(model, accessor);
    std::vector<float> out(raw.size());
    for (size_t i = 0; i < raw.size(); ++i)
        out[i] = float(a.normalized ? normalizedValue(raw[i], a.componentType) : raw[i]);
    return out;
}

// glTF's primitive modes are GL's (glTF 2.0 section 3.7.2.1): their names are gl_enums'.
const char* modeName(int mode) {
    const std::optional<PrimitiveMode> m = mode < 0 ? std::nullopt : enumFromGl<PrimitiveMode>(uint32_t(mode));
    return m ? toString(*m) : "?";
}

}  // namespace

std::vector<uint32_t> triangulate(int mode, uint32_t count) {
    std::vector<uint32_t> out;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.reserve(count / 3 * 3);
        for (uint32_t i = 0; i + 2 < count; i += 3) out.insert(out.end(), {i, i + 1, i + 2});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        if (count >= 3) out.reserve(size_t(count - 2) * 3);
        for (uint32_t i = 0; i + 2 < count; ++i) {
            if (i % 2 == 0) out.insert(out.end(), {i, i + 1, i + 2});
            else out.insert(out.end(), {i + 1, i, i + 2});
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        if (count >= 3) out.reserve(size_t(count - 2) * 3);
        for (uint32_t i = 0; i + 2 < count; ++i) out.insert(out.end(), {0u, i + 1, i + 2});
    }
    return out;
}

Topology lineTopology(int mode) {
    return mode == TINYGLTF_MODE_POINTS ? Topology::Points
           : mode == TINYGLTF_MODE_LINE ? Topology::Lines : Topology::LineStrip;
}

std::vector<uint32_t> lineOrder(int mode, uint32_t count) {
    std::vector<uint32_t> out;
    if (mode == TINYGLTF_MODE_POINTS) {
        for (uint32_t i = 0; i < count; ++i) out.push_back(i);
    } else if (mode == TINYGLTF_MODE_LINE) {
        for (uint32_t i = 0; i + 1 < count; i += 2) out.insert(out.end(), {i, i + 1});
    } else if (count >= 2) {  // a strip; a loop adds its closing segment back to the first vertex
        for (uint32_t i = 0; i < count; ++i) out.push_back(i);
        if (mode == TINYGLTF_MODE_LINE_LOOP) out.push_back(0);
    }
    return out;
}

void makeFlatNormals(Primitive& p) {
    std::vector<Vertex> flat;
    flat.reserve(p.indices.size());
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        Vertex v[3] = {p.vertices[p.indices[t]], p.vertices[p.indices[t + 1]], p.vertices[p.indices[t + 2]]};
        const glm::vec3 n = glm::cross(v[1].position - v[0].position, v[2].position - v[0].position);
        const float len = glm::length(n);
        // A degenerate triangle covers no pixel; any unit normal will do.
        const glm::vec3 unit = len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1);
        for (Vertex& x : v) {
            x.normal = unit;
            flat.push_back(x);
        }
    }
    for (std::vector<glm::vec2>& set : p.texCoordSets) {  // the units' sets, un-shared the same way
        if (set.empty()) continue;
        std::vector<glm::vec2> out;
        out.reserve(flat.size());
        for (size_t t = 0; t + 2 < p.indices.size(); t += 3)
            for (int k = 0; k < 3; ++k) out.push_back(set[p.indices[t + size_t(k)]]);
        set = std::move(out);
    }
    p.vertices = std::move(flat);
    p.indices.resize(p.vertices.size());
    for (size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = uint32_t(i);
}

std::optional<Primitive> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& src,
                                          const std::string& where, const glm::vec4& colorFactor,
                                          int texCoordSet, PrimitiveBudget& budget, std::vector<std::string>& warnings,
                                          uint32_t unitSets) {
    if (src.mode < TINYGLTF_MODE_POINTS || src.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
        warnings.push_back(where + ": mode " + modeName(src.mode) + " is not drawn (not a glTF primitive mode)");
        return std::nullopt;
    }
    auto attr = [&](const char* name) {
        auto it = src.attributes.find(name);
        return it == src.attributes.end() ? -1 : it->second;
    };
    const int pos = attr("POSITION");
    if (pos < 0) {
        warnings.push_back(where + ": no POSITION attribute; not drawn");
        return std::nullopt;
    }
    const uint64_t vertexCount = model.accessors[size_t(pos)].count;
    if (vertexCount > budget.verticesLeft)
        throw InputError(where + ": " + std::to_string(vertexCount) + " vertices: over the scene's vertex limit " + limitHint(&LoadLimits::maxVertices));

    Primitive p;
    p.vertices.resize(vertexCount);
    const std::vector<float> positions = readFloats(model, pos);
    for (size_t i = 0; i < vertexCount; ++i) p.vertices[i].position = {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
    // LAMPA_fixed_function 1.1: _LAMPA_NORMAL carries GL's normals exactly, of any length (glNormal does not
    // normalise; GL_NORMALIZE does it in eye space), where NORMAL must be unit; it replaces NORMAL.
    const int exactNormal = attr("_LAMPA_NORMAL");
    const int nrm = exactNormal >= 0 ? exactNormal : attr("NORMAL");
    if (nrm >= 0) {
        const std::vector<float> n = readFloats(model, nrm);
        for (size_t i = 0; i < vertexCount; ++i) p.vertices[i].normal = {n[3 * i], n[3 * i + 1], n[3 * i + 2]};
    }
    // LAMPA_fixed_function 1.2: _LAMPA_COLOR carries glColor exactly, outside [0, 1] too (GL keeps the current
    // colour unclamped; under GL_COLOR_MATERIAL it is the material as given), where COLOR_0 must be in [0, 1];
    // it replaces COLOR_0.
    const int exactColor = attr("_LAMPA_COLOR");
    const int col = exactColor >= 0 ? exactColor : attr("COLOR_0");
    p.hasColors = col >= 0;
    if (col >= 0) {
        const std::vector<float> c = readFloats(model, col);
        const size_t nc = c.size() / vertexCount;  // 3 or 4
        for (size_t i = 0; i < vertexCount; ++i)
            p.vertices[i].color = glm::vec4(c[nc * i], c[nc * i + 1], c[nc * i + 2], nc == 4 ? c[nc * i + 3] : 1.0f);
    }
    for (Vertex& v : p.vertices) v.color *= colorFactor;
    // LAMPA_fixed_function 1.2: _LAMPA_FOG_COORD carries glFogCoord, the distance fog reads under GL_FOG_COORD_SRC
    // GL_FOG_COORD (0 where left out, as GL's initial current fog coordinate).
    const int fogCoord = attr("_LAMPA_FOG_COORD");
    p.hasFogCoords = fogCoord >= 0;
    if (fogCoord >= 0) {
        const std::vector<float> f = readFloats(model, fogCoord);
        for (size_t i = 0; i < vertexCount; ++i) p.vertices[i].fogCoord = f[i];  // finite: gltf_validate.cpp
    }
    // The set the material's base colour texture reads (its texCoord, or KHR_texture_transform's); other
    // sets (TEXCOORD_1 for a light map, ...) are not used and not read.
    const int uv = attr(("TEXCOORD_" + std::to_string(texCoordSet)).c_str());
    if (uv >= 0) {
        const std::vector<float> t = readFloats(model, uv);
        for (size_t i = 0; i < vertexCount; ++i) p.vertices[i].uv = {t[2 * i], t[2 * i + 1]};
    }
    // The sets texture units past 0 read (LAMPA_fixed_function 1.2 textureUnits), where the primitive has them.
    for (int n = 0; n < kMaxTextureUnits; ++n) {
        if (!(unitSets & (1u << n))) continue;
        const int set = attr(("TEXCOORD_" + std::to_string(n)).c_str());
        if (set < 0) continue;
        if (p.texCoordSets.size() <= size_t(n)) p.texCoordSets.resize(size_t(n) + 1);
        const std::vector<float> t = readFloats(model, set);
        p.texCoordSets[size_t(n)].resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i) p.texCoordSets[size_t(n)][i] = {t[2 * i], t[2 * i + 1]};
    }

    // The sequence the mode walks: the index accessor, or 0..n-1 for a non-indexed draw.
    std::vector<uint32_t> sequence;
    if (src.indices >= 0) {
        const std::vector<double> raw = readAccessorRaw(model, src.indices);  // validated: every value < vertexCount
        sequence.resize(raw.size());
        for (size_t i = 0; i < raw.size(); ++i) sequence[i] = uint32_t(raw[i]);
    } else {
        sequence.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i) sequence[i] = uint32_t(i);
    }
    if (sequence.size() > 0xFFFFFFFFull) throw InputError(where + ": too many indices");
    const bool triangles = src.mode >= TINYGLTF_MODE_TRIANGLES;
    p.topology = triangles ? Topology::Triangles : lineTopology(src.mode);
    const std::vector<uint32_t> order = triangles ? triangulate(src.mode, uint32_t(sequence.size()))
                                                  : lineOrder(src.mode, uint32_t(sequence.size()));
    if (order.size() > budget.indicesLeft)
        throw InputError(where + ": " + std::to_string(order.size()) + " indices: over the scene's index limit " + limitHint(&LoadLimits::maxIndices));
    if (src.mode == TINYGLTF_MODE_TRIANGLES && sequence.size() % 3 != 0)
        warnings.push_back(where + ": " + std::to_string(sequence.size()) + " TRIANGLES indices is not a multiple of 3; the rest is dropped");
    if (src.mode == TINYGLTF_MODE_LINE && sequence.size() % 2 != 0)
        warnings.push_back(where + ": " + std::to_string(sequence.size()) + " LINES indices is not a multiple of 2; the last is dropped");
    p.indices.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) p.indices[i] = sequence[order[i]];

    // Lines and points without NORMAL keep GL's initial normal (0, 0, 1): they have no face to be flat to.
    if (nrm < 0 && triangles) {
        if (p.indices.size() > budget.verticesLeft)
            throw InputError(where + ": flat normals need " + std::to_string(p.indices.size()) + " vertices: over the scene's vertex limit " + limitHint(&LoadLimits::maxVertices));
        makeFlatNormals(p);
    }
    budget.verticesLeft -= p.vertices.size();
    budget.indicesLeft -= p.indices.size();
    return p;
}

}  // namespace lampa::gltf
