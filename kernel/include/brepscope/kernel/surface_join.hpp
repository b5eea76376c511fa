#pragma once

#include <optional>

#include "brepscope/kernel/bspline_surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// One B-spline holding two patches that are pieces of one surface, split along a whole
/// boundary side of each (as writers cut a surface at a knot line or into trimmed pieces):
/// the two sides have the same poles (weights up to one factor for all of `b`), both
/// patches the same degrees and the same knots along the side (up to reversal and an
/// affine map), and across the side neither the tangent plane nor the curvature of the
/// crossing iso-curves jumps by more than tol.linear can tell over the pieces' extent
/// (checked at samples along it: a fillet meeting a plane tangentially, or a crease, is two
/// surfaces, not one; two pieces fitted each on its own, a hair's kink apart, are one).
///
/// `a`'s parametrisation is kept over its part of the result; `b` is turned, reversed and
/// shifted as needed and joined on the far side of the shared boundary with a knot of
/// multiplicity degree there. nullopt when the patches are not pieces of one surface so
/// joined (periodic patches are not joined).
///
/// `near`, a part of a's domain, limits the smoothness test to the part of the shared side
/// inside it: where faces on the patches meet, not along margins that writers fit each on its
/// own and no face uses. The joined surface must still reproduce both patches within
/// tol.linear everywhere.
std::optional<BSplineSurface> join_surfaces(
    const BSplineSurface& a, const BSplineSurface& b, const Tolerance& tol,
    const std::optional<SurfaceDomain>& near = std::nullopt);

}  // namespace brepscope
