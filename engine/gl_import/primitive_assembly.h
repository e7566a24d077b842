// glBegin/glEnd primitives as triangle lists, decomposed the way Mesa 22.3 (llvmpipe) decomposes them, with
// GL's provoking vertex last in every triangle (lampa's flat-shading convention, scene/scene.h).
// The one place of these rules; each names how it was established.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gl/gl_enums.h"
#include "gl/mesa_math.h"

namespace lampa::gl_import {

// The glBegin modes (GL 2.1 section 2.6.1) are gl_enums' PrimitiveMode (gl_import::PrimitiveMode as before).
using lampa::PrimitiveMode;

// The mode for a glBegin argument; nullopt for a value that is no primitive (GL_INVALID_ENUM).
std::optional<PrimitiveMode> primitiveMode(uint64_t glEnum);
// "GL_TRIANGLES", for messages and node names.
std::string modeName(PrimitiveMode mode);

// GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP: drawn as they are (glTF has the same four modes), not
// decomposed into triangles; glPolygonMode does not apply to them.
bool isLineOrPoint(PrimitiveMode mode);

// Indices into the glBegin vertex sequence (count vertices), three per triangle, provoking vertex last.
// Incomplete trailing primitives are dropped, as GL drops them.
// immediateSmooth: a GL_QUADS glBegin/glEnd or glDrawArrays executed outside display lists under GL_SMOOTH,
// which Mesa splits differently from quads in lists, quads of glDrawElements, or quads under GL_FLAT, except
// in the runs of kQuadSegment vertices that clipping reaches: clippedSegments[i] says whether a vertex of
// vertices i * kQuadSegment .. (i + 1) * kQuadSegment - 1 is outside the view volume (quadSegmentsClipped).
inline constexpr uint32_t kQuadSegment = 4096;
std::vector<uint32_t> triangleIndices(PrimitiveMode mode, uint32_t count, bool immediateSmooth = false,
                                      const std::vector<bool>& clippedSegments = {});
// The indices a draw of `count` vertices exports: a line or point mode's vertex sequence as glTF's mode of the
// same number reads it (GL_LINES trimmed to pairs; a strip or loop of fewer than 2 vertices draws nothing), a
// polygon mode's triangleIndices.
std::vector<uint32_t> drawIndices(PrimitiveMode mode, uint32_t count, bool immediateSmooth = false,
                                  const std::vector<bool>& clippedSegments = {});
// Per vertex, whether one of `positions` (object space, w = 1) is outside the view volume of `modelview` and
// `projection` (-w <= x, y, z <= w in clip coordinates, as Mesa's draw module tests each vertex it shades).
std::vector<bool> outsideViewVolume(const std::vector<glm::vec3>& positions, mesa::Matrix modelview, mesa::Matrix projection);
// ... and outside an enabled user clip plane (eye space), which sends the run through the clipper too.
void markOutsideClipPlanes(std::vector<bool>& outside, const std::vector<glm::vec3>& positions, mesa::Matrix modelview,
                           const std::vector<glm::vec4>& eyePlanes);
// Per run of kQuadSegment vertices, whether one of them is outside (`outside` per vertex).
std::vector<bool> quadSegmentsClipped(const std::vector<bool>& outside);
// Immediate smooth GL_QUADS that Mesa merged into one primitive with the ones before (MergedQuads): the
// indices of a draw of `count` vertices starting `offset` vertices into the merged primitive, whose runs'
// clipping is `clippedSegments` (counted from the merged primitive's first vertex).
std::vector<uint32_t> mergedQuadIndices(uint32_t offset, uint32_t count, const std::vector<bool>& clippedSegments);

}  // namespace lampa::gl_import
