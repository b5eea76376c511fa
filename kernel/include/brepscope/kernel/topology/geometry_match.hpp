#pragma once

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::topology {

/// Whether two surfaces are the same point set within `tol`, whatever their frames,
/// parametrisations and normal directions: coplanar planes, cylinders on one axis line with
/// one radius, cones with one apex, axis line and semi-angle, spheres with one centre and
/// radius, tori with one centre, axis line and radii, B-splines with the same data, swept
/// surfaces with the same axis / direction and swept curve. Different kinds never match.
/// The maximal view merges adjacent faces on one such surface (it checks orientation
/// separately, at the shared edge).
bool same_underlying_surface(const Surface& a, const Surface& b, const Tolerance& tol);

/// Whether two curves are the same point set within `tol` (either direction): collinear
/// lines, circles and ellipses with one centre, plane and radii, B-splines with the same
/// degree, knot vector (up to an affine reparametrisation), poles and weights in the same or
/// reversed order. Different kinds never match.
bool same_underlying_curve(const Curve& a, const Curve& b, const Tolerance& tol);

}  // namespace brepscope::topology
