#include "gl_import/trace_coverage.h"

#include <map>

#include "gl_import/gl_machine.h"
#include "io/error.h"
#include "trace/trace_frames.h"
#include "trace/trace_reader.h"

namespace lampa::gl_import {
namespace {

// "call 43 glEnable: GL_BLEND: not supported (in a display list called by call 40)" -> glEnable,
// "GL_BLEND: not supported". False for the glEnd of a skipped glBegin (part of the glBegin's refusal).
bool splitSkip(const std::string& message, std::string& function, std::string& reason) {
    const size_t space = message.find(' ', 5);  // after "call N"
    const size_t colon = message.find(": ", space == std::string::npos ? 0 : space);
    if (!message.starts_with("call ") || space == std::string::npos || colon == std::string::npos) {
        function = "?";
        reason = message;
        return true;
    }
    function = message.substr(space + 1, colon - space - 1);
    reason = message.substr(colon + 2);
    if (reason.starts_with("the end of skipped glBegin")) return false;
    const size_t list = reason.find(" (in a display list called by call ");
    if (list != std::string::npos) reason.erase(list);
    return true;
}

struct FrameGrouper {
    FrameCoverage frame;
    std::map<std::string, size_t> index;  // function + reason -> refusals[i]

    void add(const SkippedCall& s) {
        std::string function, reason;
        if (!splitSkip(s.message, function, reason)) return;
        const std::string key = function + '\n' + reason;
        auto [it, fresh] = index.emplace(key, frame.refusals.size());
        if (fresh) frame.refusals.push_back({function, reason, 0, s.ranBy});
        ++frame.refusals[it->second].count;
    }
};

}  // namespace

std::vector<RefusalKind> groupSkipped(const std::vector<SkippedCall>& skipped) {
    FrameGrouper g;
    for (const SkippedCall& s : skipped) g.add(s);
    return std::move(g.frame.refusals);
}

std::string kindsText(const std::vector<RefusalKind>& kinds) {
    std::string s;
    for (size_t i = 0; i < kinds.size(); ++i)
        s += (i ? ", " : "") + kinds[i].function + ": " + kinds[i].reason + " \u00d7" + std::to_string(kinds[i].count) +
             " first at " + std::to_string(kinds[i].firstCall);
    return s;
}

Coverage traceCoverage(const std::string& tracePath, const ImportLimits& limits, std::optional<uint64_t> lastFrame) {
    auto reader = trace::TraceReader::openFile(tracePath);
    GlMachine machine(tracePath, /*skipUnsupported=*/true, limits);
    Coverage c;
    FrameGrouper g;
    uint64_t listedBefore = 0;  // machine.skippedCount() at the frame's start
    bool started = false;
    const auto finishFrame = [&](uint64_t lastCall) {
        g.frame.lastCall = lastCall;
        g.frame.draws = machine.frame().draws.size();
        c.frames.push_back(std::move(g.frame));
        g = FrameGrouper{};
        g.frame.frame = c.frames.size();
        started = false;
    };
    while (auto call = reader.next()) {
        ++c.calls;
        if (!started) {
            g.frame.firstCall = call->no;
            started = true;
        }
        ++g.frame.calls;
        const bool swap = trace::endsFrame(call->name());
        if ((call->flags & trace::call_flag::kIncomplete) && !swap) break;
        if (!swap) {
            try {
                machine.execute(*call);
            } catch (const InputError& e) {  // not skippable: the run stops here
                for (const SkippedCall& s : machine.takeSkipped()) g.add(s);
                c.stop = e.what();
                c.stopFrame = g.frame.frame;
                finishFrame(call->no);
                return c;
            }
            const uint64_t count = machine.skippedCount();
            if (count != listedBefore) {
                const std::vector<SkippedCall> listed = machine.takeSkipped();
                for (const SkippedCall& s : listed) g.add(s);
                g.frame.unlisted += (count - listedBefore) - listed.size();
                listedBefore = count;
            }
        }
        if (swap) {
            finishFrame(call->no);
            machine.endFrame();
            if (lastFrame && c.frames.size() > *lastFrame) return c;
        }
    }
    if (started) finishFrame(g.frame.firstCall + g.frame.calls - 1);  // calls after the last swap
    c.cut = reader.truncatedTail().has_value();
    return c;
}

std::string coverageSummary(const Coverage& c) {
    if (c.frames.empty()) return "no frames: the trace has no calls";
    std::map<std::string, RefusalKind> kinds;  // over all frames, by function + reason
    std::vector<std::string> order;
    uint64_t framesRefused = 0;
    for (const FrameCoverage& f : c.frames) {
        if (!f.refusals.empty() || f.unlisted) ++framesRefused;
        for (const RefusalKind& k : f.refusals) {
            const std::string key = k.function + '\n' + k.reason;
            auto [it, fresh] = kinds.emplace(key, RefusalKind{k.function, k.reason, 0, k.firstCall});
            if (fresh) order.push_back(key);
            it->second.count += k.count;
        }
    }
    const std::string range = c.frames.size() == 1 ? "frame 0" : "frames 0-" + std::to_string(c.frames.size() - 1);
    std::string s;
    if (kinds.empty()) {
        s = range + ": 0 refusals";
    } else {
        std::vector<RefusalKind> ordered;
        for (const std::string& key : order) ordered.push_back(kinds[key]);
        s = range + ": " + std::to_string(kinds.size()) + (kinds.size() == 1 ? " kind" : " kinds") +
            " of call refused in " + std::to_string(framesRefused) + (framesRefused == 1 ? " frame (" : " frames (") +
            kindsText(ordered) + ")";
    }
    if (c.stop) s += "; stopped in frame " + std::to_string(*c.stopFrame) + ", not skippable: " + *c.stop;
    return s;
}

}  // namespace lampa::gl_import
