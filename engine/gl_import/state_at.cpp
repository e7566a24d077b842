#include "gl_import/state_at.h"

#include "gl/gl_groups_json.h"
#include "gl_import/gl_machine.h"
#include "io/error.h"
#include "trace/trace_frames.h"
#include "trace/trace_reader.h"

namespace lampa::gl_import {
namespace {

nlohmann::json matrixJson(const mesa::Matrix& m, size_t depth) {
    nlohmann::json a = nlohmann::json::array();
    for (float v : m.m) a.push_back(v);  // column-major, as glGetFloatv(GL_*_MATRIX)
    return {{"depth", depth}, {"top", a}};
}

}  // namespace

nlohmann::json stateAt(const std::string& tracePath, uint64_t target, const ImportLimits& limits) {
    auto reader = trace::TraceReader::openFile(tracePath);
    GlMachine machine(tracePath, /*skipUnsupported=*/true, limits);
    uint64_t frame = 0, calls = 0;
    while (auto call = reader.next()) {
        ++calls;
        const bool swap = trace::endsFrame(call->name());
        if (!swap && !(call->flags & trace::call_flag::kIncomplete)) machine.execute(*call);
        if (call->no == target) {
            const GlMachine::Matrices m = machine.matrices();
            const GlTextures::Saved t = machine.textureState();
            nlohmann::json j = groupsJson(machine.state());
            return {{"trace", tracePath},
                    {"call", target},
                    {"function", call->name()},
                    {"frame", frame},
                    {"skippedCalls", machine.skippedCount()},
                    {"groups", std::move(j)},
                    {"matrices", {{"modelview", matrixJson(m.modelview, m.modelviewDepth)},
                                  {"projection", matrixJson(m.projection, m.projectionDepth)},
                                  {"texture", matrixJson(m.texture, m.textureDepth)}}},
                    {"texture2D", {{"enabled", t.units[0].enabled}, {"binding", t.units[0].bound}}},
                    {"displayLists", machine.displayLists()},
                    {"framebuffer", {{"depthBuffer", machine.framebuffer().depth},
                                     {"stencilBuffer", machine.framebuffer().stencil},
                                     {"chosenBy", machine.framebuffer().chosenBy}}}};
        }
        if (swap) {
            machine.endFrame();
            ++frame;
        }
    }
    throw InputError(tracePath + ": --state-at " + std::to_string(target) + ": the trace has " + std::to_string(calls) +
                     " calls (0.." + std::to_string(calls ? calls - 1 : 0) + ")");
}

}  // namespace lampa::gl_import
