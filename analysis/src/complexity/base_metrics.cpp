#include "brepscope/analysis/base_metrics.hpp"

#include <algorithm>

#include "brepscope/kernel/topology/queries.hpp"

#include "cartesian_edges.hpp"
#include "inverse_topology_count.hpp"

namespace brepscope::analysis {

using namespace topology;

std::vector<FaceId> solid_faces(const Model& m, SolidId solid) {
    std::vector<FaceId> out;
    for (const ShellId s : solid_shells(m, solid)) {
        const std::vector<FaceId> fs = shell_faces(m, s);
        out.insert(out.end(), fs.begin(), fs.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

namespace {

// Every distinct edge of the solid's faces, increasing ids.
std::vector<EdgeId> all_solid_edges(const Model& m, SolidId solid) {
    std::vector<EdgeId> out;
    for (const FaceId f : solid_faces(m, solid)) {
        const std::vector<EdgeId> es = face_edges(m, f);
        out.insert(out.end(), es.begin(), es.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

std::vector<EdgeId> solid_model_edges(const Model& m, SolidId solid) {
    std::vector<EdgeId> out = all_solid_edges(m, solid);
    std::erase_if(out, [&](EdgeId e) { return is_seam(m, e) || is_degenerate(m, e); });
    return out;
}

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
