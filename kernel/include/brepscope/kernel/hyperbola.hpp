#pragma once

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/interval.hpp"

namespace brepscope {

/// One branch: C(t) = o + a cosh t x + b sinh t y, a the semi-axis, b the semi-imaginary
/// axis (ISO 10303-42). Unbounded: projection and length need a parameter window.
class Hyperbola {
  public:
    /// Throws GeometryError unless both semi-axes are > 0.
    Hyperbola(const Frame& frame, double semi_axis, double semi_imag_axis);

    const Frame& frame() const { return frame_; }
    double semi_axis() const { return a_; }
    double semi_imag_axis() const { return b_; }

    Point3 point(double t) const;
    CurveDerivatives derivatives(double t) const;
    Interval range() const { return Interval::unbounded(); }
    bool is_periodic() const { return false; }
    double period() const { return 0.0; }

    Hyperbola transformed(const Transform& t) const;

  private:
    Frame frame_;
    double a_, b_;
};

}  // namespace brepscope
