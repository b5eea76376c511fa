#include "brepscope/kernel/conical_surface.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

ConicalSurface::ConicalSurface(const Frame& frame, double radius, double semi_angle)
    : frame_(frame), radius_(radius), semi_angle_(semi_angle), tan_(std::tan(semi_angle)) {
    if (!(radius >= 0.0) || !std::isfinite(radius)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "cone radius must be non-negative");
    }
    if (!(semi_angle > 0.0) || !(semi_angle < std::numbers::pi / 2)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "cone semi-angle must be in (0, pi/2) radians");
    }
}

Point3 ConicalSurface::point(double u, double v) const {
    const double rho = radius_ + v * tan_;
    return frame_.origin() + rho * (std::cos(u) * frame_.x() + std::sin(u) * frame_.y()) +
           v * frame_.z();
}

SurfaceDerivatives ConicalSurface::derivatives(double u, double v) const {
    const double c = std::cos(u), s = std::sin(u);
    const Vector3 e = c * frame_.x() + s * frame_.y();
    const Vector3 de = -s * frame_.x() + c * frame_.y();
    const double rho = radius_ + v * tan_;
    return {frame_.origin() + rho * e + v * frame_.z(),
            rho * de,
            tan_ * e + frame_.z(),
            -rho * e,
            tan_ * de,
            Vector3::Zero()};
}

std::optional<Vector3> ConicalSurface::unit_normal(double u, double v, const Tolerance&) const {
    const Vector3 e = std::cos(u) * frame_.x() + std::sin(u) * frame_.y();
    // Su × Sv = rho (e - tan α z): its direction flips on the far nappe, where rho < 0.
    const double sign = radius_ + v * tan_ < 0.0 ? -1.0 : 1.0;
    return Vector3(sign * (std::cos(semi_angle_) * e - std::sin(semi_angle_) * frame_.z()));
}

Singularities ConicalSurface::singularities(const Tolerance&) const {
    return {{Singularity::Iso::v_constant, apex_parameter(), apex()}};
}

ConicalSurface ConicalSurface::transformed(const Transform& t) const {
    return ConicalSurface(frame_.transformed(t), radius_, semi_angle_);
}

}  // namespace brepscope
