#include "domain_cuts.hpp"

#include <algorithm>
#include <cmath>

#include "internal.hpp"

namespace brepscope::analysis::measures::detail {

namespace {

// The direction an open loop runs a period in.
int open_direction(const DomainLoop& dl) {
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    return std::abs(run.x()) >= std::abs(run.y()) ? 0 : 1;
}

// Range of a loop's points along one coordinate.
std::pair<double, double> extent(const DomainLoop& dl, int dir) {
    double lo = dl.points.front().uv[dir], hi = lo;
    for (const BoundaryPoint& p : dl.points) {
        lo = std::min(lo, p.uv[dir]);
        hi = std::max(hi, p.uv[dir]);
    }
    return {lo, hi};
}

// Orientation (twice the signed triangle area) below this fraction of the product of the
// two edge lengths counts as collinear: a cut grazing a boundary point is rejected, not
// accepted by round-off.
constexpr double kCollinearFraction = 1e-12;

// Whether segment pq meets segment cd anywhere but at a common end point.
bool segments_meet(const Point2& p, const Point2& q, const Point2& c, const Point2& d,
                   const Tolerance& tol) {
    const bool shared =
        same_uv(p, c, tol) || same_uv(p, d, tol) || same_uv(q, c, tol) || same_uv(q, d, tol);
    auto orient = [](const Point2& o, const Point2& x, const Point2& y) {
        const Vector2 u = x - o, w = y - o;
        const double cr = u.x() * w.y() - u.y() * w.x();
        const double scale = u.norm() * w.norm();
        return std::abs(cr) <= kCollinearFraction * scale ? 0 : (cr > 0.0 ? 1 : -1);
    };
    const int o1 = orient(p, q, c), o2 = orient(p, q, d);
    const int o3 = orient(c, d, p), o4 = orient(c, d, q);
    if (o1 * o2 < 0 && o3 * o4 < 0) {
        return true;  // proper crossing
    }
    if (shared) {
        return false;
    }
    auto within = [](const Point2& x, const Point2& y, const Point2& z) {
        return z.x() >= std::min(x.x(), y.x()) && z.x() <= std::max(x.x(), y.x()) &&
               z.y() >= std::min(x.y(), y.y()) && z.y() <= std::max(x.y(), y.y());
    };
    return (o1 == 0 && within(p, q, c)) || (o2 == 0 && within(p, q, d)) ||
           (o3 == 0 && within(c, d, p)) || (o4 == 0 && within(c, d, q));
}

}  // namespace

void rotate_open(DomainLoop& dl, std::size_t j) {
    const std::size_t n = dl.points.size() - 1;  // distinct points
    if (j == 0 || j >= n) {
        return;
    }
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    DomainLoop r = dl;
    r.points.clear();
    r.source.clear();
    r.offset.clear();
    for (std::size_t k = 0; k <= n; ++k) {
        const std::size_t i = (j + k) % n;
        const Vector2 shift = j + k >= n ? run : Vector2::Zero();
        BoundaryPoint p = dl.points[i];
        p.uv += shift;
        r.points.push_back(p);
        r.source.push_back(dl.source[i]);
        r.offset.push_back(dl.offset[i] + shift);
    }
    dl = std::move(r);
}

std::vector<std::size_t> cut_start_order(const DomainLoop& dl,
                                         const std::vector<DomainLoop>& holes) {
    const std::size_t n = dl.points.size() - 1;
    const int dir = open_direction(dl);
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    const double period = std::abs(run[dir]);
    std::vector<std::pair<double, double>> ranges;
    for (const DomainLoop& h : holes) {
        ranges.push_back(extent(h, dir));
    }
    // Periodic distance from t to the range [lo, hi] (0 inside it).
    auto clearance = [&](double t) {
        double best = period;
        for (const auto& [lo, hi] : ranges) {
            const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
            double d = std::fmod(t - mid, period);
            d = std::abs(d - period * std::round(d / period));
            best = std::min(best, std::max(0.0, d - half));
        }
        return best;
    };
    std::vector<std::pair<double, std::size_t>> keyed;
    for (std::size_t i = 0; i < n; ++i) {
        keyed.emplace_back(clearance(dl.points[i].uv[dir]), i);
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) {
        return x.first > y.first || (!(x.first < y.first) && x.second < y.second);
    });
    std::vector<std::size_t> out;
    for (const auto& k : keyed) {
        out.push_back(k.second);
    }
    return out;
}

void append_segments(const DomainLoop& dl, std::vector<UvSegment>& out) {
    const std::size_t n = dl.points.size();
    const std::size_t count = dl.closed ? n : (n == 0 ? 0 : n - 1);
    for (std::size_t i = 0; i < count; ++i) {
        out.push_back({dl.points[i].uv, dl.points[(i + 1) % n].uv});
    }
}

bool cut_is_clear(const Point2& p, const Point2& q, const std::vector<UvSegment>& segs,
                  const detail::Periods& per, const Tolerance& tol) {
    const Point2 mid = 0.5 * (p + q);
    for (const UvSegment& sg : segs) {
        const Vector2 base = detail::period_shift(per, 0.5 * (sg.a + sg.b), mid);
        for (int ku = -1; ku <= 1; ++ku) {
            if (ku != 0 && !per.closed(0)) {
                continue;
            }
            for (int kv = -1; kv <= 1; ++kv) {
                if (kv != 0 && !per.closed(1)) {
                    continue;
                }
                const Vector2 off = base + Vector2(ku * per.u, kv * per.v);
                if (segments_meet(p, q, sg.a + off, sg.b + off, tol)) {
                    return false;
                }
            }
        }
    }
    return true;
}

void shift_into_container(const detail::Periods& per, std::vector<DomainLoop>& loops) {
    if (loops.size() < 2) {
        return;
    }
    std::size_t outer = 0;
    for (std::size_t i = 1; i < loops.size(); ++i) {
        if (std::abs(loops[i].signed_area) > std::abs(loops[outer].signed_area)) {
            outer = i;
        }
    }
    for (int dir = 0; dir < 2; ++dir) {
        if (!per.closed(dir)) {
            continue;
        }
        const double period = per.along(dir);
        const auto [olo, ohi] = extent(loops[outer], dir);
        for (std::size_t i = 0; i < loops.size(); ++i) {
            if (i == outer) {
                continue;
            }
            const auto [lo, hi] = extent(loops[i], dir);
            const long k = std::lround((0.5 * (olo + ohi) - 0.5 * (lo + hi)) / period);
            if (k != 0) {
                const double shift = static_cast<double>(k) * period;
                for (std::size_t q = 0; q < loops[i].points.size(); ++q) {
                    loops[i].points[q].uv[dir] += shift;
                    loops[i].offset[q][dir] += shift;
                }
            }
        }
    }
}

}  // namespace brepscope::analysis::measures::detail
