#include "gl_import/trace_import.h"

#include "gl_import/refusal.h"
#include "gl_import/trace_coverage.h"
#include "io/error.h"
#include "trace/trace_frames.h"
#include "trace/trace_reader.h"

namespace lampa::gl_import {
namespace {

// What a porting user can do about a call lampa does not reproduce (issue 21: a refusal says what to try next).
constexpr const char* kNextSteps =
    " (lampa import-trace --skip-unsupported skips such calls, the scene marked approximate; lampa trace-info "
    "TRACE --coverage lists every call lampa would refuse, frame by frame)";

// One pass over the trace up to the frame (or call) asked for, collecting the frame alone, or every frame from
// `carryFrom` on (GlMachine::carryFrames).
ImportResult importPass(const ImportRequest& req, std::optional<uint64_t> carryFrom) {
    auto reader = trace::TraceReader::openFile(req.tracePath);
    GlMachine machine(req.tracePath, req.skipUnsupported, req.limits);
    const uint64_t targetFrame = req.frame.value_or(0);
    ImportResult r;
    uint64_t frameNo = 0, calls = 0;
    const auto collects = [&](uint64_t f) {
        return req.call.has_value() || f == targetFrame || (carryFrom && f >= *carryFrom && f <= targetFrame);
    };
    machine.carryFrames(carryFrom.has_value());
    machine.signalEarlierFrames(!carryFrom);
    machine.collect(collects(frameNo));
    while (auto call = reader.next()) {
        ++calls;
        const bool swap = trace::endsFrame(call->name());
        // The trace ended inside this call (entered, never returned): its arguments are whole, but what it
        // did is unknown -- except for a swap, which ends its frame as apitrace and `trace-info` count it.
        if ((call->flags & trace::call_flag::kIncomplete) && !swap) break;
        if (!swap) {
            try {
                machine.execute(*call);
            } catch (const UnsupportedCall& e) {  // only without skipping: say what to try next
                throw InputError(std::string(e.what()) + kNextSteps);
            } catch (const InputError& e) {
                // A refusal --skip-unsupported cannot skip, after some that it did: the ones skipped so far, grouped.
                if (machine.skippedCount() == 0) throw;
                throw InputError(std::string(e.what()) + "; before it " + std::to_string(machine.skippedCount()) +
                                 " calls were skipped: " + kindsText(groupSkipped(machine.skipped())));
            }
        }
        const bool done = req.call ? call->no == *req.call : (swap && frameNo == targetFrame);
        if (done) {
            if (!machine.hasContext())
                throw InputError(req.tracePath + ": no context-creation call before call " + std::to_string(call->no) +
                                 ": glretrace would replay nothing (no current context)");
            r.frame = machine.takeFrame(*call);
            r.frameNo = frameNo;
            r.lastCall = call->no;
            r.callsRead = calls;
            r.skipped = machine.skipped();
            r.skippedCount = machine.skippedCount();
            r.usage = machine.usage();
            r.warnings = machine.warnings();
            return r;
        }
        if (swap) {
            machine.endFrame();
            ++frameNo;
            machine.collect(collects(frameNo));
        }
    }
    // A trace cut inside an event (the program was killed before apitrace flushed) is read up to the cut.
    const std::string cut = reader.truncatedTail() ? "; it ends cut inside an event: " + *reader.truncatedTail() : "";
    if (req.call)
        throw InputError(req.tracePath + ": --call " + std::to_string(*req.call) + ": the trace has " +
                         std::to_string(calls) + " calls (0.." + std::to_string(calls ? calls - 1 : 0) + ")" + cut);
    throw InputError(req.tracePath + ": --frame " + std::to_string(targetFrame) + ": the trace has " +
                     std::to_string(frameNo) + " frames" +
                     (frameNo ? " (0.." + std::to_string(frameNo - 1) + ")" : std::string()) + cut);
}

}  // namespace

ImportResult importTrace(const ImportRequest& req) {
    try {
        return importPass(req, std::nullopt);
    } catch (const EarlierFramesNeeded& e) {
        if (req.call)
            throw InputError(req.tracePath + ": --call " + std::to_string(*req.call) +
                             ": its frame draws before it clears, starting from the pixels of frames " + std::to_string(e.frame) +
                             " on: not supported with --call (import the frame with --frame)");
        // The frame draws before it clears: again, with every draw and clear from frame e.frame on, whose pixels
        // the window keeps from frame to frame.
        ImportResult r = importPass(req, e.frame);
        r.warnings.push_back({"frame " + std::to_string(r.frameNo) +
                                  " draws before it clears its colour buffer: imported with the draws and clears of frames " +
                                  std::to_string(e.frame) + " on, whose pixels it starts from (glretrace's window keeps "
                                  "them from one swap to the next)",
                              r.lastCall, 1});
        return r;
    }
}

}  // namespace lampa::gl_import
