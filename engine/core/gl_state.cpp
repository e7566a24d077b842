#include "core/gl_state.h"

namespace lampa {

const char* toString(CullMode m) {
    switch (m) {
        case CullMode::None: return "NONE";
        case CullMode::Front: return "FRONT";
        case CullMode::Back: return "BACK";
        case CullMode::FrontAndBack: return "FRONT_AND_BACK";
    }
    return "?";
}
const char* toString(FrontFace f) { return f == FrontFace::CCW ? "CCW" : "CW"; }
const char* toString(ShadeModel s) { return s == ShadeModel::Smooth ? "SMOOTH" : "FLAT"; }
const char* toString(ColorControl c) {
    return c == ColorControl::SingleColor ? "SINGLE_COLOR" : "SEPARATE_SPECULAR_COLOR";
}
const char* toString(ColorMaterialMode m) {
    switch (m) {
        case ColorMaterialMode::None: return "NONE";
        case ColorMaterialMode::Emission: return "EMISSION";
        case ColorMaterialMode::Ambient: return "AMBIENT";
        case ColorMaterialMode::Diffuse: return "DIFFUSE";
        case ColorMaterialMode::Specular: return "SPECULAR";
        case ColorMaterialMode::AmbientAndDiffuse: return "AMBIENT_AND_DIFFUSE";
    }
    return "?";
}
const char* toString(Face f) {
    switch (f) {
        case Face::Front: return "FRONT";
        case Face::Back: return "BACK";
        case Face::FrontAndBack: return "FRONT_AND_BACK";
    }
    return "?";
}

}  // namespace lampa
