// One validated glTF mesh primitive -> lampa::Primitive: vertex attributes read and normalized, every
// triangle mode turned into a triangle list in GL's vertex order (the provoking vertex, GL's last, stays
// last), missing normals of triangles replaced by flat face normals; lines and points as GL draws them.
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

// The topology of a glTF POINTS, LINES, LINE_LOOP or LINE_STRIP primitive, and the positions into its
// sequence of `count` vertices (or indices) that it draws: POINTS each; LINES (i, i+1) per two (a trailing
// single vertex dropped); LINE_STRIP each, one strip (fewer than 2: nothing); LINE_LOOP the strip and the
// first again, GL's closing segment (GL 2.1 section 2.6.1).
Topology lineTopology(int mode);
std::vector<uint32_t> lineOrder(int mode, uint32_t count);

// Replaces shared vertices by three per triangle carrying the face normal (glTF 2.0 section 3.7.2.1:
// "client implementations MUST calculate flat normals"). The vertex order of each triangle is kept.
void makeFlatNormals(Primitive& primitive);

struct PrimitiveBudget {
    uint64_t verticesLeft;
    uint64_t indicesLeft;
};

// Reads a validated primitive. Returns nullopt (and adds a warning) for a mode that is none of glTF's
// seven or a primitive without POSITION. vertexColorFactor multiplies COLOR_0 (or white when
// absent): glTF's baseColorFactor for mapped materials, 1 when LAMPA_fixed_function gives the material.
// unitSets: bit n set, TEXCOORD_n is read into Primitive::texCoordSets (texture units past 0 read it).
std::optional<Primitive> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                          const std::string& where, const glm::vec4& vertexColorFactor,
                                          int texCoordSet, PrimitiveBudget& budget, std::vector<std::string>& warnings,
                                          uint32_t unitSets = 0);

}  // namespace lampa::gltf
