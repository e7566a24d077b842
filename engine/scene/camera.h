// Cameras as GL matrices (column-major, GL clip convention: y up, z in [-1,1]).
// Both renderers use exactly these float matrices; the Vulkan side adapts the clip convention
// with a negative viewport height and depth clip control (docs/exactness.md).
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lampa {

struct ViewSetup {
    glm::mat4 view{1.0f};        // world -> eye (the modelview when glLight(GL_POSITION) is called)
    glm::mat4 projection{1.0f};  // eye -> clip, GL convention
    glm::vec3 eyeWorld{0};
    std::string cameraName;
};

// glTF's perspective (finite or infinite) and orthographic projections.
glm::mat4 projectionMatrix(const Camera& camera, float targetAspect);

// Rigid inverse of a camera-to-world matrix (scale is removed first).
glm::mat4 viewMatrix(const glm::mat4& cameraWorld);

// A camera that frames the scene's bounds, looking down -z from +z, a little from above.
Camera autoFitCamera(const Scene& scene);

// Selects a camera by index ("0") or by camera / node name; empty selects the first camera,
// or an auto-fit camera when the scene has none. Throws UsageError naming the choices.
Camera selectCamera(const Scene& scene, const std::string& nameOrIndex);
// The same choice as an index into scene.cameras, or kAutoFitCamera for the auto-fit camera (the first
// camera of that name when several share it).
inline constexpr int kAutoFitCamera = -1;
int selectCameraIndex(const Scene& scene, const std::string& nameOrIndex);

ViewSetup viewSetup(const Camera& camera, int width, int height);

}  // namespace lampa
