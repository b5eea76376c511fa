#include "tangential_intersections.hpp"

#include <algorithm>

#include "negative_support.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

// Step 3: the edge of the side face at the vertex that the cap does not use. `p` is the
// side face's half-edge of the shared edge; `forward_from_p` says whether the vertex is at
// p's end (look at what follows p) or at its start (look at what precedes it). Seams and
// degenerate edges at the vertex are stepped over.
EdgeId edge_off_cap(const Model& m, HalfEdgeId p, bool forward_from_p, FaceId cap) {
    HalfEdgeId h = p;
    for (std::size_t guard = loop_half_edges(m, m.half_edge(p).loop).size(); guard > 0; --guard) {
        h = forward_from_p ? m.half_edge(h).next : m.half_edge(h).prev;
        if (h == p)
            return {};
        const EdgeId e = m.half_edge(h).edge;
        if (!detail::model_edge(m, e))
            continue;
        const std::vector<FaceId> fs = edge_faces(m, e);
        if (std::find(fs.begin(), fs.end(), cap) != fs.end())
            return {};
        return e;
    }
    return {};
}

// Section 3.2.5 measures its angles as Section 3.2.2 defines an edge's angle, between the
// two faces' normals: 90 there is a material angle of 90 or 270, 180 a material angle of 0
// or 360 (faces tangent with opposite normals: the cusp of Figure 7 b). A smooth tangent
// edge (material angle 180, normals alike) is Figure 7 a's harmless tangency, and its cap
// has no small angle anyway: the cap's two edges at the vertex both lie in the tangent
// plane the two faces share there, so they continue each other (180 degrees). Read as a
// material angle of 180, step 4 could never follow step 1 at a three-edge vertex; only the
// cusp (fixtures tangent_round_7a and tangent_cusp_7b) gives both.
bool normals_perpendicular(double material_degrees, const Tolerance& tol) {
    return detail::near_degrees(material_degrees, 90.0, tol) ||
           detail::near_degrees(material_degrees, 270.0, tol);
}
bool normals_opposite(double material_degrees, const Tolerance& tol) {
    return detail::near_degrees(material_degrees, 0.0, tol) ||
           detail::near_degrees(material_degrees, 360.0, tol);
}

}  // namespace

std::vector<TangentialIntersection> tangential_intersections(
    const Model& m, std::span<const SmallVertexAngle> small_angles, const Tolerance& tol) {
    return tangential_intersections(m, small_angles, tol, measures::FaceSides(m, tol));
}

std::vector<TangentialIntersection> tangential_intersections(
    const Model& m, std::span<const SmallVertexAngle> small_angles, const Tolerance& tol,
    const measures::FaceSides& sides) {
    detail::DihedralCache dihedral(m, tol, sides);
    std::vector<TangentialIntersection> out;
    std::vector<bool> found(m.edge_capacity(), false);
    for (const SmallVertexAngle& s : small_angles) {
        // Step 2: the face across either edge of the cap at the vertex, at 90 degrees.
        for (const bool incoming : {true, false}) {
            const HalfEdgeId h = incoming ? s.incoming : s.outgoing;
            const EdgeId e = m.half_edge(h).edge;
            const auto p = partner(m, h);
            if (!p || !detail::model_edge(m, e))
                continue;
            const FaceId side = face_of(m, *p);
            const auto d = dihedral(e);
            if (side == s.face || !d || !normals_perpendicular(*d, tol))
                continue;
            // The partner runs the other way: the vertex is at its start when h came in.
            const EdgeId t = edge_off_cap(m, *p, !incoming, s.face);
            if (!t.valid() || found[t.index()])
                continue;
            // Step 4: the faces of a tangential intersection have opposite normals.
            const auto dt = dihedral(t);
            if (!dt || !normals_opposite(*dt, tol))
                continue;
            found[t.index()] = true;
            out.push_back({t, s.face, s.vertex, side, s.degrees, *dt});
        }
    }
    std::sort(out.begin(), out.end(),
              [](const TangentialIntersection& a, const TangentialIntersection& b) {
                  return a.edge < b.edge;
              });
    return out;
}

}  // namespace brepscope::analysis
