#pragma once

#include <numbers>
#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// S(u, v) = o + (r + v tan α)(cos u x + sin u y) + v z (ISO 10303-42: v is the axial
/// coordinate, r the radius at v = 0, α the semi-angle). The apex is at v = -r / tan α.
class ConicalSurface {
  public:
    /// Throws GeometryError unless radius >= 0 and 0 < semi_angle < π/2.
    ConicalSurface(const Frame& frame, double radius, double semi_angle);

    const Frame& frame() const { return frame_; }
    Axis axis() const { return {frame_.origin(), frame_.z()}; }
    double radius() const { return radius_; }
    double semi_angle() const { return semi_angle_; }
    double apex_parameter() const { return -radius_ / tan_; }
    Point3 apex() const { return frame_.origin() + apex_parameter() * frame_.z(); }

    Point3 point(double u, double v) const;
    SurfaceDerivatives derivatives(double u, double v) const;
    /// Outward normal (away from the axis) on the nappe that holds v; at the apex, the
    /// limit from the v > apex side.
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& = {}) const;
    SurfaceDomain domain() const { return {{0.0, 2.0 * std::numbers::pi}, Interval::unbounded()}; }
    bool is_u_periodic() const { return true; }
    bool is_v_periodic() const { return false; }
    double u_period() const { return 2.0 * std::numbers::pi; }
    double v_period() const { return 0.0; }
    Singularities singularities(const Tolerance& = {}) const;

    ConicalSurface transformed(const Transform& t) const;

  private:
    Frame frame_;
    double radius_;
    double semi_angle_;
    double tan_;
};

}  // namespace brepscope
