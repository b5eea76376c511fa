#pragma once

#include <optional>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// A curve swept along a vector (ISO 10303-42 surface_of_linear_extrusion):
/// S(u, v) = C(u) + v d, where d keeps its magnitude.
class SurfaceOfExtrusion {
  public:
    /// Throws GeometryError for a zero direction.
    SurfaceOfExtrusion(Curve swept_curve, const Vector3& direction);

    const Curve& swept_curve() const { return curve_; }
    const Vector3& direction() const { return direction_; }

    Point3 point(double u, double v) const;
    SurfaceDerivatives derivatives(double u, double v) const;
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& tol = {}) const;
    SurfaceDomain domain() const { return {brepscope::range(curve_), Interval::unbounded()}; }
    bool is_u_periodic() const { return brepscope::is_periodic(curve_); }
    bool is_v_periodic() const { return false; }
    double u_period() const { return brepscope::period(curve_); }
    double v_period() const { return 0.0; }
    Singularities singularities(const Tolerance& = {}) const { return {}; }

    SurfaceOfExtrusion transformed(const Transform& t) const;

  private:
    Curve curve_;
    Vector3 direction_;
};

}  // namespace brepscope
