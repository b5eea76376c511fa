#include "worker_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>

namespace brepscope::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
    pid_t pid = -1;
    int out_fd = -1, err_fd = -1;
    int pid_fd = -1;  ///< readable when the process ends (Linux 5.3+); -1: polled for
    Clock::time_point start;
    WorkerOutcome outcome;
};

double seconds_of(const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

// Reads what is available; closes the descriptor at end of file.
void drain(int& fd, std::string& into) {
    if (fd < 0)
        return;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            into.append(buf, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && (errno == EINTR))
            continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            return;
        ::close(fd);  // end of file, or an error that will not clear
        fd = -1;
        return;
    }
}

// Starts argv with stdout and stderr on pipes, in its own process group (so that a timeout
// kills whatever it started too).
bool start(const std::vector<std::string>& argv, Running& r, std::string& why) {
    int out[2], err[2];
    if (::pipe(out) != 0) {
        why = std::string("cannot create a pipe: ") + std::strerror(errno);
        return false;
    }
    if (::pipe(err) != 0) {
        why = std::string("cannot create a pipe: ") + std::strerror(errno);
        ::close(out[0]);
        ::close(out[1]);
        return false;
    }
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        why = std::string("cannot fork: ") + std::strerror(errno);
        for (const int fd : {out[0], out[1], err[0], err[1]})
            ::close(fd);
        return false;
    }
    if (pid == 0) {
        ::setpgid(0, 0);
        ::dup2(out[1], STDOUT_FILENO);
        ::dup2(err[1], STDERR_FILENO);
        for (const int fd : {out[0], out[1], err[0], err[1]})
            ::close(fd);
        ::execv(args[0], args.data());
        const std::string msg = std::string("cannot run ") + args[0] + ": " + std::strerror(errno);
        [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg.data(), msg.size());
        ::_exit(127);
    }
    ::setpgid(pid, pid);  // also here, so a kill right after the fork reaches the group
    ::close(out[1]);
    ::close(err[1]);
    for (const int fd : {out[0], err[0]}) {
        ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
        ::fcntl(fd, F_SETFD, FD_CLOEXEC);
    }
#ifdef SYS_pidfd_open
    r.pid_fd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
#endif
    r.pid = pid;
    r.out_fd = out[0];
    r.err_fd = err[0];
    r.start = Clock::now();
    r.outcome.started = true;
    return true;
}

}  // namespace

void run_workers(std::size_t count,
                 const std::function<std::vector<std::string>(std::size_t)>& argv_of,
                 const WorkerLimits& limits,
                 const std::function<void(const WorkerOutcome&)>& done) {
    const std::size_t jobs = std::max(1u, limits.jobs);
    std::deque<Running> running;
    std::size_t next = 0;
    const auto timeout = std::chrono::duration<double>(limits.timeout_seconds);
    while (next < count || !running.empty()) {
        while (next < count && running.size() < jobs) {
            Running r;
            r.outcome.task = next;
            std::string why;
            if (!start(argv_of(next), r, why)) {
                r.outcome.err = why;
                done(r.outcome);
            } else {
                running.push_back(std::move(r));
            }
            ++next;
        }
        if (running.empty())
            continue;
        // Wait for output, a process's end, or the nearest deadline (and at least every
        // 100 ms; every 2 ms where a process's end cannot be waited for).
        std::vector<pollfd> fds;
        int wait_ms = 100;
        for (const Running& r : running) {
            for (const int fd : {r.out_fd, r.err_fd, r.pid_fd})
                if (fd >= 0)
                    fds.push_back({fd, POLLIN, 0});
            if (r.pid_fd < 0)
                wait_ms = 2;
        }
        if (limits.timeout_seconds > 0.0) {
            for (const Running& r : running) {
                if (r.outcome.timed_out)
                    continue;
                const auto left = std::chrono::duration<double>(r.start + timeout - Clock::now());
                wait_ms =
                    std::min(wait_ms, std::max(0, static_cast<int>(left.count() * 1000.0) + 1));
            }
        }
        ::poll(fds.data(), fds.size(), wait_ms);
        for (auto it = running.begin(); it != running.end();) {
            Running& r = *it;
            drain(r.out_fd, r.outcome.out);
            drain(r.err_fd, r.outcome.err);
            if (limits.timeout_seconds > 0.0 && !r.outcome.timed_out &&
                Clock::now() - r.start > timeout) {
                ::kill(-r.pid, SIGKILL);
                ::kill(r.pid, SIGKILL);
                r.outcome.timed_out = true;
            }
            int status = 0;
            rusage ru{};
            if (::wait4(r.pid, &status, WNOHANG, &ru) != r.pid) {
                ++it;
                continue;
            }
            // Ended: what it wrote is still in the pipes (unless something it started keeps
            // them open, which is not waited for).
            for (int* fd : {&r.out_fd, &r.err_fd, &r.pid_fd}) {
                if (fd != &r.pid_fd)
                    drain(*fd, fd == &r.out_fd ? r.outcome.out : r.outcome.err);
                if (*fd >= 0) {
                    ::close(*fd);
                    *fd = -1;
                }
            }
            r.outcome.seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
            r.outcome.cpu_seconds = seconds_of(ru.ru_utime) + seconds_of(ru.ru_stime);
            r.outcome.peak_memory_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
            if (WIFEXITED(status))
                r.outcome.exit_code = WEXITSTATUS(status);
            if (WIFSIGNALED(status))
                r.outcome.signal = WTERMSIG(status);
            done(r.outcome);
            it = running.erase(it);
        }
    }
}

std::string own_executable() {
    std::error_code ec;
    const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : p.string();
}

std::string signal_name(int signal) {
    switch (signal) {
        case SIGSEGV:
            return "SIGSEGV";
        case SIGABRT:
            return "SIGABRT";
        case SIGBUS:
            return "SIGBUS";
        case SIGFPE:
            return "SIGFPE";
        case SIGILL:
            return "SIGILL";
        case SIGKILL:
            return "SIGKILL";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "signal " + std::to_string(signal);
    }
}

}  // namespace brepscope::cli
