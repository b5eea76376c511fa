#pragma once

#include <vector>

#include "brepscope/kernel/bspline_surface.hpp"
#include "brepscope/kernel/derivatives.hpp"

namespace brepscope {

/// A B-spline surface's knot-span patches in power form, each converted when first
/// evaluated: inside a span the surface is a polynomial (rational: a quotient of two), so a
/// quadrature that evaluates it thousands of times per span pays the basis recursion once
/// per span and Horner's rule per point. For degrees up to kMaxDegree in both directions
/// (the power form's conditioning worsens with the degree; bicubic and lower are most real
/// parts); otherwise the surface's own evaluation.
///
/// Not thread-safe (the cache fills on evaluation): one per thread, as per face. Holds a
/// pointer to the surface, which must outlive it.
class BSplinePatches {
  public:
    static constexpr int kMaxDegree = 3;

    explicit BSplinePatches(const BSplineSurface& s);

    /// BSplineSurface::first_derivatives to round-off (same span, same wrapping): the
    /// point, Su and Sv; second derivatives left zero.
    SurfaceDerivatives first_derivatives(double u, double v) const;
    /// BSplineSurface::derivatives to round-off: with the second derivatives.
    SurfaceDerivatives derivatives(double u, double v) const;
    const BSplineSurface& surface() const { return *s_; }
    /// Whether the surface is evaluated in power form (degrees up to kMaxDegree), not by
    /// its own sums.
    bool power_form() const { return power_form_; }

  private:
    static constexpr int kN = kMaxDegree + 1;
    struct Patch {
        double u0 = 0.0, hu = 1.0, v0 = 0.0, hv = 1.0;
        /// c[k][l] = coefficient of s^k t^l of the homogeneous surface, s = (u − u0) / hu,
        /// t = (v − v0) / hv (weight last; 1 and unused when not rational).
        double c[kN][kN][4] = {};
    };
    const Patch& patch(int su, int sv) const;
    template <int Order>
    SurfaceDerivatives evaluate(double u, double v) const;

    const BSplineSurface* s_;
    bool power_form_;
    mutable std::vector<int> index_;  // span pair -> patches_ index + 1 (0: not built)
    mutable std::vector<Patch> patches_;
    // The spans the last point fell in: a rule's points come in runs within one patch, and
    // checking the last span first is cheaper than find_span's binary search (-1: none yet).
    mutable int last_su_ = -1, last_sv_ = -1;
};

}  // namespace brepscope
