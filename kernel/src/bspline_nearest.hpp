#pragma once

// Branch-and-bound closest point on B-spline curves and surfaces. Internal to the kernel.

#include <span>
#include <utility>
#include <vector>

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

/// One knot-span patch of a surface within a domain: the box of its poles, its parameter
/// box clipped to the domain and its span indices.
struct SurfacePiece {
    Point3 lo, hi;
    Interval u, v;
    int su = 0, sv = 0;
};
std::vector<SurfacePiece> surface_pieces(const BSplineSurface& s, const SurfaceDomain& domain);

/// Buffers a search reuses from one point to the next.
struct NearestScratch {
    std::vector<std::pair<double, std::size_t>> order;
    std::vector<double> d2;
    std::vector<std::pair<double, double>> found;
    std::vector<Eigen::Vector4d> hom;
};

/// nearest_on_bspline with the pieces of `domain` prepared by surface_pieces.
Nearest2D nearest_on_pieces(const BSplineSurface& s, std::span<const SurfacePiece> pieces,
                            const Point3& target, const SurfaceDomain& domain, const Tolerance& tol,
                            NearestScratch& scratch);

}  // namespace brepscope::detail
