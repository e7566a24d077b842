// The rules of gl_limits.h, each with the GL section or Mesa function it follows.
#include "gl/gl_limits.h"

#include <charconv>
#include <cmath>

#include "io/error.h"

namespace lampa {

std::string showNumber(double v) {
    char buf[32];
    const float f = float(v);
    const auto r = double(f) == v ? std::to_chars(buf, buf + sizeof buf, f) : std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

namespace {
std::string outside(float v, float lo, float hi) {
    return showNumber(v) + " is outside [" + showNumber(lo) + ", " + showNumber(hi) + "]";
}
}  // namespace

std::optional<std::string> spotExponentProblem(float e) {
    // GL 2.1 2.14.1 / Mesa _mesa_light GL_SPOT_EXPONENT: GL_INVALID_VALUE outside [0, 128].
    if (!(e >= 0 && e <= gl_limits::kMaxSpotExponent)) return outside(e, 0, gl_limits::kMaxSpotExponent);
    return std::nullopt;
}

std::optional<std::string> spotCutoffProblem(float c) {
    // GL 2.1 2.14.1 / Mesa _mesa_light GL_SPOT_CUTOFF: [0, 90] or the special value 180.
    if ((c >= 0 && c <= gl_limits::kMaxSpotCutoff) || c == gl_limits::kSpotCutoffOff) return std::nullopt;
    return showNumber(c) + " is outside [0, 90] and not 180";
}

std::optional<std::string> attenuationProblem(float k) {
    // GL 2.1 2.14.1 / Mesa _mesa_light GL_*_ATTENUATION: GL_INVALID_VALUE when negative.
    if (!(k >= 0)) return showNumber(k) + " is negative (attenuation factors must be >= 0)";
    return std::nullopt;
}

std::optional<std::string> attenuationSumProblem(float k0, float k1, float k2) {
    // lampa's rule (GL accepts it): with all three factors 0 the attenuation 1 / (k0 + k1 d + k2 d^2) is
    // 1/0. Mesa's program (ffvertex_prog.c, build_lighting: RCP then MUL by the light's products) turns the
    // infinity into inf * 0 = NaN in the ambient term, and OSMesa and lavapipe resolve those NaNs into
    // different pixels (docs/LAMPA_fixed_function.md, "Ranges"): refused everywhere, one message.
    if (k0 == 0 && k1 == 0 && k2 == 0)
        return std::string("(0, 0, 0): the attenuation factors must not all be 0 (GL's 1 / (k0 + k1 d + k2 d^2) "
                           "divides by zero; lampa refuses it)");
    return std::nullopt;
}

std::optional<std::string> spotDirectionProblem(const glm::vec3& d) {
    // lampa's rule (GL accepts it): Mesa normalises the spot direction (NORMALIZE_3FV in light.c), and a
    // zero vector becomes NaN; no direction is meaningful, so it is refused even when the cutoff is 180.
    if (d == glm::vec3(0)) return std::string("must not be zero");
    return std::nullopt;
}

std::optional<std::string> shininessProblem(float s) {
    // GL 2.1 2.14.1 / Mesa _mesa_MaterialfvEXT GL_SHININESS: GL_INVALID_VALUE outside [0, 128].
    if (!(s >= 0 && s <= gl_limits::kMaxShininess)) return outside(s, 0, gl_limits::kMaxShininess);
    return std::nullopt;
}

std::optional<GlProblem> firstProblem(const GlLight& l) {
    if (auto p = spotExponentProblem(l.spotExponent)) return GlProblem{"spotExponent", *p};
    if (auto p = spotCutoffProblem(l.spotCutoff)) return GlProblem{"spotCutoff", *p};
    if (auto p = spotDirectionProblem(l.spotDirection)) return GlProblem{"spotDirection", *p};
    if (auto p = attenuationProblem(l.constantAttenuation)) return GlProblem{"constantAttenuation", *p};
    if (auto p = attenuationProblem(l.linearAttenuation)) return GlProblem{"linearAttenuation", *p};
    if (auto p = attenuationProblem(l.quadraticAttenuation)) return GlProblem{"quadraticAttenuation", *p};
    if (auto p = attenuationSumProblem(l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation))
        return GlProblem{"attenuation", *p};
    return std::nullopt;
}

std::optional<GlProblem> firstProblem(const GlMaterialFace& f) {
    if (auto p = shininessProblem(f.shininess)) return GlProblem{"shininess", *p};
    return std::nullopt;
}

namespace {
template <typename T>
void throwIfInvalid(const T& value, const std::string& where) {
    if (auto p = firstProblem(value)) throw InputError(where + "." + p->field + ": " + p->problem);
}
}  // namespace

void validate(const GlLight& light, const std::string& where) { throwIfInvalid(light, where); }
void validate(const GlMaterialFace& face, const std::string& where) { throwIfInvalid(face, where); }
void validate(const GlMaterial& m, const std::string& where) {
    validate(m.front, where + ".front");
    validate(m.back, where + ".back");
}
void validate(const GlState& s, const std::string& where) {
    for (size_t i = 0; i < s.lights.size(); ++i) validate(s.lights[i], where + ".lights[" + std::to_string(i) + "]");
}

}  // namespace lampa
