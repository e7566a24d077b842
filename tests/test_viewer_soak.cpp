// `lampa view` memory soak (issue 11): 2,000 frames of the room under a private Xvfb (tools/with_xvfb.sh), the
// camera turning every frame (--orbit: the viewer draws nothing in a frame where nothing changed, so a still
// camera would soak nothing), with the validation layer on, the viewer's VmRSS sampled from /proc while it runs. After warm-up the resident
// size must stay flat: Mesa 22.3's lavapipe used to compile and keep a vertex shader per uniform-buffer bind,
// ~4.6 MiB per frame here.
// Skipped when Xvfb is missing, like tests/test_viewer.cpp.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace lampa {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kFrames = 2000;
constexpr double kWarmUpFraction = 0.1;   // the first 10% of the run (up to about frame 200) is warm-up
constexpr long kMaxGrowthKiB = 4 * 1024;  // after warm-up
constexpr long kRunawayKiB = 1024 * 1024; // a leaking viewer is stopped here rather than filling the machine

struct Sample {
    double seconds;  // since the viewer process was first seen
    long rssKiB;
};

struct SoakRun {
    int status = -1;  // the exit status of tools/with_xvfb.sh (the viewer's), -1 if killed or not started
    std::string output;
    std::vector<Sample> samples;
    bool runaway = false;
};

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The pid of the lampa process whose command line is exactly LAMPA_BINARY ... and contains `marker` as
// one argument (this test's private --screenshot-dir), so parallel tests' viewers are never picked.
std::optional<pid_t> findViewer(const std::string& marker) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator("/proc", ec)) {
        const std::string name = e.path().filename().string();
        if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string cmdline = readFile(e.path() / "cmdline");
        std::vector<std::string> args;
        for (size_t start = 0; start < cmdline.size();) {
            const size_t end = cmdline.find('\0', start);
            args.push_back(cmdline.substr(start, end == std::string::npos ? std::string::npos : end - start));
            if (end == std::string::npos) break;
            start = end + 1;
        }
        if (args.empty() || args[0] != LAMPA_BINARY) continue;
        if (std::find(args.begin(), args.end(), marker) != args.end()) return pid_t(std::stol(name));
    }
    return std::nullopt;
}

// VmRSS of `pid` in KiB, or nothing once the process is gone.
std::optional<long> residentKiB(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return std::nullopt;
}

// Runs `command` through /bin/sh (output to `log`), sampling the viewer's RSS every 100 ms until it exits.
SoakRun soak(const std::string& command, const fs::path& log, const std::string& marker) {
    SoakRun run;
    const std::string full = command + " > '" + log.string() + "' 2>&1";
    const pid_t shell = ::fork();
    if (shell < 0) return run;
    if (shell == 0) {
        ::setpgid(0, 0);  // its own process group: a runaway is stopped with with_xvfb.sh and Xvfb
        ::execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::setpgid(shell, shell);
    std::optional<pid_t> viewer;
    Clock::time_point seen;
    int st = 0;
    for (;;) {
        if (::waitpid(shell, &st, WNOHANG) == shell) break;
        if (!viewer && (viewer = findViewer(marker))) seen = Clock::now();
        if (viewer)
            if (const std::optional<long> kib = residentKiB(*viewer)) {
                run.samples.push_back({std::chrono::duration<double>(Clock::now() - seen).count(), *kib});
                if (*kib > kRunawayKiB && !run.runaway) {
                    run.runaway = true;
                    ::kill(-shell, SIGKILL);
                }
            }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    run.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    run.output = readFile(log);
    return run;
}

TEST(ViewerSoak, RoomRssStaysFlatOver2000Frames) {
    if (test::runCommand("command -v Xvfb").status != 0)
        GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    if (std::getenv("LAMPA_SANITIZED"))  // tools/check_sanitize.sh: ASan's quarantine keeps freed memory resident
        GTEST_SKIP() << "the resident size is not lampa's under AddressSanitizer";
    const fs::path dir = fs::temp_directory_path() / ("lampa-soak-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string marker = dir.string();
    const std::string command = "LAMPA_VALIDATION=1 " + test::withXvfb("1280x1024x24", 600) + std::string(LAMPA_BINARY) +
                                " view " + LAMPA_SOURCE_DIR + "/scenes/room.gltf --size 320x240 --frames " +
                                std::to_string(kFrames) + " --orbit 0.3 --rss-every 50 --screenshot-dir " + marker;
    SoakRun run;
    const Clock::time_point start = Clock::now();
    for (int attempt = 0; attempt < 3; ++attempt) {  // Xvfb can fail to start on a loaded machine
        run = soak(command, dir / "view.log", marker);
        if (run.output.find("Xvfb failed to start") == std::string::npos) break;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();

    ASSERT_FALSE(run.runaway) << "the viewer passed " << kRunawayKiB / 1024 << " MiB after "
                              << run.samples.back().seconds << " s and was stopped";
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.find("validation"), std::string::npos) << run.output;
    ASSERT_GE(run.samples.size(), 20u) << "too few RSS samples: the run took " << wall << " s";

    // The viewer reports its VmRSS every 50 frames, each time after the device finished the frame, so the
    // samples are comparable: baseline the peak over frames 200..400, growth the peak after it minus that.
    std::vector<std::pair<int, long>> reported;
    for (size_t at = run.output.find("lampa: view: frame "); at != std::string::npos;
         at = run.output.find("lampa: view: frame ", at + 1)) {
        int frame = 0;
        long kib = 0;
        if (std::sscanf(run.output.c_str() + at, "lampa: view: frame %d VmRSS %ld KiB", &frame, &kib) == 2)
            reported.emplace_back(frame, kib);
    }
    ASSERT_EQ(reported.size(), size_t(kFrames / 50)) << run.output.substr(0, 2000);
    long base = -1, after = -1;
    for (const auto& [frame, kib] : reported) {
        if (frame >= 200 && frame <= 400) base = std::max(base, kib);
        if (frame > 400) after = std::max(after, kib);
    }
    std::printf("soak: %d frames in %.1f s; VmRSS reported by the viewer: first %ld KiB (frame %d), peak %ld KiB over "
                "frames 200..400, %ld KiB after, last %ld KiB\n",
                kFrames, wall, reported.front().second, reported.front().first, base, after, reported.back().second);
    EXPECT_LT(after - base, kMaxGrowthKiB) << "VmRSS grew " << (after - base) << " KiB after warm-up";
    if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace lampa
