#pragma once

#include <cmath>
#include <limits>

namespace brepscope {

/// A closed parameter interval [lo, hi]; either end may be infinite (lines, planes).
struct Interval {
    double lo = 0.0;
    double hi = 0.0;

    static constexpr double infinity() { return std::numeric_limits<double>::infinity(); }
    static constexpr Interval unbounded() { return {-infinity(), infinity()}; }

    constexpr double length() const { return hi - lo; }
    constexpr bool is_bounded() const { return lo > -infinity() && hi < infinity(); }
    constexpr bool contains(double t) const { return t >= lo && t <= hi; }
    constexpr double clamp(double t) const { return t < lo ? lo : (t > hi ? hi : t); }
    /// `t` shifted by whole lengths of the interval into [lo, hi): the parameter of a
    /// periodic curve or surface direction whose period is this interval.
    double wrap(double t) const {
        double w = std::fmod(t - lo, length());
        if (w < 0.0) {
            w += length();
        }
        return lo + w;
    }
};

}  // namespace brepscope
