// A Google Benchmark console reporter that also keeps each benchmark's mean wall and CPU
// seconds per iteration by name, for the summary tables the programs print at the end.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace brepscope::bench {

class SummaryReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (r.run_type != Run::RT_Iteration || r.iterations == 0)
                continue;
            std::string name = r.benchmark_name();
            const std::string suffix = "/real_time";
            if (name.size() > suffix.size() && name.ends_with(suffix))
                name.resize(name.size() - suffix.size());
            seconds[name] = r.real_accumulated_time / static_cast<double>(r.iterations);
            cpu_seconds[name] = r.cpu_accumulated_time / static_cast<double>(r.iterations);
        }
    }
    /// By benchmark name without "/real_time".
    std::map<std::string, double> seconds;
    /// The benchmark thread's CPU time: the code's own cost on a busy machine.
    std::map<std::string, double> cpu_seconds;
};

}  // namespace brepscope::bench
