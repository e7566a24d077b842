#include "scene/camera.h"

#include <algorithm>
#include <cmath>

#include "io/error.h"

namespace lampa {

glm::mat4 projectionMatrix(const Camera& c, float targetAspect) {
    if (c.projection) return *c.projection;  // LAMPA_fixed_function 1.1: the program's own matrix, exact
    glm::mat4 p(0.0f);
    if (c.type == Camera::Type::Perspective) {
        const float aspect = c.aspect.value_or(targetAspect);
        const float f = 1.0f / std::tan(0.5f * c.yfov);
        p[0][0] = f / aspect;
        p[1][1] = f;
        p[2][3] = -1.0f;
        if (c.zfar) {
            const float n = c.znear, fa = *c.zfar;
            p[2][2] = (fa + n) / (n - fa);
            p[3][2] = 2.0f * fa * n / (n - fa);
        } else {
            p[2][2] = -1.0f;
            p[3][2] = -2.0f * c.znear;
        }
    } else {
        const float n = c.znear, fa = c.zfar.value_or(c.znear + 100.0f);
        p[0][0] = 1.0f / c.xmag;
        p[1][1] = 1.0f / c.ymag;
        p[2][2] = 2.0f / (n - fa);
        p[3][2] = (fa + n) / (n - fa);
        p[3][3] = 1.0f;
    }
    return p;
}

glm::mat4 viewMatrix(const glm::mat4& world) {
    glm::mat3 r(world);
    for (int i = 0; i < 3; ++i) {
        const float len = glm::length(r[i]);
        if (len > 0) r[i] /= len;
    }
    const glm::mat3 rt = glm::transpose(r);
    const glm::vec3 t = -(rt * glm::vec3(world[3]));
    glm::mat4 v(rt);
    v[3] = glm::vec4(t, 1.0f);
    return v;
}

Camera autoFitCamera(const Scene& scene) {
    Camera c;
    c.name = "auto";
    c.yfov = 0.8f;
    glm::vec3 lo = scene.boundsMin, hi = scene.boundsMax;
    if (scene.draws.empty() || !(hi.x >= lo.x)) lo = glm::vec3(-1), hi = glm::vec3(1);
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
    const float dist = radius / std::sin(0.5f * c.yfov) * 1.1f;
    // Look from +z, raised by 20 degrees, at the centre.
    const glm::vec3 dir = glm::normalize(glm::vec3(0.0f, std::sin(0.35f), std::cos(0.35f)));
    const glm::vec3 eye = centre + dir * dist;
    const glm::vec3 zaxis = dir;  // camera looks down -z
    const glm::vec3 xaxis = glm::normalize(glm::cross(glm::vec3(0, 1, 0), zaxis));
    const glm::vec3 yaxis = glm::cross(zaxis, xaxis);
    c.world = glm::mat4(glm::vec4(xaxis, 0), glm::vec4(yaxis, 0), glm::vec4(zaxis, 0), glm::vec4(eye, 1));
    c.znear = std::max(dist - radius * 1.5f, dist * 0.01f);
    c.zfar = dist + radius * 1.5f;
    return c;
}

int selectCameraIndex(const Scene& scene, const std::string& sel) {
    if (sel.empty()) return scene.cameras.empty() ? kAutoFitCamera : 0;
    if (sel == "auto") return kAutoFitCamera;
    if (std::all_of(sel.begin(), sel.end(), [](char ch) { return ch >= '0' && ch <= '9'; }) && sel.size() < 9) {
        const size_t i = std::stoul(sel);
        if (i < scene.cameras.size()) return int(i);
    }
    for (size_t i = 0; i < scene.cameras.size(); ++i)
        if (scene.cameras[i].name == sel) return int(i);
    std::string names;
    for (size_t i = 0; i < scene.cameras.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) + " \"" + scene.cameras[i].name + "\"";
    throw UsageError("--camera " + sel + ": no such camera in " + scene.sourcePath + " (cameras: " +
                     (names.empty() ? "none" : names) + ", or \"auto\")");
}

Camera selectCamera(const Scene& scene, const std::string& sel) {
    const int i = selectCameraIndex(scene, sel);
    return i == kAutoFitCamera ? autoFitCamera(scene) : scene.cameras[size_t(i)];
}

ViewSetup viewSetup(const Camera& camera, int width, int height) {
    ViewSetup v;
    v.view = viewMatrix(camera.world);
    v.projection = projectionMatrix(camera, float(width) / float(height));
    v.eyeWorld = glm::vec3(camera.world[3]);
    v.cameraName = camera.name;
    return v;
}

}  // namespace lampa
