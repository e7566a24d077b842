// glBegin/glEnd primitives as triangle lists, decomposed the way Mesa 22.3 (llvmpipe) decomposes them, with
// GL's provoking vertex last in every triangle (lampa's flat-shading convention, scene/scene.h).
// The one place of these rules; each names how it was established.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lampa::gl_import {

// The glBegin modes (GL 2.1 section 2.6.1), by their GL enum values.
enum class PrimitiveMode : uint32_t {
    Points = 0x0000, Lines = 0x0001, LineLoop = 0x0002, LineStrip = 0x0003, Triangles = 0x0004,
    TriangleStrip = 0x0005, TriangleFan = 0x0006, Quads = 0x0007, QuadStrip = 0x0008, Polygon = 0x0009,
};

// The mode for a glBegin argument; nullopt for a value that is no primitive (GL_INVALID_ENUM).
std::optional<PrimitiveMode> primitiveMode(uint64_t glEnum);
const char* modeName(PrimitiveMode mode);

// True for the modes lampa reproduces (triangles, strips, fans, quads, quad strips, polygons); points and
// lines are refused: lampa's loader and renderers draw no point or line primitive.
bool isSupported(PrimitiveMode mode);

// Indices into the glBegin vertex sequence (count vertices), three per triangle, provoking vertex last.
// Incomplete trailing primitives are dropped, as GL drops them.
// immediateSmooth: a GL_QUADS glBegin/glEnd or glDrawArrays executed outside display lists under GL_SMOOTH,
// which Mesa splits differently from quads in lists, quads of glDrawElements, or quads under GL_FLAT.
std::vector<uint32_t> triangleIndices(PrimitiveMode mode, uint32_t count, bool immediateSmooth = false);

}  // namespace lampa::gl_import
