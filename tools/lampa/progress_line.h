// A progress line on stderr for batches: "[12/100] out/door.png", rewritten in place on a terminal; nothing
// at all when stderr is not a terminal or the command is quiet (-q), so logs and pipes stay clean.
#pragma once

#include <cstdio>
#include <string>

#include <unistd.h>

namespace lampa::cli {

class ProgressLine {
public:
    ProgressLine(size_t total, bool quiet) : total_(total), on_(!quiet && ::isatty(::fileno(stderr)) != 0) {}
    ~ProgressLine() { finish(); }
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // Called as item `name` starts.
    void step(const std::string& name) {
        ++done_;
        if (on_) std::fprintf(stderr, "\r\033[K[%zu/%zu] %s", done_, total_, name.c_str());
    }
    // Clears the line (before other output, and at the end).
    void finish() {
        if (on_ && done_) std::fputs("\r\033[K", stderr);
        done_ = on_ ? done_ : 0;
        on_ = false;
    }

private:
    size_t total_, done_ = 0;
    bool on_;
};

}  // namespace lampa::cli
