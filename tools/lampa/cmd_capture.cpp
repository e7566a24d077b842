// lampa capture -o T.trace [--frames N | --seconds S] -- PROGRAM ARGS: a GL program traced with apitrace, under a
// private X server when there is no display, GLX or EGL as the program uses them, stopped after N frames
// (compare/program_capture.h); the trace is checked whole and then moved into place.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "compare/program_capture.h"
#include "compare/work_folder.h"
#include "io/error.h"
#include "io/file_access.h"
#include "io/output_files.h"
#include "lampa/cli_common.h"
#include "lampa/commands.h"
#include "lampa/env_switches.h"

namespace lampa::cli {

int capture(int argc, char** argv) {
    CLI::App app{"Trace a GL program with apitrace, ready for lampa trace-info, import-trace and compare.",
                 "lampa capture"};
    std::string out;
    compare::CaptureRequest request;
    bool quiet = false;
    app.add_option("-o,--output", out, "the trace to write (.trace)")->required();
    CLI::Option* frames = app.add_option("--frames", request.frames,
                                         "stop the program once the trace holds this many frames (default 10)")
                              ->check(CLI::Range(uint64_t(1), uint64_t(1) << 20));
    CLI::Option* seconds = app.add_option("--seconds", request.seconds,
                                          "stop it after this many seconds (default: 60, a bound on --frames)")
                               ->check(CLI::Range(0.1, 86400.0));
    app.add_flag("-q,--quiet", quiet, "no summary line");
    app.add_option("program", request.program, "-- PROGRAM ARGS: the program and its arguments, after --")
        ->required();
    setFooter(app, "0 ok, 2 bad usage, no such program, or no readable trace with a complete frame,\n"
                   "3 apitrace or Xvfb missing or failing, 4 output not writable",
              "Without DISPLAY the program runs on a private Xvfb server. A program that ends by itself ends the capture.",
              {"lampa capture -o gears.trace --frames 5 -- glxgears -geometry 320x240"});
    if (!parseArguments(app, "capture", argc, argv)) return exit_code::kOk;
    if (!frames->count() && seconds->count()) request.frames = uint64_t(1) << 40;  // --seconds alone: only time
    request.display = x11DisplayFromEnvironment();
    request.quiet = quiet;
    OutputFiles outputs;  // checked before the program runs, written once the trace is complete
    outputs.declare(out, "-o");
    compare::WorkFolder work;
    request.tracePath = (work.path() / "capture.trace").string();
    const compare::CaptureResult r = compare::captureProgram(request);
    outputs.write(out, readFile(request.tracePath, uint64_t(1) << 34));
    outputs.commit();
    if (!quiet)
        std::printf("lampa: wrote %s (%llu frames, %llu calls, %s, %s after %.1f s)\n", out.c_str(),
                    static_cast<unsigned long long>(r.frames), static_cast<unsigned long long>(r.calls), r.api.c_str(),
                    r.stopped ? "stopped" : "the program ended", r.seconds);
    return exit_code::kOk;
}

}  // namespace lampa::cli
