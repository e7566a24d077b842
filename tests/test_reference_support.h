// Scenes built in code for the reference and agreement tests (no loader needed).
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"
#include "scene/scene.h"

namespace lampa::test {

// A camera at (0,0,distance) looking down -z, GL's default eye orientation.
inline Camera axisCamera(float distance, float yfov = 0.8f) {
    Camera c;
    c.name = "axis";
    c.yfov = yfov;
    c.znear = 0.1f;
    c.zfar = 100.0f;
    c.world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, distance));
    return c;
}

// Appends a primitive made of triangles (positions in counter-clockwise order, one normal for all) and draws it.
inline int addTriangles(Scene& scene, const std::vector<glm::vec3>& positions, glm::vec3 normal, int material,
                        const glm::mat4& world = glm::mat4(1.0f)) {
    Primitive p;
    for (const glm::vec3& pos : positions) {
        Vertex v;
        v.position = pos;
        v.normal = normal;
        p.indices.push_back(uint32_t(p.vertices.size()));
        p.vertices.push_back(v);
    }
    p.material = material;
    scene.primitives.push_back(p);
    DrawItem d;
    d.primitive = int(scene.primitives.size()) - 1;
    d.world = world;
    d.mirrored = glm::determinant(glm::mat3(world)) < 0;
    d.nodeName = "node" + std::to_string(d.primitive);
    scene.draws.push_back(d);
    return d.primitive;
}

// A square [-h,h]^2 in the z = 0 plane facing +z, as two CCW triangles.
inline std::vector<glm::vec3> square(float h) {
    return {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, -h, 0}, {h, h, 0}, {-h, h, 0}};
}

// The lecture's worked example: one directional light along the view axis, material and light colours in
// 1/255 units giving (40, 30, 110) with an infinite viewer and no global ambient.
inline Scene workedExampleScene() {
    Scene s;
    s.name = "worked-example";
    s.sourcePath = "worked-example (in code)";
    s.gl.lighting = true;
    s.gl.lightModel.ambient = {0, 0, 0, 1};
    GlLight& l = s.gl.lights[0];
    l.enabled = true;
    l.position = {0, 0, 1, 0};
    l.diffuse = glm::vec4(100, 0, 200, 255) / 255.0f;
    l.specular = glm::vec4(20, 30, 50, 255) / 255.0f;
    l.ambient = glm::vec4(0, 0, 30, 255) / 255.0f;
    Material m;
    m.name = "worked";
    m.gl.front.diffuse = {0.2f, 1.0f, 0.15f, 1};
    m.gl.front.specular = {1, 1, 1, 1};
    m.gl.front.ambient = {0.5f, 0.4f, 1.0f, 1};
    m.gl.front.shininess = 10;
    m.gl.back = m.gl.front;
    s.materials.push_back(m);
    addTriangles(s, square(1.0f), {0, 0, 1}, 0);
    s.cameras.push_back(axisCamera(3.0f));
    s.boundsMin = {-1, -1, 0};
    s.boundsMax = {1, 1, 0};
    return s;
}

// Unlit, asymmetric: a red triangle in the upper-left quadrant and a green one in the lower-right,
// to check that both conventions come back top row first, in the same orientation.
inline Scene asymmetricScene() {
    Scene s;
    s.name = "asymmetric";
    s.sourcePath = "asymmetric (in code)";
    s.gl.lighting = false;
    addTriangles(s, {{-0.9f, 0.2f, 0}, {-0.2f, 0.2f, 0}, {-0.9f, 0.9f, 0}}, {0, 0, 1}, -1);
    for (Vertex& v : s.primitives.back().vertices) v.color = {1, 0, 0, 1};
    addTriangles(s, {{0.2f, -0.9f, 0}, {0.9f, -0.9f, 0}, {0.9f, -0.2f, 0}}, {0, 0, 1}, -1);
    for (Vertex& v : s.primitives.back().vertices) v.color = {0, 1, 0, 1};
    Camera c;
    c.name = "ortho";
    c.type = Camera::Type::Orthographic;
    c.xmag = c.ymag = 1;
    c.znear = 0.1f;
    c.zfar = 10;
    c.world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2));
    s.cameras.push_back(c);
    return s;
}

}  // namespace lampa::test
