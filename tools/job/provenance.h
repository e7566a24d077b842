// The one set of PNG text chunks (provenance) that every PNG lampa writes carries: render, reference,
// compare's images and goldens (docs/ci.md, "PNG provenance"). Keys with nothing to say are left out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"
#include "scene/frame_settings.h"
#include "scene/scene.h"

namespace lampa::job {

struct Provenance {
    std::string renderer;              // "lampa (Vulkan)", the reference's rendererText(), "lampa compare (diff)"
    std::string device, driver;        // Vulkan device and driver (lampa renders)
    std::string glRenderer, glVersion; // GL_RENDERER, GL_VERSION (reference renders)
    std::string source;                // the scene path as given; an absolute one is made relative to the
                                       // working folder, so that no machine's paths end up in a PNG
    std::string comparedWith;          // an image compare's second image (Source: "A vs B")
    std::optional<int> sceneIndex;     // index in the file's "scenes"
    std::string camera;
    int width = 0, height = 0;
    std::optional<glm::vec4> background;
    std::string stateFile;             // --state, as given (relative like source)
    std::string stateSha256;           // SHA-256 (hex) of the state file's bytes
    std::string approximate;           // Scene::approximate (an import-trace --skip-unsupported scene)
};

// Software (lampa <version>), Renderer, Device, Driver, GL_RENDERER, GL_VERSION, Source, Scene index,
// Camera, Size, Background, State file, State SHA-256, Approximate: in that order, each only when known.
TextChunks provenanceText(const Provenance& p);

// The bytes of a PNG lampa writes: the image with the set `p` in its text chunks (render, batches,
// reference, compare, the viewer's F12). Throws OutputError.
inline std::vector<uint8_t> provenancePng(const ImageView& image, const Provenance& p) {
    return pngBytes(image, provenanceText(p));
}
inline std::vector<uint8_t> provenancePng(const Image& image, const Provenance& p) {
    return pngBytes(image, provenanceText(p));
}

struct Job;
struct JobRequest;
// The scene's part of the set, shared by every image drawn of a scene: source (`source`, as the caller
// names the scene), scene index, camera, size, background, approximate. The caller adds the renderer,
// device and driver or GL strings, and a state file when there is one.
Provenance sceneProvenance(const Scene& scene, const std::string& source, const std::string& camera,
                           const FrameSettings& frame);
// The job's part: sceneProvenance of the job's scene, camera and frame (source: the request's path),
// with the state file and its digest.
Provenance provenanceOf(const JobRequest& request, const Job& job);

// `path` as given when relative; an absolute path relative to the working folder (lexically).
std::string portablePath(const std::string& path);

}  // namespace lampa::job
