#include "brepscope/kernel/surface_projection.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "bspline_nearest.hpp"
#include "nearest_point.hpp"

namespace brepscope {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Grid density of the sampled search: per knot span (B-splines), per full turn (angular
// directions), or across a bounded linear direction.
constexpr int kSamplesPerTurn = 16;
constexpr int kSamplesLinear = 8;

double angle_0_2pi(double y, double x) {
    const double a = std::atan2(y, x);
    return a < 0.0 ? a + kTwoPi : a;
}

SurfaceProjection make(const Surface& s, double u, double v, const Point3& p) {
    const Point3 q = point(s, u, v);
    return {u, v, q, (q - p).norm()};
}

int spans(const std::vector<double>& k) {
    int n = 0;
    for (std::size_t i = 1; i < k.size(); ++i) {
        n += k[i] > k[i - 1] ? 1 : 0;
    }
    return std::max(n, 1);
}

// The unit direction e (orthogonal to the axis direction z) of a half-plane through the axis
// that holds the whole profile curve, when one does: the profile is then a plane curve in
// (e, z) coordinates. Lines, conics and B-splines (by their poles) are recognised.
std::optional<Vector3> meridian_direction(const Curve& c, const Point3& o, const Vector3& z,
                                          const Tolerance& tol) {
    const auto radial = [&](const Vector3& w) { return Vector3(w - w.dot(z) * z); };
    const auto plane_of = [&](const Vector3& w) -> std::optional<Vector3> {
        const Vector3 q = radial(w);
        if (tol.is_zero_vector(q)) {
            return std::nullopt;
        }
        return q.normalized();
    };
    const auto conic = [&](const Frame& f) -> std::optional<Vector3> {
        // The conic's plane contains the axis: its normal is orthogonal to z and its centre
        // lies in the plane through the axis along that normal's orthogonal.
        if (!tol.perpendicular(f.z(), z)) {
            return std::nullopt;
        }
        const Vector3 e = z.cross(f.z()).normalized();
        if (!tol.is_zero((f.origin() - o).dot(f.z()))) {
            return std::nullopt;
        }
        return e;
    };
    if (const auto* line = std::get_if<Line>(&c)) {
        std::optional<Vector3> e = plane_of(line->origin() - o);
        if (!e) {
            e = plane_of(line->direction());
        }
        if (!e || !tol.perpendicular(line->direction(), z.cross(*e))) {
            return std::nullopt;
        }
        return e;
    }
    if (const auto* ci = std::get_if<Circle>(&c)) {
        return conic(ci->frame());
    }
    if (const auto* el = std::get_if<Ellipse>(&c)) {
        return conic(el->frame());
    }
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        std::optional<Vector3> e;
        double far = 0.0;
        for (const Point3& pole : b->poles()) {
            const double r = radial(pole - o).norm();
            if (r > far) {
                far = r;
                e = plane_of(pole - o);
            }
        }
        if (!e) {
            return std::nullopt;
        }
        const Vector3 m = z.cross(*e);
        for (const Point3& pole : b->poles()) {
            if (!tol.is_zero((pole - o).dot(m))) {
                return std::nullopt;
            }
        }
        return e;
    }
    return std::nullopt;
}

// Closed-form unrestricted projections: each returns (u, v) of a global minimum.
struct FreeProjection {
    const Point3& p;
    const Tolerance& tol;

    std::optional<std::pair<double, double>> operator()(const Plane& k) const {
        const Vector3 l = k.frame().to_local(p);
        return std::pair{l.x(), l.y()};
    }
    std::optional<std::pair<double, double>> operator()(const CylindricalSurface& k) const {
        const Vector3 l = k.frame().to_local(p);
        return std::pair{angle_0_2pi(l.y(), l.x()), l.z()};
    }
    std::optional<std::pair<double, double>> operator()(const SphericalSurface& k) const {
        const Vector3 l = k.frame().to_local(p);
        return std::pair{angle_0_2pi(l.y(), l.x()), std::atan2(l.z(), std::hypot(l.x(), l.y()))};
    }
    std::optional<std::pair<double, double>> operator()(const ToroidalSurface& k) const {
        const Vector3 l = k.frame().to_local(p);
        const double rho = std::hypot(l.x(), l.y());
        return std::pair{angle_0_2pi(l.y(), l.x()), angle_0_2pi(l.z(), rho - k.major_radius())};
    }
    std::optional<std::pair<double, double>> operator()(const ConicalSurface& k) const {
        // In the plane through the axis and p the cone is two generator lines,
        // s = R + v tan α (at u = θ) and s = -(R + v tan α) (at u = θ + π).
        const Vector3 l = k.frame().to_local(p);
        const double rho = std::hypot(l.x(), l.y()), z = l.z();
        const double t = std::tan(k.semi_angle()), r = k.radius();
        const double theta = angle_0_2pi(l.y(), l.x());
        const double v1 = (z + t * (rho - r)) / (1.0 + t * t);
        const double v2 = (z - t * (r + rho)) / (1.0 + t * t);
        const double d1 = std::hypot(r + v1 * t - rho, v1 - z);
        const double d2 = std::hypot(-(r + v2 * t) - rho, v2 - z);
        if (d1 <= d2) {
            return std::pair{theta, v1};
        }
        return std::pair{std::fmod(theta + std::numbers::pi, kTwoPi), v2};
    }
    std::optional<std::pair<double, double>> operator()(const SurfaceOfRevolution& k) const {
        // Rotating freely, the distance to the circle swept by C(u) only depends on the
        // meridian coordinates (ρ, h): a 1D problem on the swept curve.
        const Vector3& z = k.axis().direction;
        const Point3& o = k.axis().origin;
        const Vector3 wp = p - o;
        const double hp = wp.dot(z);
        const Vector3 qp = wp - hp * z;
        const Point3 target(qp.norm(), hp, 0.0);
        const Curve& c = k.swept_curve();
        const auto meridian = [&](double u) {
            const CurveDerivatives d = derivatives(c, u);
            const Vector3 w = d.point - o;
            const double h = w.dot(z), h1 = d.d1.dot(z), h2 = d.d2.dot(z);
            const Vector3 q = w - h * z, q1 = d.d1 - h1 * z, q2 = d.d2 - h2 * z;
            const double rho = q.norm();
            double r1 = q1.norm(), r2 = 0.0;
            if (rho > 0.0) {  // off the axis the radius is differentiable
                r1 = q.dot(q1) / rho;
                r2 = (q1.squaredNorm() + q.dot(q2) - r1 * r1) / rho;
            }
            return CurveDerivatives{Point3(rho, h, 0.0), Vector3(r1, h1, 0.0),
                                    Vector3(r2, h2, 0.0)};
        };
        Interval r = range(c);
        int samples = kSamplesPerTurn;
        if (const auto* line = std::get_if<Line>(&c)) {
            // The nearest point's meridian lies within |p - o| + (distance to the curve's
            // origin) of the axis origin, which bounds the line parameter.
            const double reach =
                wp.norm() + (line->origin() - o).norm() + (p - line->origin()).norm();
            const double t0 = line->parameter_of(o);
            const double dt = reach / line->direction().norm();
            r = {t0 - dt, t0 + dt};
            samples = kSamplesLinear;
        } else if (const auto* b = std::get_if<BSplineCurve>(&c)) {
            samples = spans(b->knots()) * (2 * b->degree() + 2);
        }
        detail::Nearest1D n{};
        if (const std::optional<Vector3> e = meridian_direction(c, o, z, tol)) {
            // A profile in one half-plane through the axis is searched as the plane curve it
            // is, its radius signed: folded at the axis (ρ = |q|) a profile that crosses the
            // axis is kinked there, with a false minimum on the mirrored branch. The parallel
            // nearest p is the nearer of the curve's points nearest (±ρ_p, h_p).
            const auto signed_meridian = [&](double u) {
                const CurveDerivatives d = derivatives(c, u);
                const Vector3 w = d.point - o;
                return CurveDerivatives{Point3(w.dot(*e), w.dot(z), 0.0),
                                        Vector3(d.d1.dot(*e), d.d1.dot(z), 0.0),
                                        Vector3(d.d2.dot(*e), d.d2.dot(z), 0.0)};
            };
            n = detail::nearest_on_curve(signed_meridian, target, r, is_periodic(c), samples, tol);
            const detail::Nearest1D mirrored =
                detail::nearest_on_curve(signed_meridian, Point3(-target.x(), target.y(), 0.0), r,
                                         is_periodic(c), samples, tol);
            if (mirrored.dist2 < n.dist2) {
                n = mirrored;
            }
        } else {
            n = detail::nearest_on_curve(meridian, target, r, is_periodic(c), samples, tol);
        }
        const Vector3 w = point(c, n.t) - o;
        const Vector3 q = w - w.dot(z) * z;
        const double v = angle_0_2pi(q.cross(qp).dot(z), q.dot(qp));
        return std::pair{n.t, v};
    }
    std::optional<std::pair<double, double>> operator()(const SurfaceOfExtrusion& k) const {
        // Along the direction the distance is minimised in closed form, leaving the
        // nearest point of the swept curve projected onto the plane orthogonal to d.
        const Vector3 d = k.direction().normalized();
        const Curve& c = k.swept_curve();
        auto flat = [&d](const Vector3& x) { return Vector3(x - x.dot(d) * d); };
        double u = 0.0;
        if (const auto* line = std::get_if<Line>(&c)) {
            const Vector3 dir = flat(line->direction());
            if (dir.squaredNorm() > 0.0) {
                u = flat(p - line->origin()).dot(dir) / dir.squaredNorm();
            }
        } else {
            const auto eval = [&](double t) {
                const CurveDerivatives cd = derivatives(c, t);
                return CurveDerivatives{flat(cd.point), flat(cd.d1), flat(cd.d2)};
            };
            int samples = kSamplesPerTurn;
            if (const auto* b = std::get_if<BSplineCurve>(&c)) {
                samples = spans(b->knots()) * (2 * b->degree() + 2);
            }
            u = detail::nearest_on_curve(eval, flat(p), range(c), is_periodic(c), samples, tol).t;
        }
        const double v = (p - point(c, u)).dot(k.direction()) / k.direction().squaredNorm();
        return std::pair{u, v};
    }
    std::optional<std::pair<double, double>> operator()(const BSplineSurface&) const {
        return std::nullopt;  // no closed form: sampled search
    }
    std::optional<std::pair<double, double>> operator()(const OffsetSurface& k) const {
        // Offsets of the analytic surfaces are analytic surfaces of the same kind, with the
        // same parametrisation up to a shift of the cone's v.
        const Surface& b = basis(k);
        const double d = k.distance();
        if (const auto* pl = std::get_if<Plane>(&b)) {
            const Frame& f = pl->frame();
            return (*this)(Plane(Frame(f.origin() + d * f.z(), f.z(), f.x())));
        }
        if (const auto* cy = std::get_if<CylindricalSurface>(&b); cy && cy->radius() + d > 0.0) {
            return (*this)(CylindricalSurface(cy->frame(), cy->radius() + d));
        }
        if (const auto* sp = std::get_if<SphericalSurface>(&b); sp && sp->radius() + d > 0.0) {
            return (*this)(SphericalSurface(sp->frame(), sp->radius() + d));
        }
        if (const auto* to = std::get_if<ToroidalSurface>(&b); to && to->minor_radius() + d > 0.0) {
            return (*this)(
                ToroidalSurface(to->frame(), to->major_radius(), to->minor_radius() + d));
        }
        if (const auto* co = std::get_if<ConicalSurface>(&b)) {
            // S + d n = o + (R + d/cos α + w tan α) e + w z with w = v − d sin α; placed at
            // its apex (w = w0) so that the radius there is zero.
            const double a = co->semi_angle(), t = std::tan(a);
            const double w0 = -(co->radius() + d / std::cos(a)) / t;
            const Frame& f = co->frame();
            const ConicalSurface apex_cone(Frame(f.origin() + w0 * f.z(), f.z(), f.x()), 0.0, a);
            const auto uv = (*this)(apex_cone);
            return std::pair{uv->first, uv->second + w0 + d * std::sin(a)};
        }
        return std::nullopt;
    }
};

// A parameter of a periodic direction shifted by whole periods into `w`, if possible.
std::optional<double> fit(double t, const Interval& w, double period) {
    if (w.contains(t))
        return t;
    if (period > 0.0) {
        const double shifted = t + period * std::ceil((w.lo - t) / period);
        if (w.contains(shifted))
            return shifted;
    }
    return std::nullopt;
}

SurfaceProjection sampled(const Surface& s, const Point3& p, const SurfaceDomain& d,
                          const Tolerance& tol) {
    if (const auto* b = std::get_if<BSplineSurface>(&s)) {
        const SurfaceDomain nat = b->domain();
        if (nat.u.contains(d.u.lo) && nat.u.contains(d.u.hi) && nat.v.contains(d.v.lo) &&
            nat.v.contains(d.v.hi)) {
            const detail::Nearest2D n = detail::nearest_on_bspline(*b, p, d, tol);
            return {n.u, n.v, n.point, std::sqrt(n.dist2)};
        }
    }
    const bool pu = is_u_periodic(s) && tol.same_parameter(d.u.length(), u_period(s));
    const bool pv = is_v_periodic(s) && tol.same_parameter(d.v.length(), v_period(s));
    int nu = kSamplesLinear, nv = kSamplesLinear;
    if (const auto* b = std::get_if<BSplineSurface>(&s)) {
        const SurfaceDomain nat = b->domain();
        const double fu = d.u.length() / nat.u.length(), fv = d.v.length() / nat.v.length();
        nu = static_cast<int>(std::ceil(spans(b->u_knots()) * (b->u_degree() + 1) * fu));
        nv = static_cast<int>(std::ceil(spans(b->v_knots()) * (b->v_degree() + 1) * fv));
    } else {
        if (is_u_periodic(s))
            nu = static_cast<int>(std::ceil(kSamplesPerTurn * d.u.length() / u_period(s)));
        if (is_v_periodic(s))
            nv = static_cast<int>(std::ceil(kSamplesPerTurn * d.v.length() / v_period(s)));
    }
    const auto eval = [&s](double u, double v) { return derivatives(s, u, v); };
    const detail::Nearest2D n = detail::nearest_on_surface(eval, p, d.u, d.v, pu, pv, nu, nv, tol);
    return {n.u, n.v, n.point, std::sqrt(n.dist2)};
}

}  // namespace

SurfaceProjection project(const Surface& s, const Point3& p, const Tolerance& tol,
                          std::optional<SurfaceDomain> domain_opt) {
    const SurfaceDomain nat = domain(s);
    const SurfaceDomain d = domain_opt.value_or(nat);
    const auto free = std::visit(FreeProjection{p, tol}, s);
    if (!free) {
        if (!d.u.is_bounded() || !d.v.is_bounded()) {
            throw GeometryError(GeometryErrorKind::invalid_parameter,
                                "projection onto an unbounded surface domain");
        }
        return sampled(s, p, d, tol);
    }
    const auto [u, v] = *free;
    const auto fu = fit(u, d.u, u_period(s));
    const auto fv = fit(v, d.v, v_period(s));
    if (fu && fv) {
        return make(s, *fu, *fv, p);
    }
    if (d.u.is_bounded() && d.v.is_bounded()) {
        return sampled(s, p, d, tol);
    }
    // A restricted but unbounded window: the clamped free minimum (exact where u and v
    // separate, as on planes and cylinders).
    return make(s, fu.value_or(d.u.clamp(u)), fv.value_or(d.v.clamp(v)), p);
}

namespace {

// Newton from (u, v) on a B-spline surface or a surface of revolution evaluated by `eval`;
// nullopt when its local minimum is farther than max_distance.
template <class S, class Eval>
std::optional<NearFoot> local_near_foot(const S& b, const Eval& eval, const Point3& p, double u,
                                        double v, const Tolerance& tol, double max_distance) {
    const SurfaceDomain d = b.domain();
    const bool pu = b.is_u_periodic(), pv = b.is_v_periodic();
    detail::Nearest2D local{u, v, Point3::Zero(), std::numeric_limits<double>::infinity()};
    detail::refine_2d(eval, p, pu ? d.u.wrap(u) : u, pv ? d.v.wrap(v) : v, d.u, d.v, pu, pv, tol,
                      local);
    // Near the surface: no other point can be nearer by more than max_distance.
    if (!(std::sqrt(local.dist2) <= max_distance)) {
        return std::nullopt;
    }
    return NearFoot{{pu ? d.u.wrap(local.u) : local.u, pv ? d.v.wrap(local.v) : local.v,
                     local.point, std::sqrt(local.dist2)},
                    local.derivatives};
}

NearFoot global_foot(const Surface& s, const Point3& p, const Tolerance& tol) {
    const SurfaceProjection g = project(s, p, tol);
    return {g, derivatives(s, g.u, g.v)};
}

// Newton from the guess on the kinds whose global search is costly: a B-spline's (over its
// spans) and a swept profile's (along the whole profile curve). Nullopt for the others, or
// where Newton's foot is farther than max_distance.
std::optional<NearFoot> newton_foot(const Surface& s, const Point3& p, double u, double v,
                                    const Tolerance& tol, double max_distance) {
    if (const auto* b = std::get_if<BSplineSurface>(&s)) {
        const auto eval = [b](double x, double y) { return b->derivatives(x, y); };
        return local_near_foot(*b, eval, p, u, v, tol, max_distance);
    }
    if (const auto* r = std::get_if<SurfaceOfRevolution>(&s)) {
        const auto eval = [r](double x, double y) { return r->derivatives(x, y); };
        return local_near_foot(*r, eval, p, u, v, tol, max_distance);
    }
    return std::nullopt;
}

}  // namespace

NearFoot near_foot(const Surface& s, const Point3& p, double u, double v, const Tolerance& tol,
                   double max_distance) {
    if (auto f = newton_foot(s, p, u, v, tol, max_distance)) {
        return *f;
    }
    return global_foot(s, p, tol);
}

NearFoot near_foot(const BSplinePatches& patches, const Point3& p, double u, double v,
                   const Tolerance& tol, double max_distance) {
    const auto eval = [&patches](double x, double y) { return patches.derivatives(x, y); };
    if (auto f = local_near_foot(patches.surface(), eval, p, u, v, tol, max_distance)) {
        return *f;
    }
    // Far from the surface (a boundary point off its face, rare): the global search, on a
    // copy of the surface as project() takes it.
    return global_foot(Surface(patches.surface()), p, tol);
}

SurfaceProjection project_near(const Surface& s, const Point3& p, double u, double v,
                               const Tolerance& tol, double max_distance) {
    if (auto f = newton_foot(s, p, u, v, tol, max_distance)) {
        return f->projection;
    }
    return project(s, p, tol);
}

}  // namespace brepscope
