// Per-vertex dumps of the reference's lit colours as text, for comparison with the Vulkan vertex outputs.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "reference/reference_renderer.h"

namespace lampa::reference {

// Tab-separated, one line per vertex: draw, node, vertex, r, g, b, a (decimal, 9 significant digits) and
// the same four floats as exact hex bit patterns, so two dumps can be diffed bit for bit.
// The TSV text (one line per vertex, exact float bits), and the file written all or nothing.
std::string vertexDumpText(const Scene& scene, const std::vector<VertexColor>& colors);
void writeVertexDump(const std::string& path, const Scene& scene, const std::vector<VertexColor>& colors);

}  // namespace lampa::reference
