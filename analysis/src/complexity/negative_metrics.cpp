#include "brepscope/analysis/negative_metrics.hpp"

#include <array>
#include <cstdio>

#include "brepscope/analysis/measures/angles.hpp"

#include "bad_angles.hpp"
#include "bad_definitions.hpp"
#include "blend_groups.hpp"
#include "negative_support.hpp"
#include "session/solid_faces.hpp"
#include "small_features.hpp"
#include "tangential_intersections.hpp"

namespace brepscope::analysis {

using namespace topology;

NegativeMetrics NegativeMetricsResult::counts() const {
    NegativeMetrics n;
    n.small_items = small_items();
    n.bad_angles = bad_angles.size();
    n.bad_definitions = bad_definitions.size();
    n.blend_groups = blend_groups.size();
    n.tangential_intersections = tangential_intersections.size();
    return n;
}

NegativeMetricsResult compute_negative_metrics(const Model& m, SolidId solid,
                                               const Provenance& prov, SolidId file_solid,
                                               const std::vector<Diagnostic>& file_diagnostics,
                                               const NegativeOptions& options) {
    return compute_negative_metrics(m, solid, prov, file_solid, file_diagnostics, options,
                                    measures::FaceSides(m, options.tolerance));
}

NegativeMetricsResult compute_negative_metrics(const Model& m, SolidId solid,
                                               const Provenance& prov, SolidId file_solid,
                                               const std::vector<Diagnostic>& file_diagnostics,
                                               const NegativeOptions& options,
                                               const measures::FaceSides& sides) {
    const Tolerance& tol = options.tolerance;
    const double limit = kSmallFeatureFraction * options.element_size;
    const std::vector<FaceId> faces = solid_faces(m, solid);
    const std::vector<EdgeId> edges = solid_model_edges(m, solid);
    NegativeMetricsResult r;

    // 3.2.1
    EdgeLengths lengths(m);
    r.small_edges = small_edges(m, edges, limit, prov, tol, lengths);
    r.small_faces =
        small_faces(m, faces, limit, prov, tol, lengths, r.unmeasured, options.measures);
    r.close_loops = close_loops(m, faces, limit, prov, tol);

    // 3.2.2
    std::vector<SmallVertexAngle> small_angles;
    r.bad_angles = bad_angles(m, faces, edges, prov, tol, sides, small_angles);

    // 3.2.3
    r.bad_definitions = bad_definition_items(prov.file_model(), file_solid, file_diagnostics);

    // 3.2.4
    const std::vector<BlendFace> blends = detect_blend_faces(m, faces, tol, sides);
    for (const std::vector<FaceId>& g : group_blend_faces(m, blends)) {
        NegativeItem it;
        for (const FaceId f : g)
            it.entities.push_back({EntityKind::face, f.value()});
        it.step_ids = prov.step_ids(it.entities);
        it.value = static_cast<double>(g.size());
        it.at = detail::face_point(m, g.front());
        r.blend_groups.push_back(std::move(it));
    }

    // 3.2.5
    for (const TangentialIntersection& t : tangential_intersections(m, small_angles, tol, sides)) {
        NegativeItem it;
        it.entities = {{EntityKind::edge, t.edge.value()},
                       {EntityKind::face, t.cap.value()},
                       {EntityKind::vertex, t.vertex.value()},
                       {EntityKind::face, t.side.value()}};
        it.step_ids = prov.step_ids(it.entities);
        it.value = t.vertex_angle;
        it.at = m.vertex(t.vertex).point;
        std::array<char, 64> buf{};
        std::snprintf(buf.data(), buf.size(), "tangential edge dihedral %.3f deg", t.dihedral);
        it.message = buf.data();
        r.tangential_intersections.push_back(std::move(it));
    }
    return r;
}

}  // namespace brepscope::analysis
