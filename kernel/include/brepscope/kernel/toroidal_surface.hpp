#pragma once

#include <numbers>
#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// S(u, v) = o + (R + r cos v)(cos u x + sin u y) + r sin v z; both directions periodic.
/// R = major radius (centre circle), r = minor radius. R <= r gives a spindle torus whose
/// self-intersection points are reported as singularities.
class ToroidalSurface {
  public:
    /// Throws GeometryError unless minor_radius > 0 and major_radius > 0.
    ToroidalSurface(const Frame& frame, double major_radius, double minor_radius);

    const Frame& frame() const { return frame_; }
    Axis axis() const { return {frame_.origin(), frame_.z()}; }
    double major_radius() const { return major_; }
    double minor_radius() const { return minor_; }

    Point3 point(double u, double v) const;
    SurfaceDerivatives derivatives(double u, double v) const;
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& = {}) const;
    SurfaceDomain domain() const {
        return {{0.0, 2.0 * std::numbers::pi}, {0.0, 2.0 * std::numbers::pi}};
    }
    bool is_u_periodic() const { return true; }
    bool is_v_periodic() const { return true; }
    double u_period() const { return 2.0 * std::numbers::pi; }
    double v_period() const { return 2.0 * std::numbers::pi; }
    Singularities singularities(const Tolerance& = {}) const;

    ToroidalSurface transformed(const Transform& t) const;

  private:
    Frame frame_;
    double major_;
    double minor_;
};

}  // namespace brepscope
