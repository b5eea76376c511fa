#pragma once

#include "brepscope/kernel/bspline_curve.hpp"
#include "brepscope/kernel/bspline_surface.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

// Exact NURBS constructions for modelling (blade sections, ruled and lofted surfaces).

/// The arc of radius `radius` about frame.origin in frame's (x, y) plane from angle a0 to
/// a1 (radians, a0 < a1 <= a0 + 2π, counter-clockwise about frame.z) as an exact rational
/// quadratic B-spline over [0, 1]: one segment per quarter turn or less (interior weights
/// cos(θ/2)), joined by double knots. Throws GeometryError on a bad radius or range.
BSplineCurve nurbs_arc(const Frame& frame, double radius, double a0, double a1,
                       const Tolerance& tol = {});

/// The ruled surface S(u, v) = (1 − v) c0(u) + v c1(u), v in [0, 1], as a B-spline of
/// degree 1 in v: exact when c0 and c1 have the same degree, knot vector and weights
/// (compared within `tol`; throws GeometryError otherwise). u runs along the curves, pole(i, 0) =
/// c0's pole i, pole(i, 1) = c1's.
BSplineSurface ruled_surface(const BSplineCurve& c0, const BSplineCurve& c1,
                             const Tolerance& tol = {});

}  // namespace brepscope
