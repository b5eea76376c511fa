#pragma once

#include <optional>

#include "brepscope/kernel/curve.hpp"

namespace brepscope {

/// Relative accuracy the numeric arc lengths are integrated to.
inline constexpr double kArcLengthRelativeAccuracy = 1e-12;

/// Length of `c` over [t0, t1] (default: the natural range, which must then be bounded).
/// Lines and circles in closed form; ellipses and B-splines by adaptive Gauss–Legendre over
/// the pieces where they are smooth (quarter arcs, knot spans).
double length(const Curve& c, std::optional<Interval> range = std::nullopt);

}  // namespace brepscope
