#include "brepscope/kernel/topology/maximal_view.hpp"

#include <algorithm>

#include "brepscope/kernel/curve_join.hpp"
#include "brepscope/kernel/surface_join.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/geometry_match.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::topology {

namespace {

std::optional<Vector3> face_normal_at(const Model& m, FaceId f, const Point3& p,
                                      const Tolerance& tol) {
    const Surface& s = m.face_surface(f);
    const SurfaceProjection pr = project(s, p, tol);
    auto n = unit_normal(s, pr.u, pr.v, tol);
    if (n && !m.face(f).same_sense) {
        *n = -*n;
    }
    return n;
}

// Two B-spline faces on pieces of one surface (cut along a knot line, or trimmed apart):
// the surface holding both, with the parametrisation of the face that survives a merge
// (the smaller id, see Model::merge_faces) kept over its part.
std::optional<BSplineSurface> joined_pieces(const Model& m, FaceId f, FaceId g,
                                            const Tolerance& tol) {
    const auto* a = std::get_if<BSplineSurface>(&m.face_surface(std::min(f, g)));
    const auto* b = std::get_if<BSplineSurface>(&m.face_surface(std::max(f, g)));
    if (a == nullptr || b == nullptr) {
        return std::nullopt;
    }
    return join_surfaces(*a, *b, tol);
}

bool mergeable_faces(const Model& m, EdgeId e, const Tolerance& tol) {
    const Edge& ed = m.edge(e);
    if (ed.degenerate || !ed.curve.valid()) {
        return false;
    }
    const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
    if (hs.size() != 2 || m.half_edge(hs[0]).forward == m.half_edge(hs[1]).forward) {
        return false;
    }
    const FaceId f = face_of(m, hs[0]), g = face_of(m, hs[1]);
    if (f == g || m.face(f).shell != m.face(g).shell) {
        return false;
    }
    const SurfaceId sf = m.face(f).surface, sg = m.face(g).surface;
    if (sf != sg && !same_underlying_surface(m.surface(sf), m.surface(sg), tol) &&
        !joined_pieces(m, f, g, tol)) {
        return false;
    }
    const Point3 p = point(m.curve(ed.curve), 0.5 * (ed.range.lo + ed.range.hi));
    const auto nf = face_normal_at(m, f, p, tol);
    const auto ng = face_normal_at(m, g, p, tol);
    return nf && ng && nf->dot(*ng) > 0.0;
}

// An edge with both half-edges in one loop that the merged face does not need.
bool removable_internal(const Model& m, EdgeId e) {
    const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
    if (hs.size() != 2 || m.half_edge(hs[0]).loop != m.half_edge(hs[1]).loop) {
        return false;
    }
    if (m.half_edge(hs[0]).next == hs[1] || m.half_edge(hs[1]).next == hs[0]) {
        return true;  // a spur
    }
    const Surface& s = m.face_surface(face_of(m, hs[0]));
    return !is_u_periodic(s) && !is_v_periodic(s);  // a bridge; on a periodic face, a seam
}

// A vertex that a maximal edge runs through: apart from seams, exactly two open edges meet
// there, and they bound the same faces. The seams (a periodic face's seam that the writer
// happened to run through the vertex) are conventions, not model edges; they go first,
// when each is a bridge of its loop (removing it leaves two loops: a band face without
// seam), so the two edges can become one.
struct Junction {
    EdgeId a, b;
    std::vector<EdgeId> seams;
};

std::optional<Junction> junction_at(const Model& m, VertexId v) {
    Junction j;
    std::vector<EdgeId> others;
    for (const EdgeId e : vertex_edges(m, v)) {
        std::vector<EdgeId>& into = is_seam(m, e) ? j.seams : others;
        if (std::find(into.begin(), into.end(), e) == into.end()) {
            into.push_back(e);
        }
    }
    if (others.size() != 2) {
        return std::nullopt;
    }
    j.a = others[0];
    j.b = others[1];
    for (const EdgeId e : others) {
        const Edge& ed = m.edge(e);
        if (ed.degenerate || !ed.curve.valid() || ed.start == ed.end) {
            return std::nullopt;
        }
    }
    std::vector<FaceId> fa = edge_faces(m, j.a), fb = edge_faces(m, j.b);
    std::sort(fa.begin(), fa.end());
    std::sort(fb.begin(), fb.end());
    if (fa != fb) {
        return std::nullopt;
    }
    for (const EdgeId s : j.seams) {
        const std::vector<HalfEdgeId> hs = edge_half_edges(m, s);
        const Edge& ed = m.edge(s);
        if (ed.start == ed.end || hs.size() != 2 ||
            m.half_edge(hs[0]).loop != m.half_edge(hs[1]).loop ||
            m.half_edge(hs[0]).next == hs[1] || m.half_edge(hs[1]).next == hs[0]) {
            return std::nullopt;
        }
    }
    return j;
}

// Puts the smaller-id edge of the junction on one B-spline through both edges, from its
// far end through `v` (see join_curves), so that merge_edges can extend it over the
// other. Their p-curves belonged to the old curves and go. False when the curves cannot
// be joined exactly.
bool join_at(Model& m, VertexId v, EdgeId a, EdgeId b, const Tolerance& tol) {
    const EdgeId e1 = std::min(a, b), e2 = std::max(a, b);
    const Edge E1 = m.edge(e1), E2 = m.edge(e2);
    const CurvePiece pieces[2] = {
        {&m.curve(E1.curve), E1.range, E1.end == v ? !E1.same_sense : E1.same_sense},
        {&m.curve(E2.curve), E2.range, E2.start == v ? !E2.same_sense : E2.same_sense}};
    const std::optional<BSplineCurve> joined = join_curves(pieces, tol);
    if (!joined) {
        return false;
    }
    Edge& ne = m.raw(e1);
    ne.curve = m.add_curve(*joined);
    ne.range = {0.0, E1.range.length()};
    ne.same_sense = E1.end == v;  // runs from its far end (parameter 0) to v, or back
    for (const EdgeId e : {e1, e2}) {
        for (const HalfEdgeId h : edge_half_edges(m, e)) {
            m.raw(h).pcurve = PCurveId();
        }
    }
    return true;
}

}  // namespace

MaximalView maximal_view(const Model& model, const Tolerance& tol) {
    Model w = model;
    const std::size_t nf = w.face_capacity(), ne = w.edge_capacity(), nv = w.vertex_capacity();
    std::vector<FaceId> face_owner(nf);
    std::vector<std::vector<FaceId>> face_group(nf);
    for (const FaceId f : w.faces()) {
        face_owner[f.index()] = f;
        face_group[f.index()] = {f};
    }
    std::vector<EdgeId> edge_owner(ne);
    std::vector<std::vector<EdgeId>> edge_group(ne);
    for (const EdgeId e : w.edges()) {
        edge_owner[e.index()] = e;
        edge_group[e.index()] = {e};
    }
    std::vector<FaceId> vanished(ne);

    // Maximal faces.
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < ne; ++i) {
            const EdgeId e = EdgeId::from_index(i);
            if (!w.contains(e) || !mergeable_faces(w, e, tol)) {
                continue;
            }
            const std::vector<FaceId> two = edge_faces(w, e);
            // B-spline pieces: the survivor first moves onto the surface holding both (its
            // own p-curves still hold there; the other face's are recomputed on it).
            const FaceId keep = std::min(two[0], two[1]), other = std::max(two[0], two[1]);
            const SurfaceId kept_surface = w.face(keep).surface;
            if (kept_surface != w.face(other).surface &&
                !same_underlying_surface(w.surface(kept_surface), w.face_surface(other), tol)) {
                if (auto joined = joined_pieces(w, keep, other, tol)) {
                    w.raw(keep).surface = w.add_surface(std::move(*joined));
                }
            }
            FaceId f;
            try {
                f = w.merge_faces(e, tol);
            } catch (const TopologyError&) {
                w.raw(keep).surface = kept_surface;
                continue;
            }
            const FaceId g = two[0] == f ? two[1] : two[0];
            for (const FaceId o : face_group[g.index()]) {
                face_owner[o.index()] = f;
            }
            auto& grp = face_group[f.index()];
            grp.insert(grp.end(), face_group[g.index()].begin(), face_group[g.index()].end());
            std::sort(grp.begin(), grp.end());
            face_group[g.index()].clear();
            vanished[i] = f;
            edge_owner[i] = EdgeId();
            changed = true;
            for (bool again = true; again;) {
                again = false;
                for (const EdgeId x : face_edges(w, f)) {
                    if (removable_internal(w, x)) {
                        w.remove_internal_edge(x, tol);
                        vanished[x.index()] = f;
                        for (const EdgeId o : edge_group[x.index()]) {
                            edge_owner[o.index()] = EdgeId();
                            vanished[o.index()] = f;
                        }
                        again = true;
                        break;
                    }
                }
            }
        }
    }

    // Maximal edges.
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < nv; ++i) {
            const VertexId v = VertexId::from_index(i);
            if (!w.contains(v)) {
                continue;
            }
            const std::optional<Junction> j = junction_at(w, v);
            if (!j) {
                continue;
            }
            const Edge& ea = w.edge(j->a);
            const Edge& eb = w.edge(j->b);
            const bool same_curve = ea.curve == eb.curve ||
                                    same_underlying_curve(w.curve(ea.curve), w.curve(eb.curve), tol);
            // Between two faces the two edges are one intersection whatever their curves; on a
            // sheet's free boundary they may be two sides meeting at a corner.
            if (!same_curve && edge_faces(w, j->a).size() != 2) {
                continue;
            }
            // Removing seams and re-curving an edge are undone when the merge fails.
            const bool edits = !j->seams.empty() || !same_curve;
            Model before = edits ? w : Model();
            std::vector<FaceId> seam_faces;
            const std::vector<EdgeId> two = {j->a, j->b};
            EdgeId e;
            try {
                for (const EdgeId s : j->seams) {
                    seam_faces.push_back(edge_faces(w, s).front());
                    w.remove_internal_edge(s, tol);
                }
                if (!same_curve && !join_at(w, v, j->a, j->b, tol)) {
                    throw TopologyError(TopologyError::Kind::precondition_failed,
                                        "curves not joinable");
                }
                e = w.merge_edges(v, tol);
            } catch (const std::exception&) {  // a topology or geometry refusal
                if (edits) {
                    w = std::move(before);
                }
                continue;
            }
            for (std::size_t k = 0; k < j->seams.size(); ++k) {
                const EdgeId s = j->seams[k];
                for (const EdgeId o : edge_group[s.index()]) {
                    edge_owner[o.index()] = EdgeId();
                    vanished[o.index()] = seam_faces[k];
                }
                edge_group[s.index()].clear();
            }
            const EdgeId gone = two[0] == e ? two[1] : two[0];
            for (const EdgeId o : edge_group[gone.index()]) {
                edge_owner[o.index()] = e;
            }
            auto& grp = edge_group[e.index()];
            grp.insert(grp.end(), edge_group[gone.index()].begin(), edge_group[gone.index()].end());
            std::sort(grp.begin(), grp.end());
            edge_group[gone.index()].clear();
            changed = true;
        }
    }

    MaximalView view;
    Compaction c;
    view.model = w.compacted(&c);
    view.face_map.assign(nf, FaceId());
    view.face_origins.assign(view.model.face_capacity(), {});
    for (std::size_t i = 0; i < nf; ++i) {
        const FaceId owner = face_owner[i];
        if (owner.valid() && c.face[owner.index()].valid()) {
            view.face_map[i] = c.face[owner.index()];
            view.face_origins[view.face_map[i].index()].push_back(FaceId::from_index(i));
        }
    }
    view.edge_map.assign(ne, EdgeId());
    view.vanished_into.assign(ne, FaceId());
    view.edge_origins.assign(view.model.edge_capacity(), {});
    for (std::size_t i = 0; i < ne; ++i) {
        const EdgeId owner = edge_owner[i];
        if (owner.valid() && c.edge[owner.index()].valid()) {
            view.edge_map[i] = c.edge[owner.index()];
            view.edge_origins[view.edge_map[i].index()].push_back(EdgeId::from_index(i));
        } else if (vanished[i].valid()) {
            const FaceId f = face_owner[vanished[i].index()];
            view.vanished_into[i] = f.valid() ? c.face[f.index()] : FaceId();
        }
    }
    view.vertex_map.assign(nv, VertexId());
    for (std::size_t i = 0; i < nv; ++i) {
        view.vertex_map[i] = c.vertex[i];
    }
    return view;
}

}  // namespace brepscope::topology
