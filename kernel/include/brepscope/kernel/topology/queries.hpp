#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

// Read-only navigation, each O(1) or O(size of the neighbourhood asked about). Results are
// in a deterministic order (loop order, radial order, fan order) with duplicates removed
// where the name says "faces"/"edges".

/// Half-edges of a loop in traversal order (empty for a vertex loop).
std::vector<HalfEdgeId> loop_half_edges(const Model& m, LoopId loop);
/// Half-edges of an edge in radial order, starting at Edge::first_half_edge.
std::vector<HalfEdgeId> edge_half_edges(const Model& m, EdgeId edge);
/// The partner of a half-edge on a manifold edge (the other of its two half-edges).
std::optional<HalfEdgeId> partner(const Model& m, HalfEdgeId h);
/// The face a half-edge bounds.
FaceId face_of(const Model& m, HalfEdgeId h);

/// Distinct faces using an edge, in radial order.
std::vector<FaceId> edge_faces(const Model& m, EdgeId edge);
/// Loops of a face in list order; the outer one (declared), and the others.
std::vector<LoopId> face_loops(const Model& m, FaceId face);
std::optional<LoopId> outer_loop(const Model& m, FaceId face);
std::vector<LoopId> inner_loops(const Model& m, FaceId face);
/// Distinct edges of a face, in loop order.
std::vector<EdgeId> face_edges(const Model& m, FaceId face);
/// Distinct faces sharing an edge with `face` (itself excluded, e.g. across a seam).
std::vector<FaceId> adjacent_faces(const Model& m, FaceId face);
std::vector<FaceId> shell_faces(const Model& m, ShellId shell);
std::vector<ShellId> solid_shells(const Model& m, SolidId solid);

/// Edges that start or end at a vertex, in disk-cycle order (a closed edge once).
std::vector<EdgeId> vertex_edges(const Model& m, VertexId v);

/// The half-edges leaving a vertex ordered around it: consecutive entries share a face
/// (h, then the partner's successor). `closed` when the fan goes all the way round (an
/// interior vertex of a closed shell); `manifold` false when some edge at the vertex has
/// more than two half-edges or the vertex joins several separate fans (then `outgoing`
/// lists the fans one after the other).
struct VertexFan {
    std::vector<HalfEdgeId> outgoing;
    bool closed = true;
    bool manifold = true;
};
VertexFan vertex_fan(const Model& m, VertexId v);
/// Distinct faces around a vertex in fan order.
std::vector<FaceId> vertex_faces(const Model& m, VertexId v);

/// An edge whose two half-edges lie in one face (a periodic face's seam).
bool is_seam(const Model& m, EdgeId e);
/// A degenerate edge (a pole or apex: no 3D curve, zero length).
bool is_degenerate(const Model& m, EdgeId e);
/// An edge loop made of seams used twice by this very loop (and degenerate edges) only: the
/// boundary of a whole closed surface (a torus's two seams, a sphere's meridian). Both ways
/// round it bound the same face, so its direction in (u, v) says nothing about the face's
/// side (writers differ in it); the face's same_sense does.
bool seam_only_loop(const Model& m, LoopId loop);
/// Number of half-edges on an edge (2 manifold, 1 free, 0 wire, more non-manifold).
std::size_t use_count(const Model& m, EdgeId e);

/// Euler–Poincaré numbers of one shell. Degenerate edges are not counted (they are points);
/// seams are. chi = V − E + 2F − L, which is 2 − 2·genus for a closed orientable shell and
/// 2 − 2·genus − boundaries for an open one (boundaries = connected sets of free edges).
struct ShellEuler {
    std::size_t vertices = 0, edges = 0, faces = 0, loops = 0;
    std::size_t seam_edges = 0, degenerate_edges = 0, boundaries = 0;
    long chi = 0;
    /// nullopt when chi and the boundary count give no whole genus (a broken shell).
    std::optional<long> genus;
};
ShellEuler shell_euler(const Model& m, ShellId shell);

/// Whole-model counts. `model_edges` excludes seams and degenerate edges (the E of the
/// complexity paper's inverse topology count).
struct TopologyCounts {
    std::size_t solids = 0, shells = 0, faces = 0, loops = 0, half_edges = 0;
    std::size_t edges = 0, seam_edges = 0, degenerate_edges = 0, model_edges = 0;
    std::size_t vertices = 0, instances = 0;
};
TopologyCounts counts(const Model& m);

/// Per-solid (or per-shell) counts as Open CASCADE's TopExp maps of the solid count them:
/// distinct faces, edges and vertices of its shells, `edges` without seams and degenerate
/// edges (the E of the inverse topology count).
struct SolidCounts {
    std::size_t shells = 0, faces = 0, edges = 0, seam_edges = 0, degenerate_edges = 0;
    std::size_t vertices = 0;
};
SolidCounts count_solid(const Model& model, SolidId solid);
SolidCounts count_shell(const Model& model, ShellId shell);
/// A solid's faces by surface kind name (kind_name(Surface)), sorted by name.
std::vector<std::pair<std::string, std::size_t>> surface_type_counts(const Model& model,
                                                                     SolidId solid);

/// Why a shell's faces do not bound a region (so the divergence theorem gives no volume):
/// the first edge, by id, that the shell's loops do not traverse as often forwards as
/// backwards (a free edge, one used the same way twice, a face listed twice), degenerate
/// edges apart; a seam is traversed once each way by its own face. Nullopt when every
/// edge balances. Costs the shell's size, not the model's.
struct EnclosureDefect {
    EdgeId edge;
    std::size_t forward = 0, backward = 0;
};
std::optional<EnclosureDefect> enclosure_defect(const Model& model, ShellId shell);

}  // namespace brepscope::topology
