#pragma once

// Internal helpers shared by the measures sources.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"

namespace brepscope::analysis::measures {

inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

namespace detail {

/// Gauss–Legendre rule with n points on [0, 1] (nodes and weights summing to 1), computed by
/// Newton iteration on P_n from the Chebyshev-like initial guesses (Numerical Recipes
/// gauleg); the stopping threshold is a few ulps of 1, the accuracy of the nodes.
struct GaussRule {
    std::vector<double> x, w;
};

inline GaussRule gauss_legendre(int n) {
    constexpr double kNewtonStop = 4.0 * std::numeric_limits<double>::epsilon();
    constexpr int kNewtonMaxIterations = 100;
    GaussRule r;
    r.x.resize(static_cast<std::size_t>(n));
    r.w.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < (n + 1) / 2; ++i) {
        double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double pp = 1.0;
        for (int it = 0; it < kNewtonMaxIterations; ++it) {
            double p1 = 1.0, p2 = 0.0;
            for (int j = 0; j < n; ++j) {
                const double p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
            }
            pp = n * (z * p1 - p2) / (z * z - 1.0);
            const double z1 = z;
            z = z1 - p1 / pp;
            if (std::abs(z - z1) <= kNewtonStop) {
                break;
            }
        }
        const double w = 2.0 / ((1.0 - z * z) * pp * pp);
        const auto lo = static_cast<std::size_t>(i), hi = static_cast<std::size_t>(n - 1 - i);
        r.x[lo] = 0.5 * (1.0 - z);
        r.x[hi] = 0.5 * (1.0 + z);
        r.w[lo] = r.w[hi] = 0.5 * w;
    }
    return r;
}

}  // namespace detail
}  // namespace brepscope::analysis::measures
