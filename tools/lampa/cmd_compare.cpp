// lampa compare: two PNGs (metrics, heatmap, JSON), or scenes rendered by lampa (Vulkan) and by the GL
// reference in both clip conventions, with results.json and report.html.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compare/compare_results.h"
#include "core/camera.h"
#include "core/error.h"
#include "core/gltf_loader.h"
#include "core/image_compare.h"
#include "core/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "reference/reference_options.h"
#include "reference/reference_renderer.h"
#include "vk/headless_renderer.h"

namespace lampa::cli {
namespace {

namespace fs = std::filesystem;
using compare::CaseResult;

bool isScenePath(const std::string& p) {
    const std::string ext = fs::path(p).extension().string();
    return ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
}

std::string psnrText(double psnr) {
    char buf[32] = "inf";
    if (!std::isinf(psnr)) std::snprintf(buf, sizeof buf, "%.2f dB", psnr);
    return buf;
}

void printDiff(const char* label, const ImageDiff& d) {
    std::printf("%s%dx%d, %zu of %zu pixels differ (%.6f%%), %zu over tolerance %d; max delta R %d G %d B %d A %d, "
                "largest %d at (%d,%d); PSNR %s\n",
                label, d.width, d.height, d.differing, d.pixels, 100.0 * d.fractionDiffering(), d.overTolerance,
                d.tolerance, d.channel[0].delta, d.channel[1].delta, d.channel[2].delta, d.channel[3].delta,
                d.any.delta, d.any.x, d.any.y, psnrText(d.psnr).c_str());
}

// ---- Two PNGs -------------------------------------------------------------------------------------------

int compareImagesCommand(const std::string& pathA, const std::string& pathB, const std::string& jsonOut,
                         const std::string& diffOut, int tolerance, double maxFraction) {
    // Outputs checked first, written together at the end or not at all (core/output_files.h).
    OutputFiles outputs;
    outputs.addInput(pathA);
    outputs.addInput(pathB);
    if (!diffOut.empty()) outputs.declare(diffOut);
    if (!jsonOut.empty()) outputs.declare(jsonOut);
    const PngReadLimits pngLimits{.maxPixels = limitsFromEnvironment().imagePixels};
    const Image a = readPng(pathA, nullptr, pngLimits);
    const Image b = readPng(pathB, nullptr, pngLimits);
    const ImageDiff d = compareImages(a, b, tolerance, pathA + " vs " + pathB);
    const bool pass = d.within(maxFraction);
    std::printf("%s vs %s: ", pathA.c_str(), pathB.c_str());
    printDiff("", d);
    const auto first = differingPixels(a, b, 10);
    for (const PixelDelta& p : first)
        std::printf("  (%d,%d): A %d,%d,%d,%d B %d,%d,%d,%d delta %+d,%+d,%+d,%+d\n", p.x, p.y, a.pixel(p.x, p.y)[0],
                    a.pixel(p.x, p.y)[1], a.pixel(p.x, p.y)[2], a.pixel(p.x, p.y)[3], b.pixel(p.x, p.y)[0],
                    b.pixel(p.x, p.y)[1], b.pixel(p.x, p.y)[2], b.pixel(p.x, p.y)[3], p.delta[0], p.delta[1],
                    p.delta[2], p.delta[3]);
    if (d.differing > first.size()) std::printf("  ... and %zu more\n", d.differing - first.size());
    std::printf("result: %s\n", d.differing == 0 ? "identical" : pass ? "within tolerance" : "DIFFERENT");
    if (!diffOut.empty()) outputs.write(diffOut, pngBytes(diffHeatmap(a, b), {{"renderer", "lampa compare (diff)"}}));
    if (!jsonOut.empty()) {
        nlohmann::json j = compare::toJson(d);
        j["a"] = pathA;
        j["b"] = pathB;
        j["maxFraction"] = maxFraction;
        j["pass"] = pass;
        nlohmann::json list = nlohmann::json::array();
        for (const PixelDelta& p : first)
            list.push_back({{"x", p.x}, {"y", p.y}, {"delta", {p.delta[0], p.delta[1], p.delta[2], p.delta[3]}}});
        j["firstDiffering"] = list;
        outputs.write(jsonOut, j.dump(2) + "\n");
    }
    outputs.commit();
    return pass ? exit_code::kOk : exit_code::kDifferent;
}

// ---- Scenes ---------------------------------------------------------------------------------------------

struct SceneOptions {
    std::string outDir = "compare-out";
    glm::ivec2 size{512, 512};
    std::string camera = "all";
    std::string convention = "both";  // which references to draw; both: judged against vulkan
    reference::GlBackend backend = reference::GlBackend::OSMesa;
    glm::vec4 background{0, 0, 0, 1};
    int tolerance = 0;
    double maxFraction = 0;
    bool floatTarget = false;
};

std::string safeName(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
    return out.empty() ? "unnamed" : out.substr(0, 60);
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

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

private:
    size_t total_, done_ = 0;
    bool tty_;
};

// Cameras to compare for one scene: every camera (an auto-fit one when it has none), or the one selected.
std::vector<std::pair<int, Camera>> casesOf(const Scene& scene, const std::string& sel) {
    std::vector<std::pair<int, Camera>> out;
    if (sel == "all") {
        for (size_t i = 0; i < scene.cameras.size(); ++i) out.emplace_back(int(i), scene.cameras[i]);
        if (out.empty()) out.emplace_back(-1, autoFitCamera(scene));
    } else {
        const Camera c = selectCamera(scene, sel);
        int index = -1;
        for (size_t i = 0; i < scene.cameras.size(); ++i)
            if (scene.cameras[i].name == c.name) index = int(i);
        out.emplace_back(index, c);
    }
    return out;
}

void runCase(CaseResult& r, const Scene& scene, const Camera& cam, vk::HeadlessRenderer& lampaRenderer,
             reference::ReferenceRenderer& ref, const SceneOptions& o, const fs::path& caseDir, const fs::path& out,
             OutputFiles& outputs) {
    const ViewSetup view = viewSetup(cam, o.size.x, o.size.y);
    vk::RenderSettings vs;
    vs.width = o.size.x;
    vs.height = o.size.y;
    vs.background = o.background;
    reference::ReferenceSettings rs{.width = o.size.x, .height = o.size.y, .background = o.background};
    const bool wantGl = o.convention != "vulkan", wantVk = o.convention != "gl";
    fs::create_directories(caseDir);
    const auto rel = [&](const char* name) { return (caseDir / name).lexically_relative(out).generic_string(); };
    const auto save = [&](const char* name, const Image& img, const TextChunks& text, std::string& field) {
        outputs.write((caseDir / name).string(), pngBytes(img, text));
        field = rel(name);
    };

    auto t0 = std::chrono::steady_clock::now();
    const Image lampaImage = lampaRenderer.render(view, vs);
    r.lampaMs = msSince(t0);
    save("lampa.png", lampaImage, {{"renderer", "lampa (vulkan)"}, {"scene", r.scene}, {"camera", r.camera}}, r.lampaPng);
    Image refGl, refVk;
    if (wantGl) {
        t0 = std::chrono::steady_clock::now();
        rs.convention = reference::ClipConvention::Gl;
        refGl = ref.render(scene, view, rs);
        r.referenceGlMs = msSince(t0);
        save("reference-gl.png", refGl, reference::provenanceText(ref, rs.convention, r.scene, r.camera), r.referenceGlPng);
        r.vsGl = compareImages(refGl, lampaImage, o.tolerance);
        save("diff-gl.png", diffHeatmap(refGl, lampaImage), {}, r.diffGlPng);
    }
    if (wantVk) {
        t0 = std::chrono::steady_clock::now();
        rs.convention = reference::ClipConvention::Vulkan;
        refVk = ref.render(scene, view, rs);
        r.referenceVulkanMs = msSince(t0);
        save("reference-vulkan.png", refVk, reference::provenanceText(ref, rs.convention, r.scene, r.camera),
             r.referenceVulkanPng);
        r.vsVulkan = compareImages(refVk, lampaImage, o.tolerance);
        save("diff-vulkan.png", diffHeatmap(refVk, lampaImage), {}, r.diffVulkanPng);
    }
    if (wantGl && wantVk) {
        r.references = compareImages(refGl, refVk, 0);
        r.tieRule = classifyTieRule(lampaImage, refGl, refVk);
    }
    if (o.floatTarget) {
        rs.convention = wantVk ? reference::ClipConvention::Vulkan : reference::ClipConvention::Gl;
        r.floatVsReference = compareFloatImages(ref.renderFloat(scene, view, rs), lampaRenderer.renderFloat(view, vs));
    }
    const ImageDiff& judged = wantVk ? *r.vsVulkan : *r.vsGl;
    r.status = judged.within(o.maxFraction) ? "pass" : "fail";
    if (r.status == "fail")
        r.message = std::to_string(judged.overTolerance) + " pixels over tolerance " + std::to_string(o.tolerance) +
                    " against the " + (wantVk ? "vulkan" : "gl") + "-convention reference";
}

int compareScenesCommand(const std::vector<std::string>& scenes, const SceneOptions& o) {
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

    // Load every scene first, so the progress line knows the number of cases.
    struct Loaded {
        std::string path;
        std::optional<Scene> scene;
        std::vector<std::pair<int, Camera>> cameras;
        std::string error;
    };
    std::vector<Loaded> loaded;
    size_t total = 0;
    const LoadOptions options{.limits = loadLimitsFromEnvironment()};
    for (const std::string& path : scenes) {
        Loaded l{path, std::nullopt, {}, {}};
        try {
            l.scene = loadScene(path, options);
            outputs.addInputs(l.scene->inputFiles);
            l.cameras = casesOf(*l.scene, o.camera);
        } catch (const std::exception& e) {
            l.error = e.what();
        }
        total += l.error.empty() ? l.cameras.size() : 1;
        loaded.push_back(std::move(l));
    }

    reference::ReferenceRenderer ref(o.backend);
    compare::RunInfo run;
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
                    lampaRenderer.emplace(*l.scene);  // one renderer per scene, reused for every camera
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
                r.width = o.size.x;
                r.height = o.size.y;
                try {
                    runCase(r, *l.scene, cam, *lampaRenderer, ref, o,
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

    outputs.write(resultsPath, compare::resultsJson(run, results).dump(2) + "\n");
    outputs.write(reportPath, compare::reportHtml(run, results));
    outputs.commit();
    size_t bad = 0;
    for (const CaseResult* r : compare::worstFirst(results)) {
        const ImageDiff* d = r->vsVulkan ? &*r->vsVulkan : r->vsGl ? &*r->vsGl : nullptr;
        std::printf("%-5s %s [%s]", r->status.c_str(), r->scene.c_str(), r->camera.c_str());
        if (d) std::printf(" differing %zu, max %d", d->differing, d->any.delta);
        if (r->tieRule) std::printf(", vs gl: %zu tie-rule + %zu lighting", r->tieRule->tieRule, r->tieRule->lighting);
        if (r->floatVsReference) std::printf(", float %.3f%% identical", r->floatVsReference->percentIdentical());
        if (!r->message.empty() && r->status == "error") std::printf(": %s", r->message.c_str());
        std::printf("\n");
        bad += r->status != "pass";
    }
    std::printf("%zu of %zu cases pass; %s, %s\n", results.size() - bad, results.size(), resultsPath.c_str(),
                reportPath.c_str());
    return bad ? exit_code::kDifferent : exit_code::kOk;
}

}  // namespace

int compare(int argc, char** argv) {
    CLI::App app{"Compare two PNGs, or render scenes with lampa and the GL reference and compare them.",
                 "lampa compare"};
    std::vector<std::string> inputs;
    std::string jsonOut, diffOut, size = "512x512", backend = "osmesa", background = "0,0,0,1";
    SceneOptions o;
    app.add_option("inputs", inputs, "A.png B.png, or one or more scenes (.gltf / .glb)")->required();
    app.add_option("--json", jsonOut, "PNG mode: write the metrics as JSON");
    app.add_option("--diff", diffOut, "PNG mode: write a heatmap PNG (dimmed A, differing pixels coloured)");
    app.add_option("--tolerance", o.tolerance, "per-channel delta (1/255) a pixel may have and still match")
        ->check(CLI::Range(0, 255))
        ->capture_default_str();
    std::string maxFraction = "0";
    app.add_option("--max-fraction", maxFraction, "fraction of pixels allowed over the tolerance: 0.001 or 0.1%")
        ->capture_default_str();
    app.add_option("--size", size, "scene mode: image size WxH")->capture_default_str();
    app.add_option("--camera", o.camera, "scene mode: camera index or name, or all")->capture_default_str();
    app.add_option("--out", o.outDir, "scene mode: output folder (results.json, report.html, images)")
        ->capture_default_str();
    app.add_option("--convention", o.convention,
                   "scene mode: reference convention(s): both (judged against vulkan, gl classified), gl, vulkan")
        ->check(CLI::IsMember({"both", "gl", "vulkan"}))
        ->capture_default_str();
    app.add_option("--backend", backend, "scene mode: reference backend osmesa | egl")->capture_default_str();
    app.add_option("--background", background, "scene mode: clear colour R,G,B[,A] or #rrggbb[aa]")->capture_default_str();
    app.add_flag("--float", o.floatTarget, "scene mode: also compare RGBA32F renders bit for bit");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        throw UsageError(std::string("compare: ") + e.what() + " (see lampa compare --help)");
    }
    o.maxFraction = parseFraction("--max-fraction", maxFraction);
    size_t sceneCount = 0;
    for (const std::string& in : inputs) sceneCount += isScenePath(in);
    if (sceneCount == 0) {
        if (inputs.size() != 2) throw UsageError("compare: expected two PNG files (A.png B.png) or scene files");
        return compareImagesCommand(inputs[0], inputs[1], jsonOut, diffOut, o.tolerance, o.maxFraction);
    }
    if (sceneCount != inputs.size()) throw UsageError("compare: do not mix PNG files and scene files");
    if (!jsonOut.empty() || !diffOut.empty())
        throw UsageError("compare: --json / --diff are for two PNGs; scene mode writes DIR/results.json");
    parseSize(size, o.size.x, o.size.y);
    checkImageBudget(o.size.x, o.size.y, o.floatTarget ? kFloatRenderBytesPerPixel : kRenderBytesPerPixel,
                     limitsFromEnvironment().imageMemoryBytes, "--size");
    o.backend = reference::parseBackend(backend);
    o.background = parseColor(background);
    return compareScenesCommand(inputs, o);
}

}  // namespace lampa::cli
