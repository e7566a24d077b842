#include "lampa/render_batch.h"

#include "job/provenance.h"

#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <optional>
#include <set>

#include "io/error.h"
#include "io/file_names.h"
#include "lampa/cli_common.h"
#include "io/output_files.h"
#include "job/provenance.h"
#include "lampa/progress_line.h"
#include "lampa/env_switches.h"

namespace lampa::cli {
namespace {

namespace fs = std::filesystem;

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    return s;
}

// The scene a view draws: its path and scene index (views sharing both share one load).
using SceneKey = std::pair<std::string, int>;
SceneKey sceneKey(const job::JobRequest& r) { return {r.scenePath, r.sceneIndex.value_or(-1)}; }

}  // namespace

job::Provenance renderProvenance(const vk::DeviceInfo& dev, const job::JobRequest& request, const job::Job& job) {
    job::Provenance p = job::provenanceOf(request, job);  // the one provenance set (docs/ci.md)
    p.renderer = "lampa render (Vulkan)";
    p.device = dev.deviceName;
    p.driver = dev.driverName + " " + dev.driverInfo;
    return p;
}

std::vector<ViewRequest> cameraViews(const Scene& scene, const job::JobRequest& request, const std::string& pattern) {
    const bool placeholder = pattern.find("{camera}") != std::string::npos || pattern.find("{index}") != std::string::npos;
    std::string pat = pattern;
    if (!placeholder) {
        const fs::path p(pattern);
        pat = (p.parent_path() / (p.stem().string() + "-{camera}" + p.extension().string())).string();
    }
    const size_t n = std::max<size_t>(scene.cameras.size(), 1);
    std::vector<ViewRequest> views;
    // A camera's name is data (io/file_names.h): it becomes one file-name component, never "..", never a
    // separator, so "{camera}" stays in the pattern's folder. Unnamed cameras are "camera<index>"; a name
    // taken by an earlier camera (after sanitising) gets "-c<index>", then "-2", ... (said on stderr).
    UniqueNames names;
    for (size_t i = 0; i < n; ++i) {
        ViewRequest v;
        v.request = request;
        v.request.camera = scene.cameras.empty() ? "auto" : std::to_string(i);
        const std::string index = std::to_string(i);
        const std::string wanted = scene.cameras.empty()            ? std::string("auto")
                                   : scene.cameras[i].name.empty() ? "camera" + index
                                                                   : fileNameComponent(scene.cameras[i].name);
        const UniqueNames::Taken name = names.take(wanted, "-c" + index);
        if (name.renamed)
            std::fprintf(stderr, "lampa: note: camera %s's file name %s is taken by an earlier camera; it is %s\n",
                         index.c_str(), wanted.c_str(), name.name.c_str());
        v.output = replaceAll(replaceAll(pat, "{camera}", name.name), "{index}", index);
        v.entry = "--camera all: camera " + index;
        views.push_back(std::move(v));
    }
    return views;
}

size_t renderViews(const std::vector<ViewRequest>& views, bool quiet, job::Job* preloaded, const std::string& viewsFile) {
    // Every input first, then every output checked, before any drawing (io/output_files.h): each a
    // lookup in OutputFiles' index, so n views cost O(n log n).
    OutputFiles outputs;
    if (!viewsFile.empty()) outputs.addInput(viewsFile, "the views file");
    std::vector<std::string> missing;  // every missing scene, reported together before anything is drawn
    std::set<std::string> seen;
    for (const ViewRequest& v : views) {
        job::declareInputs(v.request, outputs);
        std::error_code ec;
        if (seen.insert(v.request.scenePath).second && !std::filesystem::exists(v.request.scenePath, ec))
            missing.push_back(v.entry + ".scene: " + v.request.scenePath + ": no such file");
    }
    if (!missing.empty()) {
        std::string text = std::to_string(missing.size()) + " view(s) name a scene that does not exist:";
        for (const std::string& m : missing) text += "\n  " + m;
        throw InputError(text);
    }
    for (const ViewRequest& v : views) {
        try {
            outputs.declare(v.output, v.entry + " output");
        } catch (const OutputClash&) {
            throw;  // names both roles already
        } catch (const OutputError& e) {
            throw OutputError(v.entry + ": " + e.what());
        }
    }
    // Views grouped by scene, in the order each scene first appears: one load and one upload each.
    std::vector<SceneKey> order;
    std::map<SceneKey, std::vector<size_t>> byScene;
    for (size_t i = 0; i < views.size(); ++i) {
        auto [it, fresh] = byScene.try_emplace(sceneKey(views[i].request));
        if (fresh) order.push_back(it->first);
        it->second.push_back(i);
    }

    std::optional<job::Job> loaded;  // the scene being drawn: declared first, so that it outlives the renderer
    std::optional<vk::HeadlessRenderer> renderer;
    ProgressLine progress(views.size(), quiet);
    size_t written = 0;
    std::future<std::vector<uint8_t>> pending;  // the previous view's PNG, being encoded
    std::string pendingPath;
    const auto finishPending = [&] {
        if (!pending.valid()) return;
        outputs.write(pendingPath, pending.get());
        ++written;
    };
    for (const SceneKey& key : order) {
        const std::vector<size_t>& mine = byScene[key];
        const job::JobRequest& first = views[mine.front()].request;
        std::optional<job::Job> next;
        try {
            if (preloaded && key == sceneKey(views.front().request)) {
                next = std::move(*preloaded);
                preloaded = nullptr;
                if (!renderer) renderer.emplace(contextOptionsFromEnvironment());
            } else if (!renderer) {
                // The first scene loads while the device starts (job/render_job.h).
                next = job::prepareJob(first, [&] { renderer.emplace(contextOptionsFromEnvironment()); });
            } else {
                next = job::prepareJob(first);
            }
        } catch (const InputError& e) {
            throw InputError(views[mine.front()].entry + ": " + e.what());
        } catch (const UsageError& e) {
            throw UsageError(views[mine.front()].entry + ": " + e.what());
        }
        // The renderer keeps the scene by reference: it takes the scene in its final place. (The previous
        // scene went just before; the previous renderer draws nothing more and is replaced now.)
        loaded = std::move(next);
        noteApproximate(loaded->scene, first.scenePath);
        renderer->setScene(loaded->scene);
        // What a state file replaces, restored before each view (views of one scene are independent).
        const GlState gl0 = loaded->scene.gl;
        const std::vector<Material> materials0 = loaded->scene.materials;
        for (size_t i : mine) {
            const ViewRequest& v = views[i];
            progress.step(v.output);
            loaded->scene.gl = gl0;
            loaded->scene.materials = materials0;
            try {
                job::completeJob(*loaded, v.request);
            } catch (const InputError& e) {
                throw InputError(v.entry + ": " + e.what());
            } catch (const UsageError& e) {
                throw UsageError(v.entry + ": " + e.what());
            }
            // The PNG of this view is encoded on a second thread while the next view draws; files are
            // still written on this thread, in order.
            Image image = renderer->render(loaded->view, loaded->frame);
            job::Provenance prov = renderProvenance(renderer->deviceInfo(), v.request, *loaded);
            outputs.addInputs(loaded->inputFiles);
            finishPending();
            pending = std::async(std::launch::async, [image = std::move(image), prov = std::move(prov)] {
                return job::provenancePng(image, prov);
            });
            pendingPath = v.output;
        }
    }
    finishPending();
    progress.finish();
    if (renderer && renderer->validationMessageCount() > 0)
        throw DeviceError(std::to_string(renderer->validationMessageCount()) + " Vulkan validation message(s)");
    outputs.commit();
    if (!quiet) std::printf("lampa: wrote %zu image(s) from %zu scene(s) with one device\n", written, order.size());
    return written;
}

}  // namespace lampa::cli
