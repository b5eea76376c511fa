#pragma once

#include <numbers>
#include <optional>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// A curve swept about an axis (ISO 10303-42): u is the parameter of the swept curve and
/// v the rotation angle in [0, 2π), S(u, v) = the point C(u) rotated by v about the axis.
class SurfaceOfRevolution {
  public:
    SurfaceOfRevolution(Curve swept_curve, const Axis& axis);
    /// The surface about exactly this axis, bit for bit (read back from a file, not
    /// renormalised). Throws GeometryError unless the axis is finite and unit within
    /// tol.angular().
    static SurfaceOfRevolution with_unit_axis(Curve swept_curve, const Axis& axis,
                                              const Tolerance& tol);

    const Curve& swept_curve() const { return curve_; }
    const Axis& axis() const { return axis_; }

    Point3 point(double u, double v) const;
    SurfaceDerivatives derivatives(double u, double v) const;
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& tol = {}) const;
    SurfaceDomain domain() const {
        return {brepscope::range(curve_), {0.0, 2.0 * std::numbers::pi}};
    }
    bool is_u_periodic() const { return brepscope::is_periodic(curve_); }
    bool is_v_periodic() const { return true; }
    double u_period() const { return brepscope::period(curve_); }
    double v_period() const { return 2.0 * std::numbers::pi; }
    /// Ends of the swept curve that lie on the axis (within tol.linear).
    Singularities singularities(const Tolerance& tol = {}) const;

    SurfaceOfRevolution transformed(const Transform& t) const;

  private:
    Curve curve_;
    Axis axis_;
};

}  // namespace brepscope
