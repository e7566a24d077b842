// A views file for `lampa render --views VIEWS.json`: a JSON array of views, each
//   {"scene": "room.gltf", "camera": "door" | 2, "state": "shot.json", "size": [1280, 720] | "1280x720",
//    "background": "0,0,0,1" | "#rrggbb", "output": "door.png"}
// with "scene" and "output" required, "camera" or "state" (not both), and relative paths taken from the
// views file's folder. The file is untrusted input: anything else is an InputError naming the file and the
// entry ("views.json: [3].size: ..."), exit 2.
#pragma once

#include <string>
#include <vector>

#include "job/render_job.h"

namespace lampa::cli {

struct ViewRequest {
    job::JobRequest request;  // scene, camera, state, size, background (defaults: `base`'s)
    std::string output;
    std::string entry;        // "views.json: [3]" for messages
    std::string viewsFile;    // the views file it came from: an input, so no output may be it (or a link to it)
};

// Reads and checks the whole file before anything is rendered. `base` carries what the command line
// gives every view (limits, budget, the default size and background).
std::vector<ViewRequest> readViewsFile(const std::string& path, const job::JobRequest& base);

}  // namespace lampa::cli
