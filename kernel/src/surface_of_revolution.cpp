#include "brepscope/kernel/surface_of_revolution.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"
#include "surface_normal.hpp"

namespace brepscope {

SurfaceOfRevolution::SurfaceOfRevolution(Curve swept_curve, const Axis& axis)
    : curve_(std::move(swept_curve)), axis_(Axis::make(axis.origin, axis.direction)) {}

SurfaceOfRevolution SurfaceOfRevolution::with_unit_axis(Curve swept_curve, const Axis& axis,
                                                        const Tolerance& tol) {
    if (!axis.origin.allFinite() || !axis.direction.allFinite() ||
        !(std::abs(axis.direction.norm() - 1.0) <= tol.angular())) {
        throw GeometryError(GeometryErrorKind::degenerate_frame,
                            "revolution axis is not a finite unit direction");
    }
    SurfaceOfRevolution s(std::move(swept_curve), axis);
    s.axis_ = axis;
    return s;
}

Point3 SurfaceOfRevolution::point(double u, double v) const {
    const Vector3& z = axis_.direction;
    const Vector3 w = brepscope::point(curve_, u) - axis_.origin;
    const double h = w.dot(z);
    const Vector3 q = w - h * z;
    return axis_.origin + h * z + std::cos(v) * q + std::sin(v) * z.cross(q);
}

SurfaceDerivatives SurfaceOfRevolution::derivatives(double u, double v) const {
    const Vector3& z = axis_.direction;
    const CurveDerivatives c = brepscope::derivatives(curve_, u);
    const double cv = std::cos(v), sv = std::sin(v);
    // Split each curve derivative into its axial part (unchanged by the rotation) and its
    // radial part (rotated by v).
    auto rotate = [&](const Vector3& w) {
        const double h = w.dot(z);
        const Vector3 q = w - h * z;
        return Vector3(h * z + cv * q + sv * z.cross(q));
    };
    auto rotate_dv = [&](const Vector3& w) {
        const Vector3 q = w - w.dot(z) * z;
        return Vector3(-sv * q + cv * z.cross(q));
    };
    auto rotate_dvv = [&](const Vector3& w) {
        const Vector3 q = w - w.dot(z) * z;
        return Vector3(-cv * q - sv * z.cross(q));
    };
    const Vector3 w0 = c.point - axis_.origin;
    return {axis_.origin + rotate(w0), rotate(c.d1),  rotate_dv(w0), rotate(c.d2),
            rotate_dv(c.d1),           rotate_dvv(w0)};
}

std::optional<Vector3> SurfaceOfRevolution::unit_normal(double u, double v,
                                                        const Tolerance& tol) const {
    return detail::normal_from_derivatives(derivatives(u, v), u, v, domain(), tol,
                                           [&] { return singularities(tol); });
}

Singularities SurfaceOfRevolution::singularities(const Tolerance& tol) const {
    Singularities out;
    const Interval r = brepscope::range(curve_);
    if (brepscope::is_periodic(curve_) || !r.is_bounded()) {
        return out;
    }
    for (double u : {r.lo, r.hi}) {
        const Point3 p = brepscope::point(curve_, u);
        if (tol.is_zero(axis_.distance(p))) {
            out.push_back({Singularity::Iso::u_constant, u, p});
        }
    }
    return out;
}

SurfaceOfRevolution SurfaceOfRevolution::transformed(const Transform& t) const {
    return SurfaceOfRevolution(brepscope::transformed(curve_, t), axis_.transformed(t));
}

}  // namespace brepscope
