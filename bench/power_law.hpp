// The power law y = c · x^k through measured (x, y) points: how a cost grows with size.
#pragma once

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace brepscope::bench {

struct PowerLaw {
    double coefficient = 1.0;  ///< c
    double exponent = 1.0;     ///< k: 1 is linear growth, 2 quadratic
};

/// Least squares on log y against log x over the points with x, y > 0; nullopt with fewer
/// than two distinct x.
inline std::optional<PowerLaw> fit_power_law(const std::vector<std::pair<double, double>>& pts) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : pts) {
        if (!(x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)))
            continue;
        const double lx = std::log(x), ly = std::log(y);
        n += 1;
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double det = n * sxx - sx * sx;
    // det is n² times the variance of log x: zero (up to rounding) when every x is the same.
    if (n < 2 || !(det > 1e-12 * n * n))
        return std::nullopt;
    const double k = (n * sxy - sx * sy) / det;
    return PowerLaw{std::exp((sy - k * sx) / n), k};
}

}  // namespace brepscope::bench
