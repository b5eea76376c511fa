#pragma once

// Where a ray meets an analytic surface, in closed form: the roots of the surface's implicit
// equation along the ray. Free-form surfaces have none and are crossed by Newton from
// sampled seeds instead (ray_cast.cpp).

#include <vector>

#include "brepscope/kernel/surface.hpp"

namespace brepscope::topology::detail {

// The surfaces with an implicit equation: plane, cylinder, cone, sphere, torus.
bool is_analytic(const Surface& s);

// The parameters t of the ray o + t d on the surface (all of them, behind the origin too),
// ascending; empty for a surface that is not analytic.
std::vector<double> analytic_ray_roots(const Surface& s, const Point3& o, const Vector3& d);

}  // namespace brepscope::topology::detail
