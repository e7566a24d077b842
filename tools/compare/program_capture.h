// `lampa capture -o T.trace -- PROGRAM ARGS` and `lampa compare --program "PROGRAM ARGS"`: a GL program traced
// with apitrace, the porting user's first step in one command (docs/trace-import.md, "Capturing a program").
//  - under a private X server (Xvfb) when no DISPLAY is named;
//  - GLX or EGL as the program uses them: the first try is EGL when the program links libEGL, else GLX; when
//    that trace creates no context, it is traced again with the other API (`apitrace trace --api egl`);
//  - stopped after N frames (the trace, read as it grows, holds N swaps) or S seconds, with SIGINT to the
//    program's process group, so that apitrace flushes and the trace ends on whole calls;
//  - the trace read back whole (lampa's reader) before it is called complete.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lampa::compare {

struct CaptureRequest {
    std::vector<std::string> program;  // PROGRAM ARGS
    std::string tracePath;             // where apitrace writes (a new file; the caller moves it into place)
    uint64_t frames = 10;              // stop once this many frames are in the trace ...
    double seconds = 60;               // ... or after this long, whichever comes first
    bool display = false;              // an X display is named (DISPLAY): no Xvfb
    int width = 1280, height = 1024;   // the Xvfb screen
    bool quiet = false;                // no progress line
};

struct CaptureResult {
    std::string api;         // "GLX" or "EGL"
    uint64_t frames = 0;     // complete frames in the trace
    uint64_t calls = 0;
    bool stopped = false;    // lampa stopped the program (else it ended by itself)
    double seconds = 0;      // how long the program ran
    std::string log;         // apitrace's and the program's output, the last 64 KiB
};

// "glxgears -geometry 320x240" -> {"glxgears", "-geometry", "320x240"}: words split at blanks, '...' and "..."
// quoting as a shell does (no variables, no globs). UsageError for an unterminated quote or no word.
std::vector<std::string> splitCommandLine(const std::string& text);

// Throws UsageError (no program), DeviceError (apitrace or Xvfb missing), InputError (the program wrote no
// readable trace, or one with no complete frame: the message quotes the end of its output).
CaptureResult captureProgram(const CaptureRequest& request);

}  // namespace lampa::compare
