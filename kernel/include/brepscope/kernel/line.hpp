#pragma once

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/interval.hpp"
#include "brepscope/kernel/types.hpp"

namespace brepscope {

/// C(t) = origin + t * direction. The direction keeps its magnitude (STEP's VECTOR), so the
/// parameter scales with it, as in ISO 10303-42.
class Line {
  public:
    /// Throws GeometryError for a zero direction.
    Line(const Point3& origin, const Vector3& direction);

    const Point3& origin() const { return origin_; }
    const Vector3& direction() const { return direction_; }

    Point3 point(double t) const { return origin_ + t * direction_; }
    CurveDerivatives derivatives(double t) const { return {point(t), direction_, Vector3::Zero()}; }
    Interval range() const { return Interval::unbounded(); }
    bool is_periodic() const { return false; }
    double period() const { return 0.0; }

    /// Parameter of the foot of the perpendicular from p.
    double parameter_of(const Point3& p) const;
    Line transformed(const Transform& t) const;

  private:
    Point3 origin_;
    Vector3 direction_;
};

}  // namespace brepscope
