// Helpers for tests: scenes built in code, pixel access, corpus location.
#pragma once

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <glm/glm.hpp>

#include "test_paths.h"
#include "scene/camera.h"
#include "image/image.h"
#include "scene/scene.h"

namespace lampa::test {

// A square of (n x n) quads in the z = 0 plane spanning [-size, size]^2, normal +z, CCW seen from +z.
inline Primitive squareGrid(int n, float size, glm::vec4 color = {1, 1, 1, 1}) {
    Primitive p;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            Vertex v;
            v.position = {-size + 2 * size * float(i) / float(n), -size + 2 * size * float(j) / float(n), 0};
            v.normal = {0, 0, 1};
            v.color = color;
            p.vertices.push_back(v);
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, b, d, a, d, c});
        }
    return p;
}

// One primitive, one material, drawn once under `world`, camera at (0,0,3) looking down -z.
inline Scene singleSurfaceScene(const Primitive& prim, const Material& material, glm::mat4 world = glm::mat4(1)) {
    Scene s;
    s.name = "test";
    s.sourcePath = "test-scene";
    s.primitives.push_back(prim);
    s.primitives.back().material = 0;
    s.materials.push_back(material);
    s.meshes.push_back({"mesh", {0}});
    DrawItem d;
    d.primitive = 0;
    d.world = world;
    d.mirrored = glm::determinant(glm::mat3(world)) < 0;
    s.draws.push_back(d);
    Camera c;
    c.name = "front";
    c.yfov = 0.8f;
    c.znear = 0.5f;
    c.zfar = 20.0f;
    c.world = glm::mat4(1);
    c.world[3] = glm::vec4(0, 0, 3, 1);
    s.cameras.push_back(c);
    s.gl.lighting = true;
    s.boundsMin = glm::vec3(-1, -1, 0);
    s.boundsMax = glm::vec3(1, 1, 0);
    return s;
}

inline glm::ivec4 pixelAt(const Image& img, int x, int y) {
    const uint8_t* p = img.pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
}

inline glm::ivec4 centre(const Image& img) { return pixelAt(img, img.width / 2, img.height / 2); }

// Conversion of a clamped float colour to an 8-bit unorm channel as llvmpipe/lavapipe do it: the product
// c * 255 in float, then round to nearest, ties to even (0.3f -> 76.5f -> 76; measured).
inline int toByte(float c) {
    const float scaled = std::fmin(std::fmax(c, 0.0f), 1.0f) * 255.0f;
    return int(std::nearbyint(scaled));
}

// Runs a shell command; returns its exit status (-1 if it did not exit normally) and stdout + stderr.
struct CommandResult {
    int status = -1;
    std::string output;
};
inline CommandResult runCommand(const std::string& command) {
    CommandResult r;
    FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    if (!p) return r;
    char buf[4096];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}
// The start of a shell command line that runs the rest under a private X server (tools/with_xvfb.sh): one
// screen WxHxDEPTH, the command stopped after `seconds` (exit 124). Not `xvfb-run -a`: under -j2 it can race
// another test for a display number, and Debian 12's can wait forever for a ready signal it already had.
inline std::string withXvfb(const std::string& screen, int seconds = 300) {
    return (std::string("bash '") + LAMPA_SOURCE_DIR + "/tools/with_xvfb.sh' -s ") + screen + " -t " + std::to_string(seconds) + " ";
}

// `build/lampa ARGS` (the binary under test).
// CI=true: a tool a test needs must be there (missing is a failure, not a skip).
inline bool underCi() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

inline CommandResult runLampa(const std::string& args) { return runCommand(std::string(LAMPA_BINARY) + " " + args); }

// A whole file's bytes ("" when it cannot be read): for tests that check a file was left as it was.
inline std::string fileText(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string corpusDir() { return LAMPA_CORPUS_DIR; }
inline bool haveCorpus() { return std::filesystem::is_directory(corpusDir()); }

}  // namespace lampa::test
