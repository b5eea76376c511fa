#include "brepscope/kernel/surface_join.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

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

// Pole row i = 0 (first) or nu - 1 (last) of a grid. The weights may differ from one
// common ratio by `weight_slack` (relative): pieces fitted apart match to round-off of
// their fits, not of the arithmetic; the joined surface is checked against both pieces.
bool same_row(const Grid& a, int ia, const Grid& b, int ib, const Tolerance& tol,
              double weight_slack, double& ratio) {
    ratio = b.w[b.at(ib, 0)] / a.w[a.at(ia, 0)];
    for (int j = 0; j < a.nv; ++j) {
        const double wa = a.w[a.at(ia, j)] * ratio, wb = b.w[b.at(ib, j)];
        if (!tol.same_point(a.poles[a.at(ia, j)], b.poles[b.at(ib, j)]) ||
            !(same_weight(wa, wb, tol) ||
              std::abs(wa - wb) <= weight_slack * std::max(std::abs(wa), std::abs(wb)))) {
            return false;
        }
    }
    return true;
}

// Whether `joined`, from parameter u = start on, reproduces `piece` (its u shifted to start
// there, its v range mapped onto the joined one) within the linear tolerance, at a grid of
// samples.
bool reproduces(const BSplineSurface& joined, double start, const BSplineSurface& piece,
                const Tolerance& tol) {
    const SurfaceDomain d = piece.domain();
    for (int i = 0; i <= kSideSamples; ++i) {
        const double u = d.u.lo + d.u.length() * i / kSideSamples;
        for (int j = 0; j <= kSideSamples; ++j) {
            const double v = d.v.lo + d.v.length() * j / kSideSamples;
            const double jv =
                joined.domain().v.lo + (v - d.v.lo) / d.v.length() * joined.domain().v.length();
            if (!tol.same_point(joined.point(start + (u - d.u.lo), jv), piece.point(u, v))) {
                return false;
            }
        }
    }
    return true;
}

// The normal curvature of the surface along u at a point: Suu.n / |Su|^2. It is the
// surface's own (the geodesic part of the u iso-curve's bending depends on how each piece
// happens to be parametrised; two pieces fitted apart bend their iso-curves differently).
double crossing_curvature(const SurfaceDerivatives& d) {
    const Vector3 n = d.du.cross(d.dv);
    const double nn = n.norm();
    return nn > 0.0 ? d.duu.dot(n / nn) / d.du.squaredNorm() : 0.0;
}

// The diagonal of the box of both pole grids: no piece reaches further from the shared side.
double reach(const BSplineSurface& a, const BSplineSurface& b) {
    Eigen::AlignedBox3d box;
    for (const BSplineSurface* s : {&a, &b}) {
        for (const Point3& p : s->poles()) {
            box.extend(p);
        }
    }
    return box.diagonal().norm();
}

// a joined after b's turn: a's last row is b's first, both running along v the same way.
// Across the side the two may differ by what the model's tolerance cannot tell apart: a
// kink of angle t bends the far piece away from a's continuation by at most t L over the
// pieces' reach L, a jump k of crossing curvature by k L^2 / 2; writers that fit each piece
// on its own leave kinks of 1e-4 rad. A fillet against a plane jumps by all its curvature.
// Only the part `along` of the side (in a's v, which b shares after its move) is sampled.
bool smooth_across(const BSplineSurface& a, const BSplineSurface& b, const Tolerance& tol,
                   Interval along) {
    const Interval av = a.domain().v, bv = b.domain().v;
    const Interval at{std::max(av.lo, along.lo), std::min(av.hi, along.hi)};
    if (!(at.lo <= at.hi)) {
        return false;
    }
    const double au = a.domain().u.hi, bu = b.domain().u.lo;
    const double l = reach(a, b);
    for (int k = 0; k <= kSideSamples; ++k) {
        const double f = static_cast<double>(k) / kSideSamples;
        const double v = at.lo + f * at.length();
        const SurfaceDerivatives da = a.derivatives(au, v);
        const SurfaceDerivatives db =
            b.derivatives(bu, bv.lo + (v - av.lo) / av.length() * bv.length());
        // (A side where the crossing derivative vanishes, a collapsed row, is not joined.)
        if (!tol.same_point(da.point, db.point) || !(da.du.norm() > 0.0) || !(db.du.norm() > 0.0)) {
            return false;
        }
        // The crossing iso-curves go on in the same direction: one tangent plane, no crease.
        const Vector3 ta = da.du.normalized(), tb = db.du.normalized();
        if (!tol.same_direction(ta, tb) && !((ta - tb).norm() * l <= tol.linear())) {
            return false;
        }
        const double ka = crossing_curvature(da), kb = crossing_curvature(db);
        const double scale = std::max(std::abs(ka), std::abs(kb));
        const double jump = std::abs(ka - kb);
        if (!(jump <= kCurvatureAgreement * scale + kFlatCurvature) &&
            !(0.5 * jump * l * l <= tol.linear())) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::optional<BSplineSurface> join_surfaces(const BSplineSurface& a, const BSplineSurface& b,
                                            const Tolerance& tol,
                                            const std::optional<SurfaceDomain>& near) {
    if (a.is_u_periodic() || a.is_v_periodic() || b.is_u_periodic() || b.is_v_periodic()) {
        return std::nullopt;
    }
    const bool rational = a.is_rational() || b.is_rational();
    const double weight_slack = tol.linear() / std::max(reach(a, b), tol.linear());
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
                if (!same_row(first, first.nu - 1, second, 0, tol, weight_slack, ratio)) {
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
                // The part of the side to test, in a's parameter along it.
                Interval along = a_turned ? a.domain().u : a.domain().v;
                if (near) {
                    along = a_turned ? near->u : near->v;
                }
                if (!smooth_across(sa, sb, tol, along)) {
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
                // Both pieces as they were given, before b's turn and shift: compared in the
                // joined grid's own orientation.
                const BSplineSurface js = joined.surface(rational);
                if (!reproduces(js, js.domain().u.lo, first.surface(rational), tol) ||
                    !reproduces(js, first.u.back(), second.surface(rational), tol)) {
                    continue;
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
