#include "brepscope/analysis/measures/lengths.hpp"

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

double edge_length(const Model& m, EdgeId e) {
    const Edge& ed = m.edge(e);
    if (ed.degenerate || !m.contains(ed.curve)) {
        return 0.0;
    }
    return length(m.curve(ed.curve), ed.range);
}

double loop_perimeter(const Model& m, LoopId l, Seams seams) {
    double sum = 0.0;
    for (const HalfEdgeId h : loop_half_edges(m, l)) {
        const EdgeId e = m.half_edge(h).edge;
        if (seams == Seams::exclude && is_seam(m, e)) {
            continue;
        }
        sum += edge_length(m, e);
    }
    return sum;
}

double face_perimeter(const Model& m, FaceId f, Seams seams) {
    double sum = 0.0;
    for (const LoopId l : face_loops(m, f)) {
        sum += loop_perimeter(m, l, seams);
    }
    return sum;
}

}  // namespace brepscope::analysis::measures
