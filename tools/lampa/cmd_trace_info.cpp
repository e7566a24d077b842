// lampa trace-info TRACE: version, properties, calls, frame count and per-frame call ranges of an apitrace
// trace; --dump prints every call with exact values (floats 9 significant digits, doubles 17).
#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "io/error.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "trace/trace_frames.h"
#include "trace/trace_print.h"
#include "trace/trace_reader.h"

namespace lampa::cli {

int traceInfo(int argc, char** argv) {
    CLI::App app{"Read an apitrace binary trace: frames and their call ranges, or every call with exact values.",
                 "lampa trace-info"};
    std::string path;
    bool dump = false, frames = false;
    app.add_option("trace", path, "apitrace trace file (.trace)")->required();
    app.add_flag("--dump", dump, "print every call (floats with 9, doubles with 17 significant digits)");
    app.add_flag("--frames", frames, "print each frame's first and last call numbers");
    setFooter(app, "0 ok, 2 bad usage or a malformed trace (the message names the file and the call)");
    if (!parseArguments(app, "trace-info", argc, argv)) return exit_code::kOk;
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
