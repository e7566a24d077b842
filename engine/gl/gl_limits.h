// GL's valid range of every lighting parameter lampa models, and validate() for lights and materials.
// The ONE place these rules live: the extension reader, the state file, the KHR_lights_punctual mapping,
// the viewer's widgets and the trace importer all ask here. Defaults are in gl_state.h.
//
// Rules (GL 2.1 spec section 2.14.1 and the glLight / glMaterial man pages; Mesa main/light.c
// _mesa_light / _mesa_MaterialfvEXT raise GL_INVALID_VALUE outside them):
//   GL_SPOT_EXPONENT   [0, 128]
//   GL_SPOT_CUTOFF     [0, 90] or exactly 180 (180: not a spot light)
//   GL_*_ATTENUATION   >= 0 each
//   GL_SHININESS       [0, 128]
// and two lampa rules where GL accepts a value whose result is undefined arithmetic:
//   attenuation (0, 0, 0)  refused: 1 / (k0 + k1 d + k2 d^2) divides by zero (docs/LAMPA_fixed_function.md,
//                          "Ranges"; measured: OSMesa and lavapipe turn the inf/NaN into different pixels)
//   spot direction (0,0,0) refused: GL normalises it to NaN.
// Light model and switches have no ranges: they are enums (gl_enums.h) and unbounded colours.
#pragma once

#include <optional>
#include <string>

#include "gl/gl_state.h"

namespace lampa {

namespace gl_limits {
inline constexpr float kMaxSpotExponent = 128;
inline constexpr float kMaxSpotCutoff = 90;
inline constexpr float kSpotCutoffOff = lampa::kSpotCutoffOff;  // GL_SPOT_CUTOFF's default: no cone (gl_state.h)
inline constexpr float kMaxShininess = 128;
// GL 2.1 sections 3.3 and 3.4: the rasterised width of an aliased line and size of an aliased point is the
// program's value clamped to the implementation's range; llvmpipe's (Mesa 22.3 lp_screen.c
// PIPE_CAPF_MIN_LINE_WIDTH / MAX_LINE_WIDTH, MIN_POINT_SIZE / MAX_POINT_SIZE: 1 and 255 each), which
// glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE) reports to the traced programs. Both renderers draw the clamped value.
inline constexpr float kMinLineWidth = 1, kMaxLineWidth = 255;
inline constexpr float kMinPointSize = 1, kMaxPointSize = 255;
}  // namespace gl_limits

// One refused value: the field (GlLight / GlMaterialFace member name, e.g. "spotCutoff",
// "quadraticAttenuation"; "attenuation" for the three together) and the problem
// ("129 is outside [0, 128]").
struct GlProblem {
    std::string field;
    std::string problem;
};

// The problem of one value, or nullopt when it is valid (each names its rule).
std::optional<std::string> spotExponentProblem(float e);
std::optional<std::string> spotCutoffProblem(float c);
std::optional<std::string> attenuationProblem(float k);  // one factor
std::optional<std::string> attenuationSumProblem(float k0, float k1, float k2);
std::optional<std::string> spotDirectionProblem(const glm::vec3& d);
std::optional<std::string> shininessProblem(float s);

// The first problem of a whole light / material face, or nullopt.
std::optional<GlProblem> firstProblem(const GlLight& light);
std::optional<GlProblem> firstProblem(const GlMaterialFace& face);

// Throw InputError "<where>.<field>: <problem>"; `where` names the file and the object, e.g.
// "room.gltf: materials[2].extensions.LAMPA_fixed_function.front".
void validate(const GlLight& light, const std::string& where);
void validate(const GlMaterialFace& face, const std::string& where);
void validate(const GlMaterial& material, const std::string& where);  // where + ".front" / ".back"
void validate(const GlState& state, const std::string& where);        // where + ".lights[i]"

// A number as the messages show it: the shortest decimal that reads back as the same float ("0.1", "129").
std::string showNumber(double v);

}  // namespace lampa
