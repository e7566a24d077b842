#include "gl_import/trace_import.h"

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

}  // namespace

ImportResult importTrace(const ImportRequest& req) {
    auto reader = trace::TraceReader::openFile(req.tracePath);
    GlMachine machine(req.tracePath, req.skipUnsupported, req.limits);
    const uint64_t targetFrame = req.frame.value_or(0);
    ImportResult r;
    uint64_t frameNo = 0, calls = 0;
    machine.collect(req.call.has_value() || frameNo == targetFrame);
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
            machine.collect(req.call.has_value() || frameNo == targetFrame);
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

}  // namespace lampa::gl_import
