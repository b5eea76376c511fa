#include "bspline_nearest.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope::detail {

namespace {

double box_distance2(const Point3& lo, const Point3& hi, const Point3& p) {
    const Vector3 below = (lo - p).cwiseMax(0.0);
    const Vector3 above = (p - hi).cwiseMax(0.0);
    return (below + above).squaredNorm();
}

// A curve's knot span.
struct Piece {
    double bound2;  // squared lower bound of the distance
    Interval u;     // parameter range, clipped to the requested one
};

// Non-empty spans of a knot vector clipped to `window`, each with the index of its last pole.
std::vector<std::pair<Interval, int>> spans_in(const std::vector<double>& k, int degree,
                                               const Interval& window) {
    std::vector<std::pair<Interval, int>> out;
    const int n = static_cast<int>(k.size()) - degree - 1;  // pole count
    for (int i = degree; i < n; ++i) {
        const Interval s{k[static_cast<std::size_t>(i)], k[static_cast<std::size_t>(i + 1)]};
        if (!(s.hi > s.lo))
            continue;
        const Interval c{std::max(s.lo, window.lo), std::min(s.hi, window.hi)};
        if (c.hi >= c.lo && (c.hi > c.lo || out.empty()))
            out.push_back({c, i});
    }
    return out;
}

// Samples across one span: enough to separate the local minima of a degree-p piece.
int samples_per_span(int degree) {
    return 2 * degree + 2;
}

bool less_bound(const Piece& a, const Piece& b) {
    return a.bound2 < b.bound2;
}

}  // namespace

Nearest1D nearest_on_bspline(const BSplineCurve& c, const Point3& target, const Interval& range,
                             const Tolerance& tol) {
    const int p = c.degree();
    std::vector<Piece> pieces;
    for (const auto& [span, last] : spans_in(c.knots(), p, range)) {
        Point3 lo = c.poles()[static_cast<std::size_t>(last - p)], hi = lo;
        for (int j = last - p + 1; j <= last; ++j) {
            lo = lo.cwiseMin(c.poles()[static_cast<std::size_t>(j)]);
            hi = hi.cwiseMax(c.poles()[static_cast<std::size_t>(j)]);
        }
        pieces.push_back({box_distance2(lo, hi, target), span});
    }
    std::stable_sort(pieces.begin(), pieces.end(), less_bound);
    const auto eval = [&c](double t) { return c.derivatives(t); };
    Nearest1D best{range.lo, c.point(range.lo), (c.point(range.lo) - target).squaredNorm()};
    const int m = samples_per_span(p);
    std::vector<double> ts(static_cast<std::size_t>(m + 1)), d2(ts.size());
    for (const Piece& piece : pieces) {
        if (piece.bound2 > best.dist2)
            break;
        const double step = piece.u.length() / m;
        for (int i = 0; i <= m; ++i) {
            ts[static_cast<std::size_t>(i)] = i == m ? piece.u.hi : piece.u.lo + i * step;
            d2[static_cast<std::size_t>(i)] =
                (c.point(ts[static_cast<std::size_t>(i)]) - target).squaredNorm();
        }
        for (int i = 0; i <= m; ++i) {
            const double di = d2[static_cast<std::size_t>(i)];
            const bool left = i == 0 || di <= d2[static_cast<std::size_t>(i - 1)];
            const bool right = i == m || di <= d2[static_cast<std::size_t>(i + 1)];
            if (!left || !right)
                continue;
            // The bracket may reach into the neighbouring span: a minimum at a span end
            // belongs to both.
            const double a = std::max(range.lo, ts[static_cast<std::size_t>(i)] - step);
            const double b = std::min(range.hi, ts[static_cast<std::size_t>(i)] + step);
            refine_1d(eval, target, ts[static_cast<std::size_t>(i)], a, b, tol, best);
        }
    }
    return best;
}

std::vector<SurfacePiece> surface_pieces(const BSplineSurface& s, const SurfaceDomain& domain) {
    const int p = s.u_degree(), q = s.v_degree();
    const auto su = spans_in(s.u_knots(), p, domain.u);
    const auto sv = spans_in(s.v_knots(), q, domain.v);
    std::vector<SurfacePiece> pieces;
    pieces.reserve(su.size() * sv.size());
    for (const auto& [iu, lu] : su) {
        for (const auto& [iv, lv] : sv) {
            Point3 lo = s.pole(lu - p, lv - q), hi = lo;
            for (int a = lu - p; a <= lu; ++a) {
                for (int b = lv - q; b <= lv; ++b) {
                    lo = lo.cwiseMin(s.pole(a, b));
                    hi = hi.cwiseMax(s.pole(a, b));
                }
            }
            pieces.push_back({lo, hi, iu, iv, lu, lv});
        }
    }
    return pieces;
}

Nearest2D nearest_on_pieces(const BSplineSurface& s, std::span<const SurfacePiece> pieces,
                            const Point3& target, const SurfaceDomain& domain, const Tolerance& tol,
                            NearestScratch& scratch) {
    const int p = s.u_degree(), q = s.v_degree();
    const auto eval = [&s](double u, double v) { return s.derivatives(u, v); };
    const bool pu = false, pv = false;  // the domain is walked span by span: no wrap needed
    Nearest2D best{domain.u.lo, domain.v.lo, s.point(domain.u.lo, domain.v.lo),
                   std::numeric_limits<double>::infinity()};
    best.dist2 = (best.point - target).squaredNorm();
    // Pieces are visited nearest bound first (ties by index, as a stable sort would leave
    // them), until a bound exceeds the best distance. That distance only shrinks from the
    // corner's, so a piece bounded beyond the corner is never reached; of the others a heap
    // gives the few visited in order without sorting the hundreds a surface may have.
    std::vector<std::pair<double, std::size_t>>& order = scratch.order;
    order.clear();
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        const double b2 = box_distance2(pieces[k].lo, pieces[k].hi, target);
        if (!(b2 > best.dist2))
            order.emplace_back(std::isnan(b2) ? std::numeric_limits<double>::infinity() : b2, k);
    }
    const auto later = std::greater<std::pair<double, std::size_t>>();
    std::make_heap(order.begin(), order.end(), later);
    // A patch is sampled (p+1) x (q+1) intervals: the grid that separates the minima of a
    // gently curved patch, with the Newton step doing the rest.
    const int mu = p + 1, mv = q + 1;
    std::vector<double>& d2 = scratch.d2;
    d2.assign(static_cast<std::size_t>((mu + 1) * (mv + 1)), 0.0);
    std::vector<std::pair<double, double>>& found = scratch.found;
    found.clear();
    std::vector<Eigen::Vector4d>& hom = scratch.hom;
    while (!order.empty()) {
        std::pop_heap(order.begin(), order.end(), later);
        const auto [bound2, k] = order.back();
        order.pop_back();
        if (bound2 > best.dist2)
            break;
        const SurfacePiece& piece = pieces[k];
        const double hu = piece.u.length() / mu, hv = piece.v.length() / mv;
        auto U = [&](int i) { return i == mu ? piece.u.hi : piece.u.lo + i * hu; };
        auto V = [&](int j) { return j == mv ? piece.v.hi : piece.v.lo + j * hv; };
        auto at = [&](int i, int j) -> double& {
            return d2[static_cast<std::size_t>(i * (mv + 1) + j)];
        };
        // The grid is evaluated with the patch's own spans and its homogeneous poles
        // gathered once: basis values per grid line, not per grid point.
        double bu[(kMaxBSplineDegree + 2) * (kMaxBSplineDegree + 1)];
        double bv[(kMaxBSplineDegree + 2) * (kMaxBSplineDegree + 1)];
        for (int i = 0; i <= mu; ++i)
            knots::basis_functions(s.u_knots(), p, piece.su, U(i), bu + i * (p + 1));
        for (int j = 0; j <= mv; ++j)
            knots::basis_functions(s.v_knots(), q, piece.sv, V(j), bv + j * (q + 1));
        hom.clear();
        for (int a = 0; a <= p; ++a) {
            for (int b = 0; b <= q; ++b) {
                const int pi = piece.su - p + a, pj = piece.sv - q + b;
                const double w = s.weight(pi, pj);
                hom.emplace_back(w * s.pole(pi, pj).x(), w * s.pole(pi, pj).y(),
                                 w * s.pole(pi, pj).z(), w);
            }
        }
        for (int i = 0; i <= mu; ++i) {
            for (int j = 0; j <= mv; ++j) {
                Eigen::Vector4d sum = Eigen::Vector4d::Zero();
                for (int a = 0; a <= p; ++a) {
                    Eigen::Vector4d row = Eigen::Vector4d::Zero();
                    for (int b = 0; b <= q; ++b)
                        row += bv[j * (q + 1) + b] * hom[static_cast<std::size_t>(a * (q + 1) + b)];
                    sum += bu[i * (p + 1) + a] * row;
                }
                at(i, j) = (sum.head<3>() / sum.w() - target).squaredNorm();
            }
        }
        for (int i = 0; i <= mu; ++i) {
            for (int j = 0; j <= mv; ++j) {
                bool is_min = true;
                for (int di = -1; di <= 1 && is_min; ++di)
                    for (int dj = -1; dj <= 1 && is_min; ++dj) {
                        const int ii = i + di, jj = j + dj;
                        if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii > mu || jj > mv)
                            continue;
                        is_min = at(i, j) <= at(ii, jj);
                    }
                if (!is_min)
                    continue;
                // A sample within one grid step of a minimum already converged to lies in
                // its basin (patches share their edge samples): refining it again finds
                // nothing new.
                const double u0 = U(i), v0 = V(j);
                const bool known = std::any_of(found.begin(), found.end(), [&](const auto& f) {
                    return std::abs(f.first - u0) <= hu && std::abs(f.second - v0) <= hv;
                });
                if (known)
                    continue;
                Nearest2D local{u0, v0, Point3::Zero(), std::numeric_limits<double>::infinity()};
                refine_2d(eval, target, u0, v0, domain.u, domain.v, pu, pv, tol, local);
                found.emplace_back(local.u, local.v);
                if (local.dist2 < best.dist2)
                    best = local;
            }
        }
    }
    return best;
}

Nearest2D nearest_on_bspline(const BSplineSurface& s, const Point3& target,
                             const SurfaceDomain& domain, const Tolerance& tol) {
    NearestScratch scratch;
    return nearest_on_pieces(s, surface_pieces(s, domain), target, domain, tol, scratch);
}

}  // namespace brepscope::detail
