// Runs another program (glretrace, xvfb-run) with an argument vector — no shell, so paths need no quoting —
// and collects its stdout and stderr together, keeping the last 64 KiB for messages.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lampa::compare {

struct ProgramResult {
    int exitCode = -1;  // the program's exit status; 128 + N when signal N ended it; 127 when it could not start
    std::string output; // stdout and stderr, interleaved, at most the last 64 KiB
};

// When to stop a program that runs on by itself (lampa capture: a GL hack draws until it is stopped). The
// program runs in a process group of its own; stopping sends SIGINT to the whole group (as `timeout -s INT`
// does: apitrace's wrapper then flushes the trace and the program ends on whole calls), and SIGKILL 10 s later.
struct StopPolicy {
    double seconds = 0;              // > 0: stop after this long
    std::function<bool()> stopWhen;  // asked every 250 ms while the program runs: true stops it
};

// argv[0] is looked up in PATH. `environment` entries ("NAME=value") are added to (or replace) this
// process's environment for the child. `stopped`, when given, says whether the policy stopped it.
ProgramResult runProgram(const std::vector<std::string>& argv, const std::vector<std::string>& environment = {},
                         const StopPolicy& policy = {}, bool* stopped = nullptr);

// `name` as exec would find it: the path itself when it has a slash, else the first executable of that name
// in PATH (a folder does not count); nullopt when there is none.
std::optional<std::string> findProgram(const std::string& name);
// Whether `name` is an executable in PATH.
inline bool programInPath(const std::string& name) { return findProgram(name).has_value(); }

}  // namespace lampa::compare
