// `lampa compare TRACE.trace --frames 0,10,20 --out DIR`: the porting user's one command. Each frame of an
// apitrace capture is snapshotted by glretrace (the program's own calls on Mesa's software rasteriser),
// imported (gl_import), drawn by lampa and by the GL reference, and judged against the snapshot; the run
// writes the scene suite's results.json and report.html (snapshot | lampa | heat map per frame) and, in each
// case folder, the imported .gltf + .bin. docs/trace-import.md, "Comparing a program".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compare/scene_suite.h"

namespace lampa::compare {

// "0,10,20" -> {0, 10, 20}; UsageError naming --frames for anything else (empty items, signs, duplicates).
std::vector<uint64_t> parseFrameList(const std::string& text);

// The frames compared when --frames is not given: 1 (frame 0 is often drawn before the window is shown), a
// middle one and the last complete one, as many of them as differ; frame 0 alone in a one-frame trace.
std::vector<uint64_t> defaultFrames(const std::string& tracePath, uint64_t frameCount);

// Throws InputError for a malformed trace or a frame past its end (saying how many frames it has),
// DeviceError when glretrace cannot run; a frame that cannot be imported is an error case, not a throw.
// `frames` empty: defaultFrames. options.skipUnsupported: frames are imported skipping what lampa refuses
// (their scenes approximate, compare's exit 6).
// `keepAs`: compare --program's capture, a temporary file, is copied into --out under this name, and the
// results name that copy.
SuiteOutcome runTraceSuite(const std::string& tracePath, std::vector<uint64_t> frames, SuiteOptions options,
                           const std::string& keepAs = "");

}  // namespace lampa::compare
