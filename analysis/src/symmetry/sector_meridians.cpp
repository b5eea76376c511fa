// What a half-plane through the axis cuts from each surface the cut handles (its meridian,
// in closed form), and where it crosses an edge.

#include <algorithm>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "brepscope/analysis/sector.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"

#include "rotation_match.hpp"
#include "sector_internal.hpp"

namespace brepscope::analysis {

using topology::EdgeId;
using topology::FaceId;
using topology::Model;

namespace sector {

namespace {

Meridian line_meridian(const Point3& origin, const Vector3& dir, std::optional<double> axis_lo) {
    Meridian m;
    m.curve = Line(origin, dir);
    m.origin = origin;
    m.x = dir;
    m.axis_lo = axis_lo;
    return m;
}

Meridian circle_meridian(const Point3& centre, double radius, const HalfPlane& h, bool periodic) {
    Meridian m;
    m.curve = Circle(Frame(centre, h.er.cross(h.d), h.er), radius);
    m.circular = true;
    m.periodic = periodic;
    m.origin = centre;
    m.x = h.er;
    m.y = h.d;
    if (!periodic) {
        m.axis_lo = -0.5 * std::numbers::pi;
        m.axis_hi = 0.5 * std::numbers::pi;
    }
    return m;
}

// The angle of the half-plane through the axis a surface of revolution's profile lies in;
// nullopt when it lies in none (a profile that winds round the axis has no planar meridian).
std::optional<double> profile_angle(const SurfaceOfRevolution& s, const AxisFrame& frame,
                                    const Tolerance& tol) {
    Interval r = range(s.swept_curve());
    if (!r.is_bounded())
        r = {-1.0, 1.0};  // a line: two points tell its half-plane
    constexpr int kProfileSamples = 16;
    std::vector<Point3> pts;
    for (int i = 0; i <= kProfileSamples; ++i)
        pts.push_back(point(s.swept_curve(), r.lo + (r.hi - r.lo) * i / kProfileSamples));
    return common_angle(pts, frame, tol);
}

Meridian profile_meridian(const SurfaceOfRevolution& s, const AxisFrame& frame, const HalfPlane& h,
                          const Tolerance& tol, const std::string& face) {
    const auto angle = profile_angle(s, frame, tol);
    if (!angle)
        refuse("the profile of " + face + " does not lie in a half-plane through the axis");
    Meridian m;
    m.curve = transformed(s.swept_curve(), rotation_about(frame.axis, h.angle - *angle));
    m.profile = true;
    m.tol = tol;
    m.periodic = is_periodic(m.curve);  // a circle turned about the axis: a torus
    const Interval r = range(m.curve);
    if (r.is_bounded() && !m.periodic) {
        if (tol.is_zero(frame.radius(point(m.curve, r.lo))))
            m.axis_lo = r.lo;
        if (tol.is_zero(frame.radius(point(m.curve, r.hi))))
            m.axis_hi = r.hi;
    }
    return m;
}

}  // namespace

// The polar angle all the points share, those on the axis passed over (nullopt when they do
// not share one, or all are on the axis): the half-plane through the axis they lie in.
std::optional<double> common_angle(std::span<const Point3> points, const AxisFrame& frame,
                                   const Tolerance& tol) {
    std::optional<double> angle;
    for (const Point3& p : points) {
        const double rad = frame.radius(p);
        if (tol.is_zero(rad))
            continue;
        const double a = frame.polar_angle(p);
        if (!angle)
            angle = a;
        else if (!angle_tolerance_at(tol, rad).same_angle_mod_2pi(a, *angle))
            return std::nullopt;
    }
    return angle;
}

// `hint`: a point of the face on the half-plane (it tells a cone's nappe).
Meridian meridian_of(const Surface& s, const AxisFrame& frame, const HalfPlane& h,
                     const Point3& hint, const Tolerance& tol, const std::string& face) {
    if (const auto* rev = std::get_if<SurfaceOfRevolution>(&s))
        return profile_meridian(*rev, frame, h, tol, face);
    const Point3 foot_origin = h.origin;
    auto foot = [&](const Point3& p) { return foot_origin + h.d * (p - foot_origin).dot(h.d); };
    if (const auto* pl = std::get_if<Plane>(&s))
        return line_meridian(foot(pl->origin()), h.er, 0.0);
    if (const auto* cy = std::get_if<CylindricalSurface>(&s))
        return line_meridian(h.origin + cy->radius() * h.er, h.d, std::nullopt);
    if (const auto* co = std::get_if<ConicalSurface>(&s)) {
        const Point3 apex = co->apex();
        const Vector3 g = hint - apex;
        if (tol.is_zero(g.norm()))
            refuse("the half-plane at " + std::to_string(h.angle) + " rad meets the apex of " +
                   face);
        return line_meridian(apex, g.normalized(), 0.0);
    }
    if (const auto* sp = std::get_if<SphericalSurface>(&s))
        return circle_meridian(sp->center(), sp->radius(), h, false);
    if (const auto* to = std::get_if<ToroidalSurface>(&s)) {
        if (!(to->major_radius() > to->minor_radius()))
            refuse("the cut does not handle a spindle torus (" + face + ")");
        return circle_meridian(foot(to->frame().origin()) + to->major_radius() * h.er,
                               to->minor_radius(), h, true);
    }
    refuse("the half-plane crosses " + face + ", whose surface has no closed-form meridian");
}

// Where an edge crosses a half-plane (curve parameters strictly inside its range).
std::vector<double> edge_crossings(const Model& m, EdgeId e, const HalfPlane& h,
                                   const Tolerance& tol, const std::vector<FaceId>& faces) {
    const topology::Edge& ed = m.edge(e);
    if (ed.degenerate || !ed.curve.valid())
        return {};
    const Curve& c = m.curve(ed.curve);
    const double lo = ed.range.lo, hi = ed.range.hi;
    std::vector<double> out;
    const auto side = [&](double t) { return h.side(point(c, t)); };
    for (const double t : sign_changes(side, lo, hi, tol, [](double, double) { return true; })) {
        const Point3 p = point(c, t);
        if (!(h.reach(p) > tol.linear()))
            continue;  // the other half of the plane
        const double near_end = std::min((p - point(c, lo)).norm(), (p - point(c, hi)).norm());
        if (tol.is_zero(near_end))
            refuse("the half-plane at " + std::to_string(h.angle) + " rad passes through a vertex",
                   faces);
        out.push_back(t);
    }
    return out;
}

}  // namespace sector

using namespace sector;

bool cuttable_surface(const Surface& s, const Axis& axis, const Tolerance& tol) {
    if (const auto* rev = std::get_if<SurfaceOfRevolution>(&s))
        return is_axisymmetric(s, axis, tol) &&
               profile_angle(*rev, AxisFrame::about(axis), tol).has_value();
    const bool kind =
        std::holds_alternative<Plane>(s) || std::holds_alternative<CylindricalSurface>(s) ||
        std::holds_alternative<ConicalSurface>(s) || std::holds_alternative<SphericalSurface>(s) ||
        std::holds_alternative<ToroidalSurface>(s);
    return kind && is_axisymmetric(s, axis, tol);
}

}  // namespace brepscope::analysis
