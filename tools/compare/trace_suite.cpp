#include "compare/trace_suite.h"

#include <stdlib.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "compare/replaced_folder.h"
#include "compare/run_program.h"
#include "compare/virtual_display.h"
#include "compare/work_folder.h"
#include "io/created_folders.h"
#include "io/error.h"
#include "io/output_files.h"
#include "gl_import/gltf_export.h"
#include "gl_import/trace_coverage.h"
#include "gl_import/trace_import.h"
#include "trace/trace_frames.h"
#include "trace/trace_reader.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;

// The window-system API of the capture: the first glX* or egl* call says which retracer replays it.
bool capturedOnEgl(const std::string& tracePath) {
    auto reader = trace::TraceReader::openFile(tracePath);
    for (int i = 0; i < 100000; ++i) {
        const auto call = reader.next();
        if (!call) break;
        const std::string& n = call->name();
        if (n.rfind("egl", 0) == 0) return true;
        if (n.rfind("glX", 0) == 0) return false;
    }
    return false;
}

std::string frameListText(const std::vector<uint64_t>& frames) {
    std::string s;
    for (uint64_t f : frames) s += (s.empty() ? "" : ",") + std::to_string(f);
    return s;
}

std::string joined(const std::vector<std::string>& argv) {
    std::string s;
    for (const std::string& a : argv) s += (s.empty() ? "" : " ") + (a.find(' ') == std::string::npos ? a : "'" + a + "'");
    return s;
}

}  // namespace

std::vector<uint64_t> parseFrameList(const std::string& text) {
    std::vector<uint64_t> out;
    std::set<uint64_t> seen;
    size_t start = 0;
    for (;;) {
        const size_t end = std::min(text.find(',', start), text.size());
        uint64_t v = 0;
        const char* b = text.data() + start;
        const char* e = text.data() + end;
        const auto r = std::from_chars(b, e, v);
        if (b == e || r.ec != std::errc() || r.ptr != e)
            throw UsageError("--frames " + text + ": expected frame numbers from 0, separated by commas (0,10,20)");
        if (!seen.insert(v).second) throw UsageError("--frames " + text + ": frame " + std::to_string(v) + " twice");
        out.push_back(v);
        if (end == text.size()) break;
        start = end + 1;
    }
    return out;
}

std::vector<uint64_t> defaultFrames(const std::string& tracePath, uint64_t count) {
    if (count == 0) throw InputError(tracePath + ": the trace has no complete frame (no swap call): nothing to compare");
    std::set<uint64_t> pick{std::min<uint64_t>(1, count - 1), count / 2, count - 1};
    return {pick.begin(), pick.end()};
}

SuiteOutcome runTraceSuite(const std::string& tracePath, std::vector<uint64_t> frames, SuiteOptions o,
                           const std::string& keepAs) {
    // The trace as the results name it: the file given, or its copy in --out.
    const std::string shownTrace = keepAs.empty() ? tracePath : (fs::path(o.outDir) / keepAs).string();
    if (!keepAs.empty()) o.copies.push_back({keepAs, tracePath});
    // The run's outputs are checked before any work (the suite declares them again when it writes them);
    // --out goes again if the run fails (io/created_folders.h).
    if (keepAs.empty() && insideReplacedRun(o.outDir, tracePath))
        throw UsageError("the trace " + tracePath + " is inside --out " + o.outDir +
                         ", which holds an earlier run that this one replaces whole: give another --out");
    CreatedFolders outFolder;
    outFolder.create(o.outDir);
    {
        OutputFiles check;
        check.addInput(tracePath, "the trace");
        check.declare((fs::path(o.outDir) / "results.json").string(), "the results (--out)");
        check.declare((fs::path(o.outDir) / "report.html").string(), "the report (--out)");
        if (!o.junitPath.empty()) check.declare(o.junitPath, "--junit");
    }
    if (!o.quiet) std::fprintf(stderr, "lampa compare: indexing the frames of %s\n", tracePath.c_str());
    trace::FrameIndex index;
    {
        auto reader = trace::TraceReader::openFile(tracePath);
        index = trace::indexFrames(reader);
    }
    const size_t count = index.frames.size();
    if (frames.empty()) frames = defaultFrames(tracePath, count);
    for (uint64_t f : frames)
        if (f >= count)
            throw InputError(tracePath + ": --frames " + std::to_string(f) + ": the trace has " + std::to_string(count) +
                             " frames" + (count ? " (0.." + std::to_string(count - 1) + ")" : std::string()));

    if (!o.quiet) std::fprintf(stderr, "lampa compare: frames %s\n", frameListText(frames).c_str());
    // What lampa refuses or skips in each frame (trace-info --coverage), read up to the last frame compared.
    std::vector<gl_import::FrameCoverage> coverage;
    {
        const gl_import::Coverage cov =
            gl_import::traceCoverage(tracePath, o.importLimits, *std::max_element(frames.begin(), frames.end()));
        o.coverage = gl_import::coverageSummary(cov);
        if (!o.quiet) std::fprintf(stderr, "lampa compare: coverage: %s\n", o.coverage.c_str());
        coverage = cov.frames;
    }
    WorkFolder work;
    int widest = 800, tallest = 600;
    const std::string stem = fs::path(tracePath).stem().string();
    for (uint64_t f : frames) {
        if (!o.quiet) std::fprintf(stderr, "lampa compare: importing frame %llu\n", static_cast<unsigned long long>(f));
        const fs::path dir = work.path() / ("f" + std::to_string(f));
        fs::create_directories(dir);
        const std::string name = stem + "-f" + std::to_string(f);
        const fs::path gltf = dir / (name + ".gltf"), bin = dir / (name + ".bin");
        TraceFrameCase c{.tracePath = shownTrace, .frame = f, .lastCall = index.frames[f].lastCall};
        if (f < coverage.size()) c.coverage = coverage[f];
        try {
            const gl_import::ImportResult r =
                gl_import::importTrace({tracePath, f, std::nullopt, o.skipUnsupported, o.importLimits});
            if (r.skippedCount)
                if (!o.quiet) std::fprintf(stderr, "lampa compare: frame %llu: approximate: %llu calls skipped (%s)\n",
                             static_cast<unsigned long long>(f), static_cast<unsigned long long>(r.skippedCount),
                             gl_import::kindsText(gl_import::groupSkipped(r.skipped)).c_str());
            const gl_import::GltfFiles files = gl_import::exportGltf(
                r.frame, {shownTrace, r.frameNo, r.lastCall, r.skipped, r.skippedCount}, gltf.string(),
                bin.filename().string());
            writeOutputFile(gltf.string(), std::span(reinterpret_cast<const unsigned char*>(files.json.data()),
                                                     files.json.size()));
            writeOutputFile(bin.string(), std::span<const unsigned char>(files.buffer.data(), files.buffer.size()));
            c.sceneFiles = {{gltf.filename().string(), gltf.string()}, {bin.filename().string(), bin.string()}};
            // The scene came from lampa's own import, within its budgets (import_limits.h: up to 2^18 draws a
            // frame): loaded with room for all its draws, whatever the loader's default for files (4096; found on
            // xscreensaver discoball, 5,377 draws).
            o.limits.maxDraws = std::max<uint64_t>(o.limits.maxDraws, r.frame.draws.size());
            widest = std::max(widest, r.frame.viewport.x);
            tallest = std::max(tallest, r.frame.viewport.y);
        } catch (const InputError& e) {
            c.importError = e.what();
            if (c.importError.starts_with(tracePath)) c.importError.replace(0, tracePath.size(), shownTrace);
        }
        o.traceFrames[gltf.string()] = std::move(c);
    }

    std::vector<std::string> scenes;
    for (const auto& [path, c] : o.traceFrames) scenes.push_back(path);
    o.camera = "all";
    o.scene.clear();
    if (!o.goldenDir.empty()) {
        // Golden mode (docs/ci.md): each imported frame judged against GDIR/<case name>.png like any scene; no
        // snapshot, no glretrace, no GL.
        const SuiteOutcome s = runSceneSuite(scenes, o);
        outFolder.keep();
        return s;
    }

    // The program's own pixels: one glretrace run snapshots every frame's swap call, on Mesa's software
    // rasteriser (the one OSMesa, the reference, uses), under a virtual X server when there is no display.
    const bool egl = capturedOnEgl(tracePath);
    std::string calls;
    for (uint64_t f : frames) calls += (calls.empty() ? "" : ",") + std::to_string(index.frames[f].lastCall);
    const fs::path snapDir = work.path() / "snapshots";
    fs::create_directories(snapDir);
    // Refused frames are snapshotted too: their cases show the program's own pixels beside the refusal.
    std::vector<std::string> argv = {egl ? "eglretrace" : "glretrace", "-s", snapDir.string() + "/", "-S", calls,
                                     tracePath};
    if (!programInPath(egl ? "eglretrace" : "glretrace"))
        throw DeviceError(std::string("lampa compare: ") + (egl ? "eglretrace" : "glretrace") +
                          " not found (Debian package apitrace)");
    std::vector<std::string> env = {"LIBGL_ALWAYS_SOFTWARE=1", "GALLIUM_DRIVER=llvmpipe"};
    std::optional<VirtualDisplay> xvfb;  // a private X server when no display is named
    if (!o.display) {
        xvfb.emplace(widest, tallest);
        env.push_back("DISPLAY=" + xvfb->name());
    }
    // As results.json and the report quote it: the snapshots' folder is the run's temporary one (gone after it);
    // each frame's snapshot is kept as CASE/snapshot.png in --out.
    std::vector<std::string> shown = argv;
    shown[2] = "TMP/";
    shown.back() = shownTrace;
    o.snapshotter = (xvfb ? "DISPLAY=" + xvfb->name() + " (Xvfb -screen 0 " + std::to_string(widest) + "x" +
                                std::to_string(tallest) + "x24) "
                          : std::string()) +
                    "LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe " + joined(shown) +
                    " (TMP: a temporary folder; each frame's snapshot is kept as CASE/snapshot.png)";
    if (!o.quiet) std::fprintf(stderr, "lampa compare: snapshotting %zu frames: %s\n", frames.size(), o.snapshotter.c_str());
    const ProgramResult replay = runProgram(argv, env);
    for (auto& [path, c] : o.traceFrames) {
        std::string call = std::to_string(c.lastCall);
        const fs::path png = snapDir / (std::string(call.size() < 10 ? 10 - call.size() : 0, '0') + call + ".png");
        if (fs::is_regular_file(png)) c.snapshotPath = png.string();
        else if (c.importError.empty())
            c.importError = tracePath + ": frame " + std::to_string(c.frame) + ": glretrace wrote no snapshot of call " +
                            call + " (exit " + std::to_string(replay.exitCode) + "): " +
                            replay.output.substr(replay.output.size() > 2000 ? replay.output.size() - 2000 : 0);
    }

    o.convention = "both";  // the tie-rule pixels need both references
    const SuiteOutcome s = runSceneSuite(scenes, o);
    outFolder.keep();
    return s;
}

}  // namespace lampa::compare
