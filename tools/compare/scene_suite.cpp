#include "compare/scene_suite.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <utility>

#include "compare/compare_results.h"
#include "compare/golden.h"
#include "compare/junit_xml.h"
#include "compare/replaced_folder.h"
#include "scene/camera.h"
#include "io/created_folders.h"
#include "io/error.h"
#include "io/file_access.h"
#include "image/image_compare.h"
#include "io/json_text.h"
#include "io/output_files.h"
#include "job/provenance.h"
#include "job/render_job.h"
#include "reference/reference_options.h"
#include "reference/reference_renderer.h"
#include "vk/headless_renderer.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// "[3/12] case" on stderr: rewritten in place on a terminal, one line each otherwise.
class Progress {
public:
    Progress(size_t total, bool quiet) : total_(total), tty_(::isatty(::fileno(stderr)) != 0), quiet_(quiet) {}
    void step(const std::string& name) {
        ++done_;
        if (quiet_) return;
        const std::string line = "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " + name;
        if (tty_)
            std::fprintf(stderr, "\r\033[K%s ...", line.c_str());
        else
            std::fprintf(stderr, "%s\n", line.c_str());
    }
    ~Progress() {
        if (tty_ && done_ && !quiet_) std::fputc('\n', stderr);
    }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

private:
    size_t total_, done_ = 0;
    bool tty_, quiet_;
};

// One scene of one file, loaded (or not).
struct Loaded {
    std::string path;
    std::optional<int> requestedIndex;
    std::optional<job::Job> job;
    std::string error;
};

std::optional<int> parseSceneIndex(const std::string& text) {
    if (text.empty() || text == "all") return std::nullopt;
    int v = -1;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < 0)
        throw UsageError("--scene " + text + ": expected a scene index (0, 1, ...) or all");
    return v;
}

Loaded load(const std::string& path, std::optional<int> index, const SuiteOptions& o, OutputFiles& outputs) {
    Loaded l{path, index, std::nullopt, {}};
    if (const auto tf = o.traceFrames.find(path); tf != o.traceFrames.end() && !tf->second.importError.empty()) {
        l.error = tf->second.importError;  // the frame could not be imported: nothing to load
        return l;
    }
    try {
        job::JobRequest request{.scenePath = path, .sceneIndex = index,
                                .camera = o.camera == "all" ? "" : o.camera,
                                .size = o.sizeGiven ? std::optional(glm::ivec2(o.frame.width, o.frame.height))
                                                    : std::nullopt,
                                .frame = o.frame, .backgroundGiven = o.backgroundGiven, .limits = o.limits};
        l.job = job::prepareJob(request);
        outputs.addInputs(l.job->inputFiles);
    } catch (const UsageError& e) {
        l.error = e.what();  // a camera the scene does not have: this scene's error, not the run's
    } catch (const InputError& e) {
        l.error = e.what();
    }
    return l;
}

// Every scene to draw: the default one of each file, the one --scene names, or each of them (--scene all).
std::vector<Loaded> loadAll(const std::vector<std::string>& scenes, const SuiteOptions& o, OutputFiles& outputs) {
    std::vector<Loaded> out;
    const std::optional<int> index = parseSceneIndex(o.scene);
    for (const std::string& path : scenes) {
        Loaded first = load(path, index, o, outputs);
        if (o.scene != "all" || !first.job) {
            out.push_back(std::move(first));
            continue;
        }
        const int count = int(first.job->scene.fileSceneCount), drawn = first.job->scene.sceneIndex;
        for (int i = 0; i < count; ++i) {
            if (i == drawn) out.push_back(std::move(first));
            else out.push_back(load(path, i, o, outputs));
        }
        if (count == 0) out.push_back(std::move(first));
    }
    return out;
}

struct PlannedCase {
    CaseKey key;
    size_t loaded;      // index into the loaded scenes
    Camera camera;
};

std::vector<PlannedCase> planCases(const std::vector<Loaded>& loaded, const SuiteOptions& o) {
    const std::string& selection = o.camera;
    std::vector<PlannedCase> out;
    for (size_t li = 0; li < loaded.size(); ++li) {
        const Loaded& l = loaded[li];
        // Trace mode: one case per frame, named after the trace and the frame, whatever the imported file is.
        if (const auto tf = o.traceFrames.find(l.path); tf != o.traceFrames.end()) {
            CaseKey key{.scene = tf->second.tracePath, .sceneIndex = 0, .camera = "program",
                        .frame = int(tf->second.frame)};
            out.push_back({key, li, l.job ? l.job->camera : Camera{}});
            continue;
        }
        if (!l.job) {
            out.push_back({CaseKey{.scene = l.path, .sceneIndex = l.requestedIndex}, li, Camera{}});
            continue;
        }
        const Scene& s = l.job->scene;
        const std::optional<int> si = s.sceneIndex >= 0 ? std::optional<int>(s.sceneIndex) : std::nullopt;
        const auto add = [&](int index, const Camera& cam) {
            out.push_back({CaseKey{.scene = l.path, .sceneIndex = si.value_or(0),
                                   .cameraIndex = index >= 0 ? std::optional<int>(index) : std::nullopt,
                                   .camera = cam.name.empty() && index < 0 ? "auto" : cam.name},
                           li, cam});
        };
        if (selection == "all") {
            for (size_t i = 0; i < s.cameras.size(); ++i) add(int(i), s.cameras[i]);
            if (s.cameras.empty()) add(kAutoFitCamera, autoFitCamera(s));
        } else {
            add(l.job->cameraIndex, l.job->camera);
        }
    }
    return out;
}

TextChunks lampaProvenance(const vk::DeviceInfo& dev, const Scene& scene, const std::string& path,
                           const std::string& camera, const FrameSettings& frame) {
    job::Provenance p = job::sceneProvenance(scene, path, camera, frame);
    p.renderer = "lampa (Vulkan)";
    p.device = dev.deviceName;
    p.driver = dev.driverName + " " + dev.driverInfo;
    return job::provenanceText(p);
}

// The one provenance set (job/provenance.h) of a trace frame's PNGs: the trace, the frame and its swap call, the
// snapshot's size, and what made the image.
job::Provenance frameProvenance(const TraceFrameCase& tf, const Image& snap, const std::string& renderer) {
    job::Provenance p;
    p.source = tf.tracePath;
    p.camera = "frame " + std::to_string(tf.frame) + ", call " + std::to_string(tf.lastCall);
    p.width = snap.width;
    p.height = snap.height;
    p.renderer = renderer;
    return p;
}

// A snapshot kept in the case folder as snapshot.png.
void keepSnapshot(CaseResult& r, const TraceFrameCase& tf, const Image& snap, const fs::path& caseDir,
                  const fs::path& out, OutputFiles& outputs) {
    const job::Provenance p = frameProvenance(tf, snap, "glretrace (the program's own calls, Mesa llvmpipe)");
    outputs.write((caseDir / "snapshot.png").string(), job::provenancePng(snap, p));
    r.snapshotPng = (caseDir / "snapshot.png").lexically_relative(out).generic_string();
}

// A case of an approximate scene (calls skipped by --skip-unsupported) is never a plain pass: its pixels are
// judged as any case's, a pass is reported as a warning, and the message says so first (docs/ci.md).
void markApproximate(CaseResult& r) {
    if (r.approximate.empty() || r.status == "error") return;
    if (r.status == "pass") r.status = "warn";
    r.message = "approximate: " + r.approximate + (r.message.empty() ? std::string() : "; " + r.message);
}

// Trace mode: lampa's image judged against the program's own pixels. A pixel where lampa differs from the
// snapshot is a tie-rule pixel when the gl-convention reference has the snapshot's colour there and the
// vulkan-convention one has lampa's (the two conventions split an edge tie differently: exactness-notes);
// those are named and allowed, every other difference counts against the levels. The gl-convention
// reference must itself match the snapshot within the levels: that is the import being exact.
void judgeSnapshot(CaseResult& r, const TraceFrameCase& tf, const Image& lampaImage, const Image& refGl,
                   const Image& refVk, const SuiteOptions& o, const fs::path& caseDir, const fs::path& out,
                   OutputFiles& outputs) {
    r.traceCall = tf.lastCall;
    for (const auto& [name, from] : tf.sceneFiles) {
        outputs.write((caseDir / name).string(), readFile(from, uint64_t(1) << 32));
        if (fs::path(name).extension() == ".gltf") r.importedScene = (caseDir / name).lexically_relative(out).generic_string();
    }
    if (tf.snapshotPath.empty()) {
        r.status = "error";
        r.message = tf.tracePath + ": frame " + std::to_string(tf.frame) + ": glretrace wrote no snapshot of call " +
                    std::to_string(tf.lastCall);
        return;
    }
    const Image snap = opaque(readPng(tf.snapshotPath));
    keepSnapshot(r, tf, snap, caseDir, out, outputs);
    if (snap.width != lampaImage.width || snap.height != lampaImage.height) {
        r.status = "fail";
        r.sizeMismatch = true;
        r.message = "the snapshot is " + std::to_string(snap.width) + "x" + std::to_string(snap.height) +
                    ", lampa drew " + std::to_string(lampaImage.width) + "x" + std::to_string(lampaImage.height);
        return;
    }
    const Image lampa = opaque(lampaImage), gl = opaque(refGl), vk = opaque(refVk);
    const job::Provenance p = frameProvenance(tf, snap, "lampa compare (diff vs the program's snapshot)");
    outputs.write((caseDir / "diff-snapshot.png").string(), job::provenancePng(diffHeatmap(snap, lampa), p));
    r.diffSnapshotPng = (caseDir / "diff-snapshot.png").lexically_relative(out).generic_string();
    r.vsSnapshot = compareImages(snap, lampa, o.levels.tolerance);
    r.glVsSnapshot = compareImages(snap, gl, o.levels.tolerance);
    TieRuleCounts ties;
    Image masked = lampa;  // lampa with its tie-rule pixels given the snapshot's colour
    const auto same = [](const Image& a, const Image& b, size_t p) {
        return std::equal(a.rgba.begin() + 4 * p, a.rgba.begin() + 4 * p + 4, b.rgba.begin() + 4 * p);
    };
    for (size_t p = 0; p < size_t(snap.width) * size_t(snap.height); ++p) {
        if (same(snap, lampa, p)) continue;
        if (same(gl, snap, p) && same(vk, lampa, p) && !same(gl, vk, p)) {
            ++ties.tieRule;
            std::copy(snap.rgba.begin() + 4 * p, snap.rgba.begin() + 4 * p + 4, masked.rgba.begin() + 4 * p);
            if (r.tiePixels.size() < kNamedPixels) {
                PixelDelta d{int(p % size_t(snap.width)), int(p / size_t(snap.width)), {}};
                for (int c = 0; c < 4; ++c) d.delta[c] = int(lampa.rgba[4 * p + c]) - int(snap.rgba[4 * p + c]);
                r.tiePixels.push_back(d);
            }
        } else {
            ++ties.lighting;
        }
    }
    r.snapshotTies = ties;
    std::string why, lampaWhy;
    const std::string lampaStatus = judgeLevels(compareImages(snap, masked, o.levels.tolerance), snap, masked, o.levels,
                                                "the program's snapshot (tie-rule pixels aside)", lampaWhy);
    if (judgeLevels(*r.glVsSnapshot, snap, gl, o.levels, "the program's snapshot", why) != "pass") {
        // The import is not the program where the gl-convention reference differs from it, unless lampa itself
        // reproduces the program (then Mesa drew the imported scene otherwise than the program's own calls:
        // docs/exactness.md "Residual 1", its undefined channels): a warning, never a plain pass.
        r.status = lampaStatus == "pass" ? "warn" : "fail";
        r.message = lampaStatus == "pass"
                        ? "lampa reproduces the program, but the gl-convention reference does not: it has " + why
                        : "the import does not reproduce the program: the gl-convention reference has " + why;
        return;
    }
    r.status = lampaStatus;
    r.message = lampaWhy;
}

void runReference(CaseResult& r, const std::string& scenePath, const Scene& scene, const ViewSetup& view,
                  const Image& lampaImage, const FrameSettings& frame,
                  vk::HeadlessRenderer& lampaRenderer, reference::ReferenceRenderer& ref, const SuiteOptions& o,
                  const fs::path& caseDir, const fs::path& out, OutputFiles& outputs) {
    using reference::ClipConvention;
    const bool wantGl = o.convention != "vulkan", wantVk = o.convention != "gl";
    // Trace mode compares RGB (a snapshot has no alpha): every image of the case is written and compared opaque,
    // so that the report shows each side as it was judged.
    const bool rgbOnly = o.traceFrames.count(scenePath) > 0;
    const auto save = [&](const char* name, const Image& img, const TextChunks& text, std::string& field) {
        outputs.write((caseDir / name).string(), pngBytes(img, text));
        field = (caseDir / name).lexically_relative(out).generic_string();
    };
    // The reference's image names the reference; its heat map names compare, and what it is the diff of.
    const auto refText = [&](ClipConvention c, bool diff = false) {
        job::Provenance p = job::sceneProvenance(scene, r.key.scene, r.key.camera, frame);
        p.renderer = diff ? "lampa compare (diff: lampa vs " + ref.rendererText(c) + ")" : ref.rendererText(c);
        p.glRenderer = ref.info().glRenderer;
        p.glVersion = ref.info().glVersion;
        return job::provenanceText(p);
    };
    // One reference render in convention `c`: timed, saved, compared with lampa's image, its heat map saved.
    const auto drawReference = [&](ClipConvention c, const char* name, const char* diffName, Image& image,
                                   std::optional<double>& ms, std::string& pngField, std::optional<ImageDiff>& diff,
                                   std::string& diffField) {
        const auto t0 = std::chrono::steady_clock::now();
        image = ref.render(scene, view, frame, c);
        ms = msSince(t0);
        if (rgbOnly) image = opaque(std::move(image));
        save(name, image, refText(c), pngField);
        diff = compareImages(image, lampaImage, o.levels.tolerance);
        save(diffName, diffHeatmap(image, lampaImage), refText(c, true), diffField);
    };
    Image refGl, refVk;
    if (wantGl)
        drawReference(ClipConvention::Gl, "reference-gl.png", "diff-gl.png", refGl, r.referenceGlMs, r.referenceGlPng,
                      r.vsGl, r.diffGlPng);
    if (wantVk)
        drawReference(ClipConvention::Vulkan, "reference-vulkan.png", "diff-vulkan.png", refVk, r.referenceVulkanMs,
                      r.referenceVulkanPng, r.vsVulkan, r.diffVulkanPng);
    if (wantGl && wantVk) {
        r.references = compareImages(refGl, refVk, 0);
        r.tieRule = classifyTieRule(lampaImage, refGl, refVk);
    }
    if (o.floatTarget) {
        const ClipConvention judged = wantVk ? ClipConvention::Vulkan : ClipConvention::Gl;
        r.floatVsReference =
            compareFloatImages(ref.renderFloat(scene, view, frame, judged), lampaRenderer.renderFloat(view, frame));
    }
    // Trace mode: the program's snapshot judges the case (its status, also when the snapshot cannot be used).
    if (const auto tf = o.traceFrames.find(scenePath); tf != o.traceFrames.end()) {
        judgeSnapshot(r, tf->second, lampaImage, refGl, refVk, o, caseDir, out, outputs);
        return;
    }
    r.status = judgeLevels(wantVk ? *r.vsVulkan : *r.vsGl, wantVk ? refVk : refGl, lampaImage, o.levels,
                           std::string("the ") + (wantVk ? "vulkan" : "gl") + "-convention reference", r.message);
}

void printSummary(const std::vector<CaseResult>& results, const SuiteOutcome& s, const std::string& resultsPath,
                  const std::string& reportPath, bool quiet) {
    for (const CaseResult* r : worstFirst(results)) {
        if (quiet && (r->status == "pass" || r->status == "warn")) continue;
        std::printf("%-5s %s", r->status.c_str(), r->name.c_str());
        if (const ImageDiff* d = r->judged())
            std::printf(": differing %zu, max %d", d->differing, d->any.delta);
        if (r->snapshotTies) {
            std::printf(", vs the program: %zu tie-rule + %zu other", r->snapshotTies->tieRule, r->snapshotTies->lighting);
            for (size_t i = 0; i < r->tiePixels.size() && i < 4; ++i)
                std::printf("%s(%d,%d)", i ? " " : " at ", r->tiePixels[i].x, r->tiePixels[i].y);
            if (r->tiePixels.size() > 4) std::printf(" ...");
        } else if (r->tieRule) {
            std::printf(", vs gl: %zu tie-rule + %zu lighting", r->tieRule->tieRule, r->tieRule->lighting);
        }
        if (r->floatVsReference) std::printf(", float %.3f%% identical", r->floatVsReference->percentIdentical());
        if (!r->goldenUpdate.empty()) std::printf(" [golden %s]", r->goldenUpdate.c_str());
        if (r->coverage && !r->coverage->refusals.empty())
            std::printf(" [refused or skipped in the frame: %s]", gl_import::kindsText(r->coverage->refusals).c_str());
        if (!r->message.empty()) std::printf(" (%s)", r->message.c_str());
        std::printf("\n");
    }
    if (!quiet)
        std::printf("%zu cases: %zu pass, %zu warn, %zu fail, %zu error; %s, %s\n", s.cases, s.pass, s.warn, s.fail,
                    s.error, resultsPath.c_str(), reportPath.c_str());
    if (s.approximate)  // said also with -q: an approximate run is never a plain pass
        std::printf("approximate: %zu of %zu cases draw scenes with skipped calls (--skip-unsupported): their pixels are "
                    "no verdict on the program (exit 6 unless a whole scene failed); see \"approximate\" in %s\n",
                    s.approximate, s.cases, resultsPath.c_str());
    if (s.error && !quiet) {
        std::printf("error cases (exit 2):\n");
        for (const CaseResult& r : results)
            if (r.status == "error") std::printf("  %s: %s\n", r.name.c_str(), r.message.c_str());
    }
}

}  // namespace

std::string judgeLevels(const ImageDiff& d, const Image& a, const Image& b, const Levels& levels,
                        const std::string& against, std::string& why) {
    if (!d.within(levels.maxFraction)) {
        why = std::to_string(d.overTolerance) + " pixels over tolerance " + std::to_string(levels.tolerance) +
              " against " + against + "; worst delta " + std::to_string(d.any.delta) + " at (" +
              std::to_string(d.any.x) + "," + std::to_string(d.any.y) + ")";
        return "fail";
    }
    const ImageDiff w = levels.warnTolerance == levels.tolerance ? d : compareImages(a, b, levels.warnTolerance);
    if (!w.within(levels.warnFraction)) {
        why = std::to_string(w.overTolerance) + " pixels over the warn tolerance " +
              std::to_string(levels.warnTolerance) + " against " + against + "; worst delta " +
              std::to_string(w.any.delta) + " at (" + std::to_string(w.any.x) + "," + std::to_string(w.any.y) + ")";
        return "warn";
    }
    return "pass";
}

SuiteOutcome runSceneSuite(const std::vector<std::string>& scenes, const SuiteOptions& o) {
    // --out holds only this run: an earlier run there is replaced whole at the end (compare/replaced_folder.h).
    ReplacedFolder replaced(o.outDir);
    const fs::path out(replaced.writeTo());
    const std::string junitPath = replaced.map(o.junitPath);
    const auto notInsideOut = [&](const std::string& path, const char* role) {
        if (replaced.contains(path))
            throw UsageError(std::string(role) + " " + path + " is inside --out " + o.outDir +
                             ", which holds an earlier run that this one replaces whole: give another --out");
    };
    for (const std::string& path : scenes) notInsideOut(path, "the scene");
    for (const auto& [scene, frame] : o.traceFrames) {
        // compare --program's capture is named by its copy in --out, which this run writes: not an input there.
        bool copy = false;
        for (const auto& [name, from] : o.copies) copy = copy || frame.tracePath == (fs::path(o.outDir) / name).string();
        if (!copy) notInsideOut(frame.tracePath, "the trace");
    }
    const bool golden = !o.goldenDir.empty();
    if (golden) notInsideOut(o.goldenDir, "--golden");
    if (golden) {
        std::error_code dirEc;
        if (o.updateGolden) fs::create_directories(o.goldenDir, dirEc);
        if (!fs::is_directory(o.goldenDir)) throw UsageError("--golden " + o.goldenDir + ": not a folder");
    }
    // The folders the run makes (--out, each case's) go again when it fails (io/created_folders.h);
    // declared first, so that the temporaries are removed before them.
    CreatedFolders folders;
    folders.create(out.string());
    const std::string resultsPath = (out / "results.json").string(), reportPath = (out / "report.html").string();
    // As the console names them: in --out, where they are once the run is in place.
    const std::string shownResults = (fs::path(o.outDir) / "results.json").string(),
                      shownReport = (fs::path(o.outDir) / "report.html").string();
    // Every file of the run (images, goldens, results.json, report.html, JUnit) is written at the end,
    // together, or none is (io/output_files.h); no scene may be replaced by one.
    OutputFiles outputs;
    for (const std::string& path : scenes) outputs.addInput(path, "the scene");
    for (const auto& [scene, frame] : o.traceFrames) outputs.addInput(frame.tracePath, "the trace");
    outputs.declare(resultsPath, "the results (--out)");
    outputs.declare(reportPath, "the report (--out)");
    // The earlier run's files, when the run replaces one, are checked too: one that is an input is refused.
    if (replaced.replacing()) {
        outputs.declare(shownResults, "the earlier run's results (--out)");
        outputs.declare(shownReport, "the earlier run's report (--out)");
    }
    if (!junitPath.empty()) outputs.declare(junitPath, "--junit");

    // Every scene of every shard is loaded, so that every shard sees the same sorted case list.
    const std::vector<Loaded> loaded = loadAll(scenes, o, outputs);
    std::vector<PlannedCase> planned = planCases(loaded, o);
    std::vector<CaseKey> keys;
    for (const PlannedCase& p : planned) keys.push_back(p.key);
    std::vector<std::string> renames;
    const std::vector<std::string> names = stableCaseNames(keys, &renames);
    for (const std::string& note : renames) std::fprintf(stderr, "lampa: note: %s\n", note.c_str());
    std::vector<size_t> order(planned.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return names[a] < names[b]; });
    // The goldens of this shard's cases, before anything is drawn: inputs when judged (no output may be
    // one), outputs with --update-golden (no other output may name one, nor two cases one file).
    if (golden)
        for (size_t i = 0; i < order.size(); ++i) {
            if (!o.shard.contains(i)) continue;
            const std::string name = names[order[i]], path = goldenPathOf(o.goldenDir, name);
            if (o.updateGolden)
                outputs.declare(path, "the golden of case " + name + " (--update-golden)");
            else
                outputs.addInput(path, "the golden of case " + name);
        }

    RunInfo run;
    run.mode = golden ? "golden" : !o.traceFrames.empty() ? "trace" : "reference";
    run.snapshotter = o.snapshotter;
    run.coverage = o.coverage;
    run.skipUnsupported = o.skipUnsupported;
    if (!o.traceFrames.empty()) run.trace = o.traceFrames.begin()->second.tracePath;
    run.goldenDir = o.goldenDir;
    run.convention = o.convention;
    run.tolerance = o.levels.tolerance;
    run.maxFraction = o.levels.maxFraction;
    run.warnTolerance = o.levels.warnTolerance;
    run.warnFraction = o.levels.warnFraction;
    if (o.sizeGiven) run.size = std::array{o.frame.width, o.frame.height};
    if (o.backgroundGiven)
        run.background = std::array{o.frame.background.r, o.frame.background.g, o.frame.background.b,
                                    o.frame.background.a};
    run.floatCompared = o.floatTarget;
    run.shard = o.shard;
    run.totalCases = planned.size();
    std::unique_ptr<reference::ReferenceRenderer> ref;
    if (!golden) {
        ref = std::make_unique<reference::ReferenceRenderer>(o.backend);
        run.referenceRenderer = std::string("lampa reference (") + reference::toString(o.backend) + ")";
        run.glRenderer = ref->info().glRenderer;
        run.glVersion = ref->info().glVersion;
    }

    size_t mine = 0;
    for (size_t i = 0; i < order.size(); ++i) mine += o.shard.contains(i);
    std::vector<CaseResult> results;
    {
        Progress progress(mine, o.quiet);
        std::optional<vk::HeadlessRenderer> renderer;  // one per scene, reused for its cameras
        size_t rendererScene = SIZE_MAX;
        for (size_t i = 0; i < order.size(); ++i) {
            if (!o.shard.contains(i)) continue;
            const PlannedCase& pc = planned[order[i]];
            const Loaded& l = loaded[pc.loaded];
            CaseResult r;
            r.name = names[order[i]];
            r.key = pc.key;
            if (golden) r.goldenPath = goldenPathOf(o.goldenDir, r.name);
            progress.step(r.name);
            const fs::path caseDir = out / r.name;
            const auto tf = o.traceFrames.find(l.path);
            if (tf != o.traceFrames.end()) {
                r.traceCall = tf->second.lastCall;
                r.coverage = tf->second.coverage;
            }
            if (!l.job) {
                r.message = l.error;
                // A refused frame still shows the program's own pixels (and, in r.coverage, what was refused).
                if (tf != o.traceFrames.end() && !tf->second.snapshotPath.empty()) {
                    folders.create(caseDir.string());
                    keepSnapshot(r, tf->second, opaque(readPng(tf->second.snapshotPath)), caseDir, out, outputs);
                }
                results.push_back(std::move(r));
                continue;
            }
            r.approximate = l.job->scene.approximateReason();
            try {
                if (rendererScene != pc.loaded) {
                    renderer.reset();
                    rendererScene = SIZE_MAX;
                    renderer.emplace(l.job->scene, o.vulkan);
                    rendererScene = pc.loaded;
                    const vk::DeviceInfo dev = renderer->deviceInfo();
                    run.vulkanDevice = dev.deviceName;
                    run.vulkanDriver = dev.driverName + " " + dev.driverInfo;
                }
                folders.create(caseDir.string());
                // The job's frame: --size and --background, else a 1.1 scene's own viewport and clear colour.
                const FrameSettings& frame = l.job->frame;
                const ViewSetup view = viewSetup(pc.camera, frame.width, frame.height);
                const auto t0 = std::chrono::steady_clock::now();
                Image lampaImage = renderer->render(view, frame);
                if (tf != o.traceFrames.end()) lampaImage = opaque(std::move(lampaImage));  // RGB, as judged
                r.lampaMs = msSince(t0);
                r.width = lampaImage.width;
                r.height = lampaImage.height;
                const TextChunks text =
                    lampaProvenance(renderer->deviceInfo(), l.job->scene, r.key.scene, r.key.camera, frame);
                outputs.write((caseDir / "lampa.png").string(), pngBytes(lampaImage, text));
                r.lampaPng = (caseDir / "lampa.png").lexically_relative(out).generic_string();
                if (golden)
                    judgeGolden(r, lampaImage, text, o, caseDir.string(), out.string(), outputs);
                else
                    runReference(r, l.path, l.job->scene, view, lampaImage, frame, *renderer, *ref, o, caseDir, out, outputs);
                r.validationMessages = renderer->validationMessageCount();
                markApproximate(r);
            } catch (const OutputError&) {
                throw;
            } catch (const OutputClash&) {
                throw;  // the run's files, not this case: nothing is written
            } catch (const std::exception& e) {
                r.status = "error";
                r.message = e.what();
            }
            results.push_back(std::move(r));
        }
    }

    const SuiteOutcome s = outcomeOf(results);
    for (const auto& [name, from] : o.copies) outputs.write((out / name).string(), readFile(from, uint64_t(1) << 34));
    outputs.write(resultsPath, jsonFileText(resultsJson(run, results), 2, resultsPath));
    outputs.write(reportPath, reportHtml(run, results, fs::path(reportPath).parent_path().string()));
    if (!junitPath.empty()) outputs.write(junitPath, junitXml(run, results));
    outputs.commit();
    folders.keep();
    replaced.commit();
    printSummary(results, s, shownResults, shownReport, o.quiet);
    if (golden && !o.quiet) {
        // Goldens no case of the run names (another suite's, or a scene gone): one line, or each with --verbose.
        const std::vector<std::string> orphans = orphanedGoldens(o.goldenDir, names);
        if (o.verbose)
            for (const std::string& orphan : orphans)
                std::printf("orphaned golden (no case names it; not removed): %s\n", orphan.c_str());
        else if (!orphans.empty())
            std::printf("%zu golden%s in %s name%s no case of this run (not removed; --verbose lists them), e.g. %s\n",
                        orphans.size(), orphans.size() == 1 ? "" : "s", o.goldenDir.c_str(),
                        orphans.size() == 1 ? "s" : "", orphans.front().c_str());
    }
    return s;
}

}  // namespace lampa::compare
