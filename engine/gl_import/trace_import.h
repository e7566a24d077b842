// lampa import-trace: runs an apitrace capture through GlMachine up to the end of the chosen frame (frame N
// ends with the (N+1)-th swap call, apitrace's numbering) or up to and including a call, and returns that
// frame's draws and state.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gl_import/gl_machine.h"

namespace lampa::gl_import {

struct ImportRequest {
    std::string tracePath;
    std::optional<uint64_t> frame;  // default: frame 0
    std::optional<uint64_t> call;   // instead of frame: up to and including this call
    bool skipUnsupported = false;   // skip calls refused as unsupported (GlMachine), listing them
    ImportLimits limits;            // the budgets, checked as the calls run (import_limits.h)
};

struct ImportResult {
    ImportedFrame frame;
    uint64_t frameNo = 0;   // the frame the last call belongs to
    uint64_t lastCall = 0;  // the last call executed (the frame's swap call with --frame)
    uint64_t callsRead = 0;
    std::vector<SkippedCall> skipped;  // with skipUnsupported: the first GlMachine::kMaxSkippedListed skipped calls
    uint64_t skippedCount = 0;         // all of them
    ImportUsage usage;                 // the most of each budget the import used
    std::vector<GlMachine::Warning> warnings;  // what GL (and the import) ignored without an error
};

// Throws InputError: a malformed trace (the reader's message), a refused call, a budget hit (naming the call
// and the budget's variable), a frame or call past the end (saying how many frames / calls the trace has).
ImportResult importTrace(const ImportRequest& request);

}  // namespace lampa::gl_import
