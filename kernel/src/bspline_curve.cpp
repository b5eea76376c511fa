#include "brepscope/kernel/bspline_curve.hpp"

#include <cmath>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope {

namespace {
void validate_weights(const std::vector<double>& weights, std::size_t pole_count) {
    if (weights.empty()) {
        return;
    }
    if (weights.size() != pole_count) {
        throw GeometryError(GeometryErrorKind::invalid_weights,
                            "B-spline has " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(pole_count) + " poles");
    }
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] > 0.0) || !std::isfinite(weights[i])) {
            throw GeometryError(GeometryErrorKind::invalid_weights,
                                "B-spline weight " + std::to_string(i) + " is not positive");
        }
    }
}

}  // namespace

BSplineCurve::BSplineCurve(int degree, std::vector<double> knots, std::vector<Point3> poles,
                           std::vector<double> weights, bool periodic)
    : degree_(degree),
      knots_(std::move(knots)),
      poles_(std::move(poles)),
      weights_(std::move(weights)),
      periodic_(periodic) {
    knots::validate(knots_, degree_, static_cast<int>(poles_.size()));
    validate_weights(weights_, poles_.size());
    domain_ = knots::domain(knots_, degree_);
}

BSplineCurve BSplineCurve::periodic_uniform(int degree, std::vector<Point3> poles,
                                            std::vector<double> weights) {
    const std::size_t n = poles.size();
    if (degree < 1 || n < static_cast<std::size_t>(degree) + 1) {
        throw GeometryError(GeometryErrorKind::invalid_poles,
                            "a periodic B-spline needs more poles than its degree");
    }
    for (int i = 0; i < degree; ++i) {
        poles.push_back(poles[static_cast<std::size_t>(i)]);
        if (!weights.empty()) {
            weights.push_back(weights[static_cast<std::size_t>(i)]);
        }
    }
    std::vector<double> knots(poles.size() + static_cast<std::size_t>(degree) + 1);
    for (std::size_t i = 0; i < knots.size(); ++i) {
        knots[i] = static_cast<double>(i) - degree;
    }
    return BSplineCurve(degree, std::move(knots), std::move(poles), std::move(weights), true);
}

double BSplineCurve::wrap(double t) const {
    return periodic_ ? domain_.wrap(t) : t;
}

Point3 BSplineCurve::point(double t) const {
    // de Boor's triangular scheme on the homogeneous poles: cheaper than the basis
    // functions when no derivative is wanted.
    const double u = wrap(t);
    const int p = degree_;
    const int k = knots::find_span(knots_, p, u);
    Eigen::Vector4d d[kMaxBSplineDegree + 1];
    for (int j = 0; j <= p; ++j) {
        const std::size_t idx = static_cast<std::size_t>(k - p + j);
        const double w = weight(idx);
        d[j] << w * poles_[idx], w;
    }
    for (int r = 1; r <= p; ++r) {
        for (int j = p; j >= r; --j) {
            const double lo = knots_[static_cast<std::size_t>(j + k - p)];
            const double hi = knots_[static_cast<std::size_t>(j + 1 + k - r)];
            const double alpha = (u - lo) / (hi - lo);
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
        }
    }
    return d[p].head<3>() / d[p].w();
}

CurveDerivatives BSplineCurve::derivatives(double t) const {
    const double u = wrap(t);
    const int p = degree_;
    const int span = knots::find_span(knots_, p, u);
    double ders[3 * (kMaxBSplineDegree + 1)];
    knots::basis_derivatives(knots_, p, span, u, 2, ders);
    Eigen::Vector4d c[3] = {Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(),
                            Eigen::Vector4d::Zero()};
    for (int j = 0; j <= p; ++j) {
        const std::size_t idx = static_cast<std::size_t>(span - p + j);
        const double w = weight(idx);
        Eigen::Vector4d pw;
        pw << w * poles_[idx], w;
        for (int k = 0; k < 3; ++k) {
            c[k] += ders[k * (p + 1) + j] * pw;
        }
    }
    if (!is_rational()) {
        return {c[0].head<3>(), c[1].head<3>(), c[2].head<3>()};
    }
    // Quotient rule on the homogeneous curve (A4.2).
    const double w0 = c[0].w(), w1 = c[1].w(), w2 = c[2].w();
    const Vector3 p0 = c[0].head<3>() / w0;
    const Vector3 p1 = (c[1].head<3>() - w1 * p0) / w0;
    const Vector3 p2 = (c[2].head<3>() - 2.0 * w1 * p1 - w2 * p0) / w0;
    return {p0, p1, p2};
}

BSplineCurve BSplineCurve::insert_knot(double t, int times, const Tolerance& tol) const {
    const int p = degree_;
    double u = wrap(t);
    // A parameter within tolerance of an existing knot raises that knot's multiplicity.
    for (double kv : knots_) {
        if (tol.same_parameter(kv, u)) {
            u = kv;
            break;
        }
    }
    if (!(u > domain_.lo) || !(u < domain_.hi) || times < 1) {
        return *this;  // inserting at a domain end or zero times changes nothing
    }
    const int k = knots::find_span(knots_, p, u);
    int s = 0;
    for (double kv : knots_) {
        s += tol.same_parameter(kv, u) ? 1 : 0;
    }
    const int r = std::min(times, p - s);
    if (r <= 0) {
        return *this;
    }
    const int n = static_cast<int>(poles_.size()) - 1;
    using Vec4 = Eigen::Vector4d;
    auto hom = [&](int i) {
        const double w = weight(static_cast<std::size_t>(i));
        Vec4 v;
        v << w * poles_[static_cast<std::size_t>(i)], w;
        return v;
    };
    std::vector<double> uq(knots_.size() + static_cast<std::size_t>(r));
    for (int i = 0; i <= k; ++i)
        uq[static_cast<std::size_t>(i)] = knots_[static_cast<std::size_t>(i)];
    for (int i = 1; i <= r; ++i)
        uq[static_cast<std::size_t>(k + i)] = u;
    for (int i = k + 1; i < static_cast<int>(knots_.size()); ++i) {
        uq[static_cast<std::size_t>(i + r)] = knots_[static_cast<std::size_t>(i)];
    }
    std::vector<Vec4> q(static_cast<std::size_t>(n + 1 + r));
    for (int i = 0; i <= k - p; ++i)
        q[static_cast<std::size_t>(i)] = hom(i);
    for (int i = k - s; i <= n; ++i)
        q[static_cast<std::size_t>(i + r)] = hom(i);
    std::vector<Vec4> rw(static_cast<std::size_t>(p - s + 1));
    for (int i = 0; i <= p - s; ++i)
        rw[static_cast<std::size_t>(i)] = hom(k - p + i);
    int L = 0;
    for (int j = 1; j <= r; ++j) {
        L = k - p + j;
        for (int i = 0; i <= p - j - s; ++i) {
            const double alpha = (u - knots_[static_cast<std::size_t>(L + i)]) /
                                 (knots_[static_cast<std::size_t>(i + k + 1)] -
                                  knots_[static_cast<std::size_t>(L + i)]);
            rw[static_cast<std::size_t>(i)] = alpha * rw[static_cast<std::size_t>(i + 1)] +
                                              (1.0 - alpha) * rw[static_cast<std::size_t>(i)];
        }
        q[static_cast<std::size_t>(L)] = rw[0];
        q[static_cast<std::size_t>(k + r - j - s)] = rw[static_cast<std::size_t>(p - j - s)];
    }
    for (int i = L + 1; i < k - s; ++i)
        q[static_cast<std::size_t>(i)] = rw[static_cast<std::size_t>(i - L)];

    std::vector<Point3> poles(q.size());
    std::vector<double> weights;
    if (is_rational()) {
        weights.resize(q.size());
    }
    for (std::size_t i = 0; i < q.size(); ++i) {
        poles[i] = q[i].head<3>() / q[i].w();
        if (is_rational()) {
            weights[i] = q[i].w();
        }
    }
    return BSplineCurve(p, std::move(uq), std::move(poles), std::move(weights), periodic_);
}

BSplineCurve BSplineCurve::restricted(Interval r, const Tolerance& tol) const {
    const int p = degree_;
    const auto m = static_cast<int>(knots_.size());
    if (periodic_ || !tol.same_parameter(knots_.front(), knots_[static_cast<std::size_t>(p)]) ||
        !tol.same_parameter(knots_.back(), knots_[static_cast<std::size_t>(m - 1 - p)])) {
        throw GeometryError(GeometryErrorKind::invalid_knots,
                            "restricted: the curve is periodic or not clamped");
    }
    if (!(r.lo < r.hi) || r.lo < domain_.lo - tol.parametric() ||
        r.hi > domain_.hi + tol.parametric()) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "restricted: the range is not a part of the domain");
    }
    const BSplineCurve b = insert_knot(r.lo, p, tol).insert_knot(r.hi, p, tol);
    const std::vector<double>& kn = b.knots_;
    const auto nk = static_cast<int>(kn.size());
    // After the insertions r.lo ends a run of at least p equal knots and r.hi starts one
    // (insert_knot snapped either to a knot within tolerance): the piece between them is
    // shaped by the poles from the last lo knot - p to the first hi knot - 1.
    int last_lo = 0, first_hi = nk - 1;
    for (int i = 0; i < nk; ++i) {
        if (tol.same_parameter(kn[static_cast<std::size_t>(i)], r.lo)) {
            last_lo = i;
        }
    }
    for (int i = nk - 1; i >= 0; --i) {
        if (tol.same_parameter(kn[static_cast<std::size_t>(i)], r.hi)) {
            first_hi = i;
        }
    }
    const double lo = kn[static_cast<std::size_t>(last_lo)];
    const double hi = kn[static_cast<std::size_t>(first_hi)];
    std::vector<double> knots = {lo};
    knots.insert(knots.end(), kn.begin() + (last_lo - p + 1), kn.begin() + (first_hi + p));
    knots.push_back(hi);
    std::vector<Point3> poles(b.poles_.begin() + (last_lo - p), b.poles_.begin() + first_hi);
    std::vector<double> weights;
    if (b.is_rational()) {
        weights.assign(b.weights_.begin() + (last_lo - p), b.weights_.begin() + first_hi);
    }
    return BSplineCurve(p, std::move(knots), std::move(poles), std::move(weights));
}

BSplineCurve BSplineCurve::transformed(const Transform& t) const {
    std::vector<Point3> poles(poles_.size());
    for (std::size_t i = 0; i < poles_.size(); ++i) {
        poles[i] = t * poles_[i];
    }
    return BSplineCurve(degree_, knots_, std::move(poles), weights_, periodic_);
}

}  // namespace brepscope
