#include "brepscope/kernel/topology/queries.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <vector>

namespace brepscope::topology {

namespace {

template <class T>
void push_unique(std::vector<T>& v, T x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) {
        v.push_back(x);
    }
}

template <class T>
void sort_unique(std::vector<T>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

std::vector<HalfEdgeId> loop_half_edges(const Model& m, LoopId loop) {
    std::vector<HalfEdgeId> out;
    const HalfEdgeId first = m.loop(loop).first;
    for (HalfEdgeId h = first; h.valid() && out.size() <= m.half_edge_capacity();) {
        out.push_back(h);
        h = m.half_edge(h).next;
        if (h == first) {
            break;
        }
    }
    return out;
}

std::vector<HalfEdgeId> edge_half_edges(const Model& m, EdgeId edge) {
    std::vector<HalfEdgeId> out;
    const HalfEdgeId first = m.edge(edge).first_half_edge;
    for (HalfEdgeId h = first; h.valid() && out.size() <= m.half_edge_capacity();) {
        out.push_back(h);
        h = m.half_edge(h).radial_next;
        if (h == first) {
            break;
        }
    }
    return out;
}

std::optional<HalfEdgeId> partner(const Model& m, HalfEdgeId h) {
    const HalfEdgeId r = m.half_edge(h).radial_next;
    if (!r.valid() || r == h || m.half_edge(r).radial_next != h) {
        return std::nullopt;
    }
    return r;
}

FaceId face_of(const Model& m, HalfEdgeId h) {
    return m.loop(m.half_edge(h).loop).face;
}

std::vector<FaceId> edge_faces(const Model& m, EdgeId edge) {
    std::vector<FaceId> out;
    for (const HalfEdgeId h : edge_half_edges(m, edge)) {
        push_unique(out, face_of(m, h));
    }
    return out;
}

std::vector<LoopId> face_loops(const Model& m, FaceId face) {
    std::vector<LoopId> out;
    const LoopId first = m.face(face).first_loop;
    for (LoopId l = first; l.valid() && out.size() <= m.loop_capacity();) {
        out.push_back(l);
        l = m.loop(l).next;
        if (l == first) {
            break;
        }
    }
    return out;
}

std::optional<LoopId> outer_loop(const Model& m, FaceId face) {
    for (const LoopId l : face_loops(m, face)) {
        if (m.loop(l).outer) {
            return l;
        }
    }
    return std::nullopt;
}

std::vector<LoopId> inner_loops(const Model& m, FaceId face) {
    std::vector<LoopId> out;
    for (const LoopId l : face_loops(m, face)) {
        if (!m.loop(l).outer) {
            out.push_back(l);
        }
    }
    return out;
}

std::vector<EdgeId> face_edges(const Model& m, FaceId face) {
    std::vector<EdgeId> out;
    for (const LoopId l : face_loops(m, face)) {
        for (const HalfEdgeId h : loop_half_edges(m, l)) {
            push_unique(out, m.half_edge(h).edge);
        }
    }
    return out;
}

std::vector<FaceId> adjacent_faces(const Model& m, FaceId face) {
    std::vector<FaceId> out;
    for (const EdgeId e : face_edges(m, face)) {
        for (const FaceId f : edge_faces(m, e)) {
            if (f != face) {
                push_unique(out, f);
            }
        }
    }
    return out;
}

std::vector<FaceId> shell_faces(const Model& m, ShellId shell) {
    std::vector<FaceId> out;
    const FaceId first = m.shell(shell).first_face;
    for (FaceId f = first; f.valid() && out.size() <= m.face_capacity();) {
        out.push_back(f);
        f = m.face(f).next;
        if (f == first) {
            break;
        }
    }
    return out;
}

std::vector<ShellId> solid_shells(const Model& m, SolidId solid) {
    std::vector<ShellId> out;
    for (ShellId s = m.solid(solid).first_shell; s.valid() && out.size() <= m.shell_capacity();
         s = m.shell(s).next) {
        out.push_back(s);
    }
    return out;
}

std::vector<EdgeId> vertex_edges(const Model& m, VertexId v) {
    std::vector<EdgeId> out;
    const EdgeId first = m.vertex(v).first_edge;
    for (EdgeId e = first; e.valid() && out.size() <= m.edge_capacity();) {
        out.push_back(e);
        const Edge& ed = m.edge(e);
        e = ed.start == v ? ed.next_at_start : ed.next_at_end;
        if (e == first) {
            break;
        }
    }
    return out;
}

VertexFan vertex_fan(const Model& m, VertexId v) {
    VertexFan fan;
    std::vector<HalfEdgeId> out;
    for (const EdgeId e : vertex_edges(m, v)) {
        const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
        if (hs.size() > 2) {
            fan.manifold = false;
        }
        for (const HalfEdgeId h : hs) {
            if (m.start_vertex(h) == v) {
                out.push_back(h);
            }
        }
    }
    std::sort(out.begin(), out.end());
    auto degenerate = [&](HalfEdgeId h) { return m.edge(m.half_edge(h).edge).degenerate; };
    auto rot = [&](HalfEdgeId h) -> std::optional<HalfEdgeId> {
        if (degenerate(h)) {
            return m.half_edge(h).next;
        }
        if (const auto p = partner(m, h)) {
            return m.half_edge(*p).next;
        }
        return std::nullopt;
    };
    auto rot_back = [&](HalfEdgeId h) -> std::optional<HalfEdgeId> {
        const HalfEdgeId p = m.half_edge(h).prev;
        if (degenerate(p)) {
            return p;
        }
        return partner(m, p);
    };
    std::vector<bool> done(out.size(), false);
    auto index_of = [&](HalfEdgeId h) -> std::optional<std::size_t> {
        const auto it = std::lower_bound(out.begin(), out.end(), h);
        if (it == out.end() || *it != h) {
            return std::nullopt;
        }
        return static_cast<std::size_t>(it - out.begin());
    };
    std::size_t fans = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
        if (done[k]) {
            continue;
        }
        ++fans;
        // Back up to the fan's start (a boundary), or stay when the fan is closed.
        HalfEdgeId start = out[k];
        bool open = false;
        for (std::size_t guard = 0; guard < out.size(); ++guard) {
            const auto b = rot_back(start);
            if (!b) {
                open = true;
                break;
            }
            const auto bi = index_of(*b);
            if (!bi || *b == out[k] || done[*bi]) {
                break;
            }
            start = *b;
        }
        HalfEdgeId h = start;
        for (std::size_t guard = 0; guard < out.size(); ++guard) {
            const auto hi = index_of(h);
            if (!hi || done[*hi]) {
                break;
            }
            done[*hi] = true;
            fan.outgoing.push_back(h);
            const auto n = rot(h);
            if (!n) {
                open = true;
                break;
            }
            h = *n;
        }
        if (open) {
            fan.closed = false;
        }
    }
    if (fans > 1) {
        fan.manifold = false;
        fan.closed = false;
    }
    return fan;
}

std::vector<FaceId> vertex_faces(const Model& m, VertexId v) {
    std::vector<FaceId> out;
    for (const HalfEdgeId h : vertex_fan(m, v).outgoing) {
        push_unique(out, face_of(m, h));
    }
    return out;
}

bool is_seam(const Model& m, EdgeId e) {
    // Two uses, as edge_half_edges() lists them, of one face; asked per edge by most
    // analyses, so the radial ring is read in place.
    const HalfEdgeId first = m.edge(e).first_half_edge;
    if (!first.valid()) {
        return false;
    }
    const HalfEdgeId second = m.half_edge(first).radial_next;
    if (!second.valid() || second == first) {
        return false;
    }
    const HalfEdgeId third = m.half_edge(second).radial_next;
    return (!third.valid() || third == first) && face_of(m, first) == face_of(m, second);
}

bool is_degenerate(const Model& m, EdgeId e) {
    return m.edge(e).degenerate;
}

bool seam_only_loop(const Model& m, LoopId l) {
    if (!m.loop(l).first.valid()) {
        return false;
    }
    bool any_seam = false;
    for (const HalfEdgeId h : loop_half_edges(m, l)) {
        const EdgeId e = m.half_edge(h).edge;
        if (m.edge(e).degenerate) {
            continue;
        }
        const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
        if (hs.size() != 2 || m.half_edge(hs[0]).loop != l || m.half_edge(hs[1]).loop != l) {
            return false;
        }
        any_seam = true;
    }
    return any_seam;
}

std::size_t use_count(const Model& m, EdgeId e) {
    return edge_half_edges(m, e).size();
}

ShellEuler shell_euler(const Model& m, ShellId shell) {
    ShellEuler r;
    std::vector<VertexId> vertices;
    std::vector<std::pair<EdgeId, FaceId>> uses;
    for (const FaceId f : shell_faces(m, shell)) {
        ++r.faces;
        for (const LoopId l : face_loops(m, f)) {
            ++r.loops;
            if (m.loop(l).vertex.valid()) {
                vertices.push_back(m.loop(l).vertex);
            }
            for (const HalfEdgeId h : loop_half_edges(m, l)) {
                uses.emplace_back(m.half_edge(h).edge, f);
            }
        }
    }
    // Uses per edge, grouped: sort (edge, face) pairs and walk the runs.
    std::sort(uses.begin(), uses.end());
    std::vector<EdgeId> free_edges;
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].first == uses[i].first) {
            ++j;
        }
        const EdgeId e = uses[i].first;
        const Edge& ed = m.edge(e);
        vertices.push_back(ed.start);
        vertices.push_back(ed.end);
        if (ed.degenerate) {
            ++r.degenerate_edges;
        } else {
            ++r.edges;
            if (j - i == 1) {
                free_edges.push_back(e);
            } else if (j - i == 2 && uses[i].second == uses[i + 1].second) {
                ++r.seam_edges;
            }
        }
        i = j;
    }
    sort_unique(vertices);
    r.vertices = vertices.size();

    // Boundaries: connected components of the free edges (union–find over vertices).
    std::vector<std::size_t> parent(vertices.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    auto find = [&](std::size_t x) {
        while (parent[x] != x) {
            x = parent[x] = parent[parent[x]];
        }
        return x;
    };
    auto idx = [&](VertexId v) {
        return static_cast<std::size_t>(std::lower_bound(vertices.begin(), vertices.end(), v) -
                                        vertices.begin());
    };
    std::vector<std::size_t> roots;
    for (const EdgeId e : free_edges) {
        parent[find(idx(m.edge(e).start))] = find(idx(m.edge(e).end));
    }
    for (const EdgeId e : free_edges) {
        roots.push_back(find(idx(m.edge(e).start)));
    }
    sort_unique(roots);
    r.boundaries = roots.size();

    r.chi = static_cast<long>(r.vertices) - static_cast<long>(r.edges) +
            2 * static_cast<long>(r.faces) - static_cast<long>(r.loops);
    const long twice_genus = 2 - r.chi - static_cast<long>(r.boundaries);
    if (twice_genus >= 0 && twice_genus % 2 == 0) {
        r.genus = twice_genus / 2;
    }
    return r;
}

TopologyCounts counts(const Model& m) {
    TopologyCounts c;
    for ([[maybe_unused]] const SolidId s : m.solids()) {
        ++c.solids;
    }
    for ([[maybe_unused]] const ShellId s : m.shells()) {
        ++c.shells;
    }
    for ([[maybe_unused]] const FaceId f : m.faces()) {
        ++c.faces;
    }
    for ([[maybe_unused]] const LoopId l : m.loops()) {
        ++c.loops;
    }
    for ([[maybe_unused]] const HalfEdgeId h : m.half_edges()) {
        ++c.half_edges;
    }
    for (const EdgeId e : m.edges()) {
        ++c.edges;
        if (is_degenerate(m, e)) {
            ++c.degenerate_edges;
        } else if (is_seam(m, e)) {
            ++c.seam_edges;
        }
    }
    c.model_edges = c.edges - c.seam_edges - c.degenerate_edges;
    for ([[maybe_unused]] const VertexId v : m.vertices()) {
        ++c.vertices;
    }
    for ([[maybe_unused]] const InstanceId i : m.instances()) {
        ++c.instances;
    }
    return c;
}

namespace {
// Distinct faces, edges (seams and degenerate edges apart) and vertices over any number of
// shells, counted through one set of marks as TopExp does.
class TopologyCounter {
  public:
    explicit TopologyCounter(const Model& m)
        : m_(m), edge_seen_(m.edge_capacity(), 0), vertex_seen_(m.vertex_capacity(), 0) {}

    void add_shell(ShellId shell) {
        ++c_.shells;
        for (FaceId f : shell_faces(m_, shell)) {
            ++c_.faces;
            for (LoopId l : face_loops(m_, f)) {
                const Loop& lp = m_.loop(l);
                if (!lp.first.valid()) {
                    see_vertex(lp.vertex);
                    continue;
                }
                for (HalfEdgeId h : loop_half_edges(m_, l)) {
                    see_edge(m_.half_edge(h).edge);
                }
            }
        }
    }
    const SolidCounts& counts() const { return c_; }

  private:
    void see_vertex(VertexId v) {
        if (v.valid() && !vertex_seen_[v.index()]) {
            vertex_seen_[v.index()] = 1;
            ++c_.vertices;
        }
    }
    void see_edge(EdgeId e) {
        if (edge_seen_[e.index()])
            return;
        edge_seen_[e.index()] = 1;
        if (is_degenerate(m_, e))
            ++c_.degenerate_edges;
        else if (is_seam(m_, e))
            ++c_.seam_edges;
        else
            ++c_.edges;
        see_vertex(m_.edge(e).start);
        see_vertex(m_.edge(e).end);
    }

    const Model& m_;
    SolidCounts c_;
    std::vector<std::uint8_t> edge_seen_, vertex_seen_;
};
}  // namespace

SolidCounts count_shell(const Model& m, ShellId shell) {
    TopologyCounter counter(m);
    counter.add_shell(shell);
    return counter.counts();
}

SolidCounts count_solid(const Model& m, SolidId solid) {
    // A void shell shares nothing with the outer one, but one set of marks serves both.
    TopologyCounter counter(m);
    for (ShellId s : solid_shells(m, solid))
        counter.add_shell(s);
    return counter.counts();
}

std::vector<std::pair<std::string, std::size_t>> surface_type_counts(const Model& m,
                                                                     SolidId solid) {
    std::map<std::string, std::size_t> counts;
    for (ShellId s : solid_shells(m, solid))
        for (FaceId f : shell_faces(m, s))
            ++counts[std::string(kind_name(m.face_surface(f)))];
    return {counts.begin(), counts.end()};
}

std::optional<EnclosureDefect> enclosure_defect(const Model& m, ShellId shell) {
    // (edge, 1 when traversed forwards) for every use; sorted, each edge's run is counted.
    std::vector<std::pair<EdgeId, int>> uses;
    for (const FaceId f : shell_faces(m, shell)) {
        for (const LoopId l : face_loops(m, f)) {
            if (!m.loop(l).first.valid()) {
                continue;  // a vertex loop
            }
            for (const HalfEdgeId h : loop_half_edges(m, l)) {
                const HalfEdge& he = m.half_edge(h);
                if (!is_degenerate(m, he.edge)) {
                    uses.emplace_back(he.edge, he.forward ? 1 : 0);
                }
            }
        }
    }
    std::sort(uses.begin(), uses.end());
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i, forward = 0;
        while (j < uses.size() && uses[j].first == uses[i].first) {
            forward += static_cast<std::size_t>(uses[j].second);
            ++j;
        }
        const std::size_t backward = (j - i) - forward;
        if (forward != backward) {
            return EnclosureDefect{uses[i].first, forward, backward};
        }
        i = j;
    }
    return std::nullopt;
}

}  // namespace brepscope::topology
