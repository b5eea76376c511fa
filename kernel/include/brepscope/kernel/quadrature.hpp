#pragma once

#include <functional>

namespace brepscope {

/// Adaptive Gauss–Legendre quadrature of a smooth integrand over [a, b]: an interval is
/// accepted when its rule and the sum over its two halves agree to `relative_accuracy`
/// of the running total. Iterative (no recursion), at most `max_intervals` subintervals.
struct QuadratureResult {
    double value;
    double error_estimate;
    int intervals;
};

QuadratureResult integrate(const std::function<double(double)>& f, double a, double b,
                           double relative_accuracy, int max_intervals = 1 << 14);

}  // namespace brepscope
