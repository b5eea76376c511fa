#pragma once

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::topology {

/// Whether two surfaces are the same point set within `tol`, whatever their frames,
/// parametrisations and normal directions: the kernel's same_surface() (same_geometry.hpp)
/// with orientation ignored (coplanar planes with opposite normals match). Different kinds
/// never match.
/// The maximal view merges adjacent faces on one such surface (it checks orientation
/// separately, at the shared edge).
bool same_underlying_surface(const Surface& a, const Surface& b, const Tolerance& tol);

/// Whether two curves are the same point set within `tol` (either direction): the kernel's
/// same_curve() (same_geometry.hpp). Different kinds never match.
bool same_underlying_curve(const Curve& a, const Curve& b, const Tolerance& tol);

}  // namespace brepscope::topology
