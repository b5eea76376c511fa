#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/interval.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/ids.hpp"
#include "brepscope/kernel/topology/pcurve.hpp"

namespace brepscope::topology {

// ---------------------------------------------------------------------------------------
// Entities. Every link is a typed index into the owning Model's arenas; a removed entity
// stays in its arena with alive == false until the model is compacted, so ids held by a
// caller never silently change meaning.
// ---------------------------------------------------------------------------------------

/// A point of the model. `tolerance` is the STEP/CAD vertex tolerance (0: the model's).
struct Vertex {
    Point3 point = Point3::Zero();
    double tolerance = 0.0;
    EdgeId first_edge;  ///< entry of the vertex's disk cycle (edges that end here)
    bool alive = true;
};

/// A bounded piece of a 3D curve between two vertices. The edge runs from `start` to `end`;
/// with same_sense it follows the curve from range.lo to range.hi, otherwise from range.hi
/// to range.lo (STEP's EDGE_CURVE.same_sense). A closed edge (a full circle) has
/// start == end. A degenerate edge (at a sphere pole or cone apex) has no 3D curve, one
/// vertex, and a range that parametrises its half-edges' p-curves only.
struct Edge {
    VertexId start, end;
    CurveId curve;  ///< invalid for a degenerate edge
    Interval range;
    HalfEdgeId first_half_edge;  ///< entry of the radial cycle (invalid: a wire edge)
    EdgeId next_at_start;        ///< disk cycle of `start`
    EdgeId next_at_end;          ///< disk cycle of `end` (unused when start == end)
    bool same_sense = true;
    bool degenerate = false;
    bool alive = true;
};

/// One use of an edge by a loop (STEP's ORIENTED_EDGE / a coedge). `forward` means the loop
/// traverses the edge from its start to its end. `radial_next` links the half-edges of one
/// edge in a cycle: two for a manifold edge (each the other's partner), one for a free
/// edge, more for a non-manifold edge.
struct HalfEdge {
    EdgeId edge;
    LoopId loop;
    HalfEdgeId next, prev, radial_next;
    PCurveId pcurve;  ///< optional 2D curve in the face's (u, v), same-parameter as the edge
    bool forward = true;
    bool alive = true;
};

/// A closed boundary of a face: a cycle of half-edges, or a single vertex (STEP's
/// VERTEX_LOOP, first == invalid). `outer` is the FACE_OUTER_BOUND classification.
struct Loop {
    FaceId face;
    HalfEdgeId first;
    VertexId vertex;  ///< the vertex of a vertex loop
    LoopId prev, next;
    bool outer = true;
    bool alive = true;
};

/// A bounded piece of a surface. The face normal is the surface normal when same_sense,
/// its opposite otherwise; loops run counter-clockwise about the face normal (outer) or
/// clockwise (inner), the material on their left.
struct Face {
    ShellId shell;
    SurfaceId surface;
    LoopId first_loop;
    FaceId prev, next;  ///< in the shell's face list
    bool same_sense = true;
    bool alive = true;
};

/// A connected set of faces; `closed` as declared (STEP CLOSED_SHELL vs OPEN_SHELL), checked
/// by the validator. A void shell bounds a cavity of its solid.
struct Shell {
    SolidId solid;  ///< invalid for a free shell (a sheet body or a loose STEP shell)
    FaceId first_face;
    ShellId next;  ///< in the solid's shell list
    bool closed = true;
    bool is_void = false;
    bool alive = true;
};

/// A lump: one outer shell followed by void shells.
struct Solid {
    ShellId first_shell;
    bool alive = true;
};

/// An assembly occurrence: a solid definition placed by a rigid motion. The definition is
/// shared by all its instances, never copied.
struct Instance {
    SolidId solid;
    Transform placement = Transform::Identity();
    std::string name;
    bool alive = true;
};

/// One element of a loop under construction: an edge, its direction, its p-curve.
struct Coedge {
    EdgeId edge;
    bool forward = true;
    PCurveId pcurve;
};

/// Why a topological operation refused to run. Carries the entities involved.
class TopologyError : public std::runtime_error {
  public:
    enum class Kind {
        invalid_reference,    ///< an id out of range or naming a removed entity
        precondition_failed,  ///< the operation does not apply to these entities
    };
    TopologyError(Kind kind, const std::string& message, std::vector<EntityRef> entities = {})
        : std::runtime_error(message), kind_(kind), entities_(std::move(entities)) {}
    Kind kind() const { return kind_; }
    const std::vector<EntityRef>& entities() const { return entities_; }

  private:
    Kind kind_;
    std::vector<EntityRef> entities_;
};

/// Result of Model::split_edge: the new vertex and the new edge (from the vertex to the old
/// end); the original edge keeps its id and now ends at the new vertex.
struct SplitEdge {
    VertexId vertex;
    EdgeId edge;
};

/// Result of Model::split_face: the new edge and the new face.
struct SplitFace {
    EdgeId edge;
    FaceId face;
};

/// Old-to-new id maps of Model::compacted(); an invalid id marks a dropped entity.
struct Compaction;

namespace testing {
struct UncheckedAccess;
}  // namespace testing

/// Iterates the alive ids of one arena in increasing order.
template <class IdT, class Entity>
class AliveIds {
  public:
    class iterator {
      public:
        using value_type = IdT;
        using difference_type = std::ptrdiff_t;
        iterator() = default;
        iterator(const std::vector<Entity>* v, std::size_t i) : v_(v), i_(i) { skip(); }
        IdT operator*() const { return IdT::from_index(i_); }
        iterator& operator++() {
            ++i_;
            skip();
            return *this;
        }
        iterator operator++(int) {
            iterator old = *this;
            ++*this;
            return old;
        }
        friend bool operator==(const iterator& a, const iterator& b) { return a.i_ == b.i_; }

      private:
        void skip() {
            while (i_ < v_->size() && !(*v_)[i_].alive) {
                ++i_;
            }
        }
        const std::vector<Entity>* v_ = nullptr;
        std::size_t i_ = 0;
    };
    explicit AliveIds(const std::vector<Entity>& v) : v_(&v) {}
    iterator begin() const { return {v_, 0}; }
    iterator end() const { return {v_, v_->size()}; }

  private:
    const std::vector<Entity>* v_;
};

/// A boundary representation: arenas of topology and geometry with typed ids.
///
/// Geometry (3D curves, surfaces, p-curves) is stored by value in arenas and shared by id.
/// The make_* operations keep the structure consistent (radial cycles, disk cycles, loop,
/// face and shell lists); the Euler-style operations (split/merge) keep it consistent too.
/// The operations that change one entity's geometry or flags (set_face_surface, move_vertex,
/// ...) check the ids they are given but leave the geometry's agreement with the topology
/// to the validator, as add_edge does. Nothing here hands out a mutable entity: a link
/// changed by hand would break the cycles every walk relies on. Tests that corrupt a model
/// on purpose reach its records through testing::UncheckedAccess, which is theirs alone.
class Model {
  public:
    // -- geometry arenas --------------------------------------------------------------
    CurveId add_curve(Curve c);
    SurfaceId add_surface(Surface s);
    PCurveId add_pcurve(PCurve c);
    const Curve& curve(CurveId id) const;
    const Surface& surface(SurfaceId id) const;
    const PCurve& pcurve(PCurveId id) const;
    std::size_t curve_count() const { return curves_.size(); }
    std::size_t surface_count() const { return surfaces_.size(); }
    std::size_t pcurve_count() const { return pcurves_.size(); }

    // -- making topology --------------------------------------------------------------
    SolidId add_solid();
    /// A shell of `solid` (appended to its shell list; the first is the outer shell), or a
    /// free shell when `solid` is invalid.
    ShellId add_shell(SolidId solid, bool closed = true, bool is_void = false);
    FaceId add_face(ShellId shell, SurfaceId surface, bool same_sense = true);
    VertexId add_vertex(const Point3& p, double tolerance = 0.0);
    /// An edge on `curve` over `range` (lo < hi). Not checked geometrically: the validator
    /// reports vertices off the curve's ends.
    EdgeId add_edge(VertexId start, VertexId end, CurveId curve, const Interval& range,
                    bool same_sense = true);
    /// A degenerate edge at `vertex` (a pole): no 3D curve; `range` parametrises p-curves.
    EdgeId add_degenerate_edge(VertexId vertex, const Interval& range);
    /// A loop of `face` from its coedges, in order. Continuity is not required here (an
    /// importer reads what the file says); the validator reports gaps.
    LoopId add_loop(FaceId face, std::span<const Coedge> coedges, bool outer = true);
    LoopId add_vertex_loop(FaceId face, VertexId vertex, bool outer = false);
    InstanceId add_instance(SolidId solid, const Transform& placement, std::string name = {});

    // -- Euler-style operations (each keeps every structural invariant) ------------------
    /// Splits `edge` at curve parameter t (strictly inside its range): every half-edge of the
    /// edge is split too, in every loop that uses it; p-curves are shared by both pieces. A
    /// degenerate edge splits into two degenerate edges at its vertex (SplitEdge::vertex is
    /// that vertex), each with its part of the range.
    SplitEdge split_edge(EdgeId edge, double t);
    /// Adds an edge inside face `face` from the start vertex of `from` to the start vertex of
    /// `to` (two half-edges of one outer loop), on curve `curve` over `range`, and splits the
    /// face in two: the loop part from `from` stays with `face`, the part from `to` goes to
    /// a new face on the same surface. Inner loops stay with `face`. P-curves of the new
    /// half-edges are computed with pcurve_on_surface() when possible.
    SplitFace split_face(HalfEdgeId from, HalfEdgeId to, CurveId curve, const Interval& range,
                         bool same_sense, const Tolerance& tol);
    /// Removes the manifold edge between two distinct faces of one shell and merges the two
    /// faces (their loops join across the edge); the face with the smaller id survives and
    /// keeps its surface. The faces are assumed to lie on one surface (the maximal view
    /// checks that); p-curves of the absorbed face are kept when both faces share a surface
    /// id, recomputed on the survivor's surface otherwise (dropped when that fails).
    /// Vertices left without edges are removed. Returns the surviving face.
    FaceId merge_faces(EdgeId edge, const Tolerance& tol);
    /// Removes an edge whose two half-edges belong to one loop: a spur (the half-edges are
    /// consecutive; its dangling vertex goes too) or a bridge (the loop splits into two
    /// loops; the one with the larger (u, v) area, or 3D extent, stays outer).
    void remove_internal_edge(EdgeId edge, const Tolerance& tol);
    /// Merges the two edges at `vertex` (which no other edge uses) into one; the edge with
    /// the smaller id survives with its curve, extended to the far end of the other (found by
    /// projecting that vertex onto the curve). Every half-edge of one edge must be followed
    /// through `vertex` by a half-edge of the other in the same loop. Returns the survivor.
    EdgeId merge_edges(VertexId vertex, const Tolerance& tol);
    /// Adds an edge inside a face from the start vertex of `from` to the start vertex of `to`,
    /// which lie on two different loops of that face (its outer loop and a hole, or two
    /// holes): the two loops become one, outer when either was, that uses the new edge once
    /// each way (Euler's "make edge, kill ring": the face count stays). P-curves as split_face.
    EdgeId join_loops(HalfEdgeId from, HalfEdgeId to, CurveId curve, const Interval& range,
                      bool same_sense, const Tolerance& tol);
    /// Adds an edge from the start vertex of `at` into its face, ending at a new vertex at the
    /// curve's far end (a spur: its two half-edges follow each other in `at`'s loop, the way
    /// out then the way back), or at `tip` when given: a vertex no edge uses (one a removed
    /// vertex loop left). Returns the end vertex and the edge.
    SplitEdge add_spur(HalfEdgeId at, CurveId curve, const Interval& range, bool same_sense,
                       const Tolerance& tol, VertexId tip = {});
    /// Moves an inner loop to another face on the same surface: after a split, a hole belongs
    /// to the piece that holds it.
    void move_loop(LoopId loop, FaceId face);
    /// Removes every edge that no loop uses (a wire edge, as removing faces leaves them) and
    /// the vertices left with no edge and no vertex loop. Returns how many edges went.
    std::size_t remove_wire_edges();
    /// Removes a face, its loops and half-edges; its edges stay (possibly as free edges).
    void remove_face(FaceId face);
    /// Removes a solid: its shells and their faces, the instances placing it, and the edges
    /// and vertices no other face uses.
    void remove_solid(SolidId solid);
    /// Removes an assembly occurrence; the solid it placed stays.
    void remove_instance(InstanceId instance);
    /// Removes a vertex loop from its face; the vertex stays.
    void remove_vertex_loop(LoopId loop);

    // -- changing geometry and flags (ids checked; geometry left to the validator) --------
    /// Puts a face on a surface, facing `same_sense`. Its p-curves stay: only the caller
    /// knows whether they still hold on that surface (set_pcurve drops or replaces them).
    void set_face_surface(FaceId face, SurfaceId surface, bool same_sense);
    /// Sets which way a face faces with respect to its surface. Its loops stay as they run:
    /// making the normal agree with them is the caller's part.
    void set_face_sense(FaceId face, bool same_sense);
    /// Puts a non-degenerate edge on a curve over `range` (lo < hi, as add_edge), running
    /// with it when `same_sense`. Its vertices and p-curves stay, as for set_face_surface.
    void set_edge_curve(EdgeId edge, CurveId curve, const Interval& range, bool same_sense);
    /// Attaches a p-curve to a half-edge, or detaches its p-curve when `pcurve` is invalid.
    void set_pcurve(HalfEdgeId half_edge, PCurveId pcurve);
    /// Marks a loop as its face's outer bound (FACE_OUTER_BOUND) or not.
    void set_loop_outer(LoopId loop, bool outer);
    /// Moves a vertex. Its edges' curves stay where they are: moving them too (as a rigid
    /// motion of the whole model does) is the caller's part.
    void move_vertex(VertexId vertex, const Point3& point);
    /// Replaces a curve or surface in place, for every edge or face on it (ids kept).
    void replace_curve(CurveId id, Curve c);
    void replace_surface(SurfaceId id, Surface s);

    // -- reading ----------------------------------------------------------------------
    const Vertex& vertex(VertexId id) const { return at(vertices_, id, "vertex"); }
    const Edge& edge(EdgeId id) const { return at(edges_, id, "edge"); }
    const HalfEdge& half_edge(HalfEdgeId id) const { return at(half_edges_, id, "half-edge"); }
    const Loop& loop(LoopId id) const { return at(loops_, id, "loop"); }
    const Face& face(FaceId id) const { return at(faces_, id, "face"); }
    const Shell& shell(ShellId id) const { return at(shells_, id, "shell"); }
    const Solid& solid(SolidId id) const { return at(solids_, id, "solid"); }
    const Instance& instance(InstanceId id) const { return at(instances_, id, "instance"); }

    bool contains(VertexId id) const { return alive(vertices_, id); }
    bool contains(EdgeId id) const { return alive(edges_, id); }
    bool contains(HalfEdgeId id) const { return alive(half_edges_, id); }
    bool contains(LoopId id) const { return alive(loops_, id); }
    bool contains(FaceId id) const { return alive(faces_, id); }
    bool contains(ShellId id) const { return alive(shells_, id); }
    bool contains(SolidId id) const { return alive(solids_, id); }
    bool contains(InstanceId id) const { return alive(instances_, id); }
    bool contains(CurveId id) const { return id.valid() && id.index() < curves_.size(); }
    bool contains(SurfaceId id) const { return id.valid() && id.index() < surfaces_.size(); }
    bool contains(PCurveId id) const { return id.valid() && id.index() < pcurves_.size(); }

    AliveIds<VertexId, Vertex> vertices() const { return AliveIds<VertexId, Vertex>(vertices_); }
    AliveIds<EdgeId, Edge> edges() const { return AliveIds<EdgeId, Edge>(edges_); }
    AliveIds<HalfEdgeId, HalfEdge> half_edges() const {
        return AliveIds<HalfEdgeId, HalfEdge>(half_edges_);
    }
    AliveIds<LoopId, Loop> loops() const { return AliveIds<LoopId, Loop>(loops_); }
    AliveIds<FaceId, Face> faces() const { return AliveIds<FaceId, Face>(faces_); }
    AliveIds<ShellId, Shell> shells() const { return AliveIds<ShellId, Shell>(shells_); }
    AliveIds<SolidId, Solid> solids() const { return AliveIds<SolidId, Solid>(solids_); }
    AliveIds<InstanceId, Instance> instances() const {
        return AliveIds<InstanceId, Instance>(instances_);
    }

    /// The topology arenas as held, indexed by id (removed entities included, alive ==
    /// false): for a pass over the whole model that would otherwise look up id by id.
    std::span<const Vertex> vertex_records() const { return vertices_; }
    std::span<const Edge> edge_records() const { return edges_; }
    std::span<const HalfEdge> half_edge_records() const { return half_edges_; }
    std::span<const Loop> loop_records() const { return loops_; }
    std::span<const Face> face_records() const { return faces_; }
    std::span<const Shell> shell_records() const { return shells_; }
    std::span<const Instance> instance_records() const { return instances_; }

    /// Arena sizes (alive and removed entities): the bound of every id of that kind.
    std::size_t vertex_capacity() const { return vertices_.size(); }
    std::size_t edge_capacity() const { return edges_.size(); }
    std::size_t half_edge_capacity() const { return half_edges_.size(); }
    std::size_t loop_capacity() const { return loops_.size(); }
    std::size_t face_capacity() const { return faces_.size(); }
    std::size_t shell_capacity() const { return shells_.size(); }
    std::size_t solid_capacity() const { return solids_.size(); }
    std::size_t instance_capacity() const { return instances_.size(); }
    std::size_t capacity(EntityKind kind) const;

    /// Start and end vertex of a half-edge in its loop's direction of travel.
    VertexId start_vertex(HalfEdgeId h) const;
    VertexId end_vertex(HalfEdgeId h) const;
    /// The curve parameter at which a half-edge starts / ends.
    double start_parameter(HalfEdgeId h) const;
    double end_parameter(HalfEdgeId h) const;
    /// The surface of a half-edge's face.
    const Surface& face_surface(FaceId f) const { return surface(face(f).surface); }

    // -- provenance -------------------------------------------------------------------
    /// The source STEP instance (#id) of an entity, filled by the importer.
    void set_source_id(EntityRef entity, std::int64_t step_id);
    std::optional<std::int64_t> source_id(EntityRef entity) const;

    /// A copy with removed entities and unreferenced geometry dropped and ids renumbered
    /// densely in their old order.
    Model compacted(Compaction* maps = nullptr) const;

    /// Heap and inline bytes held by the model's arenas (capacities, including the heap
    /// blocks of B-spline geometry), for footprint measurements.
    std::size_t memory_bytes() const;

  private:
    // The native file codec reads and writes the arenas exactly as held.
    friend struct NativeModelAccess;
    // Tests corrupting a model on purpose, to see the validator report it.
    friend struct testing::UncheckedAccess;

    template <class E, class IdT>
    static const E& at(const std::vector<E>& v, IdT id, const char* what);
    [[noreturn]] static void no_such(const char* what);
    template <class E, class IdT>
    static E& at(std::vector<E>& v, IdT id, const char* what);
    template <class E, class IdT>
    static bool alive(const std::vector<E>& v, IdT id) {
        return id.valid() && id.index() < v.size() && v[id.index()].alive;
    }

    // disk cycles
    EdgeId& disk_next(EdgeId e, VertexId v);
    void disk_insert(VertexId v, EdgeId e);
    void disk_remove(VertexId v, EdgeId e);
    // lists
    void radial_insert(EdgeId e, HalfEdgeId h);
    void radial_remove(HalfEdgeId h);
    void loop_list_append(FaceId f, LoopId l);
    void loop_list_remove(LoopId l);
    void face_list_remove(FaceId f);
    void unlink_half_edge(HalfEdgeId h);  // from its loop (prev/next), keeping loop.first
    void remove_edge_record(EdgeId e);    // disk cycles + tombstone
    void remove_vertex_if_isolated(VertexId v);
    HalfEdgeId new_half_edge(EdgeId e, LoopId l, bool forward, PCurveId pc);
    void realign_pcurves(LoopId loop, std::span<const HalfEdgeId> recompute, const Tolerance& tol);
    // P-curves for the two half-edges of a new edge `e` inside face `f`: the one running
    // with the edge follows `before_forward`, the other `before_backward`, each shifted by
    // whole periods to continue from where that half-edge ends.
    std::pair<PCurveId, PCurveId> new_edge_pcurves(FaceId f, EdgeId e, HalfEdgeId before_forward,
                                                   HalfEdgeId before_backward,
                                                   const Tolerance& tol);

    std::vector<Vertex> vertices_;
    std::vector<Edge> edges_;
    std::vector<HalfEdge> half_edges_;
    std::vector<Loop> loops_;
    std::vector<Face> faces_;
    std::vector<Shell> shells_;
    std::vector<Solid> solids_;
    std::vector<Instance> instances_;
    std::vector<Curve> curves_;
    std::vector<Surface> surfaces_;
    std::vector<PCurve> pcurves_;
    /// Per entity kind, STEP #ids by index (empty until the importer sets one; -1 = none).
    std::vector<std::vector<std::int64_t>> source_ids_;
};

struct Compaction {
    std::vector<VertexId> vertex;
    std::vector<EdgeId> edge;
    std::vector<HalfEdgeId> half_edge;
    std::vector<LoopId> loop;
    std::vector<FaceId> face;
    std::vector<ShellId> shell;
    std::vector<SolidId> solid;
    std::vector<InstanceId> instance;
    std::vector<CurveId> curve;
    std::vector<SurfaceId> surface;
    std::vector<PCurveId> pcurve;
};

template <class E, class IdT>
const E& Model::at(const std::vector<E>& v, IdT id, const char* what) {
    // One compare on the hot path (an invalid id is the largest value); the throw is out of
    // line so that this inlines wherever the model is walked.
    if (id.index() >= v.size()) [[unlikely]] {
        no_such(what);
    }
    return v[id.index()];
}

template <class E, class IdT>
E& Model::at(std::vector<E>& v, IdT id, const char* what) {
    const std::vector<E>& cv = v;
    return const_cast<E&>(at(cv, id, what));
}

}  // namespace brepscope::topology
