#include "brepscope/kernel/topology/maximal_view.hpp"

#include <algorithm>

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
    if (sf != sg && !same_underlying_surface(m.surface(sf), m.surface(sg), tol)) {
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

bool mergeable_edges(const Model& m, VertexId v, const Tolerance& tol) {
    const std::vector<EdgeId> es = vertex_edges(m, v);
    if (es.size() != 2 || es[0] == es[1]) {
        return false;
    }
    const Edge& a = m.edge(es[0]);
    const Edge& b = m.edge(es[1]);
    if (a.degenerate || b.degenerate || a.start == a.end || b.start == b.end) {
        return false;
    }
    return a.curve == b.curve || same_underlying_curve(m.curve(a.curve), m.curve(b.curve), tol);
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
            FaceId f;
            try {
                f = w.merge_faces(e, tol);
            } catch (const TopologyError&) {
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
            if (!w.contains(v) || !mergeable_edges(w, v, tol)) {
                continue;
            }
            const std::vector<EdgeId> two = vertex_edges(w, v);
            EdgeId e;
            try {
                e = w.merge_edges(v, tol);
            } catch (const TopologyError&) {
                continue;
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
