#include "compare/scene_suite.h"

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>

#include "compare/compare_results.h"
#include "core/camera.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "core/output_files.h"
#include "job/render_job.h"
#include "reference/reference_options.h"
#include "reference/reference_renderer.h"
#include "vk/headless_renderer.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;

std::string safeName(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
    return out.empty() ? "unnamed" : out.substr(0, 60);
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// "[3/12] scene camera" on stderr: rewritten in place on a terminal, one line each otherwise.
class Progress {
public:
    explicit Progress(size_t total) : total_(total), tty_(::isatty(::fileno(stderr)) != 0) {}
    void step(const std::string& scene, const std::string& camera) {
        ++done_;
        const std::string line = "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " + scene + " " + camera;
        if (tty_)
            std::fprintf(stderr, "\r\033[K%s ...", line.c_str());
        else
            std::fprintf(stderr, "%s\n", line.c_str());
    }
    ~Progress() {
        if (tty_ && done_) std::fputc('\n', stderr);
    }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

private:
    size_t total_, done_ = 0;
    bool tty_;
};

// Cameras to compare for one scene: every camera (an auto-fit one when it has none), or the job's.
std::vector<std::pair<int, Camera>> casesOf(const job::Job& job, const std::string& selection) {
    std::vector<std::pair<int, Camera>> out;
    if (selection == "all") {
        for (size_t i = 0; i < job.scene.cameras.size(); ++i) out.emplace_back(int(i), job.scene.cameras[i]);
        if (out.empty()) out.emplace_back(kAutoFitCamera, autoFitCamera(job.scene));
    } else {
        out.emplace_back(job.cameraIndex, job.camera);
    }
    return out;
}

void runCase(CaseResult& r, const Scene& scene, const Camera& cam, vk::HeadlessRenderer& lampaRenderer,
             reference::ReferenceRenderer& ref, const SuiteOptions& o, const fs::path& caseDir, const fs::path& out,
             OutputFiles& outputs) {
    using reference::ClipConvention;
    const FrameSettings& frame = o.frame;
    const ViewSetup view = viewSetup(cam, frame.width, frame.height);
    const bool wantGl = o.convention != "vulkan", wantVk = o.convention != "gl";
    fs::create_directories(caseDir);
    const auto rel = [&](const char* name) { return (caseDir / name).lexically_relative(out).generic_string(); };
    const auto save = [&](const char* name, const Image& img, const TextChunks& text, std::string& field) {
        outputs.write((caseDir / name).string(), pngBytes(img, text));
        field = rel(name);
    };

    auto t0 = std::chrono::steady_clock::now();
    const Image lampaImage = lampaRenderer.render(view, frame);
    r.lampaMs = msSince(t0);
    save("lampa.png", lampaImage, {{"renderer", "lampa (vulkan)"}, {"scene", r.scene}, {"camera", r.camera}}, r.lampaPng);
    Image refGl, refVk;
    if (wantGl) {
        t0 = std::chrono::steady_clock::now();
        refGl = ref.render(scene, view, frame, ClipConvention::Gl);
        r.referenceGlMs = msSince(t0);
        save("reference-gl.png", refGl, reference::provenanceText(ref, ClipConvention::Gl, r.scene, r.camera),
             r.referenceGlPng);
        r.vsGl = compareImages(refGl, lampaImage, o.tolerance);
        save("diff-gl.png", diffHeatmap(refGl, lampaImage), {}, r.diffGlPng);
    }
    if (wantVk) {
        t0 = std::chrono::steady_clock::now();
        refVk = ref.render(scene, view, frame, ClipConvention::Vulkan);
        r.referenceVulkanMs = msSince(t0);
        save("reference-vulkan.png", refVk, reference::provenanceText(ref, ClipConvention::Vulkan, r.scene, r.camera),
             r.referenceVulkanPng);
        r.vsVulkan = compareImages(refVk, lampaImage, o.tolerance);
        save("diff-vulkan.png", diffHeatmap(refVk, lampaImage), {}, r.diffVulkanPng);
    }
    if (wantGl && wantVk) {
        r.references = compareImages(refGl, refVk, 0);
        r.tieRule = classifyTieRule(lampaImage, refGl, refVk);
    }
    if (o.floatTarget) {
        const ClipConvention judged = wantVk ? ClipConvention::Vulkan : ClipConvention::Gl;
        r.floatVsReference =
            compareFloatImages(ref.renderFloat(scene, view, frame, judged), lampaRenderer.renderFloat(view, frame));
    }
    const ImageDiff& judged = wantVk ? *r.vsVulkan : *r.vsGl;
    r.status = judged.within(o.maxFraction) ? "pass" : "fail";
    if (r.status == "fail")
        r.message = std::to_string(judged.overTolerance) + " pixels over tolerance " + std::to_string(o.tolerance) +
                    " against the " + (wantVk ? "vulkan" : "gl") + "-convention reference";
}

void printSummary(const std::vector<CaseResult>& results, size_t bad, const std::string& resultsPath,
                  const std::string& reportPath) {
    for (const CaseResult* r : worstFirst(results)) {
        const ImageDiff* d = r->vsVulkan ? &*r->vsVulkan : r->vsGl ? &*r->vsGl : nullptr;
        std::printf("%-5s %s [%s]", r->status.c_str(), r->scene.c_str(), r->camera.c_str());
        if (d) std::printf(" differing %zu, max %d", d->differing, d->any.delta);
        if (r->tieRule) std::printf(", vs gl: %zu tie-rule + %zu lighting", r->tieRule->tieRule, r->tieRule->lighting);
        if (r->floatVsReference) std::printf(", float %.3f%% identical", r->floatVsReference->percentIdentical());
        if (!r->message.empty() && r->status == "error") std::printf(": %s", r->message.c_str());
        std::printf("\n");
    }
    std::printf("%zu of %zu cases pass; %s, %s\n", results.size() - bad, results.size(), resultsPath.c_str(),
                reportPath.c_str());
}

}  // namespace

size_t runSceneSuite(const std::vector<std::string>& scenes, const SuiteOptions& o) {
    const fs::path out(o.outDir);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw OutputError(o.outDir + ": cannot create: " + ec.message());
    const std::string resultsPath = (out / "results.json").string(), reportPath = (out / "report.html").string();
    // Every file of the run (images, results.json, report.html) is written at the end, together, or none
    // is (core/output_files.h); no scene may be replaced by one.
    OutputFiles outputs;
    for (const std::string& path : scenes) outputs.addInput(path);
    outputs.declare(resultsPath);
    outputs.declare(reportPath);

    // Prepare every scene's job first, so the progress line knows the number of cases.
    struct Loaded {
        std::string path;
        std::optional<job::Job> job;
        std::vector<std::pair<int, Camera>> cameras;
        std::string error;
    };
    std::vector<Loaded> loaded;
    size_t total = 0;
    for (const std::string& path : scenes) {
        Loaded l{path, std::nullopt, {}, {}};
        try {
            job::JobRequest request{.scenePath = path, .camera = o.camera == "all" ? "" : o.camera,
                                     .frame = o.frame, .limits = o.limits};
            l.job = job::prepareJob(request);
            outputs.addInputs(l.job->inputFiles);
            l.cameras = casesOf(*l.job, o.camera);
        } catch (const std::exception& e) {
            l.error = e.what();
        }
        total += l.error.empty() ? l.cameras.size() : 1;
        loaded.push_back(std::move(l));
    }

    reference::ReferenceRenderer ref(o.backend);
    RunInfo run;
    run.referenceRenderer = std::string("lampa reference (") + reference::toString(o.backend) + ")";
    run.glRenderer = ref.info().glRenderer;
    run.glVersion = ref.info().glVersion;
    run.convention = o.convention;
    run.tolerance = o.tolerance;
    run.maxFraction = o.maxFraction;

    std::vector<CaseResult> results;
    {
        Progress progress(total);
        for (size_t si = 0; si < loaded.size(); ++si) {
            Loaded& l = loaded[si];
            const fs::path sceneDir = out / (std::to_string(si) + "-" + safeName(fs::path(l.path).stem().string()));
            std::optional<vk::HeadlessRenderer> lampaRenderer;
            if (l.error.empty()) {
                try {
                    lampaRenderer.emplace(l.job->scene);  // one renderer per scene, reused for every camera
                    const vk::DeviceInfo dev = lampaRenderer->deviceInfo();
                    run.vulkanDevice = dev.deviceName;
                    run.vulkanDriver = dev.driverName + " " + dev.driverInfo;
                } catch (const std::exception& e) {
                    l.error = e.what();
                }
            }
            if (!l.error.empty()) {
                progress.step(l.path, "(error)");
                CaseResult r;
                r.scene = l.path;
                r.message = l.error;
                results.push_back(r);
                continue;
            }
            for (const auto& [index, cam] : l.cameras) {
                progress.step(l.path, cam.name);
                CaseResult r;
                r.scene = l.path;
                r.camera = cam.name;
                r.cameraIndex = index;
                r.width = o.frame.width;
                r.height = o.frame.height;
                try {
                    runCase(r, l.job->scene, cam, *lampaRenderer, ref, o,
                            sceneDir / (std::to_string(index) + "-" + safeName(cam.name)), out, outputs);
                } catch (const std::exception& e) {
                    r.status = "error";
                    r.message = e.what();
                }
                r.validationMessages = lampaRenderer->validationMessageCount();
                results.push_back(std::move(r));
            }
        }
    }

    outputs.write(resultsPath, resultsJson(run, results).dump(2) + "\n");
    outputs.write(reportPath, reportHtml(run, results));
    outputs.commit();
    size_t bad = 0;
    for (const CaseResult& r : results) bad += r.status != "pass";
    printSummary(results, bad, resultsPath, reportPath);
    return bad;
}

}  // namespace lampa::compare
