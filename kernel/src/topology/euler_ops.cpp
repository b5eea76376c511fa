// The Euler-style operations of Model: each takes a consistent structure to a consistent
// structure (radial cycles, disk cycles, loop, face and shell lists), which the property
// tests check after every step.
//
// One file past 800 lines on purpose: the operations come in inverse pairs (split_edge and
// merge_edges, split_face and merge_faces, join_loops and add_spur against
// remove_internal_edge) that are read and checked against each other, and they share the
// ring and cycle walks and the p-curve realignment that keep (u, v) images continuous
// across an operation. Split apart, each half would hold half of every pair.

#include <algorithm>
#include <cmath>

#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

namespace {

// Samples at which a p-curve kept across an edge merge is re-verified against the merged
// curve (ends included): as many as pcurve_on_surface uses to accept a p-curve.
constexpr int kPCurveCheckSamples = 9;

[[noreturn]] void fail(const std::string& what, std::vector<EntityRef> entities = {}) {
    throw TopologyError(TopologyError::Kind::precondition_failed, what, std::move(entities));
}

std::vector<HalfEdgeId> ring(const Model& m, EdgeId e) {
    std::vector<HalfEdgeId> out;
    const HalfEdgeId first = m.edge(e).first_half_edge;
    HalfEdgeId h = first;
    while (h.valid() && out.size() <= m.half_edge_capacity()) {
        out.push_back(h);
        h = m.half_edge(h).radial_next;
        if (h == first) {
            break;
        }
    }
    return out;
}

std::vector<HalfEdgeId> cycle(const Model& m, LoopId l) {
    std::vector<HalfEdgeId> out;
    const HalfEdgeId first = m.loop(l).first;
    HalfEdgeId h = first;
    while (h.valid() && out.size() <= m.half_edge_capacity()) {
        out.push_back(h);
        h = m.half_edge(h).next;
        if (h == first) {
            break;
        }
    }
    return out;
}

double tolerance_at(const Model& m, VertexId v, const Tolerance& tol) {
    return std::max(tol.linear(), m.vertex(v).tolerance);
}

}  // namespace

// -- split edge -------------------------------------------------------------------------

SplitEdge Model::split_edge(EdgeId e, double t) {
    if (!contains(e)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such edge", {ref(e)});
    }
    const Edge old = edges_[e.index()];
    if (!old.degenerate && !old.curve.valid()) {
        fail("cannot split an edge without a curve", {ref(e)});
    }
    if (!(t > old.range.lo && t < old.range.hi)) {
        fail("split parameter must lie strictly inside the edge's range", {ref(e)});
    }
    // A degenerate edge (a pole) splits at its one vertex: two pieces of its p-curves' range.
    const VertexId v =
        old.degenerate ? old.start : add_vertex(point(curves_[old.curve.index()], t));
    const bool closed = old.start == old.end;

    // The original keeps [start, v], the new edge takes [v, end].
    Interval first_part = old.same_sense ? Interval{old.range.lo, t} : Interval{t, old.range.hi};
    Interval second_part = old.same_sense ? Interval{t, old.range.hi} : Interval{old.range.lo, t};
    EdgeId e2;
    if (old.degenerate) {
        edges_[e.index()].range = first_part;
        Edge ne = old;
        ne.range = second_part;
        ne.first_half_edge = HalfEdgeId();
        ne.next_at_start = ne.next_at_end = EdgeId();
        edges_.push_back(ne);
        e2 = EdgeId::from_index(edges_.size() - 1);
        disk_insert(v, e2);
    } else {
        if (!closed) {
            disk_remove(old.end, e);
        }
        edges_[e.index()].end = v;
        edges_[e.index()].range = first_part;
        edges_[e.index()].next_at_end = EdgeId();
        disk_insert(v, e);

        Edge ne;
        ne.start = v;
        ne.end = old.end;
        ne.curve = old.curve;
        ne.range = second_part;
        ne.same_sense = old.same_sense;
        edges_.push_back(ne);
        e2 = EdgeId::from_index(edges_.size() - 1);
        disk_insert(v, e2);
        disk_insert(old.end, e2);
    }

    for (const HalfEdgeId h : ring(*this, e)) {
        const HalfEdge he = half_edges_[h.index()];
        const HalfEdgeId h2 = new_half_edge(e2, he.loop, he.forward, he.pcurve);
        if (he.forward) {  // ... h (start→v), h2 (v→end) ...
            const HalfEdgeId n = he.next;
            half_edges_[h.index()].next = h2;
            half_edges_[h2.index()].prev = h;
            half_edges_[h2.index()].next = n;
            half_edges_[n.index()].prev = h2;
        } else {  // ... h2 (end→v), h (v→start) ...
            const HalfEdgeId p = he.prev;
            half_edges_[p.index()].next = h2;
            half_edges_[h2.index()].prev = p;
            half_edges_[h2.index()].next = h;
            half_edges_[h.index()].prev = h2;
        }
    }
    return {v, e2};
}

// -- split face -------------------------------------------------------------------------

SplitFace Model::split_face(HalfEdgeId from, HalfEdgeId to, CurveId curve, const Interval& range,
                            bool same_sense, const Tolerance& tol) {
    if (!contains(from) || !contains(to)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such half-edge",
                            {ref(from), ref(to)});
    }
    const LoopId l = half_edges_[from.index()].loop;
    if (half_edges_[to.index()].loop != l || from == to) {
        fail("split_face needs two distinct half-edges of one loop", {ref(from), ref(to)});
    }
    if (!loops_[l.index()].outer) {
        fail("split_face splits an outer loop", {ref(l)});
    }
    const FaceId f = loops_[l.index()].face;
    const VertexId a = start_vertex(from);
    const VertexId b = start_vertex(to);
    const EdgeId e = add_edge(a, b, curve, range, same_sense);
    const HalfEdgeId pf = half_edges_[from.index()].prev;
    const HalfEdgeId pt = half_edges_[to.index()].prev;

    // P-curves of the two sides, each aligned with the half-edge it follows.
    const auto [pc1, pc2] = new_edge_pcurves(f, e, pf, pt, tol);

    const FaceId g =
        add_face(faces_[f.index()].shell, faces_[f.index()].surface, faces_[f.index()].same_sense);
    Loop nl;
    nl.face = g;
    nl.outer = true;
    loops_.push_back(nl);
    const LoopId l2 = LoopId::from_index(loops_.size() - 1);
    loop_list_append(g, l2);

    const HalfEdgeId h1 = new_half_edge(e, l2, true, pc1);  // a → b, closes the `to` side
    const HalfEdgeId h2 = new_half_edge(e, l, false, pc2);  // b → a, closes the `from` side
    // from ... pt, h2 | to ... pf, h1
    half_edges_[pt.index()].next = h2;
    half_edges_[h2.index()].prev = pt;
    half_edges_[h2.index()].next = from;
    half_edges_[from.index()].prev = h2;
    half_edges_[pf.index()].next = h1;
    half_edges_[h1.index()].prev = pf;
    half_edges_[h1.index()].next = to;
    half_edges_[to.index()].prev = h1;
    loops_[l.index()].first = from;
    loops_[l2.index()].first = to;
    for (HalfEdgeId h = to;;) {
        half_edges_[h.index()].loop = l2;
        h = half_edges_[h.index()].next;
        if (h == to) {
            break;
        }
    }
    return {e, g};
}

// -- p-curve realignment ------------------------------------------------------------------

void Model::realign_pcurves(LoopId loop, std::span<const HalfEdgeId> recompute,
                            const Tolerance& tol) {
    const Surface& s = surfaces_[faces_[loops_[loop.index()].face.index()].surface.index()];
    std::vector<HalfEdgeId> hs = cycle(*this, loop);
    if (hs.empty()) {
        return;
    }
    std::vector<HalfEdgeId> sorted(recompute.begin(), recompute.end());
    std::sort(sorted.begin(), sorted.end());
    auto pending = [&](HalfEdgeId h) {
        return std::binary_search(sorted.begin(), sorted.end(), h);
    };
    std::vector<std::optional<PCurve>> fresh(hs.size());
    std::size_t anchor = hs.size();
    for (std::size_t i = 0; i < hs.size(); ++i) {
        const HalfEdge& h = half_edges_[hs[i].index()];
        if (!pending(hs[i])) {
            if (anchor == hs.size() && h.pcurve.valid()) {
                anchor = i;
            }
            continue;
        }
        const Edge& e = edges_[h.edge.index()];
        if (!e.degenerate && e.curve.valid()) {
            fresh[i] = pcurve_on_surface(s, curves_[e.curve.index()], e.range, tol);
        }
    }
    if (anchor == hs.size()) {
        anchor = 0;
    }
    // Walk once around the loop from the anchor, aligning each fresh p-curve with the end
    // of the previous piece.
    std::optional<Point2> prev_end;
    for (std::size_t k = 0; k < hs.size(); ++k) {
        const std::size_t i = (anchor + k) % hs.size();
        HalfEdge& h = half_edges_[hs[i].index()];
        if (pending(hs[i])) {
            if (fresh[i]) {
                PCurve p = *fresh[i];
                if (prev_end) {
                    p = shifted(p, period_offset(s, point(p, start_parameter(hs[i])), *prev_end));
                }
                h.pcurve = add_pcurve(std::move(p));
            } else {
                h.pcurve = PCurveId();
            }
        }
        if (h.pcurve.valid()) {
            prev_end = point(pcurves_[h.pcurve.index()], end_parameter(hs[i]));
        } else {
            prev_end.reset();
        }
    }
}

// -- merge faces ------------------------------------------------------------------------

FaceId Model::merge_faces(EdgeId e, const Tolerance& tol) {
    if (!contains(e)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such edge", {ref(e)});
    }
    const std::vector<HalfEdgeId> r = ring(*this, e);
    if (r.size() != 2) {
        fail("merge_faces needs a manifold edge (two half-edges)", {ref(e)});
    }
    const FaceId fa = loops_[half_edges_[r[0].index()].loop.index()].face;
    const FaceId fb = loops_[half_edges_[r[1].index()].loop.index()].face;
    if (fa == fb) {
        fail("merge_faces needs two distinct faces (this edge is internal to one)", {ref(e)});
    }
    if (faces_[fa.index()].shell != faces_[fb.index()].shell) {
        fail("merge_faces needs two faces of one shell", {ref(fa), ref(fb)});
    }
    if (half_edges_[r[0].index()].forward == half_edges_[r[1].index()].forward) {
        fail("merge_faces needs consistently oriented faces", {ref(e)});
    }
    const FaceId f = std::min(fa, fb);
    const FaceId g = std::max(fa, fb);
    const HalfEdgeId hs = loops_[half_edges_[r[0].index()].loop.index()].face == f ? r[0] : r[1];
    const HalfEdgeId hg = hs == r[0] ? r[1] : r[0];
    const LoopId ls = half_edges_[hs.index()].loop;
    const LoopId lg = half_edges_[hg.index()].loop;
    const bool same_surface = faces_[f.index()].surface == faces_[g.index()].surface;

    // Half-edges that move from g to f (their p-curves refer to g's surface).
    std::vector<HalfEdgeId> moved;
    std::vector<LoopId> g_loops;
    for (LoopId l = faces_[g.index()].first_loop; l.valid();) {
        g_loops.push_back(l);
        for (const HalfEdgeId h : cycle(*this, l)) {
            if (h != hg) {
                moved.push_back(h);
            }
        }
        l = loops_[l.index()].next;
        if (l == faces_[g.index()].first_loop) {
            break;
        }
    }

    // Join ls and lg across the edge: ... a hs b ... and ... c hg d ... become
    // ... a d ... c b ...
    const std::vector<HalfEdgeId> lg_cycle = cycle(*this, lg);
    const HalfEdgeId a = half_edges_[hs.index()].prev, b = half_edges_[hs.index()].next;
    const HalfEdgeId c = half_edges_[hg.index()].prev, d = half_edges_[hg.index()].next;
    const bool s_alone = b == hs;
    const bool g_alone = d == hg;
    const bool joined_outer = loops_[ls.index()].outer || loops_[lg.index()].outer;
    bool joined_empty = false;
    if (s_alone && g_alone) {
        joined_empty = true;
    } else if (s_alone) {
        half_edges_[c.index()].next = d;
        half_edges_[d.index()].prev = c;
        loops_[ls.index()].first = d;
    } else if (g_alone) {
        half_edges_[a.index()].next = b;
        half_edges_[b.index()].prev = a;
        loops_[ls.index()].first = b;
    } else {
        half_edges_[a.index()].next = d;
        half_edges_[d.index()].prev = a;
        half_edges_[c.index()].next = b;
        half_edges_[b.index()].prev = c;
        loops_[ls.index()].first = b;
    }
    for (const HalfEdgeId h : lg_cycle) {
        half_edges_[h.index()].loop = ls;
    }
    for (const HalfEdgeId h : {hs, hg}) {
        half_edges_[h.index()].alive = false;
        half_edges_[h.index()].next = half_edges_[h.index()].prev = HalfEdgeId();
        half_edges_[h.index()].radial_next = HalfEdgeId();
    }
    edges_[e.index()].first_half_edge = HalfEdgeId();

    // Loops: lg disappears into ls; g's other loops move to f; g goes.
    loop_list_remove(lg);
    loops_[lg.index()].alive = false;
    for (const LoopId l : g_loops) {
        if (l != lg) {
            loop_list_remove(l);
            loop_list_append(f, l);
        }
    }
    if (joined_empty) {
        loop_list_remove(ls);
        loops_[ls.index()].alive = false;
    } else {
        loops_[ls.index()].outer = joined_outer;
    }
    face_list_remove(g);
    faces_[g.index()].alive = false;

    const VertexId v0 = edges_[e.index()].start, v1 = edges_[e.index()].end;
    remove_edge_record(e);
    remove_vertex_if_isolated(v0);
    remove_vertex_if_isolated(v1);

    if (!same_surface && !moved.empty()) {
        std::vector<LoopId> touched;
        for (const HalfEdgeId h : moved) {
            const LoopId l = half_edges_[h.index()].loop;
            if (std::find(touched.begin(), touched.end(), l) == touched.end()) {
                touched.push_back(l);
            }
        }
        for (const LoopId l : touched) {
            realign_pcurves(l, moved, tol);
        }
    }
    return f;
}

// -- remove an edge internal to a face ----------------------------------------------------

void Model::remove_internal_edge(EdgeId e, const Tolerance& tol) {
    if (!contains(e)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such edge", {ref(e)});
    }
    const std::vector<HalfEdgeId> r = ring(*this, e);
    if (r.size() != 2 || half_edges_[r[0].index()].loop != half_edges_[r[1].index()].loop) {
        fail("remove_internal_edge needs an edge used twice by one loop", {ref(e)});
    }
    const LoopId l = half_edges_[r[0].index()].loop;
    const FaceId f = loops_[l.index()].face;
    const HalfEdgeId h1 = r[0], h2 = r[1];
    const VertexId v0 = edges_[e.index()].start, v1 = edges_[e.index()].end;
    auto kill = [&](HalfEdgeId h) {
        half_edges_[h.index()].alive = false;
        half_edges_[h.index()].next = half_edges_[h.index()].prev = HalfEdgeId();
        half_edges_[h.index()].radial_next = HalfEdgeId();
    };

    const bool adjacent12 = half_edges_[h1.index()].next == h2;
    const bool adjacent21 = half_edges_[h2.index()].next == h1;
    if (adjacent12 && adjacent21) {  // the loop is just this edge, there and back
        kill(h1);
        kill(h2);
        loop_list_remove(l);
        loops_[l.index()].alive = false;
    } else if (adjacent12 || adjacent21) {  // a spur
        const HalfEdgeId x = adjacent12 ? h1 : h2;
        const HalfEdgeId y = adjacent12 ? h2 : h1;
        const HalfEdgeId p = half_edges_[x.index()].prev;
        const HalfEdgeId n = half_edges_[y.index()].next;
        half_edges_[p.index()].next = n;
        half_edges_[n.index()].prev = p;
        loops_[l.index()].first = n;
        kill(x);
        kill(y);
    } else {  // a bridge: [h1 X h2 Y] → [X] and [Y]
        const HalfEdgeId fx = half_edges_[h1.index()].next, lx = half_edges_[h2.index()].prev;
        const HalfEdgeId fy = half_edges_[h2.index()].next, ly = half_edges_[h1.index()].prev;
        half_edges_[lx.index()].next = fx;
        half_edges_[fx.index()].prev = lx;
        half_edges_[ly.index()].next = fy;
        half_edges_[fy.index()].prev = ly;
        kill(h1);
        kill(h2);
        loops_[l.index()].first = fx;
        Loop nl;
        nl.face = f;
        nl.first = fy;
        nl.outer = false;
        loops_.push_back(nl);
        const LoopId l2 = LoopId::from_index(loops_.size() - 1);
        loop_list_append(f, l2);
        for (HalfEdgeId h = fy;;) {
            half_edges_[h.index()].loop = l2;
            h = half_edges_[h.index()].next;
            if (h == fy) {
                break;
            }
        }
        // Which part is outer: the larger (u, v) area, else the larger 3D extent.
        if (loops_[l.index()].outer) {
            auto size_of = [&](LoopId id) {
                if (auto uv = uv_loop(*this, id, tol); uv && uv->closed) {
                    return std::abs(signed_area(uv->points));
                }
                Eigen::AlignedBox3d box;
                for (const Point3& p : loop_points(*this, id)) {
                    box.extend(p);
                }
                return box.isEmpty() ? 0.0 : box.diagonal().squaredNorm();
            };
            if (size_of(l2) > size_of(l)) {
                loops_[l.index()].outer = false;
                loops_[l2.index()].outer = true;
            }
        }
    }
    edges_[e.index()].first_half_edge = HalfEdgeId();
    remove_edge_record(e);
    remove_vertex_if_isolated(v0);
    remove_vertex_if_isolated(v1);
}

// -- merge edges ------------------------------------------------------------------------

EdgeId Model::merge_edges(VertexId v, const Tolerance& tol) {
    if (!contains(v)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such vertex", {ref(v)});
    }
    std::vector<EdgeId> at;
    {
        const EdgeId first = vertices_[v.index()].first_edge;
        for (EdgeId x = first; x.valid() && at.size() <= edges_.size();) {
            at.push_back(x);
            x = disk_next(x, v);
            if (x == first) {
                break;
            }
        }
    }
    if (at.size() != 2) {
        fail("merge_edges needs a vertex used by exactly two edges", {ref(v)});
    }
    const EdgeId e1 = std::min(at[0], at[1]);
    const EdgeId e2 = std::max(at[0], at[1]);
    for (const EdgeId x : {e1, e2}) {
        const Edge& ed = edges_[x.index()];
        if (ed.degenerate || !ed.curve.valid() || ed.start == ed.end) {
            fail("merge_edges needs two open, non-degenerate edges", {ref(v), ref(x)});
        }
    }
    for (const Loop& lp : loops_) {
        if (lp.alive && lp.vertex == v) {
            fail("merge_edges: the vertex also bounds a vertex loop", {ref(v)});
        }
    }
    const Edge E1 = edges_[e1.index()];
    const Edge E2 = edges_[e2.index()];
    const bool v_is_end = E1.end == v;
    const VertexId far_a = v_is_end ? E1.start : E1.end;
    const VertexId far_c = E2.start == v ? E2.end : E2.start;

    // Half-edge correspondence through v.
    const std::vector<HalfEdgeId> r1 = ring(*this, e1);
    const std::vector<HalfEdgeId> r2 = ring(*this, e2);
    std::vector<std::pair<HalfEdgeId, HalfEdgeId>> pairs;
    for (const HalfEdgeId h1 : r1) {
        const HalfEdgeId h2 =
            end_vertex(h1) == v ? half_edges_[h1.index()].next : half_edges_[h1.index()].prev;
        if (!h2.valid() || half_edges_[h2.index()].edge != e2 ||
            std::any_of(pairs.begin(), pairs.end(),
                        [&](const auto& p) { return p.second == h2; })) {
            fail("merge_edges: the two edges are not used alike by the same loops",
                 {ref(v), ref(e1), ref(e2)});
        }
        pairs.emplace_back(h1, h2);
    }
    if (pairs.size() != r2.size()) {
        fail("merge_edges: the two edges are used by different numbers of loops",
             {ref(v), ref(e1), ref(e2)});
    }

    // New parameter interval on e1's curve.
    const Curve& c1 = curves_[E1.curve.index()];
    const double t_start = E1.same_sense ? E1.range.lo : E1.range.hi;
    const double t_end = E1.same_sense ? E1.range.hi : E1.range.lo;
    const double t_a = v_is_end ? t_start : t_end;
    const double t_v = v_is_end ? t_end : t_start;
    const double s = t_v > t_a ? 1.0 : -1.0;
    double t_c = 0.0;
    if (far_c == far_a) {
        if (is_periodic(c1)) {
            t_c = t_a + s * period(c1);
        } else {
            // A closed curve that is not periodic (a B-spline whose ends meet, as writers
            // give whole intersection loops): the edge runs on to the curve's end, which
            // must be the far vertex.
            const Interval whole = range(c1);
            t_c = s > 0.0 ? whole.hi : whole.lo;
            if (!((t_c - t_v) * s > 0.0) ||
                !((point(c1, t_c) - vertices_[far_a.index()].point).norm() <=
                  tolerance_at(*this, far_a, tol))) {
                fail("merge_edges: the merged edge would close on a non-periodic curve",
                     {ref(v), ref(e1)});
            }
        }
    } else {
        const CurveProjection pr = project(c1, vertices_[far_c.index()].point, tol);
        if (!(pr.distance <= tolerance_at(*this, far_c, tol))) {
            fail("merge_edges: the far vertex is not on the surviving edge's curve",
                 {ref(v), ref(far_c), ref(e1)});
        }
        t_c = pr.parameter;
        if (is_periodic(c1)) {
            const double p = period(c1);
            t_c += std::ceil((t_v - t_c) * s / p) * s * p;
            if (!((t_c - t_v) * s > 0.0)) {
                t_c += s * p;
            }
        } else if (!((t_c - t_v) * s > 0.0)) {
            fail("merge_edges: the second edge does not continue the first",
                 {ref(v), ref(e1), ref(e2)});
        }
    }
    const Interval merged{std::min(t_a, t_c), std::max(t_a, t_c)};

    // Topology: drop e2 and v; e1 now reaches far_c.
    disk_remove(v, e1);
    disk_remove(far_a, e1);
    disk_remove(v, e2);
    disk_remove(far_c, e2);
    edges_[e2.index()].alive = false;
    edges_[e2.index()].first_half_edge = HalfEdgeId();
    Edge& ne = edges_[e1.index()];
    if (v_is_end) {
        ne.end = far_c;
    } else {
        ne.start = far_c;
    }
    ne.range = merged;
    ne.next_at_start = ne.next_at_end = EdgeId();
    disk_insert(far_a, e1);
    if (far_c != far_a) {
        disk_insert(far_c, e1);
    }
    vertices_[v.index()].alive = false;
    vertices_[v.index()].first_edge = EdgeId();

    for (const auto& [h1, h2] : pairs) {
        const PCurveId p1 = half_edges_[h1.index()].pcurve;
        const PCurveId p2 = half_edges_[h2.index()].pcurve;
        unlink_half_edge(h2);
        half_edges_[h2.index()].alive = false;
        half_edges_[h2.index()].radial_next = HalfEdgeId();
        if (!p1.valid() || p1 == p2) {
            continue;
        }
        const LoopId l = half_edges_[h1.index()].loop;
        const Surface& surf = surfaces_[faces_[loops_[l.index()].face.index()].surface.index()];
        const double dev =
            pcurve_deviation(surf, pcurves_[p1.index()], c1, merged, kPCurveCheckSamples);
        if (!(dev <= tol.linear())) {
            realign_pcurves(l, std::span<const HalfEdgeId>(&h1, 1), tol);
        }
    }
    return e1;
}

// -- p-curves of a new edge ----------------------------------------------------------------

std::pair<PCurveId, PCurveId> Model::new_edge_pcurves(FaceId f, EdgeId e, HalfEdgeId before_forward,
                                                      HalfEdgeId before_backward,
                                                      const Tolerance& tol) {
    PCurveId pc1, pc2;
    const Surface& s = surfaces_[faces_[f.index()].surface.index()];
    const Edge ne = edges_[e.index()];
    if (auto base = pcurve_on_surface(s, curves_[ne.curve.index()], ne.range, tol)) {
        auto aligned = [&](HalfEdgeId before, bool forward) -> PCurve {
            const HalfEdge& hb = half_edges_[before.index()];
            if (!hb.pcurve.valid()) {
                return *base;
            }
            const Point2 end_uv = point(pcurves_[hb.pcurve.index()], end_parameter(before));
            const double t0 = (forward == ne.same_sense) ? ne.range.lo : ne.range.hi;
            return shifted(*base, period_offset(s, point(*base, t0), end_uv));
        };
        pc1 = add_pcurve(aligned(before_forward, true));
        pc2 = add_pcurve(aligned(before_backward, false));
    }
    return {pc1, pc2};
}

// -- join loops ---------------------------------------------------------------------------

EdgeId Model::join_loops(HalfEdgeId from, HalfEdgeId to, CurveId curve, const Interval& range,
                         bool same_sense, const Tolerance& tol) {
    if (!contains(from) || !contains(to)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such half-edge",
                            {ref(from), ref(to)});
    }
    const LoopId l1 = half_edges_[from.index()].loop;
    const LoopId l2 = half_edges_[to.index()].loop;
    if (l1 == l2 || loops_[l1.index()].face != loops_[l2.index()].face) {
        fail("join_loops needs half-edges of two loops of one face", {ref(from), ref(to)});
    }
    const FaceId f = loops_[l1.index()].face;
    const EdgeId e = add_edge(start_vertex(from), start_vertex(to), curve, range, same_sense);
    const HalfEdgeId pf = half_edges_[from.index()].prev;
    const HalfEdgeId pt = half_edges_[to.index()].prev;
    const auto [pc1, pc2] = new_edge_pcurves(f, e, pf, pt, tol);
    for (const HalfEdgeId h : cycle(*this, l2)) {
        half_edges_[h.index()].loop = l1;
    }
    const HalfEdgeId h1 = new_half_edge(e, l1, true, pc1);   // a → b, into the other loop
    const HalfEdgeId h2 = new_half_edge(e, l1, false, pc2);  // b → a, back
    // ... pf, h1, to ... pt, h2, from ...
    half_edges_[pf.index()].next = h1;
    half_edges_[h1.index()].prev = pf;
    half_edges_[h1.index()].next = to;
    half_edges_[to.index()].prev = h1;
    half_edges_[pt.index()].next = h2;
    half_edges_[h2.index()].prev = pt;
    half_edges_[h2.index()].next = from;
    half_edges_[from.index()].prev = h2;
    loops_[l1.index()].first = from;
    loops_[l1.index()].outer = loops_[l1.index()].outer || loops_[l2.index()].outer;
    loops_[l2.index()].first = HalfEdgeId();
    loop_list_remove(l2);
    loops_[l2.index()].alive = false;
    return e;
}

// -- spur ---------------------------------------------------------------------------------

SplitEdge Model::add_spur(HalfEdgeId at, CurveId curve, const Interval& range, bool same_sense,
                          const Tolerance& tol, VertexId tip) {
    if (!contains(at)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such half-edge", {ref(at)});
    }
    if (!contains(curve)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such curve", {});
    }
    const LoopId l = half_edges_[at.index()].loop;
    const FaceId f = loops_[l.index()].face;
    if (tip.valid() && (!contains(tip) || vertices_[tip.index()].first_edge.valid())) {
        fail("a spur ends at a new vertex or at one no edge uses", {ref(tip)});
    }
    const double far = same_sense ? range.hi : range.lo;
    const VertexId b = tip.valid() ? tip : add_vertex(point(curves_[curve.index()], far));
    const EdgeId e = add_edge(start_vertex(at), b, curve, range, same_sense);
    const HalfEdgeId pa = half_edges_[at.index()].prev;
    // Both half-edges lie on the same stretch of surface: one p-curve serves them.
    const PCurveId pc = new_edge_pcurves(f, e, pa, pa, tol).first;
    const HalfEdgeId h1 = new_half_edge(e, l, true, pc);   // a → b
    const HalfEdgeId h2 = new_half_edge(e, l, false, pc);  // b → a
    // ... pa, h1, h2, at ...
    half_edges_[pa.index()].next = h1;
    half_edges_[h1.index()].prev = pa;
    half_edges_[h1.index()].next = h2;
    half_edges_[h2.index()].prev = h1;
    half_edges_[h2.index()].next = at;
    half_edges_[at.index()].prev = h2;
    return {b, e};
}

// -- move loop ----------------------------------------------------------------------------

void Model::move_loop(LoopId l, FaceId f) {
    if (!contains(l) || !contains(f)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such loop or face",
                            {ref(l), ref(f)});
    }
    const FaceId old = loops_[l.index()].face;
    if (loops_[l.index()].outer) {
        fail("move_loop moves inner loops only", {ref(l)});
    }
    if (faces_[old.index()].surface != faces_[f.index()].surface) {
        fail("move_loop needs two faces on one surface", {ref(old), ref(f)});
    }
    if (old == f) {
        return;
    }
    loop_list_remove(l);
    loop_list_append(f, l);
}

// -- wire edges ---------------------------------------------------------------------------

std::size_t Model::remove_wire_edges() {
    std::vector<VertexId> ends;
    std::size_t removed = 0;
    for (std::size_t i = 0; i < edges_.size(); ++i) {
        Edge& ed = edges_[i];
        if (ed.alive && !ed.first_half_edge.valid()) {
            ends.push_back(ed.start);
            ends.push_back(ed.end);
            remove_edge_record(EdgeId::from_index(i));
            ++removed;
        }
    }
    if (ends.empty()) {
        return 0;
    }
    std::vector<char> in_vertex_loop(vertices_.size(), 0);
    for (const Loop& lp : loops_) {
        if (lp.alive && lp.vertex.valid()) {
            in_vertex_loop[lp.vertex.index()] = 1;
        }
    }
    for (const VertexId v : ends) {
        if (vertices_[v.index()].alive && !vertices_[v.index()].first_edge.valid() &&
            !in_vertex_loop[v.index()]) {
            vertices_[v.index()].alive = false;
        }
    }
    return removed;
}

// -- remove face ------------------------------------------------------------------------

void Model::remove_face(FaceId f) {
    if (!contains(f)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such face", {ref(f)});
    }
    while (faces_[f.index()].first_loop.valid()) {
        const LoopId l = faces_[f.index()].first_loop;
        for (const HalfEdgeId h : cycle(*this, l)) {
            radial_remove(h);
            half_edges_[h.index()].alive = false;
            half_edges_[h.index()].next = half_edges_[h.index()].prev = HalfEdgeId();
        }
        loop_list_remove(l);
        loops_[l.index()].alive = false;
    }
    face_list_remove(f);
    faces_[f.index()].alive = false;
}

void Model::remove_solid(SolidId solid) {
    if (!contains(solid)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such solid", {ref(solid)});
    }
    for (ShellId sh = solids_[solid.index()].first_shell; sh.valid();) {
        while (shells_[sh.index()].first_face.valid()) {
            remove_face(shells_[sh.index()].first_face);
        }
        shells_[sh.index()].alive = false;
        const ShellId next = shells_[sh.index()].next;
        shells_[sh.index()].next = ShellId();
        sh = next;
    }
    solids_[solid.index()].first_shell = ShellId();
    solids_[solid.index()].alive = false;
    for (Instance& in : instances_) {
        if (in.alive && in.solid == solid) {
            in.alive = false;
        }
    }
    remove_wire_edges();
}

void Model::remove_instance(InstanceId instance) {
    if (!contains(instance)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such instance",
                            {ref(instance)});
    }
    instances_[instance.index()].alive = false;
}

void Model::remove_vertex_loop(LoopId l) {
    if (!contains(l)) {
        throw TopologyError(TopologyError::Kind::invalid_reference, "no such loop", {ref(l)});
    }
    if (loops_[l.index()].first.valid()) {
        throw TopologyError(TopologyError::Kind::precondition_failed, "not a vertex loop",
                            {ref(l)});
    }
    loop_list_remove(l);
    loops_[l.index()].alive = false;
}

}  // namespace brepscope::topology
