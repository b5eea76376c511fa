#include "brepscope/kernel/curve_projection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "brepscope/kernel/geometry_error.hpp"
#include "bspline_nearest.hpp"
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

// The stationary points of the squared distance to a parabola are the real roots of
// f t³ + (2f − x) t − y = 0 (x, y: the point in the parabola's frame); the minimum over a
// window is at one of them or at a window end.
CurveProjection project_parabola(const Parabola& k, const Point3& p, const Interval& r) {
    const Vector3 l = k.frame().to_local(p);
    const double f = k.focal_distance();
    // Depressed cubic t³ + a t + b = 0.
    const double a = (2.0 * f - l.x()) / f, b = -l.y() / f;
    std::vector<double> roots;
    const double disc = b * b / 4.0 + a * a * a / 27.0;
    if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        roots.push_back(std::cbrt(-b / 2.0 + sq) + std::cbrt(-b / 2.0 - sq));
    } else {
        const double m = 2.0 * std::sqrt(-a / 3.0);
        const double theta = std::acos(3.0 * b / (a * m)) / 3.0;
        for (int i = 0; i < 3; ++i) {
            roots.push_back(m * std::cos(theta - 2.0 * std::numbers::pi * i / 3.0));
        }
    }
    CurveProjection best = make(r.lo, k.point(r.lo), p);
    auto consider = [&](double t) {
        const CurveProjection c = make(t, k.point(t), p);
        if (c.distance < best.distance)
            best = c;
    };
    consider(r.hi);
    for (double t : roots) {
        // One Newton step on the cubic polishes the closed-form root.
        const double g = t * t * t + a * t + b, dg = 3.0 * t * t + a;
        if (std::abs(dg) > 0.0)
            t -= g / dg;  // guard the division only
        if (r.contains(t))
            consider(t);
    }
    return best;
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
        if (t < r.lo)
            t += circle->period() * std::ceil((r.lo - t) / circle->period());
        if (t > r.hi)
            t -= circle->period() * std::ceil((t - r.hi) / circle->period());
        if (r.contains(t)) {
            return make(t, circle->point(t), p);
        }
        return restrict_to(c, p, t, r);
    }
    if (!r.is_bounded()) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "projection onto an unbounded curve range");
    }
    if (const auto* parabola = std::get_if<Parabola>(&c)) {
        return project_parabola(*parabola, p, r);
    }
    if (const auto* b = std::get_if<BSplineCurve>(&c);
        b && b->range().contains(r.lo) && b->range().contains(r.hi)) {
        const detail::Nearest1D n = detail::nearest_on_bspline(*b, p, r, tol);
        return {b->wrap(n.t), n.point, std::sqrt(n.dist2)};
    }
    const bool periodic = is_periodic(c) && covers_period(r, period(c), tol);
    int samples = kEllipseSamples;
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        samples = bspline_samples(*b);
    } else if (std::holds_alternative<Hyperbola>(c)) {
        // Four samples per unit of t keep the (at most four) critical points apart where
        // cosh grows fastest within any practical window.
        samples = std::clamp(static_cast<int>(std::ceil(4.0 * r.length())), kEllipseSamples, 4096);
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
