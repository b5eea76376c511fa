#pragma once

// B-spline faces whose domain is, or lies close beside, a (u, v) rectangle, and cylinder or
// cone faces that are whole bands round their axis: integrated cell by cell, with slivers
// along the sides where the boundary strays from them.

#include <optional>
#include <utility>
#include <vector>

#include "boundary_curve.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"
#include "knot_lines.hpp"
#include "quadrature_sums.hpp"

namespace brepscope::analysis::measures::detail {

using topology::Model;

// A face whose domain is its B-spline surface's whole parameter rectangle (an untrimmed
// patch, as lofts, sweeps and fills are often exported) is integrated cell by cell of the
// knot grid with tensor-product rules: on a cell the surface is one polynomial piece, and
// no triangle needs cutting along knot lines nor any sliver integrating (the boundary is
// the rectangle's sides). `off` is how far (in parameter) the boundary strays from them.
struct WholeRectangle : FaceTriangulation::Band {
    // The area a boundary `off` from the sides can add or leave out, at the mean area element
    // of a face of that area.
    double strip(double area) const {
        const Vector2 size = hi - lo;
        return off * 2.0 * (size.x() + size.y()) * std::abs(area) / (size.x() * size.y());
    }
};

// The face's domain as its patch's whole rectangle, when its one loop runs round the sides;
// nullopt otherwise.
std::optional<WholeRectangle> whole_rectangle(const Model& m, const FaceDomain& domain,
                                              const detail::FaceSurface& s, const Surface& surface,
                                              const Tolerance& tol);

// A B-spline face whose one loop runs close beside the sides of a (u, v) rectangle, without
// lying on them (a trimmed sweep whose edges are projected, a patch whose p-curves stray a
// little from its borders), is the rectangle's knot cells plus, for every boundary piece, the
// signed sliver between the piece and the stretch of side beside it: each boundary point is
// moved onto the nearest side (a corner when near two), the moved points are the base
// polygon, and the segments from each point to its moved copy cancel between the two pieces
// that share it. The base polygon must go round the rectangle once. A periodic band's two
// copies of its cut (FaceDomain::band_cut) are a period apart, so their slivers cancel, and
// the base polygon, a period wide, integrates as the rectangle [lo, lo + period] does.
// Near is within kNearSideReach of the rectangle's extent: the sliver then is thin, as the
// λ rule across it needs. A run of one edge's pieces along one side (no corner) is one sliver
// whose base is its image moved straight onto the side: the chords, which the triangles
// needed, need not cut it (see side_run_cuts for where it is cut instead).
constexpr double kNearSideReach = 1e-2;

struct NearRectangle {
    Point2 lo, hi;
    std::vector<Point2> base;   // by loop point: its copy on the rectangle's sides
    std::vector<int> sides;     // by loop point: the sides it is beside (bit 2d: lo of d)
    std::vector<bool> skipped;  // by piece: a band's cut (no sliver)
    // By side (2d: lo of direction d, 2d + 1: hi): no knot line parallel to it lies within
    // reach of it, short of the side itself.
    std::array<bool, 4> along_free{};
};

// The face's domain as a near rectangle (above), when its one loop runs beside the sides;
// nullopt otherwise.
std::optional<NearRectangle> near_rectangle(const Model& m, const FaceDomain& domain,
                                            const detail::FaceSurface& s, const Surface& surface,
                                            const KnotLines& lines, const Tolerance& tol);

// The domain of a cylinder or cone face that is a whole band round its axis (u over a full
// turn, v between two circles about the axis, no apex inside), which one rule integrates
// exactly (band_rule; why it is exact is at its definition); nullopt otherwise.
std::optional<WholeRectangle> whole_band(const Model& m, const FaceDomain& domain,
                                         const detail::FaceSurface& s, const Surface& surface,
                                         const Tolerance& tol);

// Whether a cone's v range lo..hi runs across its apex, where ρ changes sign and |ρ| kinks
// (an end at the apex may lie a round-off beyond it).
bool across_apex(const ConicalSurface& cone, double lo, double hi, const Tolerance& tol);

// The band's sums by the rule whole_band describes: exact but for round-off.
void band_rule(const detail::FaceSurface& s, const WholeRectangle& band, const Point3& ref,
               double sense, Sums& out);

// The lines of one direction that bound the knot grid's cells over lo..hi: lo, the distinct
// knot lines strictly between, hi.
std::vector<double> cell_lines(const std::vector<double>& lines, double lo, double hi,
                               const Tolerance& tol);

// The knot grid's cells over the rectangle lo..hi, each as its low and high corner, row by
// row (v outer, u inner): what the quadrature integrates and the box samples a face by.
std::vector<std::pair<Point2, Point2>> knot_cells(const KnotLines& lines, const Point2& lo,
                                                  const Point2& hi, const Tolerance& tol);

// Where a sliver whose base is its image moved onto a side (BoundaryCurve::base_axis) must be
// cut, found between consecutive samples of its guide: where the image crosses a knot line
// across the side (the base crosses it there too), and where it reaches or leaves a border
// of the patch (an edge beside the patch, its feet clamped there: with the base on that
// border the sliver is nothing on one side of the kink, and neither rule need see the rest).
// Bisections locating a kink between half-samples: 2^-24 of a sample's spacing (what the
// sliver then gets wrong is of the square of that).
constexpr int kSideBisections = 24;

std::vector<double> side_run_cuts(const BoundaryCurve& bc, const KnotLines& lines,
                                  const Tolerance& tol);

}  // namespace brepscope::analysis::measures::detail
