// How a PixelExplanation is written: the human-readable breakdown (`lampa explain`, the viewer's panel)
// and the JSON for tools (`lampa explain --json`). docs/explain.md describes both.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "explain/pixel_explainer.h"

namespace lampa::explain {

// The breakdown as text lines (no trailing newline after the last one).
std::string explainText(const PixelExplanation& e, const Scene& scene);
nlohmann::json explainJson(const PixelExplanation& e, const Scene& scene);

// The lecture's form of one vertex's sum in 8-bit units: every non-zero term (per light diffuse,
// specular, ambient, then emission and scene ambient) x 255 rounded, and the clamped total:
// "(20,0,30) + (20,30,50) + (0,0,30) = (40,30,110)".
std::string lectureSum(const VertexLighting& v);

}  // namespace lampa::explain
