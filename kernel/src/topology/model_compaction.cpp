// Model::compacted: a copy without removed entities and unreferenced geometry, ids
// renumbered densely in their old order. Apart from model.cpp because it shares none of
// that file's link bookkeeping: it rebuilds every arena and every link at once.

#include <utility>
#include <vector>

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

namespace {

template <class IdT, class E>
std::vector<IdT> alive_map(const std::vector<E>& v) {
    std::vector<IdT> m(v.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i].alive) {
            m[i] = IdT::from_index(n++);
        }
    }
    return m;
}

template <class IdT>
IdT remap(const std::vector<IdT>& m, IdT id) {
    return id.valid() && id.index() < m.size() ? m[id.index()] : IdT();
}

template <class IdT>
std::vector<IdT> used_map(const std::vector<bool>& used) {
    std::vector<IdT> m(used.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < used.size(); ++i) {
        if (used[i]) {
            m[i] = IdT::from_index(n++);
        }
    }
    return m;
}

}  // namespace

Model Model::compacted(Compaction* maps) const {
    Compaction c;
    c.vertex = alive_map<VertexId>(vertices_);
    c.edge = alive_map<EdgeId>(edges_);
    c.half_edge = alive_map<HalfEdgeId>(half_edges_);
    c.loop = alive_map<LoopId>(loops_);
    c.face = alive_map<FaceId>(faces_);
    c.shell = alive_map<ShellId>(shells_);
    c.solid = alive_map<SolidId>(solids_);
    c.instance = alive_map<InstanceId>(instances_);
    std::vector<bool> cu(curves_.size()), su(surfaces_.size()), pu(pcurves_.size());
    for (const Edge& e : edges_) {
        if (e.alive && contains(e.curve)) {
            cu[e.curve.index()] = true;
        }
    }
    for (const Face& f : faces_) {
        if (f.alive && contains(f.surface)) {
            su[f.surface.index()] = true;
        }
    }
    for (const HalfEdge& h : half_edges_) {
        if (h.alive && contains(h.pcurve)) {
            pu[h.pcurve.index()] = true;
        }
    }
    c.curve = used_map<CurveId>(cu);
    c.surface = used_map<SurfaceId>(su);
    c.pcurve = used_map<PCurveId>(pu);

    Model m;
    for (const Vertex& v : vertices_) {
        if (v.alive) {
            Vertex n = v;
            n.first_edge = remap(c.edge, v.first_edge);
            m.vertices_.push_back(n);
        }
    }
    for (const Edge& e : edges_) {
        if (e.alive) {
            Edge n = e;
            n.start = remap(c.vertex, e.start);
            n.end = remap(c.vertex, e.end);
            n.curve = remap(c.curve, e.curve);
            n.first_half_edge = remap(c.half_edge, e.first_half_edge);
            n.next_at_start = remap(c.edge, e.next_at_start);
            n.next_at_end = remap(c.edge, e.next_at_end);
            m.edges_.push_back(n);
        }
    }
    for (const HalfEdge& h : half_edges_) {
        if (h.alive) {
            HalfEdge n = h;
            n.edge = remap(c.edge, h.edge);
            n.loop = remap(c.loop, h.loop);
            n.next = remap(c.half_edge, h.next);
            n.prev = remap(c.half_edge, h.prev);
            n.radial_next = remap(c.half_edge, h.radial_next);
            n.pcurve = remap(c.pcurve, h.pcurve);
            m.half_edges_.push_back(n);
        }
    }
    for (const Loop& l : loops_) {
        if (l.alive) {
            Loop n = l;
            n.face = remap(c.face, l.face);
            n.first = remap(c.half_edge, l.first);
            n.vertex = remap(c.vertex, l.vertex);
            n.prev = remap(c.loop, l.prev);
            n.next = remap(c.loop, l.next);
            m.loops_.push_back(n);
        }
    }
    for (const Face& f : faces_) {
        if (f.alive) {
            Face n = f;
            n.shell = remap(c.shell, f.shell);
            n.surface = remap(c.surface, f.surface);
            n.first_loop = remap(c.loop, f.first_loop);
            n.prev = remap(c.face, f.prev);
            n.next = remap(c.face, f.next);
            m.faces_.push_back(n);
        }
    }
    for (const Shell& s : shells_) {
        if (s.alive) {
            Shell n = s;
            n.solid = remap(c.solid, s.solid);
            n.first_face = remap(c.face, s.first_face);
            // Skip removed shells in the solid's list.
            ShellId nx = s.next;
            while (nx.valid() && !shells_[nx.index()].alive) {
                nx = shells_[nx.index()].next;
            }
            n.next = remap(c.shell, nx);
            m.shells_.push_back(n);
        }
    }
    for (const Solid& s : solids_) {
        if (s.alive) {
            Solid n = s;
            ShellId f = s.first_shell;
            while (f.valid() && !shells_[f.index()].alive) {
                f = shells_[f.index()].next;
            }
            n.first_shell = remap(c.shell, f);
            m.solids_.push_back(n);
        }
    }
    for (const Instance& in : instances_) {
        if (in.alive) {
            Instance n = in;
            n.solid = remap(c.solid, in.solid);
            m.instances_.push_back(n);
        }
    }
    for (std::size_t i = 0; i < curves_.size(); ++i) {
        if (cu[i]) {
            m.curves_.push_back(curves_[i]);
        }
    }
    for (std::size_t i = 0; i < surfaces_.size(); ++i) {
        if (su[i]) {
            m.surfaces_.push_back(surfaces_[i]);
        }
    }
    for (std::size_t i = 0; i < pcurves_.size(); ++i) {
        if (pu[i]) {
            m.pcurves_.push_back(pcurves_[i]);
        }
    }
    if (!source_ids_.empty()) {
        auto copy_ids = [&](EntityKind kind, const auto& map) {
            const auto& src = source_ids_[static_cast<std::size_t>(kind)];
            for (std::size_t i = 0; i < src.size() && i < map.size(); ++i) {
                if (src[i] >= 0 && map[i].valid()) {
                    m.set_source_id({kind, map[i].value()}, src[i]);
                }
            }
        };
        copy_ids(EntityKind::vertex, c.vertex);
        copy_ids(EntityKind::edge, c.edge);
        copy_ids(EntityKind::half_edge, c.half_edge);
        copy_ids(EntityKind::loop, c.loop);
        copy_ids(EntityKind::face, c.face);
        copy_ids(EntityKind::shell, c.shell);
        copy_ids(EntityKind::solid, c.solid);
        copy_ids(EntityKind::instance, c.instance);
        copy_ids(EntityKind::curve, c.curve);
        copy_ids(EntityKind::surface, c.surface);
        copy_ids(EntityKind::pcurve, c.pcurve);
    }
    if (maps != nullptr) {
        *maps = std::move(c);
    }
    return m;
}

}  // namespace brepscope::topology
