#include "boundary_curve.hpp"

#include <algorithm>
#include <cmath>

#include "knot_lines.hpp"

namespace brepscope::analysis::measures::detail {

using namespace topology;

bool along_iso_line(const Curve& c, double t0, double t1, const Surface& s,
                    const Tolerance& model_tol) {
    if (!std::holds_alternative<CylindricalSurface>(s) &&
        !std::holds_alternative<ConicalSurface>(s) &&
        !std::holds_alternative<SphericalSurface>(s) &&
        !std::holds_alternative<ToroidalSurface>(s)) {
        return false;
    }
    const std::optional<Axis> axis = rotation_axis(s);
    if (!axis) {
        return false;
    }
    const Tolerance tol =
        model_tol.with_linear(kBoundaryInversionLinearFraction * model_tol.linear());
    const Vector3& d = axis->direction;
    // The part of x - origin normal to the axis.
    const auto radial = [&](const Point3& x) {
        const Vector3 r = x - axis->origin;
        return Vector3(r - r.dot(d) * d);
    };
    if (const auto* circle = std::get_if<Circle>(&c)) {
        const Vector3& n = circle->axis();
        const double r = circle->radius();
        // A parallel: centred on the axis, in a plane normal to it.
        if (tol.is_zero(axis->distance(circle->center())) && tol.is_zero(n.cross(d).norm() * r)) {
            return true;
        }
        // A circle in a plane through the axis that does not reach it.
        return tol.is_zero(std::abs(n.dot(d)) * r) &&
               tol.is_zero(std::abs((circle->center() - axis->origin).dot(n))) &&
               axis->distance(circle->center()) > r + tol.linear();
    }
    if (std::holds_alternative<Line>(c)) {
        // Both ends, and so the segment, in one half-plane through the axis.
        const Point3 a = point(c, t0), b = point(c, t1);
        const Vector3 ra = radial(a), rb = radial(b);
        const Vector3 normal = ra.cross(d);
        return !tol.is_zero(ra.norm()) && !tol.is_zero(rb.norm()) && ra.dot(rb) > 0.0 &&
               tol.is_zero(std::abs((b - a).dot(normal)) / normal.norm());
    }
    return false;
}

bool straight_image(const Model& m, const BoundaryPoint& p, UvSource src, const Surface& s) {
    if (src == UvSource::pole || src == UvSource::gap) {
        return true;
    }
    const HalfEdge& he = m.half_edge(p.half_edge);
    if (src == UvSource::pcurve) {
        return std::holds_alternative<PLine>(m.pcurve(he.pcurve));
    }
    const Edge& e = m.edge(he.edge);
    return std::holds_alternative<Plane>(s) && std::holds_alternative<Line>(m.curve(e.curve));
}

std::optional<double> image_reaches(const BoundaryCurve& bc, int axis, double x, double from,
                                    double to, const double* off_at_from) {
    const auto off = [&](double t) {
        Point2 uv;
        Vector2 unused;
        bc.eval(t, &uv, &unused);
        return uv[axis] - x;
    };
    double t0 = from, f0 = off_at_from ? *off_at_from : off(from), t1 = to, f1 = off(to);
    if (!(f0 * f1 < 0.0)) {
        return std::nullopt;
    }
    double at = t1;
    for (int step = 0; step < kBorderBisections && f0 * f1 < 0.0; ++step) {
        at = t1 - f1 * (t1 - t0) / (f1 - f0);
        const double f = off(at);
        if (f * f1 < 0.0) {
            t0 = t1;
            f0 = f1;
        } else {
            f0 *= 0.5;
        }
        t1 = at;
        f1 = f;
        if (!(std::abs(t1 - t0) > kKinkMargin * kKinkMargin)) {
            break;
        }
    }
    return at;
}

double boundary_crossing(const BoundaryCurve& bc, int axis, double tau) {
    const double line = bc.c0[axis] + tau * (bc.c1[axis] - bc.c0[axis]);
    Point2 uv;
    Vector2 unused;
    bc.eval(tau, &uv, &unused);
    const double at = uv[axis] - line;
    const bool toward_start = (at > 0.0) == (bc.c1[axis] > bc.c0[axis]);
    const double end = toward_start ? 0.0 : 1.0;
    return image_reaches(bc, axis, line, tau, end, &at).value_or(end);
}

BoundaryCurve boundary_curve(const Model& m, const DomainLoop& l, std::size_t i,
                             const detail::FaceSurface& s, const Tolerance& tol) {
    const BoundaryPoint& p = l.points[i];
    const BoundaryPoint& q = l.points[(i + 1) % l.points.size()];
    const HalfEdge& he = m.half_edge(p.half_edge);
    BoundaryCurve bc;
    bc.s = &s;
    bc.tol = &tol;
    bc.t0 = p.t;
    // A piece's last segment ends at its half-edge's end parameter: the next point starts
    // the next half-edge (or, closing a loop of one closed edge, is its first sample, the
    // same point a period of the curve back).
    const double ts = m.start_parameter(p.half_edge), te = m.end_parameter(p.half_edge);
    const bool along = q.half_edge == p.half_edge && (q.t - p.t) * (te - ts) > 0.0;
    bc.t1 = along ? q.t : te;
    bc.a = p.uv;
    bc.b = q.uv;
    bc.c0 = bc.a;
    bc.c1 = bc.b;
    if (l.source[i] == UvSource::pcurve) {
        bc.pcurve = &m.pcurve(he.pcurve);
        bc.offset = l.offset[i];
    } else {
        bc.curve = &m.curve(m.edge(he.edge).curve);
    }
    return bc;
}

bool straight_piece(const Model& m, const DomainLoop& l, std::size_t i, const BoundaryCurve& bc,
                    const Surface& surface, const Tolerance& tol) {
    return straight_image(m, l.points[i], l.source[i], surface) ||
           (bc.curve && along_iso_line(*bc.curve, bc.t0, bc.t1, surface, tol));
}

std::vector<double> curve_knot_fractions(const BoundaryCurve& bc, const Tolerance& tol) {
    std::vector<double> knots_at;
    if (bc.curve) {
        add_curve_knots(*bc.curve, tol, knots_at);
    } else if (const auto* pb = std::get_if<PBSpline>(bc.pcurve)) {
        add_curve_knots(pb->curve(), tol, knots_at);
    }
    for (double& t : knots_at) {
        t = (t - bc.t0) / (bc.t1 - bc.t0);
    }
    return knots_at;
}

}  // namespace brepscope::analysis::measures::detail
