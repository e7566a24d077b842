// The job layer: what `lampa render`, `lampa reference`, `lampa view` and `lampa compare SCENE...` share
// before they draw. One request (scene path, scene index, camera choice, state file, size given or not)
// becomes one Job: the loaded Scene (its warnings printed), the selected Camera, the state file applied,
// the final frame size, the ViewSetup, and the files read, for OutputFiles (io/output_files.h).
// Every rule of that preparation is here, once: which camera "" / "auto" / "2" / "door" means, that a
// state file's size applies unless --size was given, that a bad scene is reported before a missing device,
// and the image-memory budget (docs/reliability.md, "Limits").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "io/file_access.h"
#include "scene/frame_settings.h"
#include "gltf/gltf_loader.h"
#include "io/output_files.h"
#include "scene/scene.h"

namespace lampa::job {

// The image buffers one render may take: width * height * bytesPerPixel <= bytes.
struct ImageBudget {
    uint64_t bytesPerPixel = 0;
    uint64_t bytes = 0;
};

struct JobRequest {
    std::string scenePath;
    std::optional<int> sceneIndex;      // --scene; unset: the file's default scene (a negative one is refused)
    std::string camera;                 // --camera: index, camera or node name, "auto"; "": first camera, else auto
    std::string statePath;              // --state (a state saved by lampa view); "": none
    std::optional<glm::ivec2> size;     // --size when given: it wins over the state file's size
    FrameSettings frame;                // the size without --size or state, and the background
    bool backgroundGiven = false;       // --background given: it wins over the scene's clearColor (1.1)
    std::optional<ImageBudget> budget;  // refused with UsageError "--size ..." when over it
    LoadLimits limits;                  // the loader's limits (the CLI reads LAMPA_MAX_* into them)
};

struct Job {
    Scene scene;
    Camera camera;
    // Index into scene.cameras of the selected camera, or kAutoFitCamera; kStateCamera when the camera
    // came from the state file.
    int cameraIndex = kAutoFitCamera;
    FrameSettings frame;  // the final size and the background
    ViewSetup view;       // camera seen at frame's size
    // Every file the job read (the scene, its buffers and images, the state file): no output may be one.
    std::vector<FileId> inputFiles;
    std::string stateSha256;  // SHA-256 (hex) of the state file's bytes, when the request had one
};
inline constexpr int kStateCamera = -2;

// What can be checked before any work: the budget when the size is already known (--size, or no state
// file), and the request's own files as inputs of `outputs`. Call it before declaring the outputs.
void declareInputs(const JobRequest& request, OutputFiles& outputs);

// Loads and prepares the job. `meanwhile`, when given, runs on this thread while the scene loads on another
// (`lampa render` starts the Vulkan device there); a scene error is thrown before an error of `meanwhile`,
// as when the two ran one after the other. Throws InputError / UsageError as the core functions do.
Job prepareJob(const JobRequest& request, const std::function<void()>& meanwhile = {});

// The part of prepareJob after the load, on job.scene as loaded (batch rendering: one load, many views):
// the camera, the size, the state file (applied to job.scene: the caller restores the scene's GL state and
// materials between views), the view and the input files.
void completeJob(Job& job, const JobRequest& request);

// Throws UsageError naming the size, the need and the budget (and how to raise it, LAMPA_MAX_IMAGE_MEMORY)
// when width * height * bytesPerPixel is over the budget.
void checkImageBudget(int width, int height, const ImageBudget& budget, const char* what = "--size");

// Prints each of the scene's warnings to stderr ("lampa: warning: ...").
void printWarnings(const Scene& scene);

}  // namespace lampa::job
