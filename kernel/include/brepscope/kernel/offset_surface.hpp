#pragma once

#include <memory>
#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// Holds a Surface; defined in surface.hpp, after the variant that contains OffsetSurface.
struct SurfaceHolder;

/// S_d(u, v) = S(u, v) + d N(u, v), N the basis surface's unit normal (ISO 10303-42
/// offset_surface), over the basis's (u, v) domain. Build it with `offset(basis, d)` from
/// surface.hpp. The basis is held by a shared immutable pointer: copies are cheap and,
/// since it is never mutated, still behave as values.
class OffsetSurface {
  public:
    OffsetSurface(std::shared_ptr<const SurfaceHolder> basis, double distance);

    const SurfaceHolder& basis_holder() const { return *basis_; }
    double distance() const { return distance_; }

    Point3 point(double u, double v) const;
    /// First derivatives from the Weingarten map of the basis (exact); second derivatives
    /// by central differences of the first (that would need the basis's third derivatives).
    SurfaceDerivatives derivatives(double u, double v) const;
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& tol = {}) const;
    SurfaceDomain domain() const;
    bool is_u_periodic() const;
    bool is_v_periodic() const;
    double u_period() const;
    double v_period() const;
    /// The basis's singular points, moved along its normal there.
    Singularities singularities(const Tolerance& tol = {}) const;

    OffsetSurface transformed(const Transform& t) const;

  private:
    std::shared_ptr<const SurfaceHolder> basis_;
    double distance_;
};

}  // namespace brepscope
