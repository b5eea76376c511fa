#include "brepscope/analysis/base_metrics.hpp"

#include <algorithm>

#include "brepscope/kernel/topology/queries.hpp"

#include "cartesian_edges.hpp"
#include "complexity_combination.hpp"
#include "inverse_topology_count.hpp"
#include "session/solid_faces.hpp"
#include "sweep_detection.hpp"

namespace brepscope::analysis {

using namespace topology;

BaseMetricsResult compute_base_metrics(const ViewedModel& view, SolidId solid,
                                       const Tolerance& tol) {
    return compute_base_metrics(view, solid, tol, measures::FaceSides(view.model(), tol));
}

BaseMetricsResult compute_base_metrics(const ViewedModel& view, SolidId solid, const Tolerance& tol,
                                       const measures::FaceSides& sides,
                                       const measures::FaceMeasures* measures) {
    const Model& m = view.model();
    BaseMetricsResult r;
    r.solid = solid;
    r.view = view.view();

    r.faces = solid_faces(m, solid).size();
    for (const EdgeId e : all_solid_edges(m, solid)) {
        if (is_degenerate(m, e)) {
            ++r.degenerate_edges;
        } else if (is_seam(m, e)) {
            ++r.seam_edges;
        }
    }
    const std::vector<EdgeId> edges = solid_model_edges(m, solid);
    r.edges = edges.size();
    r.metrics.inverse_topology_count = inverse_topology_count(r.faces, r.edges);

    r.cartesian_edge_count = count_cartesian_edges(m, edges, tol, sides);
    r.cartesian_ratio = edges.empty() ? 0.0
                                      : static_cast<double>(r.cartesian_edge_count) /
                                            static_cast<double>(edges.size());
    r.metrics.cartesian_edges = r.cartesian_ratio >= kCartesianRatioFloor ? r.cartesian_ratio : 0.0;
    r.cartesian_weight = cartesian_edges_weight(r.metrics.cartesian_edges);

    r.sweep = detect_sweep(m, solid, tol, sides, measures);
    r.metrics.sweep_detection = r.sweep.value;
    r.metrics.sweepable = r.sweep.sweepable;
    return r;
}

BaseMetricsResult compute_base_metrics(const Model& model, SolidId solid,
                                       const BaseMetricsOptions& options) {
    const ViewedModel view(model, options.view, options.tolerance);
    return compute_base_metrics(view, solid, options.tolerance);
}

}  // namespace brepscope::analysis
