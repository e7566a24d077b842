// How a PixelExplanation is written: the human-readable breakdown (`lampa explain`, the viewer's panel)
// and the JSON for tools (`lampa explain --json`). docs/explain.md describes both.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "explain/pixel_explainer.h"

namespace lampa::explain {

// The breakdown as text lines (no trailing newline after the last one): the full derivation (explain --verbose).
std::string explainText(const PixelExplanation& e, const Scene& scene);
// The short form (explain's default, the viewer's panel): the pixel, the draw and triangle, each vertex's colour
// as its labelled terms (each light by its scene name and GL index), the interpolation, texture and fog when
// they apply, and the written value.
std::string explainShortText(const PixelExplanation& e, const Scene& scene);
nlohmann::json explainJson(const PixelExplanation& e, const Scene& scene);

// The lecture's form of one vertex's sum in 8-bit units: every non-zero term (per light diffuse,
// specular, ambient, then emission and scene ambient) x 255 rounded, and the clamped total:
// "(20,0,30) + (20,30,50) + (0,0,30) = (40,30,110)".
std::string lectureSum(const VertexLighting& v);

}  // namespace lampa::explain
