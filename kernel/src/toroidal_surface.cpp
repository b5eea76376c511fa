#include "brepscope/kernel/toroidal_surface.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

ToroidalSurface::ToroidalSurface(const Frame& frame, double major_radius, double minor_radius)
    : frame_(frame), major_(major_radius), minor_(minor_radius) {
    if (!(minor_radius > 0.0) || !(major_radius > 0.0) || !std::isfinite(minor_radius) ||
        !std::isfinite(major_radius)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter, "torus radii must be positive");
    }
}

Point3 ToroidalSurface::point(double u, double v) const {
    const double rho = major_ + minor_ * std::cos(v);
    return frame_.origin() + rho * (std::cos(u) * frame_.x() + std::sin(u) * frame_.y()) +
           minor_ * std::sin(v) * frame_.z();
}

SurfaceDerivatives ToroidalSurface::derivatives(double u, double v) const {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    const Vector3 e = cu * frame_.x() + su * frame_.y();
    const Vector3 de = -su * frame_.x() + cu * frame_.y();
    const Vector3& z = frame_.z();
    const double rho = major_ + minor_ * cv;
    const double r = minor_;
    return {frame_.origin() + rho * e + r * sv * z,
            rho * de,
            -r * sv * e + r * cv * z,
            -rho * e,
            -r * sv * de,
            -r * cv * e - r * sv * z};
}

std::optional<Vector3> ToroidalSurface::unit_normal(double u, double v, const Tolerance&) const {
    const Vector3 e = std::cos(u) * frame_.x() + std::sin(u) * frame_.y();
    // Outward from the tube; Su × Sv has this direction wherever R + r cos v > 0.
    const double sign = major_ + minor_ * std::cos(v) < 0.0 ? -1.0 : 1.0;
    return Vector3(sign * (std::cos(v) * e + std::sin(v) * frame_.z()));
}

Singularities ToroidalSurface::singularities(const Tolerance& tol) const {
    // A spindle (or horn) torus meets its axis where R + r cos v = 0.
    if (major_ > minor_ && !tol.same_length(major_, minor_)) {
        return {};
    }
    const double v = std::acos(std::max(-1.0, -major_ / minor_));
    if (tol.same_parameter(v, std::numbers::pi)) {
        return {{Singularity::Iso::v_constant, std::numbers::pi, point(0.0, std::numbers::pi)}};
    }
    const Singularities out{
        {Singularity::Iso::v_constant, v, point(0.0, v)},
        {Singularity::Iso::v_constant, 2.0 * std::numbers::pi - v, point(0.0, -v)}};
    return out;
}

ToroidalSurface ToroidalSurface::transformed(const Transform& t) const {
    return ToroidalSurface(frame_.transformed(t), major_, minor_);
}

}  // namespace brepscope
