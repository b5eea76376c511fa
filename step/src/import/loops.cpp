// A face's bounds: its loops of oriented edges (mended when one edge is flagged against
// the loop), vertex loops and poly loops.

#include "importer.hpp"

namespace brepscope::step::import_detail {

// Writers occasionally flag an ORIENTED_EDGE against its loop (a half circle written with
// .T. where the chain needs .F.), so the loop does not run end to start. When the loop as
// written is broken and exactly one choice of directions (keeping the file's wherever both
// connect, as for a closed edge) makes it a cycle, those directions are taken and the
// reversed uses are named in a warning; a loop that no choice mends is left as written.
void Importer::repair_edge_directions(const Entity& loop, std::vector<Coedge>& coedges) {
    const topology::Model& m = r_.model;
    auto start = [&](const Coedge& c) {
        return c.forward ? m.edge(c.edge).start : m.edge(c.edge).end;
    };
    auto end = [&](const Coedge& c) {
        return c.forward ? m.edge(c.edge).end : m.edge(c.edge).start;
    };
    const std::size_t n = coedges.size();
    bool connected = true;
    for (std::size_t i = 0; i < n && connected; ++i)
        connected = end(coedges[i]) == start(coedges[(i + 1) % n]);
    if (connected)
        return;
    std::optional<std::vector<Coedge>> mended;
    for (const bool flip_first : {false, true}) {
        std::vector<Coedge> c = coedges;
        if (flip_first)
            c[0].forward = !c[0].forward;
        bool ok = true;
        for (std::size_t i = 1; i < n && ok; ++i) {
            if (start(c[i]) != end(c[i - 1])) {
                c[i].forward = !c[i].forward;
                ok = start(c[i]) == end(c[i - 1]);
            }
        }
        if (!ok || end(c[n - 1]) != start(c[0]))
            continue;
        if (mended)
            return;  // two ways to mend it: the file does not say which
        mended = std::move(c);
    }
    if (!mended)
        return;
    std::string which;
    for (std::size_t i = 0; i < n; ++i) {
        if ((*mended)[i].forward != coedges[i].forward) {
            const auto id = m.source_id(topology::ref((*mended)[i].edge));
            which += std::string(which.empty() ? "" : ", ") + "#" +
                     (id ? std::to_string(*id) : std::string("?"));
        }
    }
    diag(ImportDiagnosticKind::invalid_geometry, Severity::warning, loop,
         "loop does not run end to start as written; the uses of EDGE_CURVE " + which +
             " reversed to close it");
    coedges = std::move(*mended);
}

void Importer::add_bound(const Entity& bound, FaceId f, bool flip, bool only_bound,
                         EntityIndex surface_entity) {
    used_[bound.index()] = 1;
    const K bk = kind_of(bound);
    if (bk != K::face_bound && bk != K::face_outer_bound)
        throw MapError{ImportDiagnosticKind::wrong_entity_type,
                       "bound: " + ref_name(bound) + " is not a FACE_BOUND"};
    const List bp = params(bound, 3);
    const Entity le = deref(bp[1], "bound");
    const bool orientation = boolean(bp[2], "orientation") != flip;
    const bool outer = bk == K::face_outer_bound || only_bound;
    used_[le.index()] = 1;
    ++r_.brep_entities;
    const K lk = kind_of(le);
    if (lk == K::vertex_loop) {
        const Entity ve = deref(params(le, 2)[1], "loop_vertex");
        const VertexId v = vertex(ve);
        if (!v.valid())
            throw follow_on(ve, "its vertex " + ref_name(ve) + " failed");
        const auto l = r_.model.add_vertex_loop(f, v, outer);
        r_.model.set_source_id(topology::ref(l), static_cast<std::int64_t>(le.id()));
        return;
    }
    std::vector<Coedge>& coedges = coedge_buffer_;
    coedges.clear();
    if (lk == K::edge_loop) {
        for (const Value v : list(params(le, 2)[1], "edge_list")) {
            Entity oe = deref(v, "oriented edge");
            if (kind_of(oe) != K::oriented_edge) {
                diag(ImportDiagnosticKind::wrong_entity_type, Severity::error, le,
                     "edge_list member " + ref_name(oe) + " is not an ORIENTED_EDGE; skipped");
                continue;
            }
            EdgeId ed;
            bool fwd = true;
            guarded(oe, [&] {
                const List op = params(oe, 5);
                ed = edge(deref(op[3], "edge_element"));
                fwd = boolean(op[4], "orientation");
                ++r_.brep_entities;
            });
            if (ed.valid())
                coedges.push_back({ed, fwd, {}});
        }
    } else if (lk == K::poly_loop) {
        const List pts = list(params(le, 2)[1], "polygon");
        std::vector<VertexId> vs;
        for (const Value v : pts)
            vs.push_back(vertex_at_point(deref(v, "polygon point")));
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const VertexId a = vs[i], b = vs[(i + 1) % vs.size()];
            if (a == b)
                continue;
            const std::pair<std::uint32_t, std::uint32_t> key =
                a.value() < b.value() ? std::pair{a.value(), b.value()}
                                      : std::pair{b.value(), a.value()};
            auto it = poly_edges_.find(key);
            EdgeId ed;
            if (it == poly_edges_.end()) {
                const Point3 pa = r_.model.vertex(a).point, pb = r_.model.vertex(b).point;
                const VertexId s0 = VertexId(key.first), s1 = VertexId(key.second);
                const Point3 q0 = r_.model.vertex(s0).point, q1 = r_.model.vertex(s1).point;
                (void)pa;
                (void)pb;
                const CurveId c = r_.model.add_curve(Line(q0, q1 - q0));
                ed = r_.model.add_edge(s0, s1, c, {0.0, 1.0}, true);
                r_.model.set_source_id(topology::ref(ed), static_cast<std::int64_t>(le.id()));
                poly_edges_.emplace(key, ed);
            } else {
                ed = it->second;
            }
            coedges.push_back({ed, a.value() == key.first, {}});
        }
    } else {
        throw MapError{ImportDiagnosticKind::unsupported_entity,
                       "loop " + ref_name(le) + " is not supported"};
    }
    if (coedges.empty()) {
        diag(ImportDiagnosticKind::invalid_geometry, Severity::error, le,
             "loop has no usable edges; dropped");
        return;
    }
    if (lk == K::edge_loop) {
        repair_edge_directions(le, coedges);
    }
    if (!orientation) {
        std::reverse(coedges.begin(), coedges.end());
        for (Coedge& c : coedges)
            c.forward = !c.forward;
    }
    const auto l = r_.model.add_loop(f, coedges, outer);
    r_.model.set_source_id(topology::ref(l), static_cast<std::int64_t>(le.id()));
    if (options_.attach_pcurves && lk == K::edge_loop)
        attach_pcurves(l, surface_entity);
}

}  // namespace brepscope::step::import_detail
