#pragma once

#include <numbers>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/interval.hpp"

namespace brepscope {

/// C(t) = o + r (cos t x + sin t y), t in [0, 2π), in its frame (ISO 10303-42).
class Circle {
  public:
    /// Throws GeometryError unless radius > 0.
    Circle(const Frame& frame, double radius);

    const Frame& frame() const { return frame_; }
    const Point3& center() const { return frame_.origin(); }
    const Vector3& axis() const { return frame_.z(); }
    double radius() const { return radius_; }

    Point3 point(double t) const;
    CurveDerivatives derivatives(double t) const;
    Interval range() const { return {0.0, 2.0 * std::numbers::pi}; }
    bool is_periodic() const { return true; }
    double period() const { return 2.0 * std::numbers::pi; }

    /// Angle of p around the axis in [0, 2π); 0 when p is on the axis.
    double parameter_of(const Point3& p) const;
    Circle transformed(const Transform& t) const;

  private:
    Frame frame_;
    double radius_;
};

}  // namespace brepscope
