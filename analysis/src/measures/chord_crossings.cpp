#include "chord_crossings.hpp"

namespace brepscope::analysis::measures::detail {

double shoelace(const std::vector<Point2>& p, std::size_t from, std::size_t to, const Point2& x) {
    // The polygon x, p[from], ..., p[to] (indices modulo p.size()).
    const std::size_t n = p.size();
    double twice = 0.0;
    Point2 prev = x;
    for (std::size_t k = from;; k = (k + 1) % n) {
        twice += prev.x() * p[k].y() - p[k].x() * prev.y();
        prev = p[k];
        if (k == to % n) {
            break;
        }
    }
    twice += prev.x() * x.y() - x.x() * prev.y();
    return 0.5 * twice;
}

double intersection_area(const std::vector<Point2>& a_in, const std::vector<Point2>& b_in) {
    if (a_in.size() < 3 || b_in.size() < 3) {
        return 0.0;
    }
    const Point2 origin = a_in.front();
    const auto ccw = [&](const std::vector<Point2>& p) {
        std::vector<Point2> q;
        for (const Point2& x : p) {
            q.push_back(Point2(x - origin));
        }
        double twice = 0.0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const Point2& u = q[i];
            const Point2& v = q[(i + 1) % q.size()];
            twice += u.x() * v.y() - v.x() * u.y();
        }
        if (twice < 0.0) {
            std::reverse(q.begin(), q.end());
        }
        return q;
    };
    const std::vector<Point2> a = ccw(a_in), b = ccw(b_in);
    const auto inside = [](const std::vector<Point2>& p, const Point2& x) {
        bool in = false;
        for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
            if ((p[i].y() > x.y()) != (p[j].y() > x.y()) &&
                x.x() <
                    p[j].x() + (x.y() - p[j].y()) * (p[i].x() - p[j].x()) / (p[i].y() - p[j].y())) {
                in = !in;
            }
        }
        return in;
    };
    const auto cross = [](const Vector2& e, const Vector2& f) {
        return e.x() * f.y() - e.y() * f.x();
    };
    constexpr double kSlack = 1e-9;  // of an edge's parameter, and of parallelism
    // Each pair of edges is tested once and cuts both, so the two boundaries agree on where
    // they cross. Edges along one line (polygons sampled alike about a point they share:
    // a hole touching the rim) overlap instead: a stretch both boundaries run the same way
    // bounds the intersection once (taken from the first polygon), a stretch they run
    // opposite ways not at all.
    struct Overlap {
        double lo, hi;
        bool same_way;
    };
    std::vector<std::vector<double>> cuts_a(a.size()), cuts_b(b.size());
    std::vector<std::vector<Overlap>> along_a(a.size()), along_b(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Point2& s0 = a[i];
        const Vector2 d = a[(i + 1) % a.size()] - s0;
        for (std::size_t j = 0; j < b.size(); ++j) {
            const Point2& t0 = b[j];
            const Vector2 e = b[(j + 1) % b.size()] - t0;
            const double den = cross(d, e);
            if (std::abs(den) <= kSlack * d.norm() * e.norm()) {
                if (std::abs(cross(t0 - s0, d)) > kSlack * d.norm() * (d.norm() + e.norm())) {
                    continue;  // parallel, apart
                }
                const double dd = d.squaredNorm(), ee = e.squaredNorm();
                if (!(dd > 0.0) || !(ee > 0.0)) {
                    continue;  // a zero-length edge overlaps nothing
                }
                const double u0 = (t0 - s0).dot(d) / dd, u1 = (t0 + e - s0).dot(d) / dd;
                const double lo = std::max(0.0, std::min(u0, u1)),
                             hi = std::min(1.0, std::max(u0, u1));
                if (!(hi > lo)) {
                    continue;
                }
                const bool same = d.dot(e) > 0.0;
                const double w_lo = (s0 + lo * d - t0).dot(e) / ee,
                             w_hi = (s0 + hi * d - t0).dot(e) / ee;
                cuts_a[i].insert(cuts_a[i].end(), {lo, hi});
                along_a[i].push_back({lo, hi, same});
                const double b_lo = std::clamp(std::min(w_lo, w_hi), 0.0, 1.0),
                             b_hi = std::clamp(std::max(w_lo, w_hi), 0.0, 1.0);
                cuts_b[j].insert(cuts_b[j].end(), {b_lo, b_hi});
                along_b[j].push_back({b_lo, b_hi, same});
                continue;
            }
            const double t = cross(t0 - s0, e) / den, w = cross(t0 - s0, d) / den;
            if (t > -kSlack && t < 1.0 + kSlack && w > -kSlack && w < 1.0 + kSlack) {
                cuts_a[i].push_back(std::clamp(t, 0.0, 1.0));
                cuts_b[j].push_back(std::clamp(w, 0.0, 1.0));
            }
        }
    }
    // Twice the area swept by p's edges where they bound the intersection.
    const auto part = [&](const std::vector<Point2>& p, std::vector<std::vector<double>>& cuts,
                          const std::vector<std::vector<Overlap>>& along,
                          const std::vector<Point2>& q, bool first) {
        double twice = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Point2& s0 = p[i];
            const Vector2 d = p[(i + 1) % p.size()] - s0;
            std::vector<double>& c = cuts[i];
            c.push_back(0.0);
            c.push_back(1.0);
            std::sort(c.begin(), c.end());
            for (std::size_t k = 0; k + 1 < c.size(); ++k) {
                if (!(c[k + 1] > c[k])) {
                    continue;
                }
                const double mid = 0.5 * (c[k] + c[k + 1]);
                bool counts = false, decided = false;
                for (const Overlap& o : along[i]) {
                    if (mid > o.lo && mid < o.hi) {
                        counts = first && o.same_way;
                        decided = true;
                        break;
                    }
                }
                const Point2 x0 = s0 + c[k] * d, x1 = s0 + c[k + 1] * d;
                if (decided ? counts : inside(q, Point2(0.5 * (x0 + x1)))) {
                    twice += x0.x() * x1.y() - x1.x() * x0.y();
                }
            }
        }
        return twice;
    };
    return 0.5 * (part(a, cuts_a, along_a, b, true) + part(b, cuts_b, along_b, a, false));
}

}  // namespace brepscope::analysis::measures::detail
