// lampa trace-info TRACE: version, properties, calls, frame count and per-frame call ranges of an apitrace
// trace; --dump prints every call with exact values (floats 9 significant digits, doubles 17); --coverage
// what lampa would refuse in each frame (gl_import/trace_coverage.h); --state-at CALL the GL state after a
// call (gl_import/state_at.h).
#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include "gl_import/state_at.h"
#include "gl_import/trace_coverage.h"
#include "io/error.h"
#include "io/json_text.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/load_limits_env.h"
#include "trace/trace_frames.h"
#include "trace/trace_print.h"
#include "trace/trace_reader.h"

namespace lampa::cli {
namespace {

nlohmann::json coverageJson(const std::string& path, const gl_import::Coverage& c) {
    nlohmann::json frames = nlohmann::json::array();
    for (const gl_import::FrameCoverage& f : c.frames) {
        nlohmann::json refusals = nlohmann::json::array();
        for (const gl_import::RefusalKind& k : f.refusals)
            refusals.push_back({{"function", k.function}, {"reason", k.reason}, {"count", k.count}, {"firstCall", k.firstCall}});
        frames.push_back({{"frame", f.frame}, {"firstCall", f.firstCall}, {"lastCall", f.lastCall}, {"calls", f.calls},
                          {"draws", f.draws}, {"refusals", refusals}, {"unlistedRefusals", f.unlisted}});
    }
    nlohmann::json j = {{"trace", path}, {"calls", c.calls}, {"frames", frames}, {"cut", c.cut},
                        {"summary", gl_import::coverageSummary(c)}};
    j["stop"] = c.stop ? nlohmann::json({{"frame", *c.stopFrame}, {"message", *c.stop}}) : nlohmann::json(nullptr);
    return j;
}

// One line per frame that has refusals (each kind indented below it); runs of frames without refusals as one
// line; the summary last.
void printCoverage(const gl_import::Coverage& c) {
    size_t i = 0;
    while (i < c.frames.size()) {
        const gl_import::FrameCoverage& f = c.frames[i];
        if (f.refusals.empty() && !f.unlisted && !(c.stopFrame && *c.stopFrame == f.frame)) {
            size_t j = i;
            uint64_t calls = 0, draws = 0;
            while (j < c.frames.size() && c.frames[j].refusals.empty() && !c.frames[j].unlisted &&
                   !(c.stopFrame && *c.stopFrame == c.frames[j].frame))
                calls += c.frames[j].calls, draws += c.frames[j].draws, ++j;
            const std::string range = j - i == 1 ? "frame " + std::to_string(f.frame)
                                                 : "frames " + std::to_string(f.frame) + "-" + std::to_string(c.frames[j - 1].frame);
            std::printf("%s: %llu calls, %llu draws, 0 refusals\n", range.c_str(), static_cast<unsigned long long>(calls),
                        static_cast<unsigned long long>(draws));
            i = j;
            continue;
        }
        std::printf("frame %llu: calls %llu..%llu (%llu calls), %llu draws, %zu %s of call refused\n",
                    static_cast<unsigned long long>(f.frame), static_cast<unsigned long long>(f.firstCall),
                    static_cast<unsigned long long>(f.lastCall), static_cast<unsigned long long>(f.calls),
                    static_cast<unsigned long long>(f.draws), f.refusals.size(), f.refusals.size() == 1 ? "kind" : "kinds");
        for (const gl_import::RefusalKind& k : f.refusals)
            std::printf("  %s: %s \u00d7%llu, first at call %llu\n", k.function.c_str(), k.reason.c_str(),
                        static_cast<unsigned long long>(k.count), static_cast<unsigned long long>(k.firstCall));
        if (f.unlisted) std::printf("  and %llu more refused calls not listed\n", static_cast<unsigned long long>(f.unlisted));
        if (c.stopFrame && *c.stopFrame == f.frame) std::printf("  stopped (not skippable): %s\n", c.stop->c_str());
        ++i;
    }
    std::printf("coverage: %s\n", gl_import::coverageSummary(c).c_str());
}

}  // namespace

int traceInfo(int argc, char** argv) {
    CLI::App app{"Read an apitrace binary trace: frames and their call ranges, or every call with exact values.",
                 "lampa trace-info"};
    std::string path;
    bool dump = false, frames = false, coverage = false, json = false;
    uint64_t stateAtCall = 0;
    app.add_option("trace", path, "apitrace trace file (.trace)")->required();
    auto* dumpOpt = app.add_flag("--dump", dump, "print every call (floats with 9, doubles with 17 significant digits)");
    app.add_flag("--frames", frames, "print each frame's first and last call numbers");
    auto* coverageOpt = app.add_flag(
        "--coverage", coverage,
        "what lampa would refuse or skip in each frame, grouped by function and reason, with counts and the first "
        "call, and a summary line: can lampa import this program?");
    auto* stateOpt = app.add_option("--state-at", stateAtCall,
                                    "print the GL state after this call as JSON: every glPushAttrib group, the "
                                    "matrices, the texture binding");
    app.add_flag("--json", json, "with --coverage: print it as JSON");
    coverageOpt->excludes(stateOpt)->excludes(dumpOpt);
    stateOpt->excludes(dumpOpt);
    setFooter(app, "0 ok (--coverage: also when calls are refused: the report says so), 2 bad usage or a malformed "
                   "trace (the message names the file and the call)", "",
              {"lampa trace-info gears.trace --coverage", "lampa trace-info gears.trace --state-at 1392 | jq .groups.GL_LIGHTING_BIT"});
    if (!parseArguments(app, "trace-info", argc, argv)) return exit_code::kOk;
    if (json && !coverage) throw UsageError("trace-info: --json goes with --coverage (--state-at always prints JSON)");
    if (stateOpt->count()) {
        const nlohmann::json j = gl_import::stateAt(path, stateAtCall, importLimitsFromEnvironment());
        std::fputs(jsonFileText(j, 2, "stdout").c_str(), stdout);
        return exit_code::kOk;
    }
    if (coverage) {
        const gl_import::Coverage c = gl_import::traceCoverage(path, importLimitsFromEnvironment());
        if (json) std::fputs(jsonFileText(coverageJson(path, c), 2, "stdout").c_str(), stdout);
        else printCoverage(c);
        return exit_code::kOk;
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto reader = trace::TraceReader::openFile(path);
    trace::FrameIndex idx;
    if (dump) {
        uint64_t start = 0, inFrame = 0;
        while (auto call = reader.next()) {
            std::printf("%s\n", trace::formatCall(*call).c_str());
            ++idx.totalCalls, ++inFrame;
            if (call->flags & trace::call_flag::kIncomplete) ++idx.incompleteCalls;
            if (trace::endsFrame(call->name())) {
                idx.frames.push_back({start, call->no, inFrame});
                start = call->no + 1, inFrame = 0;
            }
        }
        idx.trailingCalls = inFrame;
    } else {
        idx = trace::indexFrames(reader);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    FILE* out = dump ? stderr : stdout;
    std::fprintf(out, "trace: %s\nversion: %llu (semantic %llu)\n", path.c_str(),
                 static_cast<unsigned long long>(reader.version()),
                 static_cast<unsigned long long>(reader.semanticVersion()));
    for (const auto& [k, v] : reader.properties()) std::fprintf(out, "property: %s = %s\n", k.c_str(), v.c_str());
    std::fprintf(out, "calls: %llu (%llu incomplete)\nframes: %zu (%llu calls after the last)\n",
                 static_cast<unsigned long long>(idx.totalCalls), static_cast<unsigned long long>(idx.incompleteCalls),
                 idx.frames.size(), static_cast<unsigned long long>(idx.trailingCalls));
    std::fprintf(out, "chunks: %llu, %llu bytes compressed, %llu uncompressed; read in %.1f ms\n",
                 static_cast<unsigned long long>(reader.chunkCount()),
                 static_cast<unsigned long long>(reader.compressedSize()),
                 static_cast<unsigned long long>(reader.position().offset), ms);
    if (reader.truncatedTail())
        std::fprintf(out, "cut: the file ends inside an event (the program stopped before apitrace's last flush): %s\n",
                     reader.truncatedTail()->c_str());
    if (frames)
        for (size_t i = 0; i < idx.frames.size(); ++i)
            std::fprintf(out, "frame %zu: calls %llu..%llu (%llu calls)\n", i,
                         static_cast<unsigned long long>(idx.frames[i].firstCall),
                         static_cast<unsigned long long>(idx.frames[i].lastCall),
                         static_cast<unsigned long long>(idx.frames[i].calls));
    return 0;
}

}  // namespace lampa::cli
