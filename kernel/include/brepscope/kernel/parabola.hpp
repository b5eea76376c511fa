#pragma once

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/interval.hpp"

namespace brepscope {

/// C(t) = o + f (t² x + 2 t y), f the focal distance, vertex at o, focus at o + f x
/// (ISO 10303-42). Unbounded: projection and length need a parameter window.
class Parabola {
  public:
    /// Throws GeometryError unless focal_distance > 0.
    Parabola(const Frame& frame, double focal_distance);

    const Frame& frame() const { return frame_; }
    double focal_distance() const { return focal_; }

    Point3 point(double t) const;
    CurveDerivatives derivatives(double t) const;
    Interval range() const { return Interval::unbounded(); }
    bool is_periodic() const { return false; }
    double period() const { return 0.0; }

    Parabola transformed(const Transform& t) const;

  private:
    Frame frame_;
    double focal_;
};

}  // namespace brepscope
