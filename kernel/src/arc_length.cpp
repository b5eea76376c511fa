#include "brepscope/kernel/arc_length.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/quadrature.hpp"

namespace brepscope {

namespace {

// Breakpoints of [t0, t1] at the given smooth-piece boundaries (repeated by `period` when
// the curve is periodic).
std::vector<double> pieces(double t0, double t1, const std::vector<double>& breaks, double period) {
    std::vector<double> out{t0};
    if (period > 0.0) {
        const double k0 = std::floor((t0 - breaks.front()) / period);
        for (double k = k0; breaks.front() + k * period < t1; k += 1.0) {
            for (double b : breaks) {
                const double x = b + k * period;
                if (x > t0 && x < t1) {
                    out.push_back(x);
                }
            }
        }
    } else {
        for (double b : breaks) {
            if (b > t0 && b < t1) {
                out.push_back(b);
            }
        }
    }
    out.push_back(t1);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

double integrate_speed(const Curve& c, const std::vector<double>& bps) {
    double sum = 0.0;
    const auto speed = [&c](double t) { return derivatives(c, t).d1.norm(); };
    for (std::size_t i = 0; i + 1 < bps.size(); ++i) {
        sum += integrate(speed, bps[i], bps[i + 1], kArcLengthRelativeAccuracy).value;
    }
    return sum;
}

}  // namespace

double length(const Curve& c, std::optional<Interval> range_opt) {
    const Interval r = range_opt.value_or(range(c));
    if (!r.is_bounded()) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "length of an unbounded curve needs a bounded parameter range");
    }
    const double sign = r.hi >= r.lo ? 1.0 : -1.0;
    const double t0 = std::min(r.lo, r.hi), t1 = std::max(r.lo, r.hi);
    // Whole turns of a periodic curve are one turn's length each: the pieces below step
    // through the range period by period, which a range of many periods (hostile data)
    // would make endless.
    if (is_periodic(c) && t1 - t0 > 2.0 * period(c)) {
        const double p = period(c);
        const double turns = std::floor((t1 - t0) / p);
        const double rest = std::clamp(t0 + turns * p, t0, t1);
        return sign * (turns * length(c, Interval{t0, t0 + p}) + length(c, Interval{rest, t1}));
    }
    struct Visitor {
        double t0, t1;
        const Curve& c;
        double operator()(const Line& l) const { return l.direction().norm() * (t1 - t0); }
        double operator()(const Circle& k) const { return k.radius() * (t1 - t0); }
        double operator()(const Ellipse&) const {
            const double q = std::numbers::pi / 2;
            return integrate_speed(c, pieces(t0, t1, {0.0, q, 2 * q, 3 * q}, 2 * std::numbers::pi));
        }
        double operator()(const Parabola& k) const {
            // |C'(t)| = 2f sqrt(1 + t²), whose antiderivative is f (t sqrt(1+t²) + asinh t).
            auto F = [](double t) { return t * std::sqrt(1.0 + t * t) + std::asinh(t); };
            return k.focal_distance() * (F(t1) - F(t0));
        }
        double operator()(const Hyperbola&) const { return integrate_speed(c, {t0, t1}); }
        double operator()(const BSplineCurve& b) const {
            std::vector<double> breaks;
            const Interval d = b.range();
            for (double k : b.knots()) {
                if (k >= d.lo && k <= d.hi && (breaks.empty() || k > breaks.back())) {
                    breaks.push_back(k);
                }
            }
            return integrate_speed(c, pieces(t0, t1, breaks, b.period()));
        }
    };
    return sign * std::visit(Visitor{t0, t1, c}, c);
}

}  // namespace brepscope
