#include "brepscope/kernel/bspline_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "brepscope/kernel/bspline_curve.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/knot_vector.hpp"
#include "surface_normal.hpp"

namespace brepscope {

BSplineSurface::BSplineSurface(int u_degree, int v_degree, std::vector<double> u_knots,
                               std::vector<double> v_knots, int u_count, int v_count,
                               std::vector<Point3> poles, std::vector<double> weights,
                               bool u_periodic, bool v_periodic)
    : p_(u_degree),
      q_(v_degree),
      u_knots_(std::move(u_knots)),
      v_knots_(std::move(v_knots)),
      nu_(u_count),
      nv_(v_count),
      poles_(std::move(poles)),
      weights_(std::move(weights)),
      u_periodic_(u_periodic),
      v_periodic_(v_periodic) {
    if (u_count < 1 || v_count < 1 ||
        poles_.size() != static_cast<std::size_t>(u_count) * static_cast<std::size_t>(v_count)) {
        throw GeometryError(GeometryErrorKind::invalid_poles,
                            "B-spline surface has " + std::to_string(poles_.size()) +
                                " poles for a " + std::to_string(u_count) + " x " +
                                std::to_string(v_count) + " grid");
    }
    knots::validate(u_knots_, p_, nu_);
    knots::validate(v_knots_, q_, nv_);
    if (!weights_.empty()) {
        if (weights_.size() != poles_.size()) {
            throw GeometryError(GeometryErrorKind::invalid_weights,
                                "B-spline surface weight count differs from its pole count");
        }
        for (double w : weights_) {
            if (!(w > 0.0) || !std::isfinite(w)) {
                throw GeometryError(GeometryErrorKind::invalid_weights,
                                    "B-spline surface has a non-positive weight");
            }
        }
    }
    domain_ = {knots::domain(u_knots_, p_), knots::domain(v_knots_, q_)};
}

Point3 BSplineSurface::point(double u_in, double v_in) const {
    // Basis values only: the sampled searches call this far more often than derivatives().
    const double u = u_periodic_ ? domain_.u.wrap(u_in) : u_in;
    const double v = v_periodic_ ? domain_.v.wrap(v_in) : v_in;
    const int su = knots::find_span(u_knots_, p_, u);
    const int sv = knots::find_span(v_knots_, q_, v);
    double bu[kMaxBSplineDegree + 1], bv[kMaxBSplineDegree + 1];
    knots::basis_functions(u_knots_, p_, su, u, bu);
    knots::basis_functions(v_knots_, q_, sv, v, bv);
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (int a = 0; a <= p_; ++a) {
        const int i = su - p_ + a;
        Eigen::Vector4d row = Eigen::Vector4d::Zero();
        for (int b = 0; b <= q_; ++b) {
            const int j = sv - q_ + b;
            const double w = weight(i, j);
            row.head<3>() += (bv[b] * w) * pole(i, j);
            row.w() += bv[b] * w;
        }
        sum += bu[a] * row;
    }
    return sum.head<3>() / sum.w();
}

namespace {

// skl[k][l] = ∂^{k+l} S^w / ∂u^k ∂v^l in homogeneous coordinates, k + l <= Order (A3.6),
// then the Cartesian derivatives by the quotient rule (A4.4). One template for both orders
// so that the first derivatives are the same operations whichever order is asked for.
// Plain arrays rather than Eigen 4-vectors: this is the innermost loop of every surface
// integral, and a non-rational surface needs no weight coordinate at all.
// P, Q >= 0: the degrees as compile-time constants (the loops unroll; same operations, so
// the same values bit for bit as with the run-time degrees, P = Q = -1).
template <int Order, bool Rational, int P, int Q>
SurfaceDerivatives surface_derivatives_of(const BSplineSurface& s, const SurfaceDomain& dom,
                                          double u_in, double v_in) {
    const int p = P >= 0 ? P : s.u_degree(), q = Q >= 0 ? Q : s.v_degree();
    const double u = s.is_u_periodic() ? dom.u.wrap(u_in) : u_in;
    const double v = s.is_v_periodic() ? dom.v.wrap(v_in) : v_in;
    const int su = knots::find_span(s.u_knots(), p, u);
    const int sv = knots::find_span(s.v_knots(), q, v);
    constexpr int kN = kMaxBSplineDegree + 1;
    constexpr int kRows = Order + 1;
    constexpr int kC = Rational ? 4 : 3;  // homogeneous coordinates kept
    double bu[kRows * kN], bv[kRows * kN];
    knots::basis_derivatives(s.u_knots(), p, su, u, Order, bu);
    knots::basis_derivatives(s.v_knots(), q, sv, v, Order, bv);
    double skl[kRows][kRows][kC] = {};
    const std::vector<Point3>& poles = s.poles();
    const std::vector<double>& weights = s.weights();
    const auto nv = static_cast<std::size_t>(s.v_count());
    for (int a = 0; a <= p; ++a) {
        const auto row = static_cast<std::size_t>(su - p + a) * nv;
        // temp[l] = Σ_b N_b^(l)(v) P^w_{i, b}
        double temp[kRows][kC] = {};
        for (int b = 0; b <= q; ++b) {
            const std::size_t at = row + static_cast<std::size_t>(sv - q + b);
            const Point3& pole = poles[at];
            double pw[kC];
            if constexpr (Rational) {
                const double w = weights[at];
                pw[0] = w * pole.x();
                pw[1] = w * pole.y();
                pw[2] = w * pole.z();
                pw[3] = w;
            } else {
                pw[0] = pole.x();
                pw[1] = pole.y();
                pw[2] = pole.z();
            }
            for (int l = 0; l < kRows; ++l) {
                const double n = bv[l * (q + 1) + b];
                for (int c = 0; c < kC; ++c)
                    temp[l][c] += n * pw[c];
            }
        }
        for (int k = 0; k < kRows; ++k) {
            const double n = bu[k * (p + 1) + a];
            for (int l = 0; k + l < kRows; ++l) {
                for (int c = 0; c < kC; ++c)
                    skl[k][l][c] += n * temp[l][c];
            }
        }
    }
    const auto vec = [](const double* x) { return Vector3(x[0], x[1], x[2]); };
    SurfaceDerivatives out{vec(skl[0][0]),  vec(skl[1][0]),  vec(skl[0][1]),
                           Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
    if constexpr (Order >= 2) {
        out.duu = vec(skl[2][0]);
        out.duv = vec(skl[1][1]);
        out.dvv = vec(skl[0][2]);
    }
    if constexpr (Rational) {
        const double w = skl[0][0][3];
        const double wu = skl[1][0][3], wv = skl[0][1][3];
        const Vector3 pt = out.point / w;
        const Vector3 su_ = (out.du - wu * pt) / w;
        const Vector3 sv_ = (out.dv - wv * pt) / w;
        out.point = pt;
        out.du = su_;
        out.dv = sv_;
        if constexpr (Order >= 2) {
            const double wuu = skl[2][0][3], wuv = skl[1][1][3], wvv = skl[0][2][3];
            out.duu = (out.duu - 2.0 * wu * su_ - wuu * pt) / w;
            out.dvv = (out.dvv - 2.0 * wv * sv_ - wvv * pt) / w;
            out.duv = (out.duv - wu * sv_ - wv * su_ - wuv * pt) / w;
        }
    }
    return out;
}

template <int Order, bool Rational>
SurfaceDerivatives by_degree(const BSplineSurface& s, const SurfaceDomain& dom, double u,
                             double v) {
    // The corpus's surfaces are mostly bicubic, then mixed cubic-quadratic (rational
    // revolved faces) and cubic-linear (ruled faces).
    const int p = s.u_degree(), q = s.v_degree();
    if (p == 3 && q == 3)
        return surface_derivatives_of<Order, Rational, 3, 3>(s, dom, u, v);
    if (p == 3 && q == 2)
        return surface_derivatives_of<Order, Rational, 3, 2>(s, dom, u, v);
    if (p == 2 && q == 3)
        return surface_derivatives_of<Order, Rational, 2, 3>(s, dom, u, v);
    if (p == 1 && q == 3)
        return surface_derivatives_of<Order, Rational, 1, 3>(s, dom, u, v);
    if (p == 3 && q == 1)
        return surface_derivatives_of<Order, Rational, 3, 1>(s, dom, u, v);
    if (p == 2 && q == 2)
        return surface_derivatives_of<Order, Rational, 2, 2>(s, dom, u, v);
    return surface_derivatives_of<Order, Rational, -1, -1>(s, dom, u, v);
}

template <int Order>
SurfaceDerivatives surface_derivatives(const BSplineSurface& s, const SurfaceDomain& dom, double u,
                                       double v) {
    return s.is_rational() ? by_degree<Order, true>(s, dom, u, v)
                           : by_degree<Order, false>(s, dom, u, v);
}

}  // namespace

SurfaceDerivatives BSplineSurface::derivatives(double u, double v) const {
    return surface_derivatives<2>(*this, domain_, u, v);
}

SurfaceDerivatives BSplineSurface::first_derivatives(double u, double v) const {
    return surface_derivatives<1>(*this, domain_, u, v);
}

void BSplineSurface::first_derivatives_grid(std::span<const double> us, std::span<const double> vs,
                                            std::span<SurfaceDerivatives> out) const {
    if (out.size() != us.size() * vs.size()) {
        throw std::invalid_argument("first_derivatives_grid: out must hold us x vs points");
    }
    if (us.empty() || vs.empty()) {
        return;
    }
    constexpr int kN = kMaxBSplineDegree + 1;
    const int p = p_, q = q_;
    const bool rational = is_rational();
    const int nc = rational ? 4 : 3;
    // Each u node's span and basis (value and first derivative).
    std::vector<int> su(us.size());
    std::vector<double> bu(us.size() * 2 * kN);
    int lo = nu_, hi = -1;  // the pole rows the u nodes need
    for (std::size_t i = 0; i < us.size(); ++i) {
        const double u = u_periodic_ ? domain_.u.wrap(us[i]) : us[i];
        su[i] = knots::find_span(u_knots_, p, u);
        knots::basis_derivatives(u_knots_, p, su[i], u, 1, &bu[i * 2 * kN]);
        lo = std::min(lo, su[i] - p);
        hi = std::max(hi, su[i]);
    }
    const auto rows = static_cast<std::size_t>(hi - lo + 1);
    // temp[a][l][c] = Σ_b N_b^(l)(v_j) P^w_{lo + a, b}, for one v node at a time.
    std::vector<double> temp(rows * 2 * 4);
    double bv[2 * kN];
    for (std::size_t j = 0; j < vs.size(); ++j) {
        const double v = v_periodic_ ? domain_.v.wrap(vs[j]) : vs[j];
        const int sv = knots::find_span(v_knots_, q, v);
        knots::basis_derivatives(v_knots_, q, sv, v, 1, bv);
        std::fill(temp.begin(), temp.end(), 0.0);
        for (std::size_t a = 0; a < rows; ++a) {
            const auto row =
                static_cast<std::size_t>(lo + static_cast<int>(a)) * static_cast<std::size_t>(nv_);
            double* t = &temp[a * 8];
            for (int b = 0; b <= q; ++b) {
                const std::size_t at = row + static_cast<std::size_t>(sv - q + b);
                const Point3& pole = poles_[at];
                const double w = rational ? weights_[at] : 1.0;
                const double pw[4] = {w * pole.x(), w * pole.y(), w * pole.z(), w};
                const double n0 = bv[b], n1 = bv[(q + 1) + b];
                for (int c = 0; c < nc; ++c) {
                    t[c] += n0 * pw[c];
                    t[4 + c] += n1 * pw[c];
                }
            }
        }
        for (std::size_t i = 0; i < us.size(); ++i) {
            const double* n = &bu[i * 2 * kN];
            double s00[4] = {}, s10[4] = {}, s01[4] = {};
            for (int a = 0; a <= p; ++a) {
                const double* t = &temp[static_cast<std::size_t>(su[i] - p + a - lo) * 8];
                const double n0 = n[a], n1 = n[(p + 1) + a];
                for (int c = 0; c < nc; ++c) {
                    s00[c] += n0 * t[c];
                    s10[c] += n1 * t[c];
                    s01[c] += n0 * t[4 + c];
                }
            }
            SurfaceDerivatives& d = out[j * us.size() + i];
            d = SurfaceDerivatives{Vector3(s00[0], s00[1], s00[2]),
                                   Vector3(s10[0], s10[1], s10[2]),
                                   Vector3(s01[0], s01[1], s01[2]),
                                   Vector3::Zero(),
                                   Vector3::Zero(),
                                   Vector3::Zero()};
            if (rational) {
                const double w = s00[3];
                const Vector3 pt = d.point / w;
                d.du = (d.du - s10[3] * pt) / w;
                d.dv = (d.dv - s01[3] * pt) / w;
                d.point = pt;
            }
        }
    }
}

std::optional<Vector3> BSplineSurface::unit_normal(double u, double v, const Tolerance& tol) const {
    return detail::normal_from_derivatives(derivatives(u, v), u, v, domain_, tol,
                                           [&] { return singularities(tol); });
}

Singularities BSplineSurface::singularities(const Tolerance& tol) const {
    Singularities out;
    auto row_collapsed = [&](int i) {
        for (int j = 1; j < nv_; ++j) {
            if (!tol.same_point(pole(i, j), pole(i, 0)))
                return false;
        }
        return true;
    };
    auto col_collapsed = [&](int j) {
        for (int i = 1; i < nu_; ++i) {
            if (!tol.same_point(pole(i, j), pole(0, j)))
                return false;
        }
        return true;
    };
    if (!u_periodic_) {
        if (row_collapsed(0))
            out.push_back({Singularity::Iso::u_constant, domain_.u.lo, pole(0, 0)});
        if (row_collapsed(nu_ - 1)) {
            out.push_back({Singularity::Iso::u_constant, domain_.u.hi, pole(nu_ - 1, 0)});
        }
    }
    if (!v_periodic_) {
        if (col_collapsed(0))
            out.push_back({Singularity::Iso::v_constant, domain_.v.lo, pole(0, 0)});
        if (col_collapsed(nv_ - 1)) {
            out.push_back({Singularity::Iso::v_constant, domain_.v.hi, pole(0, nv_ - 1)});
        }
    }
    return out;
}

BSplineSurface BSplineSurface::restricted(Interval u, Interval v, const Tolerance& tol) const {
    if (u_periodic_ || v_periodic_) {
        throw GeometryError(GeometryErrorKind::invalid_knots, "restricted: a periodic surface");
    }
    // Along u, column by column (each column a curve in u), then along v, row by row.
    std::vector<double> uk = u_knots_;
    int nu = nu_;
    std::vector<Point3> poles = poles_;
    std::vector<double> weights = weights_;
    const auto column = [&](const std::vector<Point3>& ps, const std::vector<double>& ws, int count,
                            int stride, int j) {
        std::vector<Point3> cp(static_cast<std::size_t>(count));
        std::vector<double> cw;
        for (int i = 0; i < count; ++i) {
            cp[static_cast<std::size_t>(i)] = ps[static_cast<std::size_t>(i * stride + j)];
            if (!ws.empty()) {
                cw.push_back(ws[static_cast<std::size_t>(i * stride + j)]);
            }
        }
        return std::pair(cp, cw);
    };
    {
        std::vector<Point3> np;
        std::vector<double> nw;
        std::vector<BSplineCurve> cols;
        for (int j = 0; j < nv_; ++j) {
            auto [cp, cw] = column(poles, weights, nu, nv_, j);
            cols.push_back(BSplineCurve(p_, uk, std::move(cp), std::move(cw)).restricted(u, tol));
        }
        nu = static_cast<int>(cols.front().poles().size());
        for (int i = 0; i < nu; ++i) {
            for (int j = 0; j < nv_; ++j) {
                const auto& c = cols[static_cast<std::size_t>(j)];
                np.push_back(c.poles()[static_cast<std::size_t>(i)]);
                if (c.is_rational()) {
                    nw.push_back(c.weights()[static_cast<std::size_t>(i)]);
                }
            }
        }
        uk = cols.front().knots();
        poles = std::move(np);
        weights = std::move(nw);
    }
    std::vector<BSplineCurve> rows;
    for (int i = 0; i < nu; ++i) {
        std::vector<Point3> rp(poles.begin() + i * nv_, poles.begin() + (i + 1) * nv_);
        std::vector<double> rw;
        if (!weights.empty()) {
            rw.assign(weights.begin() + i * nv_, weights.begin() + (i + 1) * nv_);
        }
        rows.push_back(BSplineCurve(q_, v_knots_, std::move(rp), std::move(rw)).restricted(v, tol));
    }
    const int nv = static_cast<int>(rows.front().poles().size());
    std::vector<Point3> np;
    std::vector<double> nw;
    for (const BSplineCurve& r : rows) {
        np.insert(np.end(), r.poles().begin(), r.poles().end());
        nw.insert(nw.end(), r.weights().begin(), r.weights().end());
    }
    return BSplineSurface(p_, q_, std::move(uk), rows.front().knots(), nu, nv, std::move(np),
                          std::move(nw));
}

BSplineSurface BSplineSurface::transformed(const Transform& t) const {
    std::vector<Point3> poles(poles_.size());
    for (std::size_t i = 0; i < poles_.size(); ++i) {
        poles[i] = t * poles_[i];
    }
    return BSplineSurface(p_, q_, u_knots_, v_knots_, nu_, nv_, std::move(poles), weights_,
                          u_periodic_, v_periodic_);
}

}  // namespace brepscope
