#pragma once

#include <numbers>
#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// S(u, v) = o + r cos v (cos u x + sin u y) + r sin v z; u in [0, 2π) periodic,
/// v in [-π/2, π/2] with poles at both ends. Normal points outward.
class SphericalSurface {
  public:
    /// Throws GeometryError unless radius > 0.
    SphericalSurface(const Frame& frame, double radius);

    const Frame& frame() const { return frame_; }
    const Point3& center() const { return frame_.origin(); }
    Axis axis() const { return {frame_.origin(), frame_.z()}; }
    double radius() const { return radius_; }

    Point3 point(double u, double v) const;
    SurfaceDerivatives derivatives(double u, double v) const;
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& = {}) const;
    SurfaceDomain domain() const {
        return {{0.0, 2.0 * std::numbers::pi}, {-std::numbers::pi / 2, std::numbers::pi / 2}};
    }
    bool is_u_periodic() const { return true; }
    bool is_v_periodic() const { return false; }
    double u_period() const { return 2.0 * std::numbers::pi; }
    double v_period() const { return 0.0; }
    Singularities singularities(const Tolerance& = {}) const;

    SphericalSurface transformed(const Transform& t) const;

  private:
    Frame frame_;
    double radius_;
};

}  // namespace brepscope
