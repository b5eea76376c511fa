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
    std::size_t alive = 0;

    explicit Arena(std::span<const E> of) : records(of) {
        for (const E& e : records) {
            alive += e.alive ? 1 : 0;
        }
    }
    bool all_alive() const { return alive == records.size(); }
    template <class IdT>
    bool has(IdT id) const {
        return id.valid() && id.index() < records.size() &&
               (all_alive() || records[id.index()].alive);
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
        return cycles<EdgeId>(
            edges_, half_edges_, [](const Edge& e) { return e.first_half_edge; },
            [](const HalfEdge& h) { return h.edge; },
            [](const HalfEdge& h, HalfEdgeId) { return h.radial_next; });
    }

    bool loop_cycles() {
        return cycles<LoopId>(
            loops_, half_edges_, [](const Loop& l) { return l.first; },
            [](const HalfEdge& h) { return h.loop; },
            [this](const HalfEdge& he, HalfEdgeId h) {
                const HalfEdge& next = half_edges_[he.next];
                const Edge& ed = edges_[he.edge];
                const Edge& next_ed = edges_[next.edge];
                const VertexId end = he.forward ? ed.end : ed.start;
                const VertexId next_start = next.forward ? next_ed.start : next_ed.end;
                return next.prev == h && end == next_start ? he.next : HalfEdgeId();
            });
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

    // Each parent's cycle of children (an edge's radial cycle, a loop's half-edges, a face's
    // loops, a shell's faces), from the parent's first child through `next` (an invalid id
    // where the link is broken), holding exactly the children that name that parent.
    template <class ParentId, class P, class C, class FirstChild, class ParentOf, class Next>
    bool cycles(const Arena<P>& parents, const Arena<C>& children, FirstChild first_child,
                ParentOf parent_of, Next next) {
        marks_.assign(children.records.size(), 0);
        std::size_t seen = 0;
        for (std::size_t i = 0; i < parents.records.size(); ++i) {
            const auto first = first_child(parents.records[i]);
            if (!parents.records[i].alive || !first.valid()) {
                continue;
            }
            const ParentId parent = ParentId::from_index(i);
            for (auto c = first;;) {
                const C& child = children[c];
                if (parent_of(child) != parent || marks_[c.index()]) {
                    return false;
                }
                marks_[c.index()] = 1;
                ++seen;
                c = next(child, c);
                if (!c.valid()) {
                    return false;
                }
                if (c == first) {
                    break;
                }
            }
        }
        return seen == children.alive;
    }
    // A list's link: to an alive child that links back.
    template <class C, class ChildId>
    static ChildId linked(const Arena<C>& children, const C& child, ChildId c) {
        return children.has(child.next) && children[child.next].prev == c ? child.next : ChildId();
    }
    bool face_loop_lists() {
        return cycles<FaceId>(
            faces_, loops_, [](const Face& f) { return f.first_loop; },
            [](const Loop& l) { return l.face; },
            [this](const Loop& l, LoopId id) { return linked(loops_, l, id); });
    }
    bool shell_face_lists() {
        return cycles<ShellId>(
            shells_, faces_, [](const Shell& s) { return s.first_face; },
            [](const Face& f) { return f.shell; },
            [this](const Face& f, FaceId id) { return linked(faces_, f, id); });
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
