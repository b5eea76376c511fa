#pragma once

#include <optional>

#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

struct SurfaceProjection {
    double u;
    double v;
    Point3 point;
    double distance;
};

/// The globally closest point of `s` to `p` within `domain` (default: the natural domain;
/// unbounded directions are allowed only where the minimum is found in closed form).
/// Planes, cylinders, cones, spheres and tori are solved in closed form; surfaces of
/// revolution and extrusion reduce to a 1D problem on their swept curve; B-spline surfaces
/// are sampled per knot span and each candidate refined by projected Newton iteration.
SurfaceProjection project(const Surface& s, const Point3& p, const Tolerance& tol,
                          std::optional<SurfaceDomain> domain = std::nullopt);

}  // namespace brepscope
