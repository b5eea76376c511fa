#pragma once

// Where a face's boundary polygons in (u, v) cross themselves or each other, and how much
// area the crossings can misplace.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/types.hpp"
#include "internal.hpp"

namespace brepscope::analysis::measures::detail {

// Crossings of a face's boundary chords whose share of the face's (u, v) area is at most
// this fraction change nothing the quadrature's own accuracy target would notice: where two
// boundary curves meet tangentially (a cusp) their chords may cross a round-off apart.
constexpr double kHarmlessCrossingFraction = 1e-10;

// Crossings that a finer sampling leaves with at least this share of the area they could
// misplace are not the sampling's.
constexpr double kPersistentCrossing = 0.9;
// The round-off allowed between the loops' signed areas and the triangles' areas, in units of
// the machine epsilon times the sum of the shoelace terms' magnitudes (both sums are exact up
// to a few rounding errors per term; triangles re-add the same terms in another order).
constexpr double kShoelaceRoundOff = 64.0;

// Chords of a face's boundary polygons in (u, v) that cross another chord, and the area that
// can be misplaced there ((u, v) area times the surface's area element at the crossing: at
// a pole, where (u, v) area is no area, nothing).
struct ChordCrossings {
    std::size_t chords = 0;
    double area = 0.0;
};

double shoelace(const std::vector<Point2>& p, std::size_t from, std::size_t to, const Point2& x);

// The area two simple polygons share, from their boundaries (Green's theorem): each taken
// counter-clockwise, the parts of either boundary inside the other bound the intersection.
// An edge is cut wherever another edge comes within round-off of crossing it: a cut too many
// only splits a part, a cut missed (a crossing at a vertex, read a round-off beyond both of
// its edges) joins an inside part to an outside one. Coordinates are taken from the first
// polygon's first point, so a part read on the wrong side near there weighs little. Every
// pair of edges is tried: it is for the rare loops that cross.
double intersection_area(const std::vector<Point2>& a_in, const std::vector<Point2>& b_in);

// Crossings at a point farther than the parametric tolerance from all four of the chords'
// ends (samples a round-off apart, as a B-spline's nearly repeated knots give, meet their
// neighbours only at such ends). Chord i of a loop runs from its point i to point i + 1. Two
// chords of one loop crossing at x cut it in two, x, p[i + 1], ..., p[j] and the rest: the
// smaller is what changes sides; chords of two loops can misplace the smaller loop. A sweep
// in u over the chords' extents, so n chords cost about n log n.
template <class Jacobian>
ChordCrossings crossing_chords(const std::vector<std::vector<Point2>>& loops,
                               const Jacobian& jacobian, const Tolerance& tol) {
    ChordCrossings out;
    struct Chord {
        std::size_t loop, i;
        Point2 a, b;
    };
    std::vector<Chord> chords;
    std::vector<double> loop_area;
    for (std::size_t l = 0; l < loops.size(); ++l) {
        const std::vector<Point2>& p = loops[l];
        const std::size_t n = p.size();
        double twice = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Point2& a = p[i];
            const Point2& b = p[(i + 1) % n];
            twice += a.x() * b.y() - b.x() * a.y();
            if (!same_uv(a, b, tol)) {
                chords.push_back({l, i, a, b});
            }
        }
        loop_area.push_back(0.5 * twice);
    }
    std::vector<std::size_t> order(chords.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    const auto lo_u = [&](std::size_t i) { return std::min(chords[i].a.x(), chords[i].b.x()); };
    const auto hi_u = [&](std::size_t i) { return std::max(chords[i].a.x(), chords[i].b.x()); };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return lo_u(a) < lo_u(b); });
    const auto orient = [](const Point2& a, const Point2& b, const Point2& c) {
        const Vector2 e = b - a, f = c - a;
        return e.x() * f.y() - e.y() * f.x();
    };
    std::vector<bool> crossed(chords.size(), false);
    struct Between {
        std::size_t loop_a, loop_b;
        Point2 x;
    };
    std::vector<Between> between;  // crossings of two loops, loop_a < loop_b
    for (std::size_t k = 0; k < order.size(); ++k) {
        const Chord& ci = chords[order[k]];
        const Point2 &a = ci.a, &b = ci.b;
        for (std::size_t l = k + 1; l < order.size() && lo_u(order[l]) <= hi_u(order[k]); ++l) {
            const Chord& cj = chords[order[l]];
            const Point2 &c = cj.a, &d = cj.b;
            if (std::max(c.y(), d.y()) < std::min(a.y(), b.y()) ||
                std::max(a.y(), b.y()) < std::min(c.y(), d.y())) {
                continue;
            }
            const double d1 = orient(c, d, a), d2 = orient(c, d, b);
            const double d3 = orient(a, b, c), d4 = orient(a, b, d);
            if (!((d1 < 0.0 && d2 > 0.0) || (d1 > 0.0 && d2 < 0.0)) ||
                !((d3 < 0.0 && d4 > 0.0) || (d3 > 0.0 && d4 < 0.0))) {
                continue;
            }
            const Point2 x = a + (d1 / (d1 - d2)) * (b - a);
            if (same_uv(x, a, tol) || same_uv(x, b, tol) || same_uv(x, c, tol) ||
                same_uv(x, d, tol)) {
                continue;
            }
            crossed[order[k]] = true;
            crossed[order[l]] = true;
            if (ci.loop == cj.loop) {
                const std::size_t i = std::min(ci.i, cj.i), j = std::max(ci.i, cj.i);
                const double part = shoelace(loops[ci.loop], i + 1, j, x);
                out.area +=
                    jacobian(x) * std::min(std::abs(part), std::abs(loop_area[ci.loop] - part));
            } else {
                between.push_back({std::min(ci.loop, cj.loop), std::max(ci.loop, cj.loop), x});
            }
        }
    }
    // Two loops crossing each other: one of them was meant inside the other (a hole in the
    // outer loop) or beside it (two holes), and what their polygons misplace is the smaller
    // loop's part on the wrong side of the other: the smaller of their intersection and the
    // smaller loop less it. (Counting the pieces between consecutive crossings instead fails
    // where loops touch at a shared vertex, a hole tangent to the outer boundary: a crossing
    // at the vertex is not one, and an odd count leaves no pairing.)
    std::stable_sort(between.begin(), between.end(), [](const Between& p, const Between& q) {
        return std::tie(p.loop_a, p.loop_b) < std::tie(q.loop_a, q.loop_b);
    });
    for (std::size_t g = 0; g < between.size();) {
        std::size_t h = g;
        while (h < between.size() && between[h].loop_a == between[g].loop_a &&
               between[h].loop_b == between[g].loop_b) {
            ++h;
        }
        const std::size_t la = between[g].loop_a, lb = between[g].loop_b;
        const double common = intersection_area(loops[la], loops[lb]);
        const double smaller = std::min(std::abs(loop_area[la]), std::abs(loop_area[lb]));
        // Polygons that touch along a stretch (a sample of one on a chord of the other) can
        // defeat the boundary classification; an intersection it cannot have says so, and
        // the whole smaller loop is then what may be misplaced.
        const double slack = 1e-9 * std::max(smaller, 1e-300);
        const bool sound = common > -slack && common < smaller + slack;
        out.area += jacobian(between[g].x) *
                    (sound ? std::max(0.0, std::min(common, smaller - common)) : smaller);
        g = h;
    }
    out.chords = static_cast<std::size_t>(std::count(crossed.begin(), crossed.end(), true));
    return out;
}

}  // namespace brepscope::analysis::measures::detail
