#include "scene/frame_timing.h"

#include <algorithm>
#include <cstdio>

namespace lampa {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

FrameTiming::FrameTiming(std::string who, Report report, bool on)
    : who_(std::move(who)), report_(report), on_(on) {}

FrameTiming::~FrameTiming() {
    if (!on_ || frames_ == 0 || report_ != Report::Summary) return;
    std::fprintf(stderr, "lampa: timing: %s plan+record %d frame(s): mean %.1f us (plan %.1f, record %.1f), min %.1f us\n",
                 who_.c_str(), frames_, (planUs_ + recordUs_) / frames_, planUs_ / frames_, recordUs_ / frames_,
                 minUs_);
}

void FrameTiming::add(double planUs, double recordUs) {
    if (!on_) return;
    minUs_ = frames_ == 0 ? planUs + recordUs : std::min(minUs_, planUs + recordUs);
    ++frames_;
    planUs_ += planUs;
    recordUs_ += recordUs;
    if (report_ == Report::EachFrame)
        std::fprintf(stderr, "lampa: timing: %s plan+record %.1f us (plan %.1f, record %.1f)\n", who_.c_str(),
                     planUs + recordUs, planUs, recordUs);
}

}  // namespace lampa
