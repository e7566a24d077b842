// lampa compare: two PNGs (metrics, heatmap, JSON), or scenes rendered by lampa (Vulkan) and by the GL
// reference in both clip conventions, with results.json and report.html (the suite: compare/scene_suite.h).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compare/compare_results.h"
#include "compare/merge_results.h"
#include "compare/program_capture.h"
#include "compare/scene_suite.h"
#include "compare/trace_suite.h"
#include "compare/work_folder.h"
#include "io/error.h"
#include "io/json_text.h"
#include "image/image_compare.h"
#include "io/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "lampa/env_switches.h"
#include "job/provenance.h"
#include "reference/reference_options.h"

namespace lampa::cli {
namespace {

namespace fs = std::filesystem;

bool isTracePath(const std::string& p) { return fs::path(p).extension() == ".trace"; }

bool isScenePath(const std::string& p) {
    const std::string ext = fs::path(p).extension().string();
    return ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
}

std::string psnrText(double psnr) {
    char buf[32] = "inf";
    if (!std::isinf(psnr)) std::snprintf(buf, sizeof buf, "%.2f dB", psnr);
    return buf;
}

void printDiff(FILE* out, const char* label, const ImageDiff& d) {
    std::fprintf(out, "%s%dx%d, %zu of %zu pixels differ (%.6f%%), %zu over tolerance %d; max delta R %d G %d B %d A %d, "
                "largest %d at (%d,%d); PSNR %s\n",
                label, d.width, d.height, d.differing, d.pixels, 100.0 * d.fractionDiffering(), d.overTolerance,
                d.tolerance, d.channel[0].delta, d.channel[1].delta, d.channel[2].delta, d.channel[3].delta,
                d.any.delta, d.any.x, d.any.y, psnrText(d.psnr).c_str());
}

// ---- Two PNGs -------------------------------------------------------------------------------------------

int compareImagesCommand(const std::string& pathA, const std::string& pathB, const std::string& jsonOut,
                         const std::string& diffOut, const compare::Levels& levels, std::string channels, bool quiet) {
    // Outputs checked first, written together at the end or not at all (io/output_files.h); "-" (stdout)
    // is written last, once every file is in place.
    const bool jsonToStdout = jsonOut == "-";
    OutputFiles outputs;
    outputs.addInput(pathA, "image A");
    outputs.addInput(pathB, "image B");
    if (!diffOut.empty()) outputs.declare(diffOut, "--diff");
    if (!jsonOut.empty() && !jsonToStdout) outputs.declare(jsonOut, "--json");
    const PngReadLimits pngLimits{.maxPixels = limitsFromEnvironment().imagePixels};
    Image a = readPng(pathA, nullptr, pngLimits);
    Image b = readPng(pathB, nullptr, pngLimits);
    FILE* text = jsonToStdout ? stderr : stdout;  // the JSON owns stdout when it goes there
    // --channels: rgba when both files have alpha; rgb, and said so, when one has none (a glretrace snapshot):
    // its alpha would read as 255 and every transparent pixel of the other would differ.
    const bool defaultChannels = channels == "auto";
    if (defaultChannels) channels = a.fileAlpha && b.fileAlpha ? "rgba" : "rgb";
    if (channels == "rgb") {  // every alpha 255 (image/image.h opaque)
        a = opaque(std::move(a));
        b = opaque(std::move(b));
    }
    const ImageDiff d = compareImages(a, b, levels.tolerance, pathA + " vs " + pathB);
    std::string why;
    const std::string status = compare::judgeLevels(d, a, b, levels, pathA, why);
    // -q: nothing unless the images are different (then all of it, as without -q).
    if (quiet && status != "fail") text = nullptr;
    if (text && defaultChannels && channels == "rgb")
        std::fprintf(text, "comparing RGB: %s has no alpha channel (--channels rgba compares alpha too, read as 255)\n",
                     (a.fileAlpha ? pathB : pathA).c_str());
    const auto first = differingPixels(a, b, 10);
    if (text) {
        std::fprintf(text, "%s vs %s (%s): ", pathA.c_str(), pathB.c_str(), channels.c_str());
        printDiff(text, "", d);
        for (const PixelDelta& p : first)
            std::fprintf(text, "  (%d,%d): A %d,%d,%d,%d B %d,%d,%d,%d delta %+d,%+d,%+d,%+d\n", p.x, p.y,
                         a.pixel(p.x, p.y)[0], a.pixel(p.x, p.y)[1], a.pixel(p.x, p.y)[2], a.pixel(p.x, p.y)[3],
                         b.pixel(p.x, p.y)[0], b.pixel(p.x, p.y)[1], b.pixel(p.x, p.y)[2], b.pixel(p.x, p.y)[3],
                         p.delta[0], p.delta[1], p.delta[2], p.delta[3]);
        if (d.differing > first.size()) std::fprintf(text, "  ... and %zu more\n", d.differing - first.size());
        std::fprintf(text, "result: %s%s%s\n",
                     d.differing == 0 ? "identical" : status == "fail" ? "DIFFERENT" : "within tolerance",
                     status == "warn" ? ", WARNING: " : "", status == "warn" ? why.c_str() : "");
    }
    if (!diffOut.empty()) {
        job::Provenance p;
        p.renderer = "lampa compare (diff)";
        p.source = pathA;
        p.comparedWith = pathB;
        p.width = a.width;
        p.height = a.height;
        outputs.write(diffOut, job::provenancePng(diffHeatmap(a, b), p));
    }
    std::string json;
    if (!jsonOut.empty()) {
        nlohmann::json j{{"schemaVersion", compare::kResultsSchemaVersion}, {"tool", "lampa compare"},
                         {"lampaVersion", compare::lampaVersion()}};
        j.update(compare::toJson(d));
        j["a"] = pathA;
        j["b"] = pathB;
        j["channels"] = channels;
        j["maxFraction"] = levels.maxFraction;
        j["warnTolerance"] = levels.warnTolerance;
        j["warnFraction"] = levels.warnFraction;
        j["status"] = status;
        j["pass"] = status != "fail";
        j["message"] = why.empty() ? nlohmann::json(nullptr) : nlohmann::json(why);
        nlohmann::json list = nlohmann::json::array();
        for (const PixelDelta& p : first)
            list.push_back({{"x", p.x}, {"y", p.y}, {"delta", {p.delta[0], p.delta[1], p.delta[2], p.delta[3]}}});
        j["firstDiffering"] = list;
        json = jsonFileText(j, 2, jsonToStdout ? "--json -" : jsonOut);
        if (!jsonToStdout) outputs.write(jsonOut, json);
    }
    outputs.commit();
    if (jsonToStdout) std::fputs(json.c_str(), stdout);
    return status == "fail" ? exit_code::kDifferent : exit_code::kOk;
}

}  // namespace

int compare(int argc, char** argv) {
    CLI::App app{"Compare two PNGs, or render scenes with lampa and the GL reference and compare them.",
                 "lampa compare"};
    std::vector<std::string> inputs;
    std::string jsonOut, diffOut, size = "512x512", backend = "osmesa", background = "0,0,0,1";
    compare::SuiteOptions o;
    app.add_option("inputs", inputs, "A.png B.png, one or more scenes (.gltf / .glb), or one apitrace capture (.trace)");
    std::string program;
    app.add_option("--program", program,
                   "trace mode without a trace: capture \"PROGRAM ARGS\" first (as lampa capture, the frames asked "
                   "for), keep the capture in --out, compare it");
    std::string frames;
    app.add_option("--frames", frames, "trace mode: frames to snapshot, import and compare, from 0 (0,10,20); default: "
                                       "1, a middle one and the last");
    app.add_flag("--skip-unsupported", o.skipUnsupported,
                 "trace mode: import each frame skipping the calls lampa does not reproduce (as import-trace "
                 "--skip-unsupported): the cases are approximate, never a plain pass (exit 6)");
    app.add_option("--json", jsonOut, "PNG mode: write the metrics as JSON (- for stdout)");
    app.add_option("--diff", diffOut, "PNG mode: write a heatmap PNG (dimmed A, differing pixels coloured)");
    std::string channels = "auto";
    app.add_option("--channels", channels,
                   "PNG mode: rgb or rgba; default rgba when both PNGs have alpha, else rgb (a snapshot has none)")
        ->check(CLI::IsMember({"rgb", "rgba"}));
    app.add_option("--tolerance", o.levels.tolerance, "per-channel delta (1/255) a pixel may have and still match")
        ->check(CLI::Range(0, 255))
        ->capture_default_str();
    std::string maxFraction = "0";
    app.add_option("--max-fraction", maxFraction, "fraction of pixels allowed over the tolerance: 0.001 or 0.1%")
        ->capture_default_str();
    int warnTolerance = -1;
    std::string warnFraction;
    app.add_option("--warn-tolerance", warnTolerance, "warn (still pass) when pixels are over this delta (default: --tolerance)")
        ->check(CLI::Range(0, 255));
    app.add_option("--warn-fraction", warnFraction, "fraction over --warn-tolerance that warns (default: --max-fraction)");
    app.add_option("--scene", o.scene, "scene mode: scene index in each file, or all (default: the file's default scene)");
    app.add_option("--golden", o.goldenDir, "scene mode: judge lampa against DIR/<case name>.png instead of the GL reference");
    app.add_flag("--update-golden", o.updateGolden, "with --golden: write new and changed goldens (prints what changed)");
    app.add_option("--junit", o.junitPath, "scene mode: also write JUnit XML (one test case per case)");
    std::string shard;
    app.add_option("--shard", shard, "scene mode: run share K of N (K/N) of the sorted case list (docs/ci.md)");
    size_t shardCount = 0;
    app.add_option("--shard-count", shardCount,
                   "scene mode: N shards, this one K = JOB_COMPLETION_INDEX + 1 (a Kubernetes Indexed Job)")
        ->check(CLI::Range(size_t(1), size_t(1) << 20));
    bool merge = false;
    app.add_flag("--merge", merge, "join the --out folders of a sharded run (the inputs) into one --out folder");
    app.add_option("--size", size, "scene mode: image size WxH (why 512x512: below)")->capture_default_str();
    app.add_flag("-q,--quiet", o.quiet,
                 "no progress line, no summary line, no line for a passing case (failures and errors are still said)");
    app.add_flag("-v,--verbose", o.verbose, "golden mode: list every golden no case names (default: one line)");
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
    setFooter(app, "0 ok (identical, within the tolerance, or only warnings), 1 different (scene mode: a case failed),\n"
                   "2 bad usage or bad input (scene mode: a case could not be loaded or rendered), 3 device failure,\n"
                   "4 output not writable, 5 sizes differ (scene mode: a golden of another size), 6 approximate (no\n"
                   "whole scene failed, but a scene skipped calls: import-trace / compare --skip-unsupported); docs/ci.md",
              "Every output must be a regular file or a new path and no input (missing folders are made); a failed run\n"
              "leaves all as they were. Scene mode draws 512x512 by default (--size): small images keep a suite of many\n"
              "scenes fast; render's 1280x720 is the viewer's window. A 1.1 scene's own viewport wins unless --size is given.",
              {"lampa compare room.png room-gl.png --diff diff.png",
               "lampa compare scenes/*.gltf --out report/   # then open report/report.html",
               "lampa compare scenes/*.gltf --golden goldens --junit junit.xml --out ci/",
               "lampa compare --program \"glxgears -geometry 320x240\" --out gears/"});
    if (!parseArguments(app, "compare", argc, argv)) return exit_code::kOk;
    o.levels.maxFraction = parseFraction("--max-fraction", maxFraction);
    o.levels.warnTolerance = warnTolerance < 0 ? o.levels.tolerance : warnTolerance;
    o.levels.warnFraction = warnFraction.empty() ? o.levels.maxFraction : parseFraction("--warn-fraction", warnFraction);
    if (o.levels.warnTolerance > o.levels.tolerance || o.levels.warnFraction > o.levels.maxFraction)
        throw UsageError("compare: the warn levels (--warn-tolerance, --warn-fraction) must not be looser than the "
                         "fail levels (--tolerance, --max-fraction)");
    if (merge) {
        for (const char* opt : {"--scene", "--golden", "--update-golden", "--shard", "--shard-count", "--json", "--diff",
                                "--frames", "--skip-unsupported", "--program", "--size", "--camera", "--float"})
            if (app.count(opt)) throw UsageError(std::string("compare --merge: ") + opt + " is for the shard runs");
        if (!app.count("--out")) throw UsageError("compare --merge: --out DIR is needed (the merged folder)");
        return compare::mergeShardResults(inputs, o.outDir, o.junitPath).exitCode();
    }
    if (shardCount) {
        if (!shard.empty()) throw UsageError("compare: --shard and --shard-count exclude each other");
        const char* index = std::getenv("JOB_COMPLETION_INDEX");
        if (!index || !*index)
            throw UsageError("compare: --shard-count needs JOB_COMPLETION_INDEX (0..N-1) in the environment");
        size_t k = 0;
        const std::string text(index);
        const auto r = std::from_chars(text.data(), text.data() + text.size(), k);
        if (r.ec != std::errc() || r.ptr != text.data() + text.size() || k >= shardCount)
            throw UsageError("compare: JOB_COMPLETION_INDEX=" + text + ": expected 0.." + std::to_string(shardCount - 1));
        shard = std::to_string(k + 1) + "/" + std::to_string(shardCount);
    }
    if (!program.empty() && !inputs.empty())
        throw UsageError("compare: --program captures the trace itself: give no inputs with it");
    if (program.empty() && inputs.empty())
        throw UsageError("compare: inputs are required (A.png B.png, scenes, or one .trace), or --program \"PROGRAM ARGS\"");
    size_t sceneCount = 0, traceCount = program.empty() ? 0 : 1;
    for (const std::string& in : inputs) sceneCount += isScenePath(in), traceCount += isTracePath(in);
    for (const char* opt : {"--frames", "--skip-unsupported"})
        if (traceCount == 0 && app.count(opt))
            throw UsageError(std::string("compare: ") + opt + " is for trace mode (one .trace file)");
    if (traceCount && program.empty() && (traceCount != 1 || inputs.size() != 1))
        throw UsageError("compare: trace mode takes one apitrace capture (.trace) and nothing else");
    if (sceneCount == 0 && traceCount == 0) {
        if (inputs.size() != 2) throw UsageError("compare: expected two PNG files (A.png B.png) or scene files");
        for (const char* opt : {"--scene", "--golden", "--update-golden", "--junit", "--shard"})
            if (app.count(opt)) throw UsageError(std::string("compare: ") + opt + " is for scene mode (scene files)");
        return compareImagesCommand(inputs[0], inputs[1], jsonOut, diffOut, o.levels, channels, o.quiet);
    }
    if (program.empty() && sceneCount + traceCount != inputs.size())
        throw UsageError("compare: do not mix PNG files and scene files");
    if (traceCount)
        for (const char* opt : {"--scene", "--camera", "--convention"})
            if (app.count(opt)) throw UsageError(std::string("compare: ") + opt + " is not for trace mode");
    if (!jsonOut.empty() || !diffOut.empty() || app.count("--channels"))
        throw UsageError("compare: --json / --diff / --channels are for two PNGs; scene mode writes DIR/results.json "
                         "(trace mode compares RGB)");
    if (o.updateGolden && o.goldenDir.empty()) throw UsageError("compare: --update-golden needs --golden DIR");
    if (!shard.empty()) o.shard = compare::parseShard(shard);
    parseSize(size, o.frame.width, o.frame.height);
    job::checkImageBudget(o.frame.width, o.frame.height,
                          imageBudget(limitsFromEnvironment(),
                                      o.floatTarget ? kFloatRenderBytesPerPixel : kRenderBytesPerPixel));
    o.backend = reference::parseBackend(backend);
    o.vulkan = contextOptionsFromEnvironment();
    o.display = x11DisplayFromEnvironment();
    o.frame.background = parseColor(background);
    o.limits = loadLimitsFromEnvironment();
    o.importLimits = importLimitsFromEnvironment();
    o.sizeGiven = app.count("--size") > 0;
    o.backgroundGiven = app.count("--background") > 0;
    const std::vector<uint64_t> frameList = frames.empty() ? std::vector<uint64_t>{} : compare::parseFrameList(frames);
    if (!program.empty()) {
        // Captured into a temporary folder, compared, and kept in --out with the run's files (compare/program_capture.h).
        compare::CaptureRequest capture{.program = compare::splitCommandLine(program)};
        const std::string name = std::filesystem::path(capture.program[0]).filename().string() + ".trace";
        compare::WorkFolder work;
        capture.tracePath = (work.path() / name).string();
        capture.display = o.display;
        capture.quiet = o.quiet;
        // Frame f is complete with f + 1 swaps; without --frames, 10 frames (the default frames are 1, 5 and 9).
        capture.frames = frameList.empty() ? 10 : *std::max_element(frameList.begin(), frameList.end()) + 1;
        const compare::CaptureResult c = compare::captureProgram(capture);
        if (!o.quiet)
            std::fprintf(stderr, "lampa compare: captured %llu frames, %llu calls (%s) in %.1f s\n",
                     static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(c.calls), c.api.c_str(),
                     c.seconds);
        return compare::runTraceSuite(capture.tracePath, frameList, o, name).exitCode();
    }
    if (traceCount) return compare::runTraceSuite(inputs[0], frameList, o).exitCode();
    return compare::runSceneSuite(inputs, o).exitCode();
}

}  // namespace lampa::cli
