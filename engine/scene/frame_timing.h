// LAMPA_TIMING=1 (read by tools/lampa, passed down as `on`): the CPU time each frame spends building its plan (scene/frame_plan.h) and recording it
// (engine/vk/renderer.h), printed to stderr: per frame (headless renders: `lampa render` ends with _Exit,
// so no destructor would print) or summed over a run when the owner ends (the viewer). Pipeline creation
// (a one-off shader compile on lavapipe) is not counted.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace lampa {

// A steady-clock stopwatch in microseconds.
class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double elapsedUs() const {
        return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

// The median of timing samples (the mean of the middle two for an even count; 0 for none): the benchmarks'
// statistic (compare/bench_run.cpp, viewer/viewer_bench.cpp).
double median(std::vector<double> samples);

class FrameTiming {
public:
    enum class Report { EachFrame, Summary };
    FrameTiming(std::string who, Report report, bool on);  // on: the CLI saw LAMPA_TIMING (tools/lampa/env_switches.h)
    ~FrameTiming();                               // Summary: prints it (when on and a frame was counted)
    FrameTiming(const FrameTiming&) = delete;
    FrameTiming& operator=(const FrameTiming&) = delete;

    void add(double planUs, double recordUs);
    int frames() const { return frames_; }

private:
    std::string who_;
    Report report_;
    bool on_ = false;
    int frames_ = 0;
    double planUs_ = 0, recordUs_ = 0, minUs_ = 0;
};

}  // namespace lampa
