#include "brepscope/kernel/topology/model.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

namespace brepscope::topology {

void Model::no_such(const char* what) {
    throw TopologyError(TopologyError::Kind::invalid_reference, std::string("no such ") + what);
}

std::string_view to_string(EntityKind kind) {
    switch (kind) {
        case EntityKind::vertex:
            return "vertex";
        case EntityKind::edge:
            return "edge";
        case EntityKind::half_edge:
            return "half_edge";
        case EntityKind::loop:
            return "loop";
        case EntityKind::face:
            return "face";
        case EntityKind::shell:
            return "shell";
        case EntityKind::solid:
            return "solid";
        case EntityKind::instance:
            return "instance";
        case EntityKind::curve:
            return "curve";
        case EntityKind::surface:
            return "surface";
        case EntityKind::pcurve:
            return "pcurve";
    }
    return "unknown";
}

namespace {

[[noreturn]] void fail(const std::string& what, std::vector<EntityRef> entities = {}) {
    throw TopologyError(TopologyError::Kind::precondition_failed, what, std::move(entities));
}

template <class IdT>
[[noreturn]] void missing(const char* what, IdT id) {
    throw TopologyError(TopologyError::Kind::invalid_reference,
                        std::string("no such ") + what + " (or it was removed)", {ref(id)});
}

}  // namespace

// -- geometry ---------------------------------------------------------------------------

CurveId Model::add_curve(Curve c) {
    curves_.push_back(std::move(c));
    return CurveId::from_index(curves_.size() - 1);
}

SurfaceId Model::add_surface(Surface s) {
    surfaces_.push_back(std::move(s));
    return SurfaceId::from_index(surfaces_.size() - 1);
}

PCurveId Model::add_pcurve(PCurve c) {
    pcurves_.push_back(std::move(c));
    return PCurveId::from_index(pcurves_.size() - 1);
}

const Curve& Model::curve(CurveId id) const {
    if (!contains(id)) {
        missing("curve", id);
    }
    return curves_[id.index()];
}

const Surface& Model::surface(SurfaceId id) const {
    if (!contains(id)) {
        missing("surface", id);
    }
    return surfaces_[id.index()];
}

const PCurve& Model::pcurve(PCurveId id) const {
    if (!contains(id)) {
        missing("pcurve", id);
    }
    return pcurves_[id.index()];
}

std::size_t Model::capacity(EntityKind kind) const {
    switch (kind) {
        case EntityKind::vertex:
            return vertices_.size();
        case EntityKind::edge:
            return edges_.size();
        case EntityKind::half_edge:
            return half_edges_.size();
        case EntityKind::loop:
            return loops_.size();
        case EntityKind::face:
            return faces_.size();
        case EntityKind::shell:
            return shells_.size();
        case EntityKind::solid:
            return solids_.size();
        case EntityKind::instance:
            return instances_.size();
        case EntityKind::curve:
            return curves_.size();
        case EntityKind::surface:
            return surfaces_.size();
        case EntityKind::pcurve:
            return pcurves_.size();
    }
    return 0;
}

// -- making -----------------------------------------------------------------------------

SolidId Model::add_solid() {
    solids_.push_back(Solid{});
    return SolidId::from_index(solids_.size() - 1);
}

ShellId Model::add_shell(SolidId solid, bool closed, bool is_void) {
    if (solid.valid() && !contains(solid)) {
        missing("solid", solid);
    }
    Shell s;
    s.solid = solid;
    s.closed = closed;
    s.is_void = is_void;
    shells_.push_back(s);
    const ShellId id = ShellId::from_index(shells_.size() - 1);
    if (solid.valid()) {
        Solid& so = solids_[solid.index()];
        if (!so.first_shell.valid()) {
            so.first_shell = id;
        } else {
            ShellId last = so.first_shell;
            while (shells_[last.index()].next.valid()) {
                last = shells_[last.index()].next;
            }
            shells_[last.index()].next = id;
        }
    }
    return id;
}

FaceId Model::add_face(ShellId shell, SurfaceId surface, bool same_sense) {
    if (!contains(shell)) {
        missing("shell", shell);
    }
    if (!contains(surface)) {
        missing("surface", surface);
    }
    Face f;
    f.shell = shell;
    f.surface = surface;
    f.same_sense = same_sense;
    faces_.push_back(f);
    const FaceId id = FaceId::from_index(faces_.size() - 1);
    Shell& s = shells_[shell.index()];
    if (!s.first_face.valid()) {
        s.first_face = id;
        faces_[id.index()].prev = faces_[id.index()].next = id;
    } else {
        const FaceId first = s.first_face;
        const FaceId last = faces_[first.index()].prev;
        faces_[last.index()].next = id;
        faces_[id.index()].prev = last;
        faces_[id.index()].next = first;
        faces_[first.index()].prev = id;
    }
    return id;
}

VertexId Model::add_vertex(const Point3& p, double tolerance) {
    Vertex v;
    v.point = p;
    v.tolerance = tolerance;
    vertices_.push_back(v);
    return VertexId::from_index(vertices_.size() - 1);
}

EdgeId Model::add_edge(VertexId start, VertexId end, CurveId curve, const Interval& range,
                       bool same_sense) {
    if (!contains(start)) {
        missing("vertex", start);
    }
    if (!contains(end)) {
        missing("vertex", end);
    }
    if (!contains(curve)) {
        missing("curve", curve);
    }
    if (!(range.lo < range.hi) || !range.is_bounded()) {
        fail("edge range must be bounded with lo < hi", {ref(start), ref(end), ref(curve)});
    }
    Edge e;
    e.start = start;
    e.end = end;
    e.curve = curve;
    e.range = range;
    e.same_sense = same_sense;
    edges_.push_back(e);
    const EdgeId id = EdgeId::from_index(edges_.size() - 1);
    disk_insert(start, id);
    if (end != start) {
        disk_insert(end, id);
    }
    return id;
}

EdgeId Model::add_degenerate_edge(VertexId vertex, const Interval& range) {
    if (!contains(vertex)) {
        missing("vertex", vertex);
    }
    if (!(range.lo < range.hi) || !range.is_bounded()) {
        fail("degenerate edge range must be bounded with lo < hi", {ref(vertex)});
    }
    Edge e;
    e.start = e.end = vertex;
    e.range = range;
    e.degenerate = true;
    edges_.push_back(e);
    const EdgeId id = EdgeId::from_index(edges_.size() - 1);
    disk_insert(vertex, id);
    return id;
}

HalfEdgeId Model::new_half_edge(EdgeId e, LoopId l, bool forward, PCurveId pc) {
    HalfEdge h;
    h.edge = e;
    h.loop = l;
    h.forward = forward;
    h.pcurve = pc;
    half_edges_.push_back(h);
    const HalfEdgeId id = HalfEdgeId::from_index(half_edges_.size() - 1);
    radial_insert(e, id);
    return id;
}

LoopId Model::add_loop(FaceId face, std::span<const Coedge> coedges, bool outer) {
    if (!contains(face)) {
        missing("face", face);
    }
    if (coedges.empty()) {
        fail("a loop needs at least one coedge (use add_vertex_loop)", {ref(face)});
    }
    for (const Coedge& c : coedges) {
        if (!contains(c.edge)) {
            missing("edge", c.edge);
        }
        if (c.pcurve.valid() && !contains(c.pcurve)) {
            missing("pcurve", c.pcurve);
        }
    }
    Loop lp;
    lp.face = face;
    lp.outer = outer;
    loops_.push_back(lp);
    const LoopId id = LoopId::from_index(loops_.size() - 1);
    loop_list_append(face, id);
    HalfEdgeId first, prev;
    for (const Coedge& c : coedges) {
        const HalfEdgeId h = new_half_edge(c.edge, id, c.forward, c.pcurve);
        if (!first.valid()) {
            first = h;
        } else {
            half_edges_[prev.index()].next = h;
            half_edges_[h.index()].prev = prev;
        }
        prev = h;
    }
    half_edges_[prev.index()].next = first;
    half_edges_[first.index()].prev = prev;
    loops_[id.index()].first = first;
    return id;
}

LoopId Model::add_vertex_loop(FaceId face, VertexId vertex, bool outer) {
    if (!contains(face)) {
        missing("face", face);
    }
    if (!contains(vertex)) {
        missing("vertex", vertex);
    }
    Loop lp;
    lp.face = face;
    lp.vertex = vertex;
    lp.outer = outer;
    loops_.push_back(lp);
    const LoopId id = LoopId::from_index(loops_.size() - 1);
    loop_list_append(face, id);
    return id;
}

InstanceId Model::add_instance(SolidId solid, const Transform& placement, std::string name) {
    if (!contains(solid)) {
        missing("solid", solid);
    }
    Instance in;
    in.solid = solid;
    in.placement = placement;
    in.name = std::move(name);
    instances_.push_back(std::move(in));
    return InstanceId::from_index(instances_.size() - 1);
}

// -- changing geometry and flags ------------------------------------------------------------

void Model::set_face_surface(FaceId face, SurfaceId surface, bool same_sense) {
    if (!contains(face)) {
        missing("face", face);
    }
    if (!contains(surface)) {
        missing("surface", surface);
    }
    faces_[face.index()].surface = surface;
    faces_[face.index()].same_sense = same_sense;
}

void Model::set_face_sense(FaceId face, bool same_sense) {
    if (!contains(face)) {
        missing("face", face);
    }
    faces_[face.index()].same_sense = same_sense;
}

void Model::set_edge_curve(EdgeId edge, CurveId curve, const Interval& range, bool same_sense) {
    if (!contains(edge)) {
        missing("edge", edge);
    }
    if (!contains(curve)) {
        missing("curve", curve);
    }
    Edge& e = edges_[edge.index()];
    if (e.degenerate) {
        fail("a degenerate edge has no curve", {ref(edge), ref(curve)});
    }
    if (!(range.lo < range.hi) || !range.is_bounded()) {
        fail("edge range must be bounded with lo < hi", {ref(edge), ref(curve)});
    }
    e.curve = curve;
    e.range = range;
    e.same_sense = same_sense;
}

void Model::set_pcurve(HalfEdgeId half_edge, PCurveId pcurve) {
    if (!contains(half_edge)) {
        missing("half-edge", half_edge);
    }
    if (pcurve.valid() && !contains(pcurve)) {
        missing("pcurve", pcurve);
    }
    half_edges_[half_edge.index()].pcurve = pcurve;
}

void Model::set_loop_outer(LoopId loop, bool outer) {
    if (!contains(loop)) {
        missing("loop", loop);
    }
    loops_[loop.index()].outer = outer;
}

void Model::move_vertex(VertexId vertex, const Point3& point) {
    if (!contains(vertex)) {
        missing("vertex", vertex);
    }
    vertices_[vertex.index()].point = point;
}

void Model::replace_curve(CurveId id, Curve c) {
    if (!contains(id)) {
        missing("curve", id);
    }
    curves_[id.index()] = std::move(c);
}

void Model::replace_surface(SurfaceId id, Surface s) {
    if (!contains(id)) {
        missing("surface", id);
    }
    surfaces_[id.index()] = std::move(s);
}

// -- links ------------------------------------------------------------------------------

EdgeId& Model::disk_next(EdgeId e, VertexId v) {
    Edge& ed = edges_[e.index()];
    return ed.start == v ? ed.next_at_start : ed.next_at_end;
}

void Model::disk_insert(VertexId v, EdgeId e) {
    Vertex& vx = vertices_[v.index()];
    if (!vx.first_edge.valid()) {
        vx.first_edge = e;
        disk_next(e, v) = e;
        return;
    }
    EdgeId last = vx.first_edge;
    for (std::size_t guard = 0; guard <= edges_.size(); ++guard) {
        const EdgeId n = disk_next(last, v);
        if (n == vx.first_edge || !n.valid()) {
            break;
        }
        last = n;
    }
    disk_next(last, v) = e;
    disk_next(e, v) = vx.first_edge;
}

void Model::disk_remove(VertexId v, EdgeId e) {
    Vertex& vx = vertices_[v.index()];
    if (!vx.first_edge.valid()) {
        return;
    }
    const EdgeId after = disk_next(e, v);
    if (after == e) {
        if (vx.first_edge == e) {
            vx.first_edge = EdgeId();
        }
        disk_next(e, v) = EdgeId();
        return;
    }
    EdgeId p = vx.first_edge;
    for (std::size_t guard = 0; guard <= edges_.size(); ++guard) {
        const EdgeId n = disk_next(p, v);
        if (n == e) {
            disk_next(p, v) = after;
            break;
        }
        if (!n.valid() || n == vx.first_edge) {
            break;
        }
        p = n;
    }
    if (vx.first_edge == e) {
        vx.first_edge = after;
    }
    disk_next(e, v) = EdgeId();
}

void Model::radial_insert(EdgeId e, HalfEdgeId h) {
    Edge& ed = edges_[e.index()];
    if (!ed.first_half_edge.valid()) {
        ed.first_half_edge = h;
        half_edges_[h.index()].radial_next = h;
        return;
    }
    HalfEdgeId last = ed.first_half_edge;
    for (std::size_t guard = 0; guard <= half_edges_.size(); ++guard) {
        const HalfEdgeId n = half_edges_[last.index()].radial_next;
        if (n == ed.first_half_edge || !n.valid()) {
            break;
        }
        last = n;
    }
    half_edges_[last.index()].radial_next = h;
    half_edges_[h.index()].radial_next = ed.first_half_edge;
}

void Model::radial_remove(HalfEdgeId h) {
    HalfEdge& he = half_edges_[h.index()];
    Edge& ed = edges_[he.edge.index()];
    const HalfEdgeId after = he.radial_next;
    if (after == h) {
        if (ed.first_half_edge == h) {
            ed.first_half_edge = HalfEdgeId();
        }
    } else {
        HalfEdgeId p = ed.first_half_edge;
        for (std::size_t guard = 0; guard <= half_edges_.size(); ++guard) {
            const HalfEdgeId n = half_edges_[p.index()].radial_next;
            if (n == h) {
                half_edges_[p.index()].radial_next = after;
                break;
            }
            if (!n.valid() || n == ed.first_half_edge) {
                break;
            }
            p = n;
        }
        if (ed.first_half_edge == h) {
            ed.first_half_edge = after;
        }
    }
    he.radial_next = HalfEdgeId();
}

void Model::loop_list_append(FaceId f, LoopId l) {
    Face& fa = faces_[f.index()];
    Loop& lp = loops_[l.index()];
    lp.face = f;
    if (!fa.first_loop.valid()) {
        fa.first_loop = l;
        lp.prev = lp.next = l;
        return;
    }
    const LoopId first = fa.first_loop;
    const LoopId last = loops_[first.index()].prev;
    loops_[last.index()].next = l;
    lp.prev = last;
    lp.next = first;
    loops_[first.index()].prev = l;
}

void Model::loop_list_remove(LoopId l) {
    Loop& lp = loops_[l.index()];
    Face& fa = faces_[lp.face.index()];
    if (lp.next == l) {
        fa.first_loop = LoopId();
    } else {
        loops_[lp.prev.index()].next = lp.next;
        loops_[lp.next.index()].prev = lp.prev;
        if (fa.first_loop == l) {
            fa.first_loop = lp.next;
        }
    }
    lp.prev = lp.next = LoopId();
}

void Model::face_list_remove(FaceId f) {
    Face& fa = faces_[f.index()];
    Shell& s = shells_[fa.shell.index()];
    if (fa.next == f) {
        s.first_face = FaceId();
    } else {
        faces_[fa.prev.index()].next = fa.next;
        faces_[fa.next.index()].prev = fa.prev;
        if (s.first_face == f) {
            s.first_face = fa.next;
        }
    }
    fa.prev = fa.next = FaceId();
}

void Model::unlink_half_edge(HalfEdgeId h) {
    HalfEdge& he = half_edges_[h.index()];
    Loop& lp = loops_[he.loop.index()];
    if (he.next == h) {
        lp.first = HalfEdgeId();
    } else {
        half_edges_[he.prev.index()].next = he.next;
        half_edges_[he.next.index()].prev = he.prev;
        if (lp.first == h) {
            lp.first = he.next;
        }
    }
    he.next = he.prev = HalfEdgeId();
}

void Model::remove_edge_record(EdgeId e) {
    Edge& ed = edges_[e.index()];
    disk_remove(ed.start, e);
    if (ed.end != ed.start) {
        disk_remove(ed.end, e);
    }
    ed.alive = false;
}

void Model::remove_vertex_if_isolated(VertexId v) {
    if (vertices_[v.index()].alive && !vertices_[v.index()].first_edge.valid()) {
        for (const Loop& l : loops_) {
            if (l.alive && l.vertex == v) {
                return;  // still bounds a face as a vertex loop
            }
        }
        vertices_[v.index()].alive = false;
    }
}

// -- reading ----------------------------------------------------------------------------

VertexId Model::start_vertex(HalfEdgeId h) const {
    const HalfEdge& he = half_edge(h);
    const Edge& e = edge(he.edge);
    return he.forward ? e.start : e.end;
}

VertexId Model::end_vertex(HalfEdgeId h) const {
    const HalfEdge& he = half_edge(h);
    const Edge& e = edge(he.edge);
    return he.forward ? e.end : e.start;
}

double Model::start_parameter(HalfEdgeId h) const {
    const HalfEdge& he = half_edge(h);
    const Edge& e = edge(he.edge);
    const double at_start = e.same_sense ? e.range.lo : e.range.hi;
    const double at_end = e.same_sense ? e.range.hi : e.range.lo;
    return he.forward ? at_start : at_end;
}

double Model::end_parameter(HalfEdgeId h) const {
    const HalfEdge& he = half_edge(h);
    const Edge& e = edge(he.edge);
    const double at_start = e.same_sense ? e.range.lo : e.range.hi;
    const double at_end = e.same_sense ? e.range.hi : e.range.lo;
    return he.forward ? at_end : at_start;
}

void Model::set_source_id(EntityRef entity, std::int64_t step_id) {
    if (source_ids_.empty()) {
        source_ids_.resize(kEntityKindCount);
    }
    auto& v = source_ids_[static_cast<std::size_t>(entity.kind)];
    if (v.size() <= entity.index) {
        v.resize(std::max<std::size_t>(entity.index + 1, capacity(entity.kind)), -1);
    }
    v[entity.index] = step_id;
}

std::optional<std::int64_t> Model::source_id(EntityRef entity) const {
    if (source_ids_.empty()) {
        return std::nullopt;
    }
    const auto& v = source_ids_[static_cast<std::size_t>(entity.kind)];
    if (entity.index >= v.size() || v[entity.index] < 0) {
        return std::nullopt;
    }
    return v[entity.index];
}

// -- footprint --------------------------------------------------------------------------

namespace {

template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

std::size_t heap_bytes(const BSplineCurve& c) {
    return vector_bytes(c.knots()) + vector_bytes(c.poles()) + vector_bytes(c.weights());
}

std::size_t heap_bytes(const Curve& c) {
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        return heap_bytes(*b);
    }
    return 0;
}

std::size_t heap_bytes(const Surface& s) {
    return std::visit(
        [](const auto& k) -> std::size_t {
            using K = std::decay_t<decltype(k)>;
            if constexpr (std::is_same_v<K, BSplineSurface>) {
                return vector_bytes(k.u_knots()) + vector_bytes(k.v_knots()) +
                       vector_bytes(k.poles()) + vector_bytes(k.weights());
            } else if constexpr (std::is_same_v<K, SurfaceOfRevolution> ||
                                 std::is_same_v<K, SurfaceOfExtrusion>) {
                return heap_bytes(k.swept_curve());
            } else {
                return 0;  // analytic kinds hold no heap (an offset's basis is shared)
            }
        },
        s);
}

}  // namespace

std::size_t Model::memory_bytes() const {
    std::size_t n = sizeof(Model);
    n += vector_bytes(vertices_) + vector_bytes(edges_) + vector_bytes(half_edges_) +
         vector_bytes(loops_) + vector_bytes(faces_) + vector_bytes(shells_) +
         vector_bytes(solids_) + vector_bytes(instances_) + vector_bytes(curves_) +
         vector_bytes(surfaces_) + vector_bytes(pcurves_) + vector_bytes(source_ids_);
    for (const auto& v : source_ids_) {
        n += vector_bytes(v);
    }
    for (const Curve& c : curves_) {
        n += heap_bytes(c);
    }
    for (const Surface& s : surfaces_) {
        n += heap_bytes(s);
    }
    for (const PCurve& p : pcurves_) {
        if (const auto* b = std::get_if<PBSpline>(&p)) {
            n += sizeof(BSplineCurve) + heap_bytes(b->curve());
        }
    }
    for (const Instance& in : instances_) {
        n += in.name.capacity() > 15 ? in.name.capacity() : 0;
    }
    return n;
}

}  // namespace brepscope::topology
