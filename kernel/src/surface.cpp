#include "brepscope/kernel/surface.hpp"

namespace brepscope {

Point3 point(const Surface& s, double u, double v) {
    return std::visit([u, v](const auto& k) { return k.point(u, v); }, s);
}

SurfaceDerivatives derivatives(const Surface& s, double u, double v) {
    return std::visit([u, v](const auto& k) { return k.derivatives(u, v); }, s);
}

SurfaceDerivatives first_derivatives(const Surface& s, double u, double v) {
    if (const auto* b = std::get_if<BSplineSurface>(&s))
        return b->first_derivatives(u, v);
    return derivatives(s, u, v);
}

std::optional<Vector3> unit_normal(const Surface& s, double u, double v, const Tolerance& tol) {
    return std::visit([&](const auto& k) { return k.unit_normal(u, v, tol); }, s);
}

SurfaceDomain domain(const Surface& s) {
    return std::visit([](const auto& k) { return k.domain(); }, s);
}

bool is_u_periodic(const Surface& s) {
    return std::visit([](const auto& k) { return k.is_u_periodic(); }, s);
}

bool is_v_periodic(const Surface& s) {
    return std::visit([](const auto& k) { return k.is_v_periodic(); }, s);
}

namespace {

// Points compared along the two boundary iso-lines: a B-spline's rows either coincide or
// differ by far more than the tolerance, so a handful of samples decides.
constexpr int kClosureSamples = 9;

bool closes(const Surface& s, int dir, const Tolerance& tol) {
    if (dir == 0 ? is_u_periodic(s) : is_v_periodic(s)) {
        return false;
    }
    const SurfaceDomain d = domain(s);
    const Interval& a = dir == 0 ? d.u : d.v;
    // Along an unbounded other direction (an extrusion's) the ends are compared over a
    // unit stretch of it: a surface that closes there closes everywhere along a straight
    // generator.
    const Interval b =
        (dir == 0 ? d.v : d.u).is_bounded() ? (dir == 0 ? d.v : d.u) : Interval{-1.0, 1.0};
    if (!a.is_bounded() || !(a.length() > 0.0)) {
        return false;
    }
    // A surface that closes goes round: half way along it is away from its ends (a sliver
    // face's extruded segment shorter than the tolerance has ends that meet, and no closure).
    {
        const double mid = 0.5 * (a.lo + a.hi), t = 0.5 * (b.lo + b.hi);
        const Point3 p = dir == 0 ? point(s, a.lo, t) : point(s, t, a.lo);
        const Point3 q = dir == 0 ? point(s, mid, t) : point(s, t, mid);
        if (tol.same_point(p, q)) {
            return false;
        }
    }
    for (int i = 0; i < kClosureSamples; ++i) {
        const double t = b.lo + b.length() * i / (kClosureSamples - 1);
        const Point3 p = dir == 0 ? point(s, a.lo, t) : point(s, t, a.lo);
        const Point3 q = dir == 0 ? point(s, a.hi, t) : point(s, t, a.hi);
        if (!tol.same_point(p, q)) {
            return false;
        }
    }
    return true;
}

}  // namespace

bool closes_in_u(const Surface& s, const Tolerance& tol) {
    return closes(s, 0, tol);
}

bool closes_in_v(const Surface& s, const Tolerance& tol) {
    return closes(s, 1, tol);
}

double u_period(const Surface& s) {
    return std::visit([](const auto& k) { return k.u_period(); }, s);
}

double v_period(const Surface& s) {
    return std::visit([](const auto& k) { return k.v_period(); }, s);
}

Singularities singularities(const Surface& s, const Tolerance& tol) {
    return std::visit([&tol](const auto& k) { return k.singularities(tol); }, s);
}

Surface transformed(const Surface& s, const Transform& t) {
    return std::visit([&t](const auto& k) -> Surface { return k.transformed(t); }, s);
}

namespace {
struct SurfaceKindName {
    std::string_view operator()(const Plane&) const { return "plane"; }
    std::string_view operator()(const CylindricalSurface&) const { return "cylinder"; }
    std::string_view operator()(const ConicalSurface&) const { return "cone"; }
    std::string_view operator()(const SphericalSurface&) const { return "sphere"; }
    std::string_view operator()(const ToroidalSurface&) const { return "torus"; }
    std::string_view operator()(const BSplineSurface&) const { return "bspline"; }
    std::string_view operator()(const SurfaceOfRevolution&) const { return "revolution"; }
    std::string_view operator()(const SurfaceOfExtrusion&) const { return "extrusion"; }
    std::string_view operator()(const OffsetSurface&) const { return "offset"; }
};

struct RotationAxis {
    std::optional<Axis> operator()(const CylindricalSurface& k) const { return k.axis(); }
    std::optional<Axis> operator()(const ConicalSurface& k) const { return k.axis(); }
    std::optional<Axis> operator()(const SphericalSurface& k) const { return k.axis(); }
    std::optional<Axis> operator()(const ToroidalSurface& k) const { return k.axis(); }
    std::optional<Axis> operator()(const SurfaceOfRevolution& k) const { return k.axis(); }
    // Offsetting along the normal keeps a surface of revolution one about the same axis.
    std::optional<Axis> operator()(const OffsetSurface& k) const { return rotation_axis(basis(k)); }
    template <class Other>
    std::optional<Axis> operator()(const Other&) const {
        return std::nullopt;
    }
};
}  // namespace

std::string_view kind_name(const Surface& s) {
    return std::visit(SurfaceKindName{}, s);
}

std::optional<Axis> rotation_axis(const Surface& s) {
    return std::visit(RotationAxis{}, s);
}

}  // namespace brepscope
