#include "brepscope/kernel/curve_projection.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"
#include "nearest_point.hpp"

namespace brepscope {

namespace {

// Samples per full period of an ellipse: its squared distance to a point has at most four
// critical points per turn, so 16 always separates them.
constexpr int kEllipseSamples = 16;

bool covers_period(const Interval& r, double period, const Tolerance& tol) {
    return period > 0.0 && tol.same_parameter(r.length(), period);
}

CurveProjection make(double t, const Point3& q, const Point3& p) {
    return {t, q, (q - p).norm()};
}

// Closed-form answers, restricted afterwards to `r`: on a line, and on a circle (whose
// distance to a point is unimodal on each side of its minimum), the restricted minimum is
// either the free one or the nearer range end.
CurveProjection restrict_to(const Curve& c, const Point3& p, double t_free, const Interval& r) {
    if (r.contains(t_free)) {
        return make(t_free, point(c, t_free), p);
    }
    const CurveProjection lo = make(r.lo, point(c, r.lo), p);
    const CurveProjection hi = make(r.hi, point(c, r.hi), p);
    return lo.distance <= hi.distance ? lo : hi;
}

int bspline_samples(const BSplineCurve& b) {
    int spans = 0;
    const auto& k = b.knots();
    for (std::size_t i = 1; i < k.size(); ++i) {
        spans += k[i] > k[i - 1] ? 1 : 0;
    }
    return std::max(spans, 1) * (2 * b.degree() + 2);
}

}  // namespace

CurveProjection project(const Curve& c, const Point3& p, const Tolerance& tol,
                        std::optional<Interval> range_opt) {
    const Interval natural = range(c);
    const Interval r = range_opt.value_or(natural);
    if (const auto* line = std::get_if<Line>(&c)) {
        return restrict_to(c, p, line->parameter_of(p), r);
    }
    if (const auto* circle = std::get_if<Circle>(&c)) {
        double t = circle->parameter_of(p);
        // Bring the free minimum into the requested window before restricting.
        if (t < r.lo) t += circle->period() * std::ceil((r.lo - t) / circle->period());
        if (t > r.hi) t -= circle->period() * std::ceil((t - r.hi) / circle->period());
        if (r.contains(t)) {
            return make(t, circle->point(t), p);
        }
        return restrict_to(c, p, t, r);
    }
    if (!r.is_bounded()) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "projection onto an unbounded curve range");
    }
    const bool periodic = is_periodic(c) && covers_period(r, period(c), tol);
    int samples = kEllipseSamples;
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        samples = bspline_samples(*b);
    }
    if (!periodic && is_periodic(c)) {
        // A window of a periodic curve: keep the sample density of the whole period.
        samples = std::max(4, static_cast<int>(std::ceil(samples * r.length() / period(c))));
    }
    const auto eval = [&c](double t) { return derivatives(c, t); };
    const detail::Nearest1D n = detail::nearest_on_curve(eval, p, r, periodic, samples, tol);
    return {n.t, n.point, std::sqrt(n.dist2)};
}

}  // namespace brepscope
