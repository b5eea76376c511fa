#pragma once

// The lines of a face's (u, v) domain across which its surface is only piecewise smooth
// (B-spline knots), and cutting (u, v) triangles and segments along them.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/types.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures::detail {

// The knot lines of a piecewise smooth surface (B-spline knots, a swept B-spline's), by
// parameter direction, with the direction's period where it is closed.
struct KnotLines {
    std::vector<double> at[2];
    double period[2] = {0.0, 0.0};
};

// Calls visit(line) for every knot line of direction axis, and every copy of one a whole
// number of periods away, that can fall inside [lo, hi] (the caller tests where it falls).
template <class Visit>
void knot_lines_near(const KnotLines& lines, int axis, double lo, double hi, Visit&& visit) {
    const std::vector<double>& at = lines.at[axis];
    if (at.empty()) {
        return;
    }
    const double period = lines.period[axis];
    const double m0 = period > 0.0 ? std::floor((lo - at.back()) / period) : 0.0;
    const double m1 = period > 0.0 ? std::ceil((hi - at.front()) / period) : 0.0;
    // The lines are sorted: only those near [lo, hi] are visited, a little wider than the
    // shifted interval so that rounding of k + m × period loses none.
    const double slack = 1e-9 * (std::abs(lo) + std::abs(hi) + period);
    for (double m = m0; m <= m1; m += 1.0) {
        const double shift = m * period;
        auto it = std::lower_bound(at.begin(), at.end(), lo - shift - slack);
        for (; it != at.end() && *it <= hi - shift + slack; ++it) {
            visit(*it + shift);
        }
    }
}

// Fractions s in (margin, 1 - margin) at which x0 + s (x1 - x0) meets a knot line of
// direction axis, appended to out.
void line_crossings(const KnotLines& lines, int axis, double x0, double x1, double margin,
                    std::vector<double>& out);

// A B-spline curve's distinct knots within its domain, appended to out (none for other curves).
void add_curve_knots(const Curve& c, const Tolerance& tol, std::vector<double>& out);

// The knot lines of surface s (sorted), with the periods p of its closed directions.
KnotLines knot_lines(const Surface& s, const detail::Periods& p, const Tolerance& tol);

// A convex (u, v) polygon: a triangle, or a piece of one cut along knot lines.
using Polygon = std::vector<Point2>;

// The triangle a, b, c cut along the knot lines that cross it, as counter-clockwise
// triangles (a fan over each convex piece).
void cut_along_knots(const Point2& a, const Point2& b, const Point2& c, const KnotLines& lines,
                     const Tolerance& tol, std::vector<std::array<Point2, 3>>& out);

}  // namespace brepscope::analysis::measures::detail
