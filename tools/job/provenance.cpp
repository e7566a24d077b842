#include "job/provenance.h"

#include <cstdio>
#include <filesystem>

#include "job/render_job.h"

namespace lampa::job {

std::string portablePath(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path p(path);
    if (!p.is_absolute()) return path;
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (ec) return p.filename().string();
    return p.lexically_normal().lexically_relative(cwd).generic_string();
}

Provenance sceneProvenance(const Scene& scene, const std::string& source, const std::string& camera,
                           const FrameSettings& frame) {
    Provenance p;
    p.source = source;
    if (scene.sceneIndex >= 0) p.sceneIndex = scene.sceneIndex;
    p.camera = camera;
    p.width = frame.width;
    p.height = frame.height;
    p.background = frame.background;
    p.approximate = scene.approximate;
    return p;
}

Provenance provenanceOf(const JobRequest& request, const Job& job) {
    Provenance p = sceneProvenance(job.scene, request.scenePath, job.camera.name, job.frame);
    p.stateFile = request.statePath;
    p.stateSha256 = job.stateSha256;
    return p;
}

TextChunks provenanceText(const Provenance& p) {
    TextChunks t{{"Software", std::string("lampa ") + LAMPA_VERSION}};
    const auto add = [&](const char* key, const std::string& value) {
        if (!value.empty()) t.emplace_back(key, value);
    };
    add("Renderer", p.renderer);
    add("Device", p.device);
    add("Driver", p.driver);
    add("GL_RENDERER", p.glRenderer);
    add("GL_VERSION", p.glVersion);
    if (!p.source.empty())
        add("Source", portablePath(p.source) + (p.comparedWith.empty() ? "" : " vs " + portablePath(p.comparedWith)));
    if (p.sceneIndex) add("Scene index", std::to_string(*p.sceneIndex));
    add("Camera", p.camera);
    if (p.width > 0) add("Size", std::to_string(p.width) + "x" + std::to_string(p.height));
    if (p.background) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.6g,%.6g", p.background->r, p.background->g, p.background->b,
                      p.background->a);
        add("Background", buf);
    }
    add("State file", p.stateFile.empty() ? "" : portablePath(p.stateFile));
    add("State SHA-256", p.stateSha256);
    add("Approximate", p.approximate);
    return t;
}

}  // namespace lampa::job
