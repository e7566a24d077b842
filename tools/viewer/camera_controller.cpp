#include "viewer/camera_controller.h"

#include <algorithm>
#include <cmath>

namespace lampa::viewer {
namespace {

constexpr float kOrbitRadiansPerPixel = 0.005f;
constexpr float kMaxPitch = 1.55f;  // just under 90 degrees: the +y up vector stays defined

// The direction from the target to the eye (the camera's +z axis) for a yaw about +y and a pitch.
glm::vec3 backward(float yaw, float pitch) {
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

}  // namespace

CameraController::CameraController(const Scene& scene, const Camera& camera) {
    glm::vec3 lo = scene.boundsMin, hi = scene.boundsMax;
    if (scene.draws.empty() || !(hi.x >= lo.x)) lo = glm::vec3(-1), hi = glm::vec3(1);
    sceneCentre_ = 0.5f * (lo + hi);
    sceneRadius_ = std::max(0.5f * glm::length(hi - lo), 1e-3f);
    reset(camera);
}

void CameraController::reset(const Camera& camera) {
    camera_ = camera;
    const glm::vec3 eye(camera.world[3]);
    glm::vec3 z(camera.world[2]);
    z = glm::length(z) > 0 ? glm::normalize(z) : glm::vec3(0, 0, 1);
    pitch_ = std::asin(std::clamp(z.y, -1.0f, 1.0f));
    pitch_ = std::clamp(pitch_, -kMaxPitch, kMaxPitch);
    yaw_ = std::atan2(z.x, z.z);
    // Orbit about the point in front of the camera nearest the scene's centre.
    distance_ = glm::dot(sceneCentre_ - eye, -z);
    if (!(distance_ > 0.05f * sceneRadius_)) distance_ = sceneRadius_;
    target_ = eye - z * distance_;
}

void CameraController::rebuild() {
    const glm::vec3 z = backward(yaw_, pitch_);
    const glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), z));
    const glm::vec3 y = glm::cross(z, x);
    const glm::vec3 eye = target_ + z * distance_;
    camera_.world = glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(eye, 1));
    // Keep the scene inside a finite far plane however far the user zooms out.
    if (camera_.zfar) camera_.zfar = std::max(*camera_.zfar, distance_ + 2.0f * sceneRadius_);
}

void CameraController::orbit(float dx, float dy) {
    yaw_ -= dx * kOrbitRadiansPerPixel;
    pitch_ = std::clamp(pitch_ + dy * kOrbitRadiansPerPixel, -kMaxPitch, kMaxPitch);
    rebuild();
}

void CameraController::spin(float radians) {
    yaw_ += radians;
    rebuild();
}

void CameraController::pan(float dx, float dy) {
    const glm::vec3 x = glm::normalize(glm::vec3(camera_.world[0])), y = glm::normalize(glm::vec3(camera_.world[1]));
    const float unitsPerPixel = distance_ * 0.0015f;
    target_ += (-dx * x + dy * y) * unitsPerPixel;
    rebuild();
}

void CameraController::zoom(float steps) {
    const float factor = std::pow(0.9f, steps);
    distance_ = std::clamp(distance_ * factor, 1e-3f * sceneRadius_, 100.0f * sceneRadius_);
    if (camera_.type == Camera::Type::Orthographic) {
        camera_.xmag *= factor;
        camera_.ymag *= factor;
    }
    rebuild();
}

void CameraController::fly(float right, float up, float back, float seconds) {
    if (right == 0 && up == 0 && back == 0) return;
    const glm::vec3 x = glm::normalize(glm::vec3(camera_.world[0])), y = glm::normalize(glm::vec3(camera_.world[1])),
                    z = glm::normalize(glm::vec3(camera_.world[2]));
    const float speed = 0.75f * sceneRadius_;  // scene radii per second
    target_ += (right * x + up * y + back * z) * speed * seconds;
    rebuild();
}

}  // namespace lampa::viewer
