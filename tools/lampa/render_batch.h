// `lampa render --views VIEWS.json` and `lampa render SCENE --camera all`: many views drawn by one Vulkan
// device with one pipeline set; each scene is loaded and uploaded once however many views name it. Every
// output goes through one OutputFiles (io/output_files.h): all the PNGs are written, or none is.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "job/provenance.h"
#include "job/render_job.h"
#include "lampa/views_file.h"
#include "vk/headless_renderer.h"

namespace lampa::cli {

// The PNG provenance of a lampa render (render and batches write the same set; job::provenancePng).
job::Provenance renderProvenance(const vk::DeviceInfo& device, const job::JobRequest& request, const job::Job& job);

// Renders every view (outputs declared and inputs registered first, then drawn scene by scene, committed
// together). `quiet`: no progress line, no summary. `preloaded`, when given, is a job of the first view's
// scene already loaded (--camera all loads it to list the cameras): it is used instead of loading it again.
// `viewsFile`: the views file the list came from (an input: no view may write it). Every scene is checked
// to exist first, and all the missing ones are reported together. Returns the number of images written.
size_t renderViews(const std::vector<ViewRequest>& views, bool quiet, job::Job* preloaded = nullptr,
                   const std::string& viewsFile = {});

// The views of --camera all: one per camera of `scene` (the auto-fit camera when it has none), output
// `pattern` with "{camera}" (the camera's name, made file-safe: at most 64 bytes, never "." or "..") and
// "{index}" replaced; a pattern with neither gets "-{camera}" before its extension ("shot.png" ->
// "shot-door.png"). An unnamed camera, or one whose name repeats, is "camera<index>".
std::vector<ViewRequest> cameraViews(const Scene& scene, const job::JobRequest& request, const std::string& pattern);

}  // namespace lampa::cli
