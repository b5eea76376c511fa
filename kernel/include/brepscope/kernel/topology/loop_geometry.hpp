#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

/// Samples per curved piece (a conic or B-spline p-curve, or a 3D curve projected when a
/// half-edge has no p-curve): enough for a faithful polygon of arcs up to a full turn for
/// orientation, intersection and area purposes.
inline constexpr int kLoopSamplesPerCurvedEdge = 16;

/// The (u, v) image of a loop as a polygon: each half-edge contributes its samples in
/// traversal order (a p-curve where present, else its 3D curve projected onto the face's
/// surface), moved by whole periods so that each piece starts where the previous one
/// ended. Junction points appear once per piece (consecutive duplicates are possible).
struct UvLoop {
    std::vector<Point2> points;
    /// Index in `points` of the first sample of each half-edge, in loop order.
    std::vector<std::size_t> piece_start;
    std::vector<HalfEdgeId> pieces;
    /// The last point meets the first without a period jump (poles excepted).
    bool closed = false;
    /// Every half-edge contributed from a p-curve (none was projected).
    bool from_pcurves = true;
    /// The loop passes through a surface singularity (a pole, an apex) with no degenerate
    /// edge there: its (u, v) image jumps along the singular line by an amount the loop
    /// does not say, so areas and orientations of this polygon mean nothing.
    bool through_pole = false;
    /// The loop crosses the closing line of a surface that closes on itself without being
    /// periodic (closes_in_u / closes_in_v: a B-spline band); its image is not unwrapped
    /// there but jumps back by about the domain's length, so, as through a pole, areas,
    /// orientations and crossings of this polygon mean nothing.
    bool across_closure = false;
};

/// nullopt for a vertex loop or a loop whose links are broken.
std::optional<UvLoop> uv_loop(const Model& model, LoopId loop, const Tolerance& tol);

/// Calls of uv_loop() in this process so far (every thread): what the tests count to see
/// that an analysis, which images every face once for its measures, does not image a loop
/// a second time for the validator.
std::uint64_t uv_loops_imaged();

/// Shoelace signed area of a closed polygon (counter-clockwise positive).
double signed_area(std::span<const Point2> polygon);

/// The first pair of non-adjacent segments of a polyline that cross properly (closed: the
/// segment from the last point to the first is included). Segments are numbered by their
/// first point. Consecutive points within tol.parametric of each other count as one (a
/// junction sampled at the end of one piece and the start of the next), so the segments on
/// either side of them are adjacent. A crossing at a point for which `harmless` says true
/// (a caller's test: within the tolerance of a vertex, where two pieces' images meet a
/// round-off or a tolerance apart) is passed over.
std::optional<std::pair<std::size_t, std::size_t>> first_self_intersection(
    std::span<const Point2> points, bool closed, const Tolerance& tol = {},
    const std::function<bool(const Point2&)>& harmless = {});

/// Area of a face by Green's theorem over its loops' (u, v) polygons: the integral of
/// |Su × Sv| over the trimmed domain, positive when the loops are oriented as the face sense
/// requires (outer counter-clockwise about the face normal). nullopt when a loop does not
/// close in (u, v) (a seamless periodic band), passes through a pole without a degenerate
/// edge, or cannot be imaged.
std::optional<double> face_area(const Model& model, FaceId face, const Tolerance& tol);

/// face_area() by two much coarser rules: the finer one's value and its difference to the
/// coarser, for callers that only compare an area with a threshold, usually far from it
/// (a few percent of face_area()'s cost).
struct AreaEstimate {
    double area = 0.0;
    double error = 0.0;
};
std::optional<AreaEstimate> face_area_estimate(const Model& model, FaceId face,
                                               const Tolerance& tol);

/// face_area() and face_area_estimate() over the face's loops already imaged: uv_loop() of
/// each of its edge loops in face order, every one closed and not through a pole.
double face_area(const Model& model, FaceId face, std::span<const UvLoop> loops);
AreaEstimate face_area_estimate(const Model& model, FaceId face, std::span<const UvLoop> loops);

/// The loop of a face that geometry says is outer, for files that mark no FACE_OUTER_BOUND:
/// the loop whose closed (u, v) polygon has the largest area. nullopt when some edge loop
/// does not image to a closed polygon (a seamless periodic band has no outer loop) or the
/// face has no edge loop.
std::optional<LoopId> geometric_outer_loop(const Model& model, FaceId face, const Tolerance& tol);

/// 3D samples along a loop (vertices and curve interiors), in traversal order.
std::vector<Point3> loop_points(const Model& model, LoopId loop,
                                int samples_per_curved_edge = kLoopSamplesPerCurvedEdge);

}  // namespace brepscope::topology
