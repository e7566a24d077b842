#include "compare/virtual_display.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstring>
#include <vector>

#include "compare/run_program.h"
#include "io/error.h"

extern char** environ;

namespace lampa::compare {

namespace {
constexpr int kChildDisplayFd = 3;  // the descriptor Xvfb writes its display number to
constexpr int kStartSeconds = 60;

void stop(pid_t pid) {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
}
}  // namespace

VirtualDisplay::VirtualDisplay(int width, int height) {
    if (!programInPath("Xvfb"))
        throw DeviceError("lampa: no DISPLAY and no Xvfb to start (install xvfb, or run "
                          "under a display)");
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw DeviceError(std::string("lampa compare: pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], kChildDisplayFd);  // dup2 clears O_CLOEXEC
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
    std::vector<std::string> argv = {"Xvfb", "-displayfd", std::to_string(kChildDisplayFd), "-screen", "0", screen,
                                     "-nolisten", "tcp"};
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    const int spawned = posix_spawnp(&pid_, "Xvfb", &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (spawned != 0) {
        ::close(fds[0]);
        pid_ = -1;
        throw DeviceError(std::string("lampa compare: cannot start Xvfb: ") + std::strerror(spawned));
    }
    // The number arrives as one newline-terminated line; end of file first means Xvfb exited.
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kStartSeconds);
    while (line.find('\n') == std::string::npos) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;
        pollfd p{fds[0], POLLIN, 0};
        const int r = ::poll(&p, 1, int(left.count()));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        char buf[32];
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        line.append(buf, size_t(n));
    }
    ::close(fds[0]);
    const size_t end = line.find('\n');
    if (end == std::string::npos || end == 0 || line.find_first_not_of("0123456789") != end) {
        stop(pid_);
        pid_ = -1;
        throw DeviceError("lampa compare: Xvfb named no display within " + std::to_string(kStartSeconds) +
                          " s (it exited or hangs); run under a display (DISPLAY) instead");
    }
    name_ = ":" + line.substr(0, end);
}

VirtualDisplay::~VirtualDisplay() { stop(pid_); }

}  // namespace lampa::compare
