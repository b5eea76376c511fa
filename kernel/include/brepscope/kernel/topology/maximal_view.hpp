#pragma once

#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

/// The symmetry paper's maximal topology: an intrinsic topology that does not depend on how
/// an exporter split periodic faces or edges.
///
/// - Maximal faces: adjacent faces (across a manifold edge) on the same underlying surface
///   (same_underlying_surface: same kind and geometry within tolerance, any frame; or two
///   B-spline pieces of one surface, which join_surfaces puts back together exactly; or a
///   B-spline face lying on an analytic neighbour's surface, positions within the linear
///   tolerance and normals within the angular one) with agreeing face normals are merged. An edge
///   left with both half-edges in one loop is removed when it is a spur, or a bridge on a
///   non-periodic surface; on a periodic surface it is the merged face's seam and stays (seams are
///   not model edges: counts() and the metrics skip them).
/// - Maximal edges: two edges meeting at a vertex that no other edge but seams uses, and
///   bounding the same faces, are merged, repeatedly: an intersection curve often arrives as
///   several pieces, of one curve or of several (B-spline pieces, a line and an arc), and an
///   exporter's seam may run into it. Seams ending there go first (each a bridge of its
///   loop: the face becomes a band without seam). Pieces of one underlying curve keep that
///   curve; others are joined into one exact B-spline (join_curves), which only edges
///   between two faces get (the free boundary of a sheet may turn a corner there).
///
/// The result is a new, compacted model with maps both ways.
struct MaximalView {
    Model model;
    /// By original face index: the maximal face containing it (invalid for removed faces).
    std::vector<FaceId> face_map;
    /// By maximal face index: the original faces merged into it, in increasing order. The
    /// first is the one a merge keeps (merges keep the lower id): the maximal face has its
    /// sense and its surface, or B-spline pieces' surface joined onto it, on which its
    /// p-curves still hold (so its parametrisation there and its normal's side are the first
    /// face's). A B-spline first face that lies on an analytic neighbour moves onto that
    /// surface instead: its sense is then the one keeping its normal, its p-curves go.
    std::vector<std::vector<FaceId>> face_origins;
    /// By original edge index: the maximal edge it is part of; invalid when it vanished
    /// inside a merged face (see vanished_into).
    std::vector<EdgeId> edge_map;
    /// By original edge index: for an edge that vanished, the maximal face it lies inside.
    std::vector<FaceId> vanished_into;
    /// By maximal edge index: the original edges it is made of, in increasing order.
    std::vector<std::vector<EdgeId>> edge_origins;
    /// By original vertex index: the same vertex in the view; invalid when it vanished.
    std::vector<VertexId> vertex_map;
};

MaximalView maximal_view(const Model& model, const Tolerance& tol);

}  // namespace brepscope::topology
