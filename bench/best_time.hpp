// Wall and CPU time of the best (least disturbed) of several runs: on a shared machine,
// waiting for a core inflates wall time, far more for a 5 ms run than for a 2 s one, so the
// CPU time of the process is the fairer measure of a program's own cost.
#pragma once

#include <time.h>

#include <algorithm>
#include <chrono>
#include <limits>

namespace brepscope::bench {

/// User + system CPU seconds of this process (every thread) since it started.
inline double process_cpu_seconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The shortest run seen, by wall time and (separately) by CPU time; infinite before any.
struct Timing {
    double wall = std::numeric_limits<double>::infinity();
    double cpu = std::numeric_limits<double>::infinity();
};

/// Started on construction; stop_into() keeps the run in a Timing if it is the best yet and
/// returns the run's wall time.
class Stopwatch {
  public:
    Stopwatch() : wall0_(std::chrono::steady_clock::now()), cpu0_(process_cpu_seconds()) {}
    double stop_into(Timing& best) const {
        const double cpu = process_cpu_seconds() - cpu0_;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
        best.wall = std::min(best.wall, wall);
        best.cpu = std::min(best.cpu, cpu);
        return wall;
    }

  private:
    std::chrono::steady_clock::time_point wall0_;
    double cpu0_;
};

}  // namespace brepscope::bench
