#include "brepscope/kernel/spherical_surface.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

SphericalSurface::SphericalSurface(const Frame& frame, double radius)
    : frame_(frame), radius_(radius) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter, "sphere radius must be positive");
    }
}

Point3 SphericalSurface::point(double u, double v) const {
    const double cv = std::cos(v);
    return frame_.origin() + radius_ * (cv * (std::cos(u) * frame_.x() + std::sin(u) * frame_.y()) +
                                        std::sin(v) * frame_.z());
}

SurfaceDerivatives SphericalSurface::derivatives(double u, double v) const {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    const Vector3 e = cu * frame_.x() + su * frame_.y();
    const Vector3 de = -su * frame_.x() + cu * frame_.y();
    const Vector3& z = frame_.z();
    const double r = radius_;
    return {frame_.origin() + r * (cv * e + sv * z),
            r * cv * de,
            r * (-sv * e + cv * z),
            -r * cv * e,
            -r * sv * de,
            -r * (cv * e + sv * z)};
}

std::optional<Vector3> SphericalSurface::unit_normal(double u, double v, const Tolerance&) const {
    const double cv = std::cos(v);
    return Vector3(cv * (std::cos(u) * frame_.x() + std::sin(u) * frame_.y()) +
                   std::sin(v) * frame_.z());
}

Singularities SphericalSurface::singularities(const Tolerance&) const {
    const double h = std::numbers::pi / 2;
    return {{Singularity::Iso::v_constant, -h, center() - radius_ * frame_.z()},
            {Singularity::Iso::v_constant, h, center() + radius_ * frame_.z()}};
}

SphericalSurface SphericalSurface::transformed(const Transform& t) const {
    return SphericalSurface(frame_.transformed(t), radius_);
}

}  // namespace brepscope
