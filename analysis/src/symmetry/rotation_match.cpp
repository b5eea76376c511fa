#include "rotation_match.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "brepscope/kernel/same_geometry.hpp"

namespace brepscope::analysis {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vector3 radial(const Axis& axis, const Point3& p) {
    const Vector3 d = p - axis.origin;
    return d - d.dot(axis.direction) * axis.direction;
}

double height(const Axis& axis, const Point3& p) {
    return (p - axis.origin).dot(axis.direction);
}

bool on_axis(const Axis& axis, const Point3& p, const Tolerance& tol) {
    return tol.is_zero(radial(axis, p).norm());
}

bool axis_line_is(const Axis& axis, const Point3& o, const Vector3& d, const Tolerance& tol) {
    return tol.parallel(axis.direction, d) && on_axis(axis, o, tol);
}

// Samples along a B-spline's iso-curves (and along a curve) when telling whether they are
// circles about the axis: more than a cubic's pieces could pass through on one circle by
// chance.
constexpr int kParallelSamples = 16;
constexpr int kParallelLines = 5;

// Whether the points lie on one circle about the axis (one height, one radius, not on the
// axis): a parallel.
bool on_one_parallel(const std::vector<Point3>& pts, const Axis& axis, const Tolerance& tol) {
    const double h = height(axis, pts.front()), r = radial(axis, pts.front()).norm();
    if (tol.is_zero(r)) {
        return false;
    }
    return std::all_of(pts.begin(), pts.end(), [&](const Point3& p) {
        return tol.same_length(height(axis, p), h) && tol.same_length(radial(axis, p).norm(), r);
    });
}

// A B-spline written for a surface of revolution about the axis (exporters write
// cylinders, cones and revolved profiles so): every iso-curve of one direction is a
// parallel, or lies on the axis (a pole row).
bool bspline_revolves(const BSplineSurface& s, const Axis& axis, const Tolerance& tol) {
    const SurfaceDomain d = s.domain();
    for (int dir = 0; dir < 2; ++dir) {
        const Interval along = dir == 0 ? d.u : d.v, across = dir == 0 ? d.v : d.u;
        bool all = true;
        int parallels = 0;
        for (int i = 0; i <= kParallelLines && all; ++i) {
            const double c = across.lo + across.length() * i / kParallelLines;
            std::vector<Point3> pts;
            for (int k = 0; k <= kParallelSamples; ++k) {
                const double t = along.lo + along.length() * k / kParallelSamples;
                pts.push_back(dir == 0 ? s.point(t, c) : s.point(c, t));
            }
            const bool pole = std::all_of(pts.begin(), pts.end(),
                                          [&](const Point3& p) { return on_axis(axis, p, tol); });
            if (on_one_parallel(pts, axis, tol)) {
                ++parallels;
            } else if (!pole) {
                all = false;
            }
        }
        if (all && parallels > 0) {
            return true;
        }
    }
    return false;
}

Point3 foot_on_line(const Point3& p, const Point3& o, const Vector3& d) {
    const Vector3 u = d.normalized();
    return o + (p - o).dot(u) * u;
}

// Rotation-equivariant points of a surface or curve: if R maps a onto b, R maps the k-th
// feature of a to the k-th feature of b (for features with a sign ambiguity, to the k-th
// or to its "alternate").
struct Feature {
    Point3 p;
    Point3 alternate;
};

void add(std::vector<Feature>& out, const Point3& p) {
    out.push_back({p, p});
}
void add_pm(std::vector<Feature>& out, const Point3& base, const Vector3& d) {
    out.push_back({base + d, base - d});
}

void curve_features(const Curve& c, const Axis& axis, std::vector<Feature>& out);

struct CurveFeatures {
    const Axis& axis;
    std::vector<Feature>& out;
    void operator()(const Line& l) const {
        const Point3 f = foot_on_line(axis.origin, l.origin(), l.direction());
        add(out, f);
        add_pm(out, f, l.direction().normalized());
    }
    template <class Conic>
    void conic(const Conic& k) const {
        add(out, k.frame().origin());
        add_pm(out, k.frame().origin(), k.frame().z());
        add_pm(out, k.frame().origin(), k.frame().x());
    }
    void operator()(const Circle& k) const {
        add(out, k.center());
        add_pm(out, k.center(), k.axis());
    }
    void operator()(const Ellipse& k) const { conic(k); }
    void operator()(const Parabola& k) const { conic(k); }
    void operator()(const Hyperbola& k) const { conic(k); }
    void operator()(const BSplineCurve& b) const {
        // Reversed copies match too, so pair each pole with its mirror index.
        const auto& p = b.poles();
        for (std::size_t i = 0; i < p.size(); ++i)
            out.push_back({p[i], p[p.size() - 1 - i]});
    }
};

void curve_features(const Curve& c, const Axis& axis, std::vector<Feature>& out) {
    std::visit(CurveFeatures{axis, out}, c);
}

void surface_features(const Surface& s, const Axis& axis, std::vector<Feature>& out);

struct SurfaceFeatures {
    const Axis& axis;
    std::vector<Feature>& out;
    void operator()(const Plane& k) const {
        // The foot of the perpendicular from the axis origin, which the rotation fixes; the
        // normal either way, since a reversed plane is the same point set.
        const Point3 f = axis.origin - k.signed_distance(axis.origin) * k.normal();
        add(out, f);
        add_pm(out, f, k.normal());
    }
    void operator()(const CylindricalSurface& k) const {
        const Point3 f = foot_on_line(axis.origin, k.axis().origin, k.axis().direction);
        add(out, f);
        add_pm(out, f, k.axis().direction);
    }
    void operator()(const ConicalSurface& k) const {
        add(out, k.apex());
        add(out, k.apex() + k.axis().direction);
    }
    void operator()(const SphericalSurface& k) const { add(out, k.center()); }
    void operator()(const ToroidalSurface& k) const {
        add(out, k.frame().origin());
        add_pm(out, k.frame().origin(), k.axis().direction);
    }
    void operator()(const BSplineSurface& k) const {
        for (const Point3& p : k.poles())
            add(out, p);
    }
    void operator()(const SurfaceOfRevolution& k) const {
        const Point3 f = foot_on_line(axis.origin, k.axis().origin, k.axis().direction);
        add(out, f);
        add_pm(out, f, k.axis().direction);
        curve_features(k.swept_curve(), axis, out);
    }
    void operator()(const SurfaceOfExtrusion& k) const {
        curve_features(k.swept_curve(), axis, out);
        add_pm(out, axis.origin, k.direction().normalized());
    }
    void operator()(const OffsetSurface& k) const { surface_features(basis(k), axis, out); }
};

void surface_features(const Surface& s, const Axis& axis, std::vector<Feature>& out) {
    std::visit(SurfaceFeatures{axis, out}, s);
}

// The angle about the axis taking p to q, if they are off the axis, at the same height and
// the same distance from it.
std::optional<double> angle_taking(const Axis& axis, const Point3& p, const Point3& q,
                                   const Tolerance& tol) {
    const Vector3 rp = radial(axis, p), rq = radial(axis, q);
    if (tol.is_zero(rp.norm()) || !tol.same_length(rp.norm(), rq.norm()) ||
        !tol.same_length(height(axis, p), height(axis, q))) {
        return std::nullopt;
    }
    double a = std::atan2(rp.cross(rq).dot(axis.direction), rp.dot(rq));
    if (a < 0.0)
        a += kTwoPi;
    return a;
}

template <class Geometry, class Features, class Same>
RotationMatch match(const Geometry& a, const Geometry& b, const Axis& axis, const Tolerance& tol,
                    Features features, Same same) {
    RotationMatch m;
    if (a.index() != b.index()) {
        return m;
    }
    std::vector<Feature> fa, fb;
    features(a, axis, fa);
    features(b, axis, fb);
    if (fa.size() != fb.size()) {
        return m;
    }
    // The first feature of `a` off the axis fixes the candidate angles.
    for (std::size_t k = 0; k < fa.size(); ++k) {
        if (on_axis(axis, fa[k].p, tol))
            continue;
        std::vector<double> candidates;
        for (const Point3& target : {fb[k].p, fb[k].alternate}) {
            if (auto ang = angle_taking(axis, fa[k].p, target, tol))
                candidates.push_back(*ang);
        }
        // Mirror-paired features (reversed B-splines) take the k-th feature to the mirror one.
        if (!tol.same_point(fa[k].p, fa[k].alternate)) {
            if (auto ang = angle_taking(axis, fa[k].alternate, fb[k].p, tol))
                candidates.push_back(*ang);
        }
        std::sort(candidates.begin(), candidates.end());
        for (double c : candidates) {
            const bool fresh = std::none_of(m.angles.begin(), m.angles.end(),
                                            [&](double x) { return tol.same_angle_mod_2pi(x, c); });
            if (fresh && same(a, b, c))
                m.angles.push_back(c);
        }
        return m;
    }
    // Every feature is on the axis: only an axisymmetric pair can match, at any angle.
    m.any_angle = same(a, b, 0.0);
    return m;
}

}  // namespace

Transform rotation_about(const Axis& axis, double angle) {
    Transform t = Transform::Identity();
    t.translate(axis.origin);
    t.rotate(Eigen::AngleAxisd(angle, axis.direction.normalized()));
    t.translate(-axis.origin);
    return t;
}

bool rotates_onto(const Surface& a, const Surface& b, const Axis& axis, double angle,
                  const Tolerance& tol, Orientation orientation) {
    return same_surface(transformed(a, rotation_about(axis, angle)), b, tol, orientation);
}

bool rotates_onto(const Curve& a, const Curve& b, const Axis& axis, double angle,
                  const Tolerance& tol) {
    return same_curve(transformed(a, rotation_about(axis, angle)), b, tol);
}

RotationMatch rotations_between(const Surface& a, const Surface& b, const Axis& axis,
                                const Tolerance& tol, Orientation orientation) {
    RotationMatch m = match(a, b, axis, tol, surface_features,
                            [&](const Surface& x, const Surface& y, double ang) {
                                return rotates_onto(x, y, axis, ang, tol, orientation);
                            });
    if (m.any_angle) {
        m.any_angle = is_axisymmetric(a, axis, tol);
    }
    return m;
}

RotationMatch rotations_between(const Curve& a, const Curve& b, const Axis& axis,
                                const Tolerance& tol) {
    RotationMatch m =
        match(a, b, axis, tol, curve_features, [&](const Curve& x, const Curve& y, double ang) {
            return rotates_onto(x, y, axis, ang, tol);
        });
    if (m.any_angle) {
        m.any_angle = is_axisymmetric(a, axis, tol);
    }
    return m;
}

namespace {
struct SurfaceAxisymmetric {
    const Axis& axis;
    const Tolerance& tol;
    bool operator()(const Plane& k) const { return tol.parallel(k.normal(), axis.direction); }
    bool operator()(const CylindricalSurface& k) const {
        return axis_line_is(axis, k.axis().origin, k.axis().direction, tol);
    }
    bool operator()(const ConicalSurface& k) const {
        return axis_line_is(axis, k.axis().origin, k.axis().direction, tol);
    }
    bool operator()(const SphericalSurface& k) const { return on_axis(axis, k.center(), tol); }
    bool operator()(const ToroidalSurface& k) const {
        return axis_line_is(axis, k.axis().origin, k.axis().direction, tol);
    }
    bool operator()(const SurfaceOfRevolution& k) const {
        return axis_line_is(axis, k.axis().origin, k.axis().direction, tol);
    }
    bool operator()(const OffsetSurface& k) const { return is_axisymmetric(basis(k), axis, tol); }
    bool operator()(const BSplineSurface& k) const { return bspline_revolves(k, axis, tol); }
    bool operator()(const SurfaceOfExtrusion& k) const {
        // Only a circle about the axis extruded along it.
        return tol.parallel(k.direction(), axis.direction) &&
               is_axisymmetric(k.swept_curve(), axis, tol);
    }
};
}  // namespace

bool is_axisymmetric(const Surface& s, const Axis& axis, const Tolerance& tol) {
    return std::visit(SurfaceAxisymmetric{axis, tol}, s);
}

bool is_axisymmetric(const Curve& c, const Axis& axis, const Tolerance& tol) {
    if (const auto* line = std::get_if<Line>(&c)) {
        return axis_line_is(axis, line->origin(), line->direction(), tol);
    }
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        // A circle or arc about the axis written as a NURBS.
        std::vector<Point3> pts;
        const Interval r = b->range();
        for (int k = 0; k <= kParallelSamples; ++k) {
            pts.push_back(b->point(r.lo + r.length() * k / kParallelSamples));
        }
        return on_one_parallel(pts, axis, tol);
    }
    const auto* circle = std::get_if<Circle>(&c);
    return circle && on_axis(axis, circle->center(), tol) &&
           tol.parallel(circle->axis(), axis.direction);
}

}  // namespace brepscope::analysis
