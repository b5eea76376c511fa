#pragma once

// Branch-and-bound closest point on B-spline curves and surfaces. Internal to the kernel.

#include "brepscope/kernel/bspline_curve.hpp"
#include "brepscope/kernel/bspline_surface.hpp"
#include "nearest_point.hpp"

namespace brepscope::detail {

/// Knot spans (patches) are visited in order of the distance from the point to the
/// bounding box of their poles — a lower bound on the distance to that piece, since a
/// B-spline piece lies in the convex hull of its poles (positive weights included). Pieces
/// whose bound exceeds the best distance found are never sampled; the others are sampled
/// and their local minima refined by Newton iteration.
Nearest1D nearest_on_bspline(const BSplineCurve& c, const Point3& target, const Interval& range,
                             const Tolerance& tol);

Nearest2D nearest_on_bspline(const BSplineSurface& s, const Point3& target,
                             const SurfaceDomain& domain, const Tolerance& tol);

}  // namespace brepscope::detail
