#include "compare/run_program.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <optional>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

extern char** environ;

namespace lampa::compare {

namespace {
constexpr size_t kKeptOutput = 64 * 1024;

// This process's environment with `extra` applied, as "NAME=value" strings.
std::vector<std::string> childEnvironment(const std::vector<std::string>& extra) {
    std::map<std::string, std::string> env;
    for (char** e = environ; e && *e; ++e) {
        const std::string s(*e);
        env[s.substr(0, s.find('='))] = s;
    }
    for (const std::string& s : extra) env[s.substr(0, s.find('='))] = s;
    std::vector<std::string> out;
    for (auto& [k, v] : env) out.push_back(v);
    return out;
}
}  // namespace

std::optional<std::string> findProgram(const std::string& name) {
    const auto runnable = [](const std::filesystem::path& p) {
        return ::access(p.c_str(), X_OK) == 0 && !std::filesystem::is_directory(p);
    };
    if (name.find('/') != std::string::npos) return runnable(name) ? std::optional(name) : std::nullopt;
    const char* path = std::getenv("PATH");
    const std::string p = path ? path : "/usr/bin:/bin";
    for (size_t start = 0; start <= p.size();) {
        const size_t end = std::min(p.find(':', start), p.size());
        const std::filesystem::path candidate = std::filesystem::path(p.substr(start, end - start)) / name;
        if (runnable(candidate)) return candidate.string();
        start = end + 1;
    }
    return std::nullopt;
}

ProgramResult runProgram(const std::vector<std::string>& argv, const std::vector<std::string>& environment,
                         const StopPolicy& policy, bool* stopped) {
    if (stopped) *stopped = false;
    const bool watched = policy.seconds > 0 || policy.stopWhen;
    ProgramResult r;
    int fds[2];
    if (argv.empty() || ::pipe2(fds, O_CLOEXEC) != 0) return r;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const std::vector<std::string> envStrings = childEnvironment(environment);
    std::vector<char*> envp;
    for (const std::string& e : envStrings) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    if (watched) {  // its own process group, so that the stop reaches what it starts (apitrace's program)
        posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
        posix_spawnattr_setpgroup(&attr, 0);
    }
    pid_t pid = -1;
    const int spawned = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(fds[1]);
    if (spawned != 0) {
        ::close(fds[0]);
        r.exitCode = 127;
        r.output = argv[0] + ": cannot start: " + std::strerror(spawned);
        return r;
    }
    char buf[8192];
    const auto start = std::chrono::steady_clock::now();
    std::optional<std::chrono::steady_clock::time_point> interrupted;  // when SIGINT went to the group
    for (;;) {
        if (watched) {
            pollfd p{fds[0], POLLIN, 0};
            const int ready = ::poll(&p, 1, 250);
            if (ready < 0 && errno == EINTR) continue;
            const auto now = std::chrono::steady_clock::now();
            if (!interrupted && ((policy.seconds > 0 && std::chrono::duration<double>(now - start).count() >= policy.seconds) ||
                                 (policy.stopWhen && policy.stopWhen()))) {
                ::kill(-pid, SIGINT);
                interrupted = now;
                if (stopped) *stopped = true;
            } else if (interrupted && now - *interrupted > std::chrono::seconds(15)) {
                break;  // something outside the group holds the pipe open: stop reading, reap the program
            } else if (interrupted && now - *interrupted > std::chrono::seconds(10)) {
                ::kill(-pid, SIGKILL);
            }
            if (ready == 0) continue;
        }
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        r.output.append(buf, size_t(n));
        if (r.output.size() > 2 * kKeptOutput) r.output.erase(0, r.output.size() - kKeptOutput);
    }
    ::close(fds[0]);
    if (r.output.size() > kKeptOutput) r.output.erase(0, r.output.size() - kKeptOutput);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    return r;
}

}  // namespace lampa::compare
