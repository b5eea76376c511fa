// Runs one command per task in its own process, a few at a time, so that a task that crashes,
// hangs or exhausts memory costs only its own result (POSIX: fork, exec, poll, wait4).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace brepscope::cli {

struct WorkerLimits {
    unsigned jobs = 1;             ///< processes at once
    double timeout_seconds = 0.0;  ///< wall time per task before it is killed; 0: none
};

/// How one task's process ended, with what it wrote.
struct WorkerOutcome {
    std::size_t task = 0;  ///< index into the task list
    bool started = false;  ///< false when the process could not be created (`out` says why)
    bool timed_out = false;
    int exit_code = -1;  ///< when it exited
    int signal = 0;      ///< when a signal ended it (SIGKILL after a timeout included)
    std::string out, err;
    double seconds = 0.0;      ///< wall time
    double cpu_seconds = 0.0;  ///< user + system time of the process and its children
    double peak_memory_mb = 0.0;
};

/// Runs `argv_of(i)` for every task i in [0, count), at most `limits.jobs` at once, in task
/// order as slots free up; `done` is called (on this thread) as each ends, in the order they
/// end. The program is argv[0], looked up as given (no PATH search).
void run_workers(std::size_t count,
                 const std::function<std::vector<std::string>(std::size_t)>& argv_of,
                 const WorkerLimits& limits, const std::function<void(const WorkerOutcome&)>& done);

/// The running program's own path (to start copies of it as workers).
std::string own_executable();

/// "SIGSEGV" and the like, or "signal N".
std::string signal_name(int signal);

}  // namespace brepscope::cli
