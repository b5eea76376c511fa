#pragma once

#include <numbers>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/interval.hpp"

namespace brepscope {

/// C(t) = o + a cos t x + b sin t y (ISO 10303-42: semi_axis_1 along x, semi_axis_2 along y).
class Ellipse {
  public:
    /// Throws GeometryError unless both semi-axes are > 0.
    Ellipse(const Frame& frame, double semi_axis_1, double semi_axis_2);

    const Frame& frame() const { return frame_; }
    const Point3& center() const { return frame_.origin(); }
    double semi_axis_1() const { return a_; }
    double semi_axis_2() const { return b_; }

    Point3 point(double t) const;
    CurveDerivatives derivatives(double t) const;
    Interval range() const { return {0.0, 2.0 * std::numbers::pi}; }
    bool is_periodic() const { return true; }
    double period() const { return 2.0 * std::numbers::pi; }

    Ellipse transformed(const Transform& t) const;

  private:
    Frame frame_;
    double a_, b_;
};

}  // namespace brepscope
