// The viewer's keyboard switches over the GL state, as one table: the key handler, the help overlay and
// the self-test all go through it, so what the help shows is what the keys do.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace lampa::viewer {

enum class Toggle {
    Lighting,       // glEnable(GL_LIGHTING)
    Normalize,      // GL_NORMALIZE
    RescaleNormal,  // GL_RESCALE_NORMAL
    ShadeModel,     // glShadeModel SMOOTH <-> FLAT
    CullFace,       // override: glTF per material -> NONE -> BACK -> FRONT -> FRONT_AND_BACK -> glTF
    TwoSide,        // override: glTF per material -> on -> off -> glTF
    LocalViewer,    // GL_LIGHT_MODEL_LOCAL_VIEWER
    ColorControl,   // GL_LIGHT_MODEL_COLOR_CONTROL single <-> separate specular
    FrontFace,      // glFrontFace CCW <-> CW
    Light0,         // GL_LIGHT0 .. GL_LIGHT7 follow in order
};

struct ToggleKey {
    Toggle toggle;
    int lightIndex;   // for Light0: which light; else -1
    int key;          // GLFW_KEY_*
    bool withModifier;  // Shift or Ctrl held
    const char* keyName;
    const char* label;
    int cycle;  // presses that return to the starting value
};

// Every switch, in help order.
const std::vector<ToggleKey>& toggleKeys();

// The switch bound to (key, modifier held), or nullptr.
const ToggleKey* findToggle(int key, bool modifier);

// Applies one press (cull face and two-side cycle through "unset": glTF per material).
void applyToggle(Scene& scene, const ToggleKey& t);

// The current value as text ("on", "FLAT", "glTF (per material)", ...).
std::string toggleValue(const Scene& scene, const ToggleKey& t);

}  // namespace lampa::viewer
