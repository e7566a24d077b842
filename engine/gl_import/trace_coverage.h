// lampa trace-info TRACE --coverage: the porting user's first question, "can lampa take my program?",
// answered before any work. Every frame's calls run through GlMachine with --skip-unsupported's rule, each
// frame collected as if it were the one imported; every refusal is grouped by function and reason, with a
// count and its first call. A refusal --skip-unsupported cannot skip (GL 2.0 shaders, malformed input, a
// budget) stops the run there and is reported as the stop.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gl_import/gl_machine.h"
#include "gl_import/import_limits.h"

namespace lampa::gl_import {

// One kind of refused call: "glEnable: GL_BLEND: not supported", how many calls of a frame, the first.
struct RefusalKind {
    std::string function;  // "glEnable"
    std::string reason;    // "GL_BLEND: not supported"
    uint64_t count = 0;
    uint64_t firstCall = 0;  // the frame's call that made the first one (a glCallList for a call in a list)
};

struct FrameCoverage {
    uint64_t frame = 0;
    uint64_t firstCall = 0, lastCall = 0, calls = 0;
    uint64_t draws = 0;                 // draws lampa would import (after skipping)
    std::vector<RefusalKind> refusals;  // in order of first call
    uint64_t unlisted = 0;              // refusals past GlMachine's listing cap (counted, not grouped)
};

struct Coverage {
    std::vector<FrameCoverage> frames;  // every frame read (the one that stopped the run included)
    uint64_t calls = 0;
    // A refusal that --skip-unsupported does not skip: the run stopped there (its frame is the last).
    std::optional<std::string> stop;
    std::optional<uint64_t> stopFrame;
    bool cut = false;  // the trace ends inside an event (read up to the cut)
};

// The skipped calls grouped by function and reason, in order of first call (the coverage's grouping).
std::vector<RefusalKind> groupSkipped(const std::vector<SkippedCall>& skipped);
// "glEnable: GL_BLEND: not supported ×12 first at 43, glBegin: GL_LINES: not supported ×2 first at 50".
std::string kindsText(const std::vector<RefusalKind>& kinds);

// Throws InputError only for a trace the reader cannot read; what GlMachine refuses is in the result.
// `lastFrame`: stop reading once that frame is done (compare TRACE needs no frame past its last one).
Coverage traceCoverage(const std::string& tracePath, const ImportLimits& limits = {},
                       std::optional<uint64_t> lastFrame = std::nullopt);

// "frames 0-1904: 0 refusals" or "frames 0-3: 2 kinds of call refused in 3 frames (glEnable: GL_BLEND x12
// first at 43, ...)", and the stop when there is one.
std::string coverageSummary(const Coverage& c);

}  // namespace lampa::gl_import
