// The viewer's reproducible state as JSON: the camera, the image size, every GL parameter of the scene
// (GlState, cull face and two-side included) and every material. A state saved by `lampa view` and
// applied with `lampa render --state` reproduces the viewer's screenshot bit for bit (docs/viewer.md).
//
// Floats are written as JSON numbers with enough digits to round-trip (float -> double is exact and
// nlohmann::json prints the shortest decimal that reads back as the same double), so nothing drifts.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace lampa {

// The "lampa_state" field. 2: cull face and two-side in "gl" (null: glTF's per-material rule); 1 (still
// read): the same in "overrides".
inline constexpr int kStateVersion = 2;

// Everything that decides the image except the geometry (which comes from the scene file).
nlohmann::json saveState(const Scene& scene, const Camera& camera, int width, int height);

// Validates the whole document first and changes nothing when it is invalid; then replaces the scene's
// GL state and materials and the camera. Throws InputError "<source>: <field>: <problem>",
// e.g. "shot.json: gl.lights[2].spotCutoff: 120 is outside [0, 90] and not 180".
// The materials must match the scene's by count and name (a state belongs to one scene).
void applyState(Scene& scene, Camera& camera, const nlohmann::json& state, const std::string& source = "state");

// The image size stored in a state (validated as in applyState).
void stateSize(const nlohmann::json& state, int& width, int& height, const std::string& source = "state");

// Reads and parses a state file (a regular file, bounded size and nesting). Throws InputError naming the file.
// `sha256`, when given, receives the SHA-256 (hex) of the bytes that were parsed.
nlohmann::json readStateFile(const std::string& path, std::string* sha256 = nullptr);
// The same from the file's bytes (messages start with `path`).
nlohmann::json parseStateText(const std::vector<unsigned char>& bytes, const std::string& path);
// The text of the state file `path` (what writeStateFile writes; io/json_text.h: never throws on a name
// that is not UTF-8, and says so).
std::string stateFileText(const nlohmann::json& state, const std::string& path);
// One state file written all or nothing (io/output_files.h). Throws OutputError.
void writeStateFile(const std::string& path, const nlohmann::json& state);

}  // namespace lampa
