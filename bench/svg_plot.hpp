// A small log-log line plot written as SVG text: enough for the scaling curves, with no
// plotting tool (gnuplot, Python) needed by whoever runs the benchmarks.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "power_law.hpp"

namespace brepscope::bench {

struct PlotSeries {
    std::string label;
    std::vector<std::pair<double, double>> points;  ///< (x, y), both > 0; others are dropped
    std::optional<PowerLaw> fit;                    ///< drawn dashed over the series' x range
};

struct PlotOptions {
    std::string title;
    std::string x_label;
    std::string y_label;
    int width = 860;
    int height = 560;
};

/// The series on log-log axes with a decade grid, markers joined by lines, fitted power laws
/// dashed, and a legend. Deterministic: the same series give the same bytes.
std::string svg_log_log_plot(const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace brepscope::bench
