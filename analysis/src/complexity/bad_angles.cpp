#include "bad_angles.hpp"

#include "brepscope/kernel/topology/queries.hpp"

#include "negative_support.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

bool bad_angle(double degrees, const Tolerance& tol) {
    return measures::below_degrees(degrees, kSmallAngleDegrees, tol) ||
           measures::above_degrees(degrees, kLargeAngleDegrees, tol);
}

}  // namespace

std::vector<NegativeItem> bad_angles(const Model& m, std::span<const FaceId> faces,
                                     std::span<const EdgeId> edges, const Provenance& prov,
                                     const Tolerance& tol, const measures::FaceSides& sides,
                                     std::vector<SmallVertexAngle>& small_angles) {
    std::vector<NegativeItem> out;
    for (const FaceId f : faces) {
        for (const LoopId l : face_loops(m, f)) {
            for (const measures::VertexAngle& a : measures::loop_vertex_angles(m, l, tol, sides)) {
                if (!bad_angle(a.degrees, tol))
                    continue;
                if (measures::below_degrees(a.degrees, kSmallAngleDegrees, tol))
                    small_angles.push_back({f, a.vertex, a.incoming, a.outgoing, a.degrees});
                NegativeItem it;
                it.entities = {{EntityKind::face, f.value()},
                               {EntityKind::vertex, a.vertex.value()},
                               {EntityKind::edge, m.half_edge(a.incoming).edge.value()},
                               {EntityKind::edge, m.half_edge(a.outgoing).edge.value()}};
                it.step_ids = prov.step_ids(it.entities);
                it.kind = "vertex_angle";
                it.value = a.degrees;
                it.at = m.vertex(a.vertex).point;
                out.push_back(std::move(it));
            }
        }
    }
    for (const EdgeId e : edges) {
        if (!detail::model_edge(m, e))
            continue;
        const auto d = measures::dihedral_angle(m, e, tol, sides);
        if (!d || !bad_angle(*d, tol))
            continue;
        NegativeItem it;
        it.entities = {{EntityKind::edge, e.value()}};
        for (const FaceId f : edge_faces(m, e))
            it.entities.push_back({EntityKind::face, f.value()});
        it.step_ids = prov.step_ids(it.entities);
        it.kind = "dihedral_angle";
        it.value = *d;
        it.at = detail::edge_middle(m, e);
        out.push_back(std::move(it));
    }
    return out;
}

}  // namespace brepscope::analysis
