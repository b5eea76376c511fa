#pragma once

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis::measures {

/// The closest pair of points between two sets of edges, with where they are. An invalid
/// edge id with t = 0 marks a vertex (a vertex loop, or a degenerate edge's pole).
struct ClosestPair {
    double distance = 0.0;
    Point3 a = Point3::Zero(), b = Point3::Zero();
    topology::EdgeId edge_a, edge_b;
    double t_a = 0.0, t_b = 0.0;
};

/// Polyline segments per curved edge for the bounding-volume search; the exact minimum is
/// then found by local refinement on the curves (alternating global projections), so this
/// only needs to separate the candidate pairs.
inline constexpr int kDistanceSegmentsPerCurvedEdge = 64;

/// An edge's polyline for the distance search: kDistanceSegmentsPerCurvedEdge segments (one
/// for a line), its curve parameters, and a bound on its distance from the curve.
struct EdgePolyline {
    std::vector<Point3> points;
    std::vector<double> params;
    double sag = 0.0;
};

/// Each edge's polyline sampled when first asked for and kept: the negative metrics ask about
/// the same edges many times (every pair of a face's loops, every candidate opposite edge of
/// a blend face), and the sampling is most of a query's cost. Fills on use: not thread-safe.
/// `model` must outlive it.
class EdgePolylines {
  public:
    explicit EdgePolylines(const topology::Model& model);
    ~EdgePolylines();
    EdgePolylines(const EdgePolylines&) = delete;
    EdgePolylines& operator=(const EdgePolylines&) = delete;
    /// Edge e's polyline (e must have a curve and a bounded range).
    const EdgePolyline& operator()(topology::EdgeId e) const;

    /// The distance search's index over an edge's segments (internal), built on first use:
    /// an edge is searched against many others (every edge of a blend candidate's face).
    struct SegmentIndex;
    const SegmentIndex& edge_index(topology::EdgeId e) const;
    /// The same over a loop's edges (and vertices): every pair of a face's loops is asked.
    const SegmentIndex& loop_index(topology::LoopId l) const;

  private:
    const topology::Model* model_;
    // Only the edges asked about: a search over one solid's faces must not cost the whole
    // model's size (one per solid of an assembly), nor does a one-off query.
    mutable std::map<topology::EdgeId, EdgePolyline> cache_;
    mutable std::map<topology::EdgeId, std::unique_ptr<SegmentIndex>> edge_indices_;
    mutable std::map<topology::LoopId, std::unique_ptr<SegmentIndex>> loop_indices_;
};

/// Minimum 3D distance between two edges.
std::optional<ClosestPair> edge_distance(const topology::Model& model, topology::EdgeId a,
                                         topology::EdgeId b, const Tolerance& tol);
/// The same with the polylines of `polylines` (built on `model`).
std::optional<ClosestPair> edge_distance(const topology::Model& model, topology::EdgeId a,
                                         topology::EdgeId b, const Tolerance& tol,
                                         const EdgePolylines& polylines);
/// Minimum 3D distance between two loops (seams skipped; a degenerate edge or a vertex loop
/// counts as its vertex). A bounding-volume hierarchy over boundary segments prunes the
/// search, then the best candidate edge pairs are refined on the exact curves.
std::optional<ClosestPair> loop_distance(const topology::Model& model, topology::LoopId a,
                                         topology::LoopId b, const Tolerance& tol);
std::optional<ClosestPair> loop_distance(const topology::Model& model, topology::LoopId a,
                                         topology::LoopId b, const Tolerance& tol,
                                         const EdgePolylines& polylines);

}  // namespace brepscope::analysis::measures
