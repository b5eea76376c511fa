#pragma once

#include <cstddef>
#include <vector>

#include "brepscope/analysis/complexity_combination.hpp"
#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/sweep_detection.hpp"
#include "brepscope/analysis/topology_view.hpp"
#include "brepscope/analysis/viewed_model.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

struct BaseMetricsOptions {
    TopologyView view = TopologyView::maximal;
    /// The model's tolerance (a STEP import's ImportResult::tolerance).
    Tolerance tolerance;
};

/// The base side of the meshing-complexity metric for one solid, with the facts behind it.
/// The negative-metrics side extends this result; the CLI prints it.
struct BaseMetricsResult {
    topology::SolidId solid;  ///< same id in the original model and the view
    TopologyView view = TopologyView::maximal;
    /// B1, B2, B3 and the sweepable flag, ready for combine().
    BaseMetrics metrics;

    /// Topology counted on the view: F, E (model edges: seams and degenerate edges
    /// excluded, docs/complexity.md#seams-and-poles) and the excluded edges apart.
    std::size_t faces = 0, edges = 0, seam_edges = 0, degenerate_edges = 0;

    /// Cartesian edges: count, ratio over E (B3 is the ratio, or 0 below kCartesianRatioFloor)
    /// and Algorithm 3's weight of B3.
    std::size_t cartesian_edge_count = 0;
    double cartesian_ratio = 0.0;
    double cartesian_weight = 0.0;

    /// Sweep detection in full (its face ids are the view's).
    SweepResult sweep;
};

/// Counts, I, B3 and sweep detection of `solid` on an already built view (build the view
/// once per model when there are several solids). Angles are measured with each face facing
/// the way its loops say (measures::FaceSides of the view's model, built for the call), or
/// as `sides` (of the view's model) says. Face areas and boxes come from `measures` (of the
/// view's model) when given.
BaseMetricsResult compute_base_metrics(const ViewedModel& view, topology::SolidId solid,
                                       const Tolerance& tol);
BaseMetricsResult compute_base_metrics(const ViewedModel& view, topology::SolidId solid,
                                       const Tolerance& tol, const measures::FaceSides& sides,
                                       const measures::FaceMeasures* measures = nullptr);
/// Builds the view of options.view and computes the metrics on it.
BaseMetricsResult compute_base_metrics(const topology::Model& model, topology::SolidId solid,
                                       const BaseMetricsOptions& options = {});

/// The faces of a solid (every shell), increasing ids.
std::vector<topology::FaceId> solid_faces(const topology::Model& model, topology::SolidId solid);
/// The model edges of a solid's faces (seams and degenerate edges excluded), increasing ids.
std::vector<topology::EdgeId> solid_model_edges(const topology::Model& model,
                                                topology::SolidId solid);

}  // namespace brepscope::analysis
