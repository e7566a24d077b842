// lampa compare: two PNGs (metrics, heatmap, JSON), or scenes rendered by lampa (Vulkan) and by the GL
// reference in both clip conventions, with results.json and report.html (the suite: compare/scene_suite.h).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compare/compare_results.h"
#include "compare/scene_suite.h"
#include "core/error.h"
#include "core/image_compare.h"
#include "core/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "reference/reference_options.h"

namespace lampa::cli {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

int compare(int argc, char** argv) {
    CLI::App app{"Compare two PNGs, or render scenes with lampa and the GL reference and compare them.",
                 "lampa compare"};
    std::vector<std::string> inputs;
    std::string jsonOut, diffOut, size = "512x512", backend = "osmesa", background = "0,0,0,1";
    compare::SuiteOptions o;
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
    setFooter(app, "0 ok (identical, or within the tolerance), 1 different (or a scene case failed), 2 bad usage or\n"
                   "bad input, 3 device failure, 4 output not writable",
              "Every output must be a regular file or a new path and no input; a failed run leaves all as they were.");
    if (!parseArguments(app, "compare", argc, argv)) return exit_code::kOk;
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
    parseSize(size, o.frame.width, o.frame.height);
    job::checkImageBudget(o.frame.width, o.frame.height,
                          imageBudget(limitsFromEnvironment(),
                                      o.floatTarget ? kFloatRenderBytesPerPixel : kRenderBytesPerPixel));
    o.backend = reference::parseBackend(backend);
    o.frame.background = parseColor(background);
    o.limits = loadLimitsFromEnvironment();
    return compare::runSceneSuite(inputs, o) == 0 ? exit_code::kOk : exit_code::kDifferent;
}

}  // namespace lampa::cli
