// Frame boundaries by function name (trace_frames.h).
#include "trace/trace_frames.h"

#include <array>

namespace lampa::trace {

bool endsFrame(std::string_view name) {
    // apitrace trace_parser_flags.cpp: the GL, GLX, EGL, WGL and CGL names with CALL_FLAG_END_FRAME.
    static constexpr std::array<std::string_view, 10> kEndOfFrame = {
        "glXSwapBuffers",    "glXSwapBuffersMscOML", "eglSwapBuffers",        "eglSwapBuffersWithDamageEXT",
        "eglSwapBuffersWithDamageKHR", "wglSwapBuffers", "wglSwapLayerBuffers", "wglSwapMultipleBuffers",
        "CGLFlushDrawable",  "glFrameTerminatorGREMEDY"};
    for (std::string_view n : kEndOfFrame)
        if (n == name) return true;
    return false;
}

FrameIndex indexFrames(TraceReader& reader) {
    FrameIndex idx;
    uint64_t frameStart = 0, inFrame = 0;
    while (auto call = reader.next()) {
        ++idx.totalCalls;
        ++inFrame;
        if (call->flags & call_flag::kIncomplete) ++idx.incompleteCalls;
        if (endsFrame(call->name())) {
            idx.frames.push_back({frameStart, call->no, inFrame});
            frameStart = call->no + 1;
            inFrame = 0;
        }
    }
    idx.trailingCalls = inFrame;
    return idx;
}

}  // namespace lampa::trace
