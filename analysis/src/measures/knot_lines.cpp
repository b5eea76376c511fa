#include "knot_lines.hpp"

#include <span>

#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope::analysis::measures::detail {

namespace {

// Lines of the (u, v) domain across which the surface is only piecewise smooth: a
// B-spline's knot lines (and their copies a period apart). A Gauss rule across one converges
// only algebraically, on either side spectrally, so the triangles are cut along them.
void add_knots(std::span<const double> knots, const Interval& dom, const Tolerance& tol,
               std::vector<double>& out) {
    for (const double k : knots::distinct(knots, tol).values) {
        if (k >= dom.lo && k <= dom.hi) {
            out.push_back(k);
        }
    }
}

void add_surface_knots(const Surface& s, const Tolerance& tol, KnotLines& out) {
    if (const auto* b = std::get_if<BSplineSurface>(&s)) {
        add_knots(b->u_knots(), b->domain().u, tol, out.at[0]);
        add_knots(b->v_knots(), b->domain().v, tol, out.at[1]);
    } else if (const auto* r = std::get_if<SurfaceOfRevolution>(&s)) {
        add_curve_knots(r->swept_curve(), tol, out.at[0]);
    } else if (const auto* e = std::get_if<SurfaceOfExtrusion>(&s)) {
        add_curve_knots(e->swept_curve(), tol, out.at[0]);
    } else if (const auto* o = std::get_if<OffsetSurface>(&s)) {
        add_surface_knots(o->basis_holder().surface, tol, out);
    }
}

// Splits a convex polygon by the line {x[axis] = c} into the parts below and above it.
void split_polygon(const Polygon& poly, int axis, double c, Polygon& below, Polygon& above) {
    below.clear();
    above.clear();
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& p = poly[i];
        const Point2& q = poly[(i + 1) % n];
        const double dp = p[axis] - c, dq = q[axis] - c;
        if (dp <= 0.0) {
            below.push_back(p);
        }
        if (dp >= 0.0) {
            above.push_back(p);
        }
        if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
            const Point2 x = p + (dp / (dp - dq)) * (q - p);
            below.push_back(x);
            above.push_back(x);
        }
    }
}

}  // namespace

void line_crossings(const KnotLines& lines, int axis, double x0, double x1, double margin,
                    std::vector<double>& out) {
    if (!(std::abs(x1 - x0) > 0.0)) {
        return;
    }
    knot_lines_near(lines, axis, std::min(x0, x1), std::max(x0, x1), [&](double line) {
        const double f = (line - x0) / (x1 - x0);
        if (f > margin && f < 1.0 - margin) {
            out.push_back(f);
        }
    });
}

void add_curve_knots(const Curve& c, const Tolerance& tol, std::vector<double>& out) {
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        add_knots(b->knots(), knots::domain(b->knots(), b->degree()), tol, out);
    }
}

KnotLines knot_lines(const Surface& s, const detail::Periods& p, const Tolerance& tol) {
    KnotLines out;
    add_surface_knots(s, tol, out);
    std::sort(out.at[0].begin(), out.at[0].end());
    std::sort(out.at[1].begin(), out.at[1].end());
    out.period[0] = p.u;
    out.period[1] = p.v;
    return out;
}

void cut_along_knots(const Point2& a, const Point2& b, const Point2& c, const KnotLines& lines,
                     const Tolerance& tol, std::vector<std::array<Point2, 3>>& out) {
    std::vector<Polygon> pieces{Polygon{a, b, c}};
    Polygon below, above;
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = std::min({a[axis], b[axis], c[axis]});
        const double hi = std::max({a[axis], b[axis], c[axis]});
        knot_lines_near(lines, axis, lo, hi, [&](double line) {
            if (!(line > lo && line < hi) || tol.same_parameter(line, lo) ||
                tol.same_parameter(line, hi)) {
                return;
            }
            std::vector<Polygon> next;
            next.reserve(pieces.size() + 1);
            for (const Polygon& poly : pieces) {
                split_polygon(poly, axis, line, below, above);
                if (below.size() >= 3) {
                    next.push_back(below);
                }
                if (above.size() >= 3) {
                    next.push_back(above);
                }
            }
            pieces = std::move(next);
        });
    }
    for (const Polygon& poly : pieces) {
        for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
            out.push_back({poly[0], poly[i], poly[i + 1]});
        }
    }
}

}  // namespace brepscope::analysis::measures::detail
