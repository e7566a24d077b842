#include "job/render_job.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <future>

#include "io/error.h"
#include "gltf/gltf_loader.h"
#include "scene/state_json.h"

namespace lampa::job {

namespace {

// The size the job draws at before the state file is read: --size, else the default.
glm::ivec2 requestedSize(const JobRequest& r) {
    return r.size ? *r.size : glm::ivec2(r.frame.width, r.frame.height);
}

}  // namespace

void checkImageBudget(int width, int height, const ImageBudget& budget, const char* what) {
    const uint64_t need = uint64_t(width) * uint64_t(height) * budget.bytesPerPixel;
    if (need > budget.bytes)
        throw UsageError(std::string(what) + " " + std::to_string(width) + "x" + std::to_string(height) +
                         " needs about " + std::to_string(need >> 20) + " MiB of image buffers (" +
                         std::to_string(budget.bytesPerPixel) + " bytes per pixel), over the budget of " +
                         std::to_string(budget.bytes >> 20) + " MiB (LAMPA_MAX_IMAGE_MEMORY=BYTES raises it)");
}

void printWarnings(const Scene& scene) {
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "lampa: warning: %s\n", w.c_str());
}

void declareInputs(const JobRequest& r, OutputFiles& outputs) {
    // The final size is known now unless a state file may still supply it.
    if (r.budget && (r.statePath.empty() || r.size)) {
        const glm::ivec2 s = requestedSize(r);
        checkImageBudget(s.x, s.y, *r.budget);
    }
    outputs.addInput(r.scenePath, "the scene");
    if (!r.statePath.empty()) outputs.addInput(r.statePath, "the state file");
}

Job prepareJob(const JobRequest& r, const std::function<void()>& meanwhile) {
    const LoadOptions lo{.sceneIndex = r.sceneIndex, .limits = r.limits};
    Job job;
    if (meanwhile) {
        // Two cores: the scene loads (JSON, buffers, textures) while `meanwhile` runs here. A bad file is mostly refused
        // by the document's own checks (LoadOptions::documentChecked), a millisecond or two in: `meanwhile` (a
        // device start costs ~40 ms, more under the validation layer; measured: CorpusCli's 397 refused renders)
        // waits for them, at most kDocumentWait (a document of millions of objects), and then runs beside the rest
        // of the load.
        constexpr auto kDocumentWait = std::chrono::milliseconds(20);
        std::promise<bool> checkedPromise;  // true: the checks passed; false: the file was refused by them
        std::future<bool> checked = checkedPromise.get_future();
        bool told = false;  // the loading thread's alone
        LoadOptions withSignal = lo;
        withSignal.documentChecked = [&] {
            told = true;
            checkedPromise.set_value(true);
        };
        std::future<Scene> loading = std::async(std::launch::async, [&] {
            try {
                return loadScene(r.scenePath, withSignal);
            } catch (...) {
                if (!told) checkedPromise.set_value(false);
                throw;
            }
        });
        const bool refusedEarly = checked.wait_for(kDocumentWait) == std::future_status::ready && !checked.get();
        if (refusedEarly || loading.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            job.scene = loading.get();  // throws for a refused file, before anything has started
            meanwhile();
            printWarnings(job.scene);
            completeJob(job, r);
            return job;
        }
        std::exception_ptr failure;
        try {
            meanwhile();
        } catch (...) {
            failure = std::current_exception();
        }
        job.scene = loading.get();  // a bad scene first
        if (failure) std::rethrow_exception(failure);
    } else {
        job.scene = loadScene(r.scenePath, lo);
    }
    printWarnings(job.scene);
    completeJob(job, r);
    return job;
}

void completeJob(Job& job, const JobRequest& r) {
    job.cameraIndex = selectCameraIndex(job.scene, r.camera);
    job.camera = job.cameraIndex == kAutoFitCamera ? autoFitCamera(job.scene)
                                                   : job.scene.cameras[size_t(job.cameraIndex)];
    job.frame = r.frame;
    const glm::ivec2 size = requestedSize(r);
    job.frame.width = size.x;
    job.frame.height = size.y;
    // LAMPA_fixed_function 1.1: a scene that names its framebuffer size (viewport) and glClearColor (an
    // imported program's) gives them to a request whose size / background were not given.
    if (!r.size && job.scene.viewport) {
        job.frame.width = job.scene.viewport->x;
        job.frame.height = job.scene.viewport->y;
    }
    if (!r.backgroundGiven && job.scene.clearColor) job.frame.background = *job.scene.clearColor;
    job.inputFiles = job.scene.inputFiles;
    if (!r.statePath.empty()) {  // docs/viewer.md: a state saved by the viewer reproduces its screenshot
        const nlohmann::json state = readStateFile(r.statePath, &job.stateSha256);
        applyState(job.scene, job.camera, state, r.statePath);
        if (!r.size) stateSize(state, job.frame.width, job.frame.height, r.statePath);
        job.cameraIndex = kStateCamera;
        FileId id;
        if (fileIdOf(r.statePath, id)) job.inputFiles.push_back(id);
    }
    if (r.budget) checkImageBudget(job.frame.width, job.frame.height, *r.budget);
    job.view = viewSetup(job.camera, job.frame.width, job.frame.height);
}

}  // namespace lampa::job
