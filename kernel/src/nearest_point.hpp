#pragma once

// Global closest-point search shared by curve and surface projection: sample densely
// enough to separate the local minima of the distance, then refine every candidate with
// safeguarded Newton iteration and keep the best. Internal to the kernel.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/interval.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::detail {

/// Newton stops when a step moves the parameter by less than this fraction of
/// tol.parametric, or the point by less than this fraction of tol.linear.
inline constexpr double kNewtonStopFraction = 1e-3;
inline constexpr int kNewtonMaxIterations = 100;
/// The rounding of a squared distance f = |S − p|² as a multiple of ε (|S| + |p|) √f: the
/// error of S's coordinates (a few ε |S|, the evaluation's) times the residual, with margin.
inline constexpr double kDistanceRoundingFactor = 16.0;
/// How many sampled local minima are refined.
inline constexpr std::size_t kMaxCandidates = 16;

struct Nearest1D {
    double t;
    Point3 point;
    double dist2;
};

/// Safeguarded Newton on d/dt |C(t) − target|² from t inside the bracket [a, b]; every
/// evaluated point updates `best`.
template <class Eval>
void refine_1d(const Eval& eval, const Point3& target, double t, double a, double b,
               const Tolerance& tol, Nearest1D& best) {
    const double t_stop = kNewtonStopFraction * tol.parametric();
    const double p_stop = kNewtonStopFraction * tol.linear();
    auto consider = [&](double x, const CurveDerivatives& cd) {
        const double dd = (cd.point - target).squaredNorm();
        if (dd < best.dist2) {
            best = {x, cd.point, dd};
        }
    };
    // An interior minimum needs the slope of the squared distance to go from negative at a
    // to positive at b; otherwise the bracket's best point is one of its ends.
    const CurveDerivatives ca = eval(a), cb = eval(b);
    consider(a, ca);
    consider(b, cb);
    if (!((ca.point - target).dot(ca.d1) < 0.0 && (cb.point - target).dot(cb.d1) > 0.0)) {
        return;
    }
    for (int it = 0; it < kNewtonMaxIterations; ++it) {
        const CurveDerivatives cd = eval(t);
        consider(t, cd);
        const Vector3 r = cd.point - target;
        const double g1 = r.dot(cd.d1);
        const double g2 = cd.d1.squaredNorm() + r.dot(cd.d2);
        if (g1 > 0.0) {
            b = t;
        } else {
            a = t;
        }
        double next = g2 > 0.0 ? t - g1 / g2 : 0.5 * (a + b);
        if (!(next > a && next < b)) {
            next = 0.5 * (a + b);
        }
        const double dt = std::abs(next - t);
        t = next;
        if (dt <= t_stop || dt * cd.d1.norm() <= p_stop || !(b > a)) {
            break;
        }
    }
    consider(t, eval(t));
}

/// `eval(t)` returns CurveDerivatives. `range` must be bounded; `periodic` means the range
/// is one full period and the parameter wraps.
template <class Eval>
Nearest1D nearest_on_curve(const Eval& eval, const Point3& target, const Interval& range,
                           bool periodic, int samples, const Tolerance& tol) {
    const int n = std::max(samples, 4);
    const double step = range.length() / n;
    std::vector<double> ts(static_cast<std::size_t>(n + 1)), d2(static_cast<std::size_t>(n + 1));
    for (int i = 0; i <= n; ++i) {
        const double t = i == n ? range.hi : range.lo + i * step;
        ts[static_cast<std::size_t>(i)] = t;
        d2[static_cast<std::size_t>(i)] = (eval(t).point - target).squaredNorm();
    }
    const int last = periodic ? n - 1 : n;  // periodic: sample n repeats sample 0
    std::vector<int> cand;
    for (int i = 0; i <= last; ++i) {
        const int im = i > 0 ? i - 1 : (periodic ? last : -1);
        const int ip = i < last ? i + 1 : (periodic ? 0 : -1);
        const double di = d2[static_cast<std::size_t>(i)];
        const bool left_ok = im < 0 || di <= d2[static_cast<std::size_t>(im)];
        const bool right_ok = ip < 0 || di <= d2[static_cast<std::size_t>(ip)];
        if (left_ok && right_ok) {
            cand.push_back(i);
        }
    }
    std::stable_sort(cand.begin(), cand.end(), [&](int a, int b) {
        return d2[static_cast<std::size_t>(a)] < d2[static_cast<std::size_t>(b)];
    });
    if (cand.size() > kMaxCandidates) {
        cand.resize(kMaxCandidates);
    }

    Nearest1D best{ts[0], eval(ts[0]).point, d2[0]};
    for (int i : cand) {
        double a = ts[static_cast<std::size_t>(i)] - step;
        double b = ts[static_cast<std::size_t>(i)] + step;
        if (!periodic) {
            a = std::max(a, range.lo);
            b = std::min(b, range.hi);
        }
        refine_1d(eval, target, ts[static_cast<std::size_t>(i)], a, b, tol, best);
    }
    if (periodic) {
        best.t = range.wrap(best.t);
    }
    return best;
}

struct Nearest2D {
    double u, v;
    Point3 point;
    double dist2;
    /// At (u, v), as far as `eval` gives them.
    SurfaceDerivatives derivatives{Point3::Zero(),  Vector3::Zero(), Vector3::Zero(),
                                   Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
};

/// Projected Newton on |S(u, v) − target|² from (u, v), with bound constraints on the
/// non-periodic directions and a halving line search; the result updates `best`.
template <class Eval>
void refine_2d(const Eval& eval, const Point3& target, double u, double v, const Interval& du,
               const Interval& dv, bool periodic_u, bool periodic_v, const Tolerance& tol,
               Nearest2D& best) {
    const double t_stop = kNewtonStopFraction * tol.parametric();
    const double p_stop = kNewtonStopFraction * tol.linear();
    auto clamp_u = [&](double x) { return periodic_u ? x : du.clamp(x); };
    auto clamp_v = [&](double x) { return periodic_v ? x : dv.clamp(x); };
    u = clamp_u(u);
    v = clamp_v(v);
    SurfaceDerivatives sd = eval(u, v);
    double f = (sd.point - target).squaredNorm();
    for (int it = 0; it < kNewtonMaxIterations; ++it) {
        const Vector3 r = sd.point - target;
        const double gu = r.dot(sd.du), gv = r.dot(sd.dv);
        const double huu = sd.du.squaredNorm() + r.dot(sd.duu);
        const double huv = sd.du.dot(sd.dv) + r.dot(sd.duv);
        const double hvv = sd.dv.squaredNorm() + r.dot(sd.dvv);
        // Bound constraints that the gradient pushes against stay active.
        const bool fix_u = !periodic_u && ((u <= du.lo && gu > 0.0) || (u >= du.hi && gu < 0.0));
        const bool fix_v = !periodic_v && ((v <= dv.lo && gv > 0.0) || (v >= dv.hi && gv < 0.0));
        double stu = 0.0, stv = 0.0;
        const double det = huu * hvv - huv * huv;
        const bool newton = !fix_u && !fix_v && huu > 0.0 && det > 0.0;
        if (newton) {
            stu = -(hvv * gu - huv * gv) / det;
            stv = -(huu * gv - huv * gu) / det;
        } else {
            const double su2 = sd.du.squaredNorm(), sv2 = sd.dv.squaredNorm();
            if (!fix_u)
                stu = huu > 0.0 ? -gu / huu : (su2 > 0.0 ? -gu / su2 : 0.0);
            if (!fix_v)
                stv = hvv > 0.0 ? -gv / hvv : (sv2 > 0.0 ? -gv / sv2 : 0.0);
        }
        // A Newton step so short that its effect on the squared distance (its square, near
        // the minimum) is below that distance's rounding cannot be judged by the line search,
        // which would halve it for nothing (up to 40 evaluations). By quadratic convergence
        // it lands a curvature times its square from the minimum, a rounding error away: it
        // is taken unevaluated (the point and first derivatives by the first-order
        // prediction) and the iteration ends.
        const Vector3 newton_move = stu * sd.du + stv * sd.dv;
        const double rounding = kDistanceRoundingFactor * std::numeric_limits<double>::epsilon() *
                                (sd.point.norm() + target.norm()) * std::sqrt(f);
        if (newton && newton_move.squaredNorm() <= rounding && newton_move.norm() <= tol.linear() &&
            (periodic_u || du.contains(u + stu)) && (periodic_v || dv.contains(v + stv))) {
            u += stu;
            v += stv;
            sd.point += newton_move;
            sd.du += stu * sd.duu + stv * sd.duv;
            sd.dv += stu * sd.duv + stv * sd.dvv;
            f = (sd.point - target).squaredNorm();
            break;
        }
        // Converged: the proposed step itself is below the stopping size (trying it would
        // only meet rounding noise in the line search).
        if ((std::abs(stu) <= t_stop && std::abs(stv) <= t_stop) || newton_move.norm() <= p_stop) {
            break;
        }
        bool moved = false;
        double nu = u, nv = v;
        SurfaceDerivatives nsd = sd;
        for (int half = 0; half < 40; ++half) {
            nu = clamp_u(u + stu);
            nv = clamp_v(v + stv);
            nsd = eval(nu, nv);
            const double nf = (nsd.point - target).squaredNorm();
            if (nf <= f) {
                f = nf;
                moved = true;
                break;
            }
            stu *= 0.5;
            stv *= 0.5;
        }
        if (!moved) {
            break;
        }
        const double dun = std::abs(nu - u), dvn = std::abs(nv - v);
        const double moved_len = (nsd.point - sd.point).norm();
        u = nu;
        v = nv;
        sd = nsd;
        if ((dun <= t_stop && dvn <= t_stop) || moved_len <= p_stop) {
            break;
        }
    }
    if (f < best.dist2) {
        best = {u, v, sd.point, f, sd};
    }
}

/// `eval(u, v)` returns SurfaceDerivatives. Both intervals bounded; a periodic direction
/// spans one period.
template <class Eval>
Nearest2D nearest_on_surface(const Eval& eval, const Point3& target, const Interval& du,
                             const Interval& dv, bool periodic_u, bool periodic_v, int nu, int nv,
                             const Tolerance& tol) {
    nu = std::max(nu, 4);
    nv = std::max(nv, 4);
    const double su = du.length() / nu, sv = dv.length() / nv;
    const int cols = nv + 1;
    std::vector<double> d2(static_cast<std::size_t>((nu + 1) * cols));
    auto U = [&](int i) { return i == nu ? du.hi : du.lo + i * su; };
    auto V = [&](int j) { return j == nv ? dv.hi : dv.lo + j * sv; };
    for (int i = 0; i <= nu; ++i) {
        for (int j = 0; j <= nv; ++j) {
            d2[static_cast<std::size_t>(i * cols + j)] =
                (eval(U(i), V(j)).point - target).squaredNorm();
        }
    }
    const int lu = periodic_u ? nu - 1 : nu, lv = periodic_v ? nv - 1 : nv;
    auto at = [&](int i, int j) { return d2[static_cast<std::size_t>(i * cols + j)]; };
    std::vector<std::pair<int, int>> cand;
    for (int i = 0; i <= lu; ++i) {
        for (int j = 0; j <= lv; ++j) {
            bool is_min = true;
            for (int di = -1; di <= 1 && is_min; ++di) {
                for (int dj = -1; dj <= 1 && is_min; ++dj) {
                    int ii = i + di, jj = j + dj;
                    if (periodic_u)
                        ii = (ii + lu + 1) % (lu + 1);
                    if (periodic_v)
                        jj = (jj + lv + 1) % (lv + 1);
                    if (ii < 0 || ii > lu || jj < 0 || jj > lv || (di == 0 && dj == 0))
                        continue;
                    is_min = at(i, j) <= at(ii, jj);
                }
            }
            if (is_min) {
                cand.emplace_back(i, j);
            }
        }
    }
    std::stable_sort(cand.begin(), cand.end(),
                     [&](auto a, auto b) { return at(a.first, a.second) < at(b.first, b.second); });
    if (cand.size() > kMaxCandidates) {
        cand.resize(kMaxCandidates);
    }

    Nearest2D best{U(0), V(0), eval(U(0), V(0)).point, at(0, 0)};
    for (auto [ci, cj] : cand) {
        refine_2d(eval, target, U(ci), V(cj), du, dv, periodic_u, periodic_v, tol, best);
    }
    if (periodic_u)
        best.u = du.wrap(best.u);
    if (periodic_v)
        best.v = dv.wrap(best.v);
    return best;
}

}  // namespace brepscope::detail
