#include "brepscope/kernel/surface_join.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "brepscope/kernel/knot_vector.hpp"
#include "brepscope/kernel/same_geometry.hpp"

namespace brepscope {

namespace {

// Curvatures of the crossing iso-curves on the two sides may differ by this fraction of
// the larger (plus the tolerance's curvature, 1 / linear scale): two pieces of one surface
// agree to round-off, a fillet against a plane differs by all of it.
constexpr double kCurvatureAgreement = 1e-3;
// Curvatures (1 / length) below this are flat alike: a radius of a billion model units.
constexpr double kFlatCurvature = 1e-9;
// Points along the shared side at which tangency and curvature are compared.
constexpr int kSideSamples = 7;

// A pole grid in homogeneous form, u-major, that can be turned and reversed.
struct Grid {
    int p = 0, q = 0;
    std::vector<double> u, v;
    int nu = 0, nv = 0;
    std::vector<Point3> poles;
    std::vector<double> w;

    explicit Grid(const BSplineSurface& s)
        : p(s.u_degree()),
          q(s.v_degree()),
          u(s.u_knots()),
          v(s.v_knots()),
          nu(s.u_count()),
          nv(s.v_count()),
          poles(s.poles()),
          w(s.weights()) {
        if (w.empty()) {
            w.assign(poles.size(), 1.0);
        }
    }
    std::size_t at(int i, int j) const { return static_cast<std::size_t>(i * nv + j); }
    void transpose() {
        std::vector<Point3> np(poles.size());
        std::vector<double> nw(w.size());
        for (int i = 0; i < nu; ++i) {
            for (int j = 0; j < nv; ++j) {
                const auto to = static_cast<std::size_t>(j * nu + i);
                np[to] = poles[at(i, j)];
                nw[to] = w[at(i, j)];
            }
        }
        poles = std::move(np);
        w = std::move(nw);
        std::swap(p, q);
        std::swap(u, v);
        std::swap(nu, nv);
    }
    // u -> (u_lo + u_hi) - u: the rows in reverse order.
    void reverse_u() {
        const double sum = u.front() + u.back();
        std::vector<double> nk(u.rbegin(), u.rend());
        for (double& k : nk) {
            k = sum - k;
        }
        u = std::move(nk);
        for (int i = 0; i < nu / 2; ++i) {
            for (int j = 0; j < nv; ++j) {
                std::swap(poles[at(i, j)], poles[at(nu - 1 - i, j)]);
                std::swap(w[at(i, j)], w[at(nu - 1 - i, j)]);
            }
        }
    }
    void reverse_v() {
        transpose();
        reverse_u();
        transpose();
    }
    BSplineSurface surface(bool rational) const {
        return BSplineSurface(p, q, u, v, nu, nv, poles, rational ? w : std::vector<double>{});
    }
};

// Pole row i = 0 (first) or nu - 1 (last) of a grid.
bool same_row(const Grid& a, int ia, const Grid& b, int ib, const Tolerance& tol, double& ratio) {
    ratio = b.w[b.at(ib, 0)] / a.w[a.at(ia, 0)];
    for (int j = 0; j < a.nv; ++j) {
        if (!tol.same_point(a.poles[a.at(ia, j)], b.poles[b.at(ib, j)]) ||
            !same_weight(a.w[a.at(ia, j)] * ratio, b.w[b.at(ib, j)], tol)) {
            return false;
        }
    }
    return true;
}

// The curvature vector of the u iso-curve at a point: (Suu - (Suu.t) t) / |Su|^2.
Vector3 crossing_curvature(const SurfaceDerivatives& d) {
    const double s2 = d.du.squaredNorm();
    const Vector3 t = d.du / std::sqrt(s2);
    return (d.duu - d.duu.dot(t) * t) / s2;
}

// a joined after b's turn: a's last row is b's first, both running along v the same way.
bool smooth_across(const BSplineSurface& a, const BSplineSurface& b, const Tolerance& tol) {
    const Interval av = a.domain().v, bv = b.domain().v;
    const double au = a.domain().u.hi, bu = b.domain().u.lo;
    for (int k = 0; k <= kSideSamples; ++k) {
        const double f = static_cast<double>(k) / kSideSamples;
        const SurfaceDerivatives da = a.derivatives(au, av.lo + f * av.length());
        const SurfaceDerivatives db = b.derivatives(bu, bv.lo + f * bv.length());
        // (A side where the crossing derivative vanishes, a collapsed row, is not joined.)
        if (!tol.same_point(da.point, db.point) || !(da.du.norm() > 0.0) ||
            !(db.du.norm() > 0.0)) {
            return false;
        }
        // The crossing iso-curves go on in the same direction: one tangent plane, no crease.
        if (!tol.same_direction(da.du.normalized(), db.du.normalized())) {
            return false;
        }
        const Vector3 ka = crossing_curvature(da), kb = crossing_curvature(db);
        const double scale = std::max(ka.norm(), kb.norm());
        if (!((ka - kb).norm() <= kCurvatureAgreement * scale + kFlatCurvature)) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::optional<BSplineSurface> join_surfaces(const BSplineSurface& a, const BSplineSurface& b,
                                            const Tolerance& tol) {
    if (a.is_u_periodic() || a.is_v_periodic() || b.is_u_periodic() || b.is_v_periodic()) {
        return std::nullopt;
    }
    const bool rational = a.is_rational() || b.is_rational();
    // Bring a's shared side to its last u row (turning a's copy), try each of b's four
    // sides as b's first u row, either way along; then undo a's turn on the result.
    for (int a_side = 0; a_side < 4; ++a_side) {
        Grid ga(a);
        const bool a_turned = a_side >= 2;
        if (a_turned) {
            ga.transpose();
        }
        const bool a_first_row = a_side % 2 == 0;  // a's shared side is its first row
        for (int b_side = 0; b_side < 4; ++b_side) {
            for (const bool flip_v : {false, true}) {
                Grid gb(b);
                if (b_side >= 2) {
                    gb.transpose();
                }
                if (b_side % 2 == 1) {
                    gb.reverse_u();  // b's last row becomes its first
                }
                if (flip_v) {
                    gb.reverse_v();
                }
                if (ga.p != gb.p || ga.q != gb.q || ga.nv != gb.nv ||
                    !knots::same_knot_vector(ga.v, gb.v, ga.q, tol)) {
                    continue;
                }
                // a's side at its first row: put b before a, reversed in u, so that b's
                // last row meets a's first.
                Grid first = a_first_row ? gb : ga;
                Grid second = a_first_row ? ga : gb;
                if (a_first_row) {
                    first.reverse_u();  // b now ends where a starts
                }
                double ratio = 1.0;
                if (!same_row(first, first.nu - 1, second, 0, tol, ratio)) {
                    continue;
                }
                // b takes a's v knots, and a u range laid against a's.
                Grid& moved = a_first_row ? first : second;
                const Grid& kept = a_first_row ? second : first;
                moved.v = kept.v;
                // b's u range laid against a's, b's own length of parameter kept.
                const double span = moved.u.back() - moved.u.front();
                const double start = a_first_row ? kept.u.front() - span : kept.u.back();
                const double lo = moved.u.front();
                for (double& k : moved.u) {
                    k = start + (k - lo);
                }
                // b's weights scaled (which leaves b unchanged) to meet a's along the side;
                // same_row gave the second grid's weights over the first's there.
                if (a_first_row) {
                    for (double& x : first.w) {
                        x *= ratio;
                    }
                } else {
                    for (double& x : second.w) {
                        x /= ratio;
                    }
                }
                const BSplineSurface sa = first.surface(true), sb = second.surface(true);
                if (!smooth_across(sa, sb, tol)) {
                    continue;
                }
                Grid joined = first;
                joined.u.assign(first.u.begin(), first.u.end() - 1);
                joined.u.insert(joined.u.end(), second.u.begin() + second.p + 1, second.u.end());
                joined.nu = first.nu + second.nu - 1;
                joined.poles.assign(first.poles.begin(), first.poles.end());
                joined.w.assign(first.w.begin(), first.w.end());
                for (int i = 1; i < second.nu; ++i) {
                    for (int j = 0; j < second.nv; ++j) {
                        joined.poles.push_back(second.poles[second.at(i, j)]);
                        joined.w.push_back(second.w[second.at(i, j)]);
                    }
                }
                if (a_turned) {
                    joined.transpose();
                }
                return joined.surface(rational);
            }
        }
    }
    return std::nullopt;
}

}  // namespace brepscope
