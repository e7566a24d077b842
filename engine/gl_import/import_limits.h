// The importer's budgets (docs/reliability.md, "Limits"; docs/trace-import.md, "Budgets"): what one import may
// run, hold and collect, each checked as the calls are executed, so that a small trace cannot make the import
// run or grow past them (a frame that calls a display list 10^6 times is refused at that call, at once). Each
// budget has one default, here, and one environment variable, read by the lampa CLI only
// (tools/lampa/load_limits_env.cpp): the library reads no environment. A budget hit is an InputError naming the
// call, the count, the budget and the variable (never skipped by --skip-unsupported).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lampa::gl_import {

// Defaults: the largest use measured among 44 captures (the programs of tests/trace_programs/, trace_textures
// twice; glxgears and 33 xscreensaver hacks, 3 s each as tools/trace_programs.sh captures them), each imported at
// its last frame, times a margin; docs/reliability.md, "Limits", has each measurement and the command that
// repeats it. Time is about 0.5 us a call run; memory about 330 bytes a call held in a list, 1.7 KiB a draw.
struct ImportLimits {
    // Calls one frame runs: its own and every call a display list runs for it (nested lists included).
    // Measured: 978,197 (pipes, frame 0, which compiles its lists); x68.
    uint64_t maxFrameCalls = uint64_t(1) << 26;
    // Display lists one frame runs: each glCallList, each list of a glCallLists, nested ones included.
    // Measured: 1,000 (blocktube); x65.
    uint64_t maxFrameListCalls = uint64_t(1) << 16;
    // Calls display lists run over the whole import (every frame up to the imported one): a small list called
    // in every frame of a long trace. Measured: 7,092,672 (queens, 54 frames: 131,000 a frame); x37, the last
    // frame of a one-minute capture of it.
    uint64_t maxListExpansion = uint64_t(1) << 28;
    // Calls compiled into display lists, all lists together (held until a list is deleted or defined again).
    // Measured: 970,345 (pipes); x17, the limit one list had before.
    uint64_t maxListedCalls = uint64_t(1) << 24;
    // Draws of the imported frame (a glBegin/glEnd or an array draw; a glMaterial change inside one splits it).
    // Measured: 14,499 (queens); x18.
    uint64_t maxFrameDraws = uint64_t(1) << 18;
    // Vertices of the imported frame's draws, and of one glBegin/glEnd or array draw in any frame.
    // Measured: 52,712 (queens); x318, the limit the frame had before.
    uint64_t maxFrameVertices = uint64_t(1) << 24;
    // Texel bytes held (RGBA8): texture objects' levels, images compiled into display lists, and the textures
    // built for the imported frame's draws (every mip level). Measured: 786,432 (cubenetic); the limit it had
    // before: one 16384x16384 texture, llvmpipe's largest.
    uint64_t maxTexelBytes = uint64_t(1) << 30;
};

// One row per ImportLimits field: the environment variable the lampa CLI reads it from, what it counts (for
// messages), and the largest value that may be set.
struct ImportLimitInfo {
    const char* env;
    uint64_t ImportLimits::*field;
    const char* what;
    uint64_t ceiling;
};
const std::vector<ImportLimitInfo>& importLimitTable();

// "over the budget of <limit> (<ENV>=N raises it)", the end of the message of a hit budget.
std::string overBudget(uint64_t ImportLimits::*field, const ImportLimits& limits);

// The most of each budget one import used (ImportResult::usage; `lampa import-trace` prints it): the per-frame
// counts are the largest over the frames it ran, the others its totals or peaks.
struct ImportUsage {
    uint64_t frameCalls = 0;      // most calls run in one frame
    uint64_t frameListCalls = 0;  // most display lists run in one frame
    uint64_t listExpansion = 0;   // calls display lists ran in all
    uint64_t listedCalls = 0;     // most calls held in display lists at once
    uint64_t frameDraws = 0;      // draws of the imported frame
    uint64_t frameVertices = 0;   // vertices of the imported frame
    uint64_t texelBytes = 0;      // most texel bytes held at once
};

}  // namespace lampa::gl_import
