#pragma once

// Internal: the periods a face's (u, v) domain is unwrapped with, and evaluation of a
// surface at unwrapped (u, v).

#include <optional>

#include "brepscope/kernel/bspline_patches.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::analysis::measures::detail {

/// A periodic surface's periods, and, in a direction where a non-periodic surface closes on
/// itself (a clamped B-spline whose first and last pole rows coincide, as exporters write
/// revolved and swept parts), its domain length: a loop crossing such a seam is unwrapped
/// like one crossing a periodic seam. 0 where the direction is open.
struct Periods {
    double u = 0.0, v = 0.0;
    /// The direction closes without being periodic: unwrapped (u, v) are brought back into
    /// the domain before evaluation.
    bool u_wraps = false, v_wraps = false;
    double u_lo = 0.0, v_lo = 0.0;

    double along(int dir) const { return dir == 0 ? u : v; }
    bool closed(int dir) const { return along(dir) > 0.0; }
};

Periods periods(const Surface& s, const Tolerance& tol);

/// Whole periods that move `from` nearest `to`.
Vector2 period_shift(const Periods& p, const Point2& from, const Point2& to);

/// A face's surface evaluated at unwrapped (u, v).
class FaceSurface {
  public:
    FaceSurface(const Surface& s, const Tolerance& tol)
        : s_(&s), p_(detail::periods(s, tol)), domain_(brepscope::domain(s)) {
        if (const auto* b = std::get_if<BSplineSurface>(&s)) {
            patches_.emplace(*b);
        }
    }
    const Surface& surface() const { return *s_; }
    const Periods& periods() const { return p_; }
    const SurfaceDomain& domain() const { return domain_; }
    /// (u, v) moved into the surface's domain across closed, non-periodic directions.
    Point2 wrapped(const Point2& uv) const;
    Point3 point(const Point2& uv) const;
    SurfaceDerivatives derivatives(const Point2& uv) const;
    /// The point, Su and Sv of derivatives() (to round-off: a B-spline surface by its span
    /// patches in power form); second derivatives unspecified.
    SurfaceDerivatives first_derivatives(const Point2& uv) const;
    std::optional<Vector3> normal(const Point2& uv, const Tolerance& tol) const;
    /// A B-spline surface's span patches (what first_derivatives evaluates), else null.
    const BSplinePatches* patches() const { return patches_ ? &*patches_ : nullptr; }

  private:
    const Surface* s_;
    Periods p_;
    SurfaceDomain domain_;
    std::optional<BSplinePatches> patches_;  // the quadrature's many evaluations per span
};

}  // namespace brepscope::analysis::measures::detail
