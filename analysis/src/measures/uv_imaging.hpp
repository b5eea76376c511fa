#pragma once

// A boundary sample's (u, v) image: projected onto the surface (from its neighbour's foot on
// B-splines of many spans), its free coordinate at a pole, and the jumps (whole periods)
// along a singular line that make a loop through a pole close.

#include <cstddef>
#include <optional>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/kernel/bspline_projector.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures::detail {

using topology::HalfEdgeId;

// The singular point of `sing` (a pole) that p is, if any.
std::optional<Singularity> singular_at(const Point3& p, const Singularities& sing,
                                       const Tolerance& tol);

// Offset that moves `from` nearest `to` by whole periods, except along the free coordinate
// of a singular point (there the loop's jump is what the p-curves say).
Vector2 align(const detail::Periods& per, const Point2& from, const Point2& to,
              const std::optional<Singularity>& pole);

// One half-edge's boundary points as a loop is imaged, and where their (u, v) came from.
struct LoopPiece {
    HalfEdgeId h;
    std::vector<BoundaryPoint> pts;
    UvSource source = UvSource::pcurve;
    Vector2 offset = Vector2::Zero();
};

// A loop of seams enclosing less than this share of its (u, v) box encloses nothing.
constexpr double kCollapsedSeamLoop = 1e-9;

// Along an edge each sample's foot is next to the last one's: on a B-spline surface of many
// knot spans, Newton from there (accepted on the surface within the p-curve trust distance)
// costs a few evaluations where the global search visits every span. Surfaces of few spans
// keep the global search, which costs little there and whose feet are the surer (1e-9 apart
// on NIST ctc_02).
bool projects_from_neighbour(const Surface& s);

// Projection of one 3D sample, with the free coordinate at a singular point left NaN (filled
// from a neighbour by the caller). `seed`, when not null (projects_from_neighbour), holds
// the last sample's foot; otherwise `global`, when not null, is s's prepared global search.
Point2 project_uv(const Surface& s, const Point3& p, const Singularities& sing,
                  const Tolerance& tol, int* free_coord, double* distance,
                  std::optional<Point2>* seed, const BSplineProjector* global = nullptr);

// Loops through a pole without a degenerate edge there (or with one lacking a p-curve)
// leave the jump along the singular line open: a whole number of periods. At most this
// many such junctions are resolved (3^k candidates); more is no real face.
constexpr std::size_t kMaxPoleJunctions = 4;

// Chooses the jump (−1, 0 or +1 period) at each pole junction: the loop must close and run
// the way its face says (outer loops counter-clockwise about the face normal), enclosing
// the most area (round-off makes a collapsed polygon's area a tiny number of either sign, so
// the file's own jumps are not taken just because their area is positive).
void choose_pole_jumps(const detail::Periods& per, std::vector<LoopPiece>& pieces,
                       const std::vector<std::size_t>& junctions, const std::vector<int>& coords,
                       bool returns, const std::optional<Singularity>& closure_pole,
                       double expected_sign, const Tolerance& tol);

}  // namespace brepscope::analysis::measures::detail
