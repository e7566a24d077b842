#include "compare/program_capture.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "compare/run_program.h"
#include "compare/virtual_display.h"
#include "io/error.h"
#include "trace/trace_frames.h"
#include "trace/trace_reader.h"

namespace lampa::compare {
namespace {

namespace fs = std::filesystem;

// What a trace holds so far: complete frames, calls, and whether the program made a context in it.
struct TraceSummary {
    uint64_t frames = 0, calls = 0;
    bool context = false;
    bool readable = true;
    std::string problem;  // the reader's message when it is not
};

bool createsContext(const std::string& name) {
    return name == "glXCreateContext" || name == "glXCreateNewContext" || name == "glXCreateContextAttribsARB" ||
           name == "eglCreateContext";
}

TraceSummary summarize(const std::string& path) {
    TraceSummary s;
    try {
        auto reader = trace::TraceReader::openFile(path);
        while (auto call = reader.next()) {
            ++s.calls;
            s.frames += trace::endsFrame(call->name()) && !(call->flags & trace::call_flag::kIncomplete);
            s.context = s.context || createsContext(call->name());
        }
    } catch (const std::exception& e) {
        s.readable = false;
        s.problem = e.what();
    }
    return s;
}

uint64_t fileSize(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? uint64_t(st.st_size) : 0;
}

// The API to try first: EGL for a program that links libEGL (xscreensaver 6's hacks), else GLX.
bool linksEgl(const std::string& program) {
    const ProgramResult r = runProgram({"ldd", program});
    return r.exitCode == 0 && r.output.find("libEGL.so") != std::string::npos;
}

std::string tail(const std::string& s, size_t n) { return s.size() > n ? "..." + s.substr(s.size() - n) : s; }

}  // namespace

std::vector<std::string> splitCommandLine(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    bool inWord = false;
    char quote = 0;
    for (char c : text) {
        if (quote) {
            if (c == quote) quote = 0;
            else word += c;
        } else if (c == '\'' || c == '"') {
            quote = c;
            inWord = true;
        } else if (c == ' ' || c == '\t' || c == '\n') {
            if (inWord) words.push_back(word);
            word.clear();
            inWord = false;
        } else {
            word += c;
            inWord = true;
        }
    }
    if (quote) throw UsageError("--program " + text + ": a quote (" + std::string(1, quote) + ") is not closed");
    if (inWord) words.push_back(word);
    if (words.empty()) throw UsageError("--program: no program named");
    return words;
}

CaptureResult captureProgram(const CaptureRequest& request) {
    if (request.program.empty() || request.program[0].empty()) throw UsageError("capture: no program named");
    const std::optional<std::string> program = findProgram(request.program[0]);
    if (!program) throw UsageError("capture: " + request.program[0] + ": no such program (not in PATH, or not executable)");
    if (!programInPath("apitrace"))
        throw DeviceError("capture: apitrace not found (Debian packages apitrace and apitrace-tracers)");
    std::optional<VirtualDisplay> xvfb;  // a private X server when no display is named
    std::vector<std::string> env;
    if (!request.display) {
        xvfb.emplace(request.width, request.height);
        env.push_back("DISPLAY=" + xvfb->name());
    }
    const bool eglFirst = linksEgl(*program);
    CaptureResult result;
    std::string attempts;
    for (int attempt = 0; attempt < 2; ++attempt) {
        const bool egl = eglFirst != (attempt == 1);
        std::error_code ec;
        fs::remove(request.tracePath, ec);
        std::vector<std::string> argv = {"apitrace", "trace"};
        if (egl) argv.insert(argv.end(), {"--api", "egl"});
        argv.insert(argv.end(), {"-o", request.tracePath});
        argv.insert(argv.end(), request.program.begin(), request.program.end());
        // The trace read as it grows, when it grew: stopped once it holds the frames asked for.
        uint64_t lastSize = 0;
        StopPolicy policy{.seconds = request.seconds, .stopWhen = [&] {
                              const uint64_t size = fileSize(request.tracePath);
                              if (size == lastSize) return false;
                              lastSize = size;
                              return summarize(request.tracePath).frames >= request.frames;
                          }};
        if (!request.quiet)
            std::fprintf(stderr, "lampa capture: tracing %s with apitrace (%s)%s, until %llu frames or %g s\n",
                     request.program[0].c_str(), egl ? "EGL" : "GLX",
                     xvfb ? (" on a private X server " + xvfb->name()).c_str() : "",
                     static_cast<unsigned long long>(request.frames), request.seconds);
        const auto t0 = std::chrono::steady_clock::now();
        const ProgramResult run = runProgram(argv, env, policy, &result.stopped);
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        result.log = run.output;
        const TraceSummary s = summarize(request.tracePath);
        result.api = egl ? "EGL" : "GLX";
        result.frames = s.frames;
        result.calls = s.calls;
        if (!fs::exists(request.tracePath)) {
            attempts += std::string(attempts.empty() ? "" : "; ") + result.api + ": no trace written (exit " +
                        std::to_string(run.exitCode) + ")";
            continue;
        }
        if (!s.readable)
            throw InputError(request.program[0] + ": the trace apitrace wrote cannot be read: " + s.problem +
                             " (the program's output: " + tail(run.output, 600) + ")");
        if (!s.context) {
            attempts += std::string(attempts.empty() ? "" : "; ") + result.api + ": no GL context in " +
                        std::to_string(s.calls) + " calls";
            continue;
        }
        if (s.frames == 0)
            throw InputError(request.program[0] + ": no complete frame (no swap) in " + std::to_string(s.calls) +
                             " calls over " + std::to_string(int(result.seconds)) +
                             " s (the program's output: " + tail(run.output, 600) + ")");
        if (s.frames > request.frames) {
            // The trace grows by apitrace's chunks, so the program ran past the frames asked for (glxgears draws
            // ~1,500 frames a second under Xvfb): cut to them with `apitrace trim --frames`, which keeps every
            // call from the start (the state the frames need) and renumbers nothing before the cut.
            const std::string trimmed = request.tracePath + ".trim";
            const ProgramResult t = runProgram({"apitrace", "trim", "--frames=0-" + std::to_string(request.frames - 1),
                                                "-o", trimmed, request.tracePath});
            const TraceSummary ts = t.exitCode == 0 ? summarize(trimmed) : TraceSummary{.readable = false};
            if (ts.readable && ts.frames == request.frames) {
                fs::rename(trimmed, request.tracePath);
                result.frames = ts.frames;
                result.calls = ts.calls;
            } else {
                std::fprintf(stderr, "lampa capture: note: apitrace trim did not cut the trace to %llu frames (%s); "
                                     "kept as captured\n",
                             static_cast<unsigned long long>(request.frames), tail(t.output, 300).c_str());
                fs::remove(trimmed, ec);
            }
        }
        return result;
    }
    throw InputError(request.program[0] + ": traced with GLX and EGL, neither made a GL context (" + attempts +
                     "; the program's output: " + tail(result.log, 600) + ")");
}

}  // namespace lampa::compare
