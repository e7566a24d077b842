// lampa import-trace TRACE -o SCENE.gltf [--frame N | --call N]: a GL 1.x program's frame, captured by
// apitrace, as a glTF scene (+ .bin) with LAMPA_fixed_function 1.1 (docs/trace-import.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "io/error.h"
#include "io/output_files.h"
#include "lampa/cli_common.h"
#include "gl_import/gltf_export.h"
#include "gl_import/trace_coverage.h"
#include "gl_import/trace_import.h"
#include "gltf/gltf_limits.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"

namespace lampa::cli {

int importTrace(int argc, char** argv) {
    CLI::App app{"Import a frame of an apitrace capture of a GL 1.x program as a glTF scene with LAMPA_fixed_function.",
                 "lampa import-trace"};
    std::string tracePath, out;
    uint64_t frame = 0, call = 0;
    bool quiet = false, skipUnsupported = false, allowEmpty = false;
    app.add_option("trace", tracePath, "apitrace trace file (.trace)")->required();
    app.add_option("-o,--output", out, "output .gltf path (its buffer is written beside it as NAME.bin)")->required();
    auto* frameOpt = app.add_option("--frame", frame, "frame to import, from 0 (frame N ends with the (N+1)-th swap); default 0");
    auto* callOpt = app.add_option("--call", call, "import up to and including this call number");
    frameOpt->excludes(callOpt);
    app.add_flag("-q,--quiet", quiet, "no summary line");
    app.add_flag("--allow-empty", allowEmpty,
                 "write a frame that draws nothing (every draw skipped, or --call before the first draw) as the "
                 "program's clear colour at its size, instead of refusing it");
    app.add_flag("--skip-unsupported", skipUnsupported,
                 "skip calls lampa does not reproduce (each listed on stderr) instead of refusing the trace; the "
                 "scene is marked approximate. Malformed input and GL 1.5+/2.0 programs are still refused");
    setFooter(app, "0 ok, 2 bad usage, a malformed trace or a call lampa cannot reproduce (named),\n"
                   "4 output not writable", "The .gltf and its .bin are written together, or neither.",
              {"lampa import-trace gears.trace -o gears.gltf --frame 1",
               "lampa import-trace partial.trace -o partial.gltf --frame 1 --skip-unsupported   # approximate"});
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::fputs(app.help().c_str(), stdout);
        return 0;
    } catch (const CLI::ParseError& e) {
        throw UsageError(std::string("import-trace: ") + e.what() + " (see lampa import-trace --help)");
    }
    const std::filesystem::path outPath(out);
    if (outPath.extension() != ".gltf") throw UsageError("import-trace: -o " + out + ": the output must end in .gltf");
    const std::filesystem::path binPath = std::filesystem::path(outPath).replace_extension(".bin");
    OutputFiles outputs;  // both outputs checked before any work, written together at the end
    outputs.addInput(tracePath, "the trace");
    outputs.declare(out, "-o");
    outputs.declare(binPath.string(), "the buffer beside -o");

    const auto t0 = std::chrono::steady_clock::now();
    gl_import::ImportRequest req{tracePath, std::nullopt, std::nullopt, skipUnsupported,
                                 importLimitsFromEnvironment()};
    if (callOpt->count()) req.call = call;
    else req.frame = frame;
    const gl_import::ImportResult r = gl_import::importTrace(req);
    if (!quiet) {
        // What the import used of each budget (docs/reliability.md, "Limits": the defaults come from these
        // numbers), before the export, which may still refuse the frame.
        const gl_import::ImportUsage& u = r.usage;
        std::printf("lampa: budgets used: %llu calls and %llu list calls in one frame at most, %llu calls run from "
                    "display lists, %llu calls held in lists, %llu draws, %llu vertices, %llu texel bytes\n",
                    static_cast<unsigned long long>(u.frameCalls), static_cast<unsigned long long>(u.frameListCalls),
                    static_cast<unsigned long long>(u.listExpansion), static_cast<unsigned long long>(u.listedCalls),
                    static_cast<unsigned long long>(u.frameDraws), static_cast<unsigned long long>(u.frameVertices),
                    static_cast<unsigned long long>(u.texelBytes));
    }
    for (const gl_import::GlMachine::Warning& w : r.warnings)
        std::fprintf(stderr, "warning: call %llu %s%s\n", static_cast<unsigned long long>(w.firstCall), w.what.c_str(),
                     w.count > 1 ? (" (" + std::to_string(w.count) + " calls)").c_str() : "");
    for (const gl_import::SkippedCall& s : r.skipped) std::fprintf(stderr, "skipped: %s\n", s.message.c_str());
    if (r.skippedCount > r.skipped.size())
        std::fprintf(stderr, "skipped: %llu more calls not listed\n",
                     static_cast<unsigned long long>(r.skippedCount - r.skipped.size()));
    // The same calls grouped (trace-info --coverage's grouping): what the approximation left out, at a glance.
    for (const gl_import::RefusalKind& k : gl_import::groupSkipped(r.skipped))
        std::fprintf(stderr, "skipped, by kind: %s: %s \u00d7%llu, first at call %llu\n", k.function.c_str(),
                     k.reason.c_str(), static_cast<unsigned long long>(k.count),
                     static_cast<unsigned long long>(k.firstCall));
    // A scene of no draw is almost never what the user meant (issue 21: "a frame with no draw is an error unless
    // asked for"): refused, saying why and what asks for it.
    if (r.frame.draws.empty() && !allowEmpty)
        throw InputError(tracePath + ": frame " + std::to_string(r.frameNo) + " (calls up to " + std::to_string(r.lastCall) +
                         ") draws nothing" +
                         (r.skippedCount ? ": every draw was skipped (" + std::to_string(r.skippedCount) + " calls skipped)"
                                         : std::string()) +
                         "; --allow-empty writes it anyway (the clear colour at the program's size)");
    const gl_import::GltfFiles files = gl_import::exportGltf(
        r.frame, {tracePath, r.frameNo, r.lastCall, r.skipped, r.skippedCount}, out, binPath.filename().string());
    outputs.write(out, files.json);
    outputs.write(binPath.string(), std::span<const unsigned char>(files.buffer.data(), files.buffer.size()));
    outputs.commit();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet)
        std::printf("lampa: wrote %s (frame %llu, calls up to %llu, %zu draws, %dx%d) in %.1f ms\n", out.c_str(),
                    static_cast<unsigned long long>(r.frameNo), static_cast<unsigned long long>(r.lastCall),
                    r.frame.draws.size(), r.frame.viewport.x, r.frame.viewport.y, ms);
    if (r.frame.draws.size() > LoadLimits{}.maxDraws)  // say what opening the scene will need
        std::fprintf(stderr, "lampa: note: %s has %zu draws, over the loader's default of %llu: open it with "
                             "LAMPA_MAX_DRAWS=%zu (lampa compare TRACE does so itself)\n",
                     out.c_str(), r.frame.draws.size(), static_cast<unsigned long long>(LoadLimits{}.maxDraws),
                     r.frame.draws.size());
    if (!quiet && r.skippedCount > 0)
        std::printf("lampa: approximate: %llu unsupported calls skipped (--skip-unsupported)\n",
                    static_cast<unsigned long long>(r.skippedCount));
    return 0;
}

}  // namespace lampa::cli
