#pragma once

#include <optional>

#include "brepscope/kernel/bspline_patches.hpp"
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

/// The closest point of `s` to `p` found from the guess (u, v) in the natural domain, for
/// points known to lie near the surface close to the guess (the points of a boundary curve
/// near its chord): Newton iteration from the guess (to `tol`), its local minimum accepted
/// when within `max_distance` of `p`, at a fraction of project()'s cost on B-spline
/// surfaces and surfaces of revolution (whose global search walks the whole profile);
/// otherwise, and for the kinds project() solves in closed form or in 1D, project()'s
/// global answer.
SurfaceProjection project_near(const Surface& s, const Point3& p, double u, double v,
                               const Tolerance& tol, double max_distance);

/// project_near's foot point with the surface's derivatives there, as a caller that goes on
/// to differentiate the foot point needs them: on B-spline surfaces those of Newton's last
/// evaluation, carried to the foot to first order where its last step was too short to
/// evaluate (a rounding error), so no second evaluation is needed.
struct NearFoot {
    SurfaceProjection projection;
    SurfaceDerivatives derivatives;
};
NearFoot near_foot(const Surface& s, const Point3& p, double u, double v, const Tolerance& tol,
                   double max_distance);
/// The same on a B-spline surface evaluated by its span patches (the same foot to
/// round-off, at a fraction of the cost where many feet fall in few spans).
NearFoot near_foot(const BSplinePatches& patches, const Point3& p, double u, double v,
                   const Tolerance& tol, double max_distance);

}  // namespace brepscope
