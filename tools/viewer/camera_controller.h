// Orbit / pan / zoom / fly control of a lampa::Camera. The camera is kept exactly as given (a file's
// camera renders bit for bit like `lampa render --camera`) until the user moves it; every move rebuilds
// its world matrix from (target, yaw, pitch, distance) with +y up.
#pragma once

#include "scene/scene.h"

namespace lampa::viewer {

class CameraController {
public:
    // `scene` provides the bounds (orbit target and speeds).
    CameraController(const Scene& scene, const Camera& camera);

    // Replaces the camera (a file camera or "auto"); the orbit target is put in front of it.
    void reset(const Camera& camera);

    void orbit(float dxPixels, float dyPixels);  // left drag
    void pan(float dxPixels, float dyPixels);    // right / middle drag
    void zoom(float scrollSteps);                // wheel: closer for positive steps
    void spin(float radians);                    // about the target, as a drag to the left turns (--orbit)
    // Fly in camera axes (x right, y up, z backward), `seconds` of movement at the scene-scaled speed.
    void fly(float right, float up, float backward, float seconds);

    const Camera& camera() const { return camera_; }
    glm::vec3 target() const { return target_; }
    float distance() const { return distance_; }

private:
    void rebuild();

    Camera camera_;
    glm::vec3 sceneCentre_{0};
    float sceneRadius_ = 1;
    glm::vec3 target_{0};
    float yaw_ = 0, pitch_ = 0, distance_ = 1;
};

}  // namespace lampa::viewer
