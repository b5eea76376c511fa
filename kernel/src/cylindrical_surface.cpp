#include "brepscope/kernel/cylindrical_surface.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

CylindricalSurface::CylindricalSurface(const Frame& frame, double radius)
    : frame_(frame), radius_(radius) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "cylinder radius must be positive");
    }
}

Point3 CylindricalSurface::point(double u, double v) const {
    return frame_.origin() + radius_ * (std::cos(u) * frame_.x() + std::sin(u) * frame_.y()) +
           v * frame_.z();
}

SurfaceDerivatives CylindricalSurface::derivatives(double u, double v) const {
    const double c = std::cos(u), s = std::sin(u);
    const Vector3 e = c * frame_.x() + s * frame_.y();
    const Vector3 de = -s * frame_.x() + c * frame_.y();
    return {frame_.origin() + radius_ * e + v * frame_.z(),
            radius_ * de,
            frame_.z(),
            -radius_ * e,
            Vector3::Zero(),
            Vector3::Zero()};
}

std::optional<Vector3> CylindricalSurface::unit_normal(double u, double, const Tolerance&) const {
    return Vector3(std::cos(u) * frame_.x() + std::sin(u) * frame_.y());
}

CylindricalSurface CylindricalSurface::transformed(const Transform& t) const {
    return CylindricalSurface(frame_.transformed(t), radius_);
}

}  // namespace brepscope
