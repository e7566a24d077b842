// One validated glTF mesh primitive -> lampa::Primitive: vertex attributes read and normalized, every
// triangle mode turned into a triangle list in GL's vertex order (the provoking vertex, GL's last, stays
// last), missing normals replaced by flat face normals.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gltf/tinygltf_config.h"

#include "scene/scene.h"

namespace lampa::gltf {

// Triangle list, in GL's order, of `count` vertices (or indices) drawn with a glTF mode:
// TRIANGLES (i, i+1, i+2) per three; TRIANGLE_STRIP triangle i = (i, i+1, i+2) for even i and
// (i+1, i, i+2) for odd i; TRIANGLE_FAN triangle i = (0, i+1, i+2). GL 2.1 section 2.6.1 and table 2.12:
// the provoking vertex of triangle i is 3i+2 / i+2 / i+2, i.e. the last listed here. Returns positions
// into the input sequence. A trailing incomplete triangle is dropped.
std::vector<uint32_t> triangulate(int mode, uint32_t count);

// Replaces shared vertices by three per triangle carrying the face normal (glTF 2.0 section 3.7.2.1:
// "client implementations MUST calculate flat normals"). The vertex order of each triangle is kept.
void makeFlatNormals(Primitive& primitive);

struct PrimitiveBudget {
    uint64_t verticesLeft;
    uint64_t indicesLeft;
};

// Reads a validated primitive. Returns nullopt (and adds a warning) for modes lampa does not draw
// (points and lines) or a primitive without POSITION. vertexColorFactor multiplies COLOR_0 (or white when
// absent): glTF's baseColorFactor for mapped materials, 1 when LAMPA_fixed_function gives the material.
std::optional<Primitive> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                          const std::string& where, const glm::vec4& vertexColorFactor,
                                          int texCoordSet, PrimitiveBudget& budget, std::vector<std::string>& warnings);

}  // namespace lampa::gltf
