#include "brepscope/kernel/topology/validator.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace brepscope::topology {

namespace {

// One arena read directly: a loaded or freshly built model has no removed entities, and
// then an id names an alive entity exactly when it is in range.
template <class E>
struct Arena {
    std::span<const E> records;
    bool all_alive = true;
    std::size_t alive = 0;

    explicit Arena(std::span<const E> of) : records(of) {
        for (const E& e : records) {
            alive += e.alive ? 1 : 0;
        }
        all_alive = alive == records.size();
    }
    template <class IdT>
    bool has(IdT id) const {
        return id.valid() && id.index() < records.size() &&
               (all_alive || records[id.index()].alive);
    }
    template <class IdT>
    bool has_or_none(IdT id) const {
        return !id.valid() || has(id);
    }
    template <class IdT>
    const E& operator[](IdT id) const {
        return records[id.index()];
    }
};

// Each walk marks what it visits, and a cycle must close on its start without meeting a
// mark. Walks that are disjoint and together visit every entity of their kind are each
// exactly one cycle of the entities they belong to: the rules' lists, sorted and compared,
// hold the same sets. Every link a walk follows was found alive by references().
class Screen {
  public:
    explicit Screen(const Model& m)
        : m_(m),
          vertices_(m.vertex_records()),
          edges_(m.edge_records()),
          half_edges_(m.half_edge_records()),
          loops_(m.loop_records()),
          faces_(m.face_records()),
          shells_(m.shell_records()) {}

    bool run() {
        return references() && radial_cycles() && loop_cycles() && disk_cycles() &&
               face_loop_lists() && shell_face_lists();
    }

  private:
    bool references() {
        for (const Vertex& v : vertices_.records) {
            if (v.alive && !edges_.has_or_none(v.first_edge)) {
                return false;
            }
        }
        for (const Edge& e : edges_.records) {
            if (!e.alive) {
                continue;
            }
            if (!vertices_.has(e.start) || !vertices_.has(e.end) ||
                (!e.degenerate && !m_.contains(e.curve)) ||
                !half_edges_.has_or_none(e.first_half_edge) ||
                !edges_.has_or_none(e.next_at_start) || !edges_.has_or_none(e.next_at_end)) {
                return false;
            }
            slots_ += e.start == e.end ? 1 : 2;
        }
        for (const HalfEdge& h : half_edges_.records) {
            if (h.alive &&
                (!edges_.has(h.edge) || !loops_.has(h.loop) || !half_edges_.has(h.next) ||
                 !half_edges_.has(h.prev) || !half_edges_.has(h.radial_next) ||
                 (h.pcurve.valid() && !m_.contains(h.pcurve)))) {
                return false;
            }
        }
        for (const Loop& l : loops_.records) {
            if (l.alive &&
                (!faces_.has(l.face) ||
                 !(half_edges_.has(l.first) || (!l.first.valid() && vertices_.has(l.vertex))))) {
                return false;
            }
        }
        for (const Face& f : faces_.records) {
            if (f.alive && (!shells_.has(f.shell) || !m_.contains(f.surface) ||
                            !loops_.has_or_none(f.first_loop))) {
                return false;
            }
        }
        for (const Shell& s : shells_.records) {
            if (s.alive &&
                ((s.solid.valid() && !m_.contains(s.solid)) || !faces_.has_or_none(s.first_face))) {
                return false;
            }
        }
        for (const Instance& i : m_.instance_records()) {
            if (i.alive && !m_.contains(i.solid)) {
                return false;
            }
        }
        return true;
    }

    bool radial_cycles() {
        marks_.assign(half_edges_.records.size(), 0);
        std::size_t seen = 0;
        for (std::size_t i = 0; i < edges_.records.size(); ++i) {
            const Edge& ed = edges_.records[i];
            const HalfEdgeId first = ed.first_half_edge;
            if (!ed.alive || !first.valid()) {
                continue;
            }
            const EdgeId e = EdgeId::from_index(i);
            for (HalfEdgeId h = first;;) {
                const HalfEdge& he = half_edges_[h];
                if (he.edge != e || marks_[h.index()]) {
                    return false;
                }
                marks_[h.index()] = 1;
                ++seen;
                h = he.radial_next;
                if (h == first) {
                    break;
                }
            }
        }
        return seen == half_edges_.alive;
    }

    bool loop_cycles() {
        marks_.assign(half_edges_.records.size(), 0);
        std::size_t seen = 0;
        for (std::size_t i = 0; i < loops_.records.size(); ++i) {
            const HalfEdgeId first = loops_.records[i].first;
            if (!loops_.records[i].alive || !first.valid()) {
                continue;
            }
            const LoopId l = LoopId::from_index(i);
            for (HalfEdgeId h = first;;) {
                const HalfEdge& he = half_edges_[h];
                if (he.loop != l || marks_[h.index()]) {
                    return false;
                }
                marks_[h.index()] = 1;
                ++seen;
                const HalfEdge& next = half_edges_[he.next];
                const Edge& ed = edges_[he.edge];
                const Edge& next_ed = edges_[next.edge];
                const VertexId end = he.forward ? ed.end : ed.start;
                const VertexId next_start = next.forward ? next_ed.start : next_ed.end;
                if (next.prev != h || end != next_start) {
                    return false;
                }
                h = he.next;
                if (h == first) {
                    break;
                }
            }
        }
        return seen == half_edges_.alive;
    }

    // A slot is one end of an edge at one vertex (a closed edge has one): the disk cycle
    // of a vertex passes each of its edges' slots there once.
    bool disk_cycles() {
        marks_.assign(2 * edges_.records.size(), 0);
        std::size_t seen = 0;
        for (std::size_t i = 0; i < vertices_.records.size(); ++i) {
            const EdgeId first = vertices_.records[i].first_edge;
            if (!vertices_.records[i].alive || !first.valid()) {
                continue;
            }
            const VertexId v = VertexId::from_index(i);
            for (EdgeId e = first;;) {
                const Edge& ed = edges_[e];
                if (ed.start != v && ed.end != v) {
                    return false;
                }
                const bool at_start = ed.start == v;
                const std::size_t slot = 2 * e.index() + (at_start ? 0 : 1);
                if (marks_[slot]) {
                    return false;
                }
                marks_[slot] = 1;
                ++seen;
                e = at_start ? ed.next_at_start : ed.next_at_end;
                if (e == first) {
                    break;
                }
                if (!e.valid()) {
                    return false;
                }
            }
        }
        return seen == slots_;
    }

    // Each parent's list (a face's loops, a shell's faces): a cycle through next and prev
    // holding exactly the children that name that parent.
    template <class ParentId, class P, class C, class FirstChild, class ParentOf>
    bool lists(const Arena<P>& parents, const Arena<C>& children, FirstChild first_child,
               ParentOf parent_of) {
        marks_.assign(children.records.size(), 0);
        std::size_t seen = 0;
        for (std::size_t i = 0; i < parents.records.size(); ++i) {
            if (!parents.records[i].alive) {
                continue;
            }
            const ParentId parent = ParentId::from_index(i);
            const auto first = first_child(parents.records[i]);
            for (auto c = first; c.valid();) {
                const C& child = children[c];
                if (parent_of(child) != parent || marks_[c.index()] || !children.has(child.next) ||
                    children[child.next].prev != c) {
                    return false;
                }
                marks_[c.index()] = 1;
                ++seen;
                c = child.next;
                if (c == first) {
                    break;
                }
            }
        }
        return seen == children.alive;
    }
    bool face_loop_lists() {
        return lists<FaceId>(
            faces_, loops_, [](const Face& f) { return f.first_loop; },
            [](const Loop& l) { return l.face; });
    }
    bool shell_face_lists() {
        return lists<ShellId>(
            shells_, faces_, [](const Shell& s) { return s.first_face; },
            [](const Face& f) { return f.shell; });
    }

    const Model& m_;
    Arena<Vertex> vertices_;
    Arena<Edge> edges_;
    Arena<HalfEdge> half_edges_;
    Arena<Loop> loops_;
    Arena<Face> faces_;
    Arena<Shell> shells_;
    std::size_t slots_ = 0;
    std::vector<std::uint8_t> marks_;
};

}  // namespace

bool structure_is_sound(const Model& m) {
    return Screen(m).run();
}

}  // namespace brepscope::topology
