#pragma once

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// Whether two curves are the same geometric curve within `tol`, whatever their
/// parametrisation: lines with the same carrier (either direction), circles and ellipses
/// with the same centre, plane and radii, conics likewise, and B-splines with the same
/// degree, knot vector (up to an affine reparametrisation), poles and weights, in the same
/// or the reversed order. Kinds never compare equal across the variant (a NURBS circle is
/// not the Circle it traces): that is how exporters' data differ, and callers may rely on it.
bool same_curve(const Curve& a, const Curve& b, const Tolerance& tol);

/// Whether surface normals must agree too. The analytic surfaces' normals are intrinsic
/// (away from the axis or centre, whichever way their frame points), so this only matters
/// for planes, B-splines and swept surfaces.
enum class Orientation { respect, ignore };

/// Whether two surfaces are the same surface within `tol`: planes with the same plane (and
/// normal, unless orientation is ignored), cylinders, cones, spheres and tori with the same
/// axis line, centre or apex and radii, B-splines pole by pole with the same knot vectors
/// and weights, surfaces of revolution and extrusion with the same generating data, offsets
/// of the same basis by the same distance. Used to merge faces on one underlying surface
/// and to test whether a rotated face lands on another.
bool same_surface(const Surface& a, const Surface& b, const Tolerance& tol,
                  Orientation orientation = Orientation::respect);

/// NURBS weights are dimensionless: they compare within tol.parametric, relative to 1.
bool same_weight(double a, double b, const Tolerance& tol);

}  // namespace brepscope
