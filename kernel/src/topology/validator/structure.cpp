// The structural rules: references, radial and disk cycles, loop cycles and their vertex
// continuity, face and shell lists. They mark what is broken, and every later rule skips
// what they marked.

#include <algorithm>
#include <span>
#include <vector>

#include "checker.hpp"

namespace brepscope::topology::detail {

void Checker::references() {
    bad_he_.assign(m_.half_edge_capacity(), false);
    bad_edge_.assign(m_.edge_capacity(), false);
    bad_loop_.assign(m_.loop_capacity(), false);
    bad_face_.assign(m_.face_capacity(), false);
    for (const VertexId v : m_.vertices()) {
        const EdgeId e = m_.vertex(v).first_edge;
        if (e.valid() && !m_.contains(e)) {
            emit(DiagnosticKind::invalid_reference, ref(v), {ref(e)}, {},
                 "vertex's first edge does not exist");
        }
    }
    for (const EdgeId e : m_.edges()) {
        const Edge& ed = m_.edge(e);
        const bool ok = m_.contains(ed.start) && m_.contains(ed.end) &&
                        (ed.degenerate || m_.contains(ed.curve)) &&
                        (!ed.first_half_edge.valid() || m_.contains(ed.first_half_edge)) &&
                        (!ed.next_at_start.valid() || m_.contains(ed.next_at_start)) &&
                        (!ed.next_at_end.valid() || m_.contains(ed.next_at_end));
        if (!ok) {
            bad_edge_[e.index()] = true;
            emit(DiagnosticKind::invalid_reference, ref(e), {}, {},
                 "edge refers to a missing vertex, curve or half-edge");
        }
    }
    for (const HalfEdgeId h : m_.half_edges()) {
        const HalfEdge& he = m_.half_edge(h);
        const bool ok = m_.contains(he.edge) && m_.contains(he.loop) && m_.contains(he.next) &&
                        m_.contains(he.prev) && m_.contains(he.radial_next);
        if (!ok) {
            bad_he_[h.index()] = true;
            emit(DiagnosticKind::invalid_reference, ref(h), {}, {},
                 "half-edge refers to a missing edge, loop or neighbour");
        } else if (he.pcurve.valid() && !m_.contains(he.pcurve)) {
            emit(DiagnosticKind::invalid_reference, ref(h), {ref(he.pcurve)}, {},
                 "half-edge refers to a missing p-curve");
        }
    }
    for (const LoopId l : m_.loops()) {
        const Loop& lp = m_.loop(l);
        const bool ok = m_.contains(lp.face) &&
                        (m_.contains(lp.first) || (!lp.first.valid() && m_.contains(lp.vertex)));
        if (!ok) {
            bad_loop_[l.index()] = true;
            emit(DiagnosticKind::invalid_reference, ref(l), {}, {},
                 "loop refers to a missing face, half-edge or vertex");
        }
    }
    for (const FaceId f : m_.faces()) {
        const Face& fa = m_.face(f);
        const bool ok = m_.contains(fa.shell) && m_.contains(fa.surface) &&
                        (!fa.first_loop.valid() || m_.contains(fa.first_loop));
        if (!ok) {
            bad_face_[f.index()] = true;
            emit(DiagnosticKind::invalid_reference, ref(f), {}, {},
                 "face refers to a missing shell, surface or loop");
        }
    }
    for (const ShellId s : m_.shells()) {
        const Shell& sh = m_.shell(s);
        if ((sh.solid.valid() && !m_.contains(sh.solid)) ||
            (sh.first_face.valid() && !m_.contains(sh.first_face))) {
            emit(DiagnosticKind::invalid_reference, ref(s), {}, {},
                 "shell refers to a missing solid or face");
        }
    }
    for (const InstanceId i : m_.instances()) {
        if (!m_.contains(m_.instance(i).solid)) {
            emit(DiagnosticKind::invalid_reference, ref(i), {}, {},
                 "instance refers to a missing solid");
        }
    }
}

// Inverse indices (from the half-edges' own fields, not the cycles being checked), each
// one flat array in half-edge order.
void Checker::build_uses() {
    std::vector<std::uint32_t> by_edge(m_.edge_capacity() + 1, 0);
    std::vector<std::uint32_t> by_loop(m_.loop_capacity() + 1, 0);
    for (const HalfEdgeId h : m_.half_edges()) {
        if (!bad_he_[h.index()]) {
            ++by_edge[m_.half_edge(h).edge.index() + 1];
            ++by_loop[m_.half_edge(h).loop.index() + 1];
        }
    }
    uses_.start_at(std::move(by_edge));
    loop_members_.start_at(std::move(by_loop));
    for (const HalfEdgeId h : m_.half_edges()) {
        if (!bad_he_[h.index()]) {
            uses_.append(m_.half_edge(h).edge.index(), h);
            loop_members_.append(m_.half_edge(h).loop.index(), h);
        }
    }
}

void Checker::radial_cycles() {
    std::vector<HalfEdgeId> seen, flagged;  // per edge, reused
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()]) {
            continue;
        }
        const std::span<const HalfEdgeId> members = uses_[e.index()];
        const HalfEdgeId first = m_.edge(e).first_half_edge;
        seen.clear();
        flagged.clear();
        if (first.valid() && he_ok(first) && m_.half_edge(first).edge == e) {
            seen.push_back(first);
            HalfEdgeId x = first;
            for (;;) {
                const HalfEdgeId y = m_.half_edge(x).radial_next;
                const bool bad =
                    !he_ok(y) || m_.half_edge(y).edge != e ||
                    (y != first && std::find(seen.begin(), seen.end(), y) != seen.end());
                if (bad) {
                    flagged.push_back(x);
                    break;
                }
                if (y == first) {
                    break;
                }
                seen.push_back(y);
                x = y;
            }
        } else if (!members.empty()) {
            flagged.push_back(members.front());
        }
        for (const HalfEdgeId h : members) {
            if (std::find(seen.begin(), seen.end(), h) == seen.end() &&
                std::find(flagged.begin(), flagged.end(), h) == flagged.end()) {
                flagged.push_back(h);
            }
        }
        std::sort(flagged.begin(), flagged.end());
        for (const HalfEdgeId h : flagged) {
            emit(DiagnosticKind::partner_asymmetric, ref(h), {ref(e)}, {},
                 "half-edge is not in a proper radial cycle of its edge");
        }
    }
}

void Checker::loop_cycles() {
    cycle_of_.assign(m_.loop_capacity(), {0, 0});
    std::vector<std::uint8_t> on_cycle(m_.half_edge_capacity(), false);
    cycle_items_.reserve(m_.half_edge_capacity());
    for (const LoopId l : m_.loops()) {
        if (bad_loop_[l.index()] || !m_.loop(l).first.valid()) {
            continue;
        }
        const HalfEdgeId first = m_.loop(l).first;
        const std::size_t begin = cycle_items_.size();
        bool ok = true;
        HalfEdgeId h = first;
        for (;;) {
            if (!he_ok(h) || m_.half_edge(h).loop != l ||
                cycle_items_.size() - begin > m_.half_edge_capacity()) {
                ok = false;
                break;
            }
            cycle_items_.push_back(h);
            on_cycle[h.index()] = true;
            const HalfEdgeId n = m_.half_edge(h).next;
            if (!he_ok(n) || m_.half_edge(n).prev != h) {
                ok = false;
                break;
            }
            if (n == first) {
                break;
            }
            if (on_cycle[n.index()]) {
                ok = false;
                break;
            }
            h = n;
        }
        const std::size_t length = cycle_items_.size() - begin;
        for (std::size_t i = begin; i < cycle_items_.size(); ++i) {
            on_cycle[cycle_items_[i].index()] = false;
        }
        if (ok && length != loop_members_[l.index()].size()) {
            ok = false;
        }
        if (!ok) {
            cycle_items_.resize(begin);
            bad_loop_[l.index()] = true;
            emit(DiagnosticKind::loop_not_closed, ref(l), {ref(m_.loop(l).face)}, {},
                 "the loop's next/prev chain is not a cycle of its half-edges");
        } else {
            cycle_of_[l.index()] = {static_cast<std::uint32_t>(begin),
                                    static_cast<std::uint32_t>(length)};
        }
    }
}

void Checker::vertex_gaps() {
    for (const LoopId l : m_.loops()) {
        if (cycle_of_[l.index()].second == 0) {
            continue;
        }
        const std::span<const HalfEdgeId> hs = *cycle(l);
        double worst = 0.0;
        std::vector<EntityRef> related;
        for (std::size_t i = 0; i < hs.size(); ++i) {
            const HalfEdgeId h = hs[i], n = hs[(i + 1) % hs.size()];
            if (bad_edge_[m_.half_edge(h).edge.index()] ||
                bad_edge_[m_.half_edge(n).edge.index()]) {
                continue;
            }
            const VertexId a = m_.end_vertex(h), b = m_.start_vertex(n);
            if (a != b) {
                worst = std::max(worst, (m_.vertex(a).point - m_.vertex(b).point).norm());
                related.push_back(ref(h));
                related.push_back(ref(n));
            }
        }
        if (!related.empty()) {
            bad_loop_[l.index()] = true;
            emit(DiagnosticKind::loop_vertex_gap, ref(l), std::move(related), worst,
                 "a half-edge ends at another vertex than the next one starts at");
        }
    }
}

void Checker::disk_cycles() {
    Buckets<EdgeId> expected;
    {
        std::vector<std::uint32_t> counts(m_.vertex_capacity() + 1, 0);
        for (const EdgeId e : m_.edges()) {
            if (!bad_edge_[e.index()]) {
                const Edge& ed = m_.edge(e);
                ++counts[ed.start.index() + 1];
                if (ed.end != ed.start) {
                    ++counts[ed.end.index() + 1];
                }
            }
        }
        expected.start_at(std::move(counts));
    }
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()]) {
            continue;
        }
        const Edge& ed = m_.edge(e);
        expected.append(ed.start.index(), e);
        if (ed.end != ed.start) {
            expected.append(ed.end.index(), e);
        }
    }
    std::vector<EdgeId> got;
    for (const VertexId v : m_.vertices()) {
        got.clear();
        bool ok = true;
        const EdgeId first = m_.vertex(v).first_edge;
        for (EdgeId e = first; e.valid();) {
            if (!edge_ok(e) || got.size() > m_.edge_capacity()) {
                ok = false;
                break;
            }
            const Edge& ed = m_.edge(e);
            if (ed.start != v && ed.end != v) {
                ok = false;
                break;
            }
            got.push_back(e);
            e = ed.start == v ? ed.next_at_start : ed.next_at_end;
            if (e == first) {
                break;
            }
            if (!e.valid()) {
                ok = false;
                break;
            }
        }
        std::sort(got.begin(), got.end());
        const std::span<const EdgeId> want = expected[v.index()];
        if (!ok || !std::equal(got.begin(), got.end(), want.begin(), want.end())) {
            emit(DiagnosticKind::disk_cycle_broken, ref(v), {}, {},
                 "the vertex's edge cycle does not list exactly the edges that end there");
        }
    }
}

void Checker::lists() {
    Buckets<LoopId> loops_of;
    {
        std::vector<std::uint32_t> counts(m_.face_capacity() + 1, 0);
        for (const LoopId l : m_.loops()) {
            if (m_.contains(m_.loop(l).face)) {
                ++counts[m_.loop(l).face.index() + 1];
            }
        }
        loops_of.start_at(std::move(counts));
    }
    for (const LoopId l : m_.loops()) {
        if (m_.contains(m_.loop(l).face)) {
            loops_of.append(m_.loop(l).face.index(), l);
        }
    }
    std::vector<LoopId> got;
    for (const FaceId f : m_.faces()) {
        got.clear();
        bool ok = true;
        const LoopId first = m_.face(f).first_loop;
        for (LoopId l = first; l.valid();) {
            if (!m_.contains(l) || m_.loop(l).face != f || got.size() > m_.loop_capacity() ||
                !m_.contains(m_.loop(l).next) || m_.loop(m_.loop(l).next).prev != l) {
                ok = false;
                break;
            }
            got.push_back(l);
            l = m_.loop(l).next;
            if (l == first) {
                break;
            }
        }
        std::sort(got.begin(), got.end());
        const std::span<const LoopId> want = loops_of[f.index()];
        if (!ok || !std::equal(got.begin(), got.end(), want.begin(), want.end())) {
            bad_face_[f.index()] = true;
            emit(DiagnosticKind::list_inconsistent, ref(f), {}, {},
                 "the face's loop list does not hold exactly its loops");
        }
    }
    std::vector<std::vector<FaceId>> faces_of(m_.shell_capacity());
    for (const FaceId f : m_.faces()) {
        if (m_.contains(m_.face(f).shell)) {
            faces_of[m_.face(f).shell.index()].push_back(f);
        }
    }
    std::vector<FaceId> listed;
    for (const ShellId s : m_.shells()) {
        listed.clear();
        bool ok = true;
        const FaceId first = m_.shell(s).first_face;
        for (FaceId f = first; f.valid();) {
            if (!m_.contains(f) || m_.face(f).shell != s || listed.size() > m_.face_capacity() ||
                !m_.contains(m_.face(f).next) || m_.face(m_.face(f).next).prev != f) {
                ok = false;
                break;
            }
            listed.push_back(f);
            f = m_.face(f).next;
            if (f == first) {
                break;
            }
        }
        std::sort(listed.begin(), listed.end());
        if (!ok || listed != faces_of[s.index()]) {
            emit(DiagnosticKind::list_inconsistent, ref(s), {}, {},
                 "the shell's face list does not hold exactly its faces");
        }
    }
}

}  // namespace brepscope::topology::detail
