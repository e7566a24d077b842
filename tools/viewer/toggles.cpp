#include "viewer/toggles.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace lampa::viewer {
namespace {

std::vector<ToggleKey> makeTable() {
    std::vector<ToggleKey> t = {
        {Toggle::Lighting, -1, GLFW_KEY_L, false, "L", "lighting", 2},
        {Toggle::Normalize, -1, GLFW_KEY_N, false, "N", "normalize", 2},
        {Toggle::RescaleNormal, -1, GLFW_KEY_R, false, "R", "rescale normal", 2},
        {Toggle::ShadeModel, -1, GLFW_KEY_F, false, "F", "shade model", 2},
        {Toggle::CullFace, -1, GLFW_KEY_C, false, "C", "cull face (override)", 5},
        {Toggle::TwoSide, -1, GLFW_KEY_T, false, "T", "two-side (override)", 3},
        {Toggle::LocalViewer, -1, GLFW_KEY_V, false, "V", "local viewer", 2},
        {Toggle::ColorControl, -1, GLFW_KEY_K, false, "K", "separate specular", 2},
        {Toggle::FrontFace, -1, GLFW_KEY_O, false, "O", "front face", 2},
    };
    static const char* kLightKeys[kMaxLights] = {"Shift+0", "Shift+1", "Shift+2", "Shift+3",
                                                 "Shift+4", "Shift+5", "Shift+6", "Shift+7"};
    static const char* kLightLabels[kMaxLights] = {"light 0", "light 1", "light 2", "light 3",
                                                   "light 4", "light 5", "light 6", "light 7"};
    for (int i = 0; i < kMaxLights; ++i)
        t.push_back({Toggle::Light0, i, GLFW_KEY_0 + i, true, kLightKeys[i], kLightLabels[i], 2});
    return t;
}

const char* onOff(bool b) { return b ? "on" : "off"; }

}  // namespace

const std::vector<ToggleKey>& toggleKeys() {
    static const std::vector<ToggleKey> kTable = makeTable();  // immutable constant table
    return kTable;
}

const ToggleKey* findToggle(int key, bool modifier) {
    for (const ToggleKey& t : toggleKeys())
        if (t.key == key && t.withModifier == modifier) return &t;
    return nullptr;
}

void applyToggle(Scene& s, const ToggleKey& t) {
    GlState& gl = s.gl;
    switch (t.toggle) {
        case Toggle::Lighting: gl.lighting = !gl.lighting; break;
        case Toggle::Normalize: gl.normalize = !gl.normalize; break;
        case Toggle::RescaleNormal: gl.rescaleNormal = !gl.rescaleNormal; break;
        case Toggle::ShadeModel:
            gl.shadeModel = gl.shadeModel == ShadeModel::Smooth ? ShadeModel::Flat : ShadeModel::Smooth;
            break;
        case Toggle::CullFace:
            // unset (glTF per material) -> NONE -> BACK -> FRONT -> FRONT_AND_BACK -> unset
            if (!gl.cullFace) gl.cullFace = CullMode::None;
            else if (*gl.cullFace == CullMode::None) gl.cullFace = CullMode::Back;
            else if (*gl.cullFace == CullMode::Back) gl.cullFace = CullMode::Front;
            else if (*gl.cullFace == CullMode::Front) gl.cullFace = CullMode::FrontAndBack;
            else gl.cullFace.reset();
            break;
        case Toggle::TwoSide:
            if (!gl.lightModel.twoSide) gl.lightModel.twoSide = true;
            else if (*gl.lightModel.twoSide) gl.lightModel.twoSide = false;
            else gl.lightModel.twoSide.reset();
            break;
        case Toggle::LocalViewer: gl.lightModel.localViewer = !gl.lightModel.localViewer; break;
        case Toggle::ColorControl:
            gl.lightModel.colorControl = gl.lightModel.colorControl == ColorControl::SingleColor
                                             ? ColorControl::SeparateSpecular
                                             : ColorControl::SingleColor;
            break;
        case Toggle::FrontFace: gl.frontFace = gl.frontFace == FrontFace::CCW ? FrontFace::CW : FrontFace::CCW; break;
        case Toggle::Light0: gl.lights[size_t(t.lightIndex)].enabled = !gl.lights[size_t(t.lightIndex)].enabled; break;
    }
}

std::string toggleValue(const Scene& s, const ToggleKey& t) {
    const GlState& gl = s.gl;
    switch (t.toggle) {
        case Toggle::Lighting: return onOff(gl.lighting);
        case Toggle::Normalize: return onOff(gl.normalize);
        case Toggle::RescaleNormal: return onOff(gl.rescaleNormal);
        case Toggle::ShadeModel: return toString(gl.shadeModel);
        case Toggle::CullFace: return gl.cullFace ? toString(*gl.cullFace) : "glTF (per material)";
        case Toggle::TwoSide: return gl.lightModel.twoSide ? onOff(*gl.lightModel.twoSide) : "glTF (per material)";
        case Toggle::LocalViewer: return onOff(gl.lightModel.localViewer);
        case Toggle::ColorControl: return toString(gl.lightModel.colorControl);
        case Toggle::FrontFace: return toString(gl.frontFace);
        case Toggle::Light0: return onOff(gl.lights[size_t(t.lightIndex)].enabled);
    }
    return "?";
}

}  // namespace lampa::viewer
