// Runs another program (glretrace, xvfb-run) with an argument vector — no shell, so paths need no quoting —
// and collects its stdout and stderr together, keeping the last 64 KiB for messages.
#pragma once

#include <string>
#include <vector>

namespace lampa::compare {

struct ProgramResult {
    int exitCode = -1;  // the program's exit status; 128 + N when signal N ended it; 127 when it could not start
    std::string output; // stdout and stderr, interleaved, at most the last 64 KiB
};

// argv[0] is looked up in PATH. `environment` entries ("NAME=value") are added to (or replace) this
// process's environment for the child.
ProgramResult runProgram(const std::vector<std::string>& argv, const std::vector<std::string>& environment = {});

// Whether `name` is an executable in PATH.
bool programInPath(const std::string& name);

}  // namespace lampa::compare
