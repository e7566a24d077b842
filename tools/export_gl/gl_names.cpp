#include "export_gl/gl_names.h"

#include <cstdio>
#include <utility>

namespace lampa::export_gl {
namespace {

#define LAMPA_NAME(e) {e, #e}
constexpr std::pair<GLenum, const char*> kNames[] = {
    // capabilities (glEnable / glDisable) and client arrays (glEnableClientState)
    LAMPA_NAME(GL_DITHER), LAMPA_NAME(GL_MULTISAMPLE), LAMPA_NAME(GL_BLEND), LAMPA_NAME(GL_DEPTH_TEST),
    LAMPA_NAME(GL_LIGHTING), LAMPA_NAME(GL_NORMALIZE), LAMPA_NAME(GL_RESCALE_NORMAL), LAMPA_NAME(GL_CULL_FACE),
    LAMPA_NAME(GL_COLOR_MATERIAL), LAMPA_NAME(GL_TEXTURE_2D), LAMPA_NAME(GL_VERTEX_ARRAY),
    LAMPA_NAME(GL_NORMAL_ARRAY), LAMPA_NAME(GL_COLOR_ARRAY), LAMPA_NAME(GL_TEXTURE_COORD_ARRAY),
    LAMPA_NAME(GL_ALPHA_TEST),
    // alpha test and blending (GL 2.1 sections 4.1.4, 4.1.8)
    LAMPA_NAME(GL_GEQUAL), LAMPA_NAME(GL_SRC_ALPHA), LAMPA_NAME(GL_ONE_MINUS_SRC_ALPHA),
    // depth, matrices, faces, shading
    LAMPA_NAME(GL_LESS), LAMPA_NAME(GL_PROJECTION), LAMPA_NAME(GL_MODELVIEW), LAMPA_NAME(GL_TEXTURE), LAMPA_NAME(GL_FRONT),
    LAMPA_NAME(GL_BACK), LAMPA_NAME(GL_FRONT_AND_BACK), LAMPA_NAME(GL_CCW), LAMPA_NAME(GL_CW),
    LAMPA_NAME(GL_FLAT), LAMPA_NAME(GL_SMOOTH),
    // lights, light model, materials (GL 2.1 section 2.14)
    LAMPA_NAME(GL_AMBIENT), LAMPA_NAME(GL_DIFFUSE), LAMPA_NAME(GL_SPECULAR), LAMPA_NAME(GL_POSITION),
    LAMPA_NAME(GL_SPOT_DIRECTION), LAMPA_NAME(GL_SPOT_EXPONENT), LAMPA_NAME(GL_SPOT_CUTOFF),
    LAMPA_NAME(GL_CONSTANT_ATTENUATION), LAMPA_NAME(GL_LINEAR_ATTENUATION), LAMPA_NAME(GL_QUADRATIC_ATTENUATION),
    LAMPA_NAME(GL_LIGHT_MODEL_AMBIENT), LAMPA_NAME(GL_LIGHT_MODEL_LOCAL_VIEWER), LAMPA_NAME(GL_LIGHT_MODEL_TWO_SIDE),
    LAMPA_NAME(GL_LIGHT_MODEL_COLOR_CONTROL), LAMPA_NAME(GL_SEPARATE_SPECULAR_COLOR), LAMPA_NAME(GL_SINGLE_COLOR),
    LAMPA_NAME(GL_EMISSION), LAMPA_NAME(GL_SHININESS), LAMPA_NAME(GL_AMBIENT_AND_DIFFUSE),
    // arrays and draws
    LAMPA_NAME(GL_FLOAT), LAMPA_NAME(GL_UNSIGNED_INT), LAMPA_NAME(GL_UNSIGNED_BYTE), LAMPA_NAME(GL_TRIANGLES),
    // textures (GL 2.1 section 3.8)
    LAMPA_NAME(GL_UNPACK_ALIGNMENT), LAMPA_NAME(GL_PACK_ALIGNMENT), LAMPA_NAME(GL_RGBA), LAMPA_NAME(GL_RGBA8),
    LAMPA_NAME(GL_TEXTURE_BASE_LEVEL), LAMPA_NAME(GL_TEXTURE_MAX_LEVEL), LAMPA_NAME(GL_TEXTURE_MAG_FILTER),
    LAMPA_NAME(GL_TEXTURE_MIN_FILTER), LAMPA_NAME(GL_TEXTURE_WRAP_S), LAMPA_NAME(GL_TEXTURE_WRAP_T),
    LAMPA_NAME(GL_NEAREST), LAMPA_NAME(GL_LINEAR), LAMPA_NAME(GL_NEAREST_MIPMAP_NEAREST),
    LAMPA_NAME(GL_LINEAR_MIPMAP_NEAREST), LAMPA_NAME(GL_NEAREST_MIPMAP_LINEAR), LAMPA_NAME(GL_LINEAR_MIPMAP_LINEAR),
    LAMPA_NAME(GL_REPEAT), LAMPA_NAME(GL_CLAMP_TO_EDGE), LAMPA_NAME(GL_MIRRORED_REPEAT), LAMPA_NAME(GL_TEXTURE_ENV),
    LAMPA_NAME(GL_TEXTURE_ENV_MODE), LAMPA_NAME(GL_MODULATE),
};
#undef LAMPA_NAME

}  // namespace

std::string enumName(GLenum value) {
    if (value >= GL_LIGHT0 && value < GL_LIGHT0 + 8) return "GL_LIGHT" + std::to_string(value - GL_LIGHT0);
    for (const auto& [v, name] : kNames)
        if (v == value) return name;
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", unsigned(value));
    return buf;
}

std::string booleanName(GLint value) { return value ? "GL_TRUE" : "GL_FALSE"; }

std::string clearMaskText(GLbitfield mask) {
    std::string out;
    const auto add = [&](GLbitfield bit, const char* name) {
        if (!(mask & bit)) return;
        if (!out.empty()) out += " | ";
        out += name;
        mask &= ~bit;
    };
    add(GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT");
    add(GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT");
    if (mask || out.empty()) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%X", unsigned(mask));
        out += out.empty() ? buf : std::string(" | ") + buf;
    }
    return out;
}

}  // namespace lampa::export_gl
