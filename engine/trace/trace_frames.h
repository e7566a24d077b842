// Frames of a trace. apitrace ends a frame at a call whose flags include CALL_FLAG_END_FRAME; those flags are
// not in the file but in apitrace's table of function names (lib/trace/trace_parser_flags.cpp), so lampa
// decides by name, with the same list for GL: frame N is the calls after the N-th end-of-frame call up to and
// including the (N+1)-th (frames count from 0).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "trace/trace_reader.h"

namespace lampa::trace {

// glXSwapBuffers, glXSwapBuffersMscOML, eglSwapBuffers, eglSwapBuffersWithDamageEXT/KHR, wglSwapBuffers,
// wglSwapLayerBuffers, wglSwapMultipleBuffers, CGLFlushDrawable, glFrameTerminatorGREMEDY. Not glFinish/glFlush.
bool endsFrame(std::string_view functionName);

struct FrameRange {
    uint64_t firstCall = 0;  // call number of the frame's first call
    uint64_t lastCall = 0;   // its end-of-frame call
    uint64_t calls = 0;      // calls read in the frame
};

struct FrameIndex {
    std::vector<FrameRange> frames;  // one per end-of-frame call, as apitrace counts frames (`apitrace info`)
    uint64_t totalCalls = 0;
    uint64_t incompleteCalls = 0;    // calls with call_flag::kIncomplete
    uint64_t trailingCalls = 0;      // calls after the last end-of-frame call (no frame ends them)
};

// Reads the rest of the trace, recording frame boundaries. Calls are numbered in enter order and come out in
// leave order; a frame is the call numbers after the previous end-of-frame call's number.
FrameIndex indexFrames(TraceReader& reader);

}  // namespace lampa::trace
