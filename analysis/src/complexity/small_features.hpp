#pragma once

#include <span>
#include <vector>

#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/analysis/provenance.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// Small edges, small faces and close loops are measured against this fraction of the
/// element size (Section 3.2.1: "less than or equal to 1/5 the element size").
inline constexpr double kSmallFeatureFraction = 0.2;

/// Section 3.2.1 on a set of faces, against `limit`
/// (= element size / 5). A value within tol.linear of the limit counts ("less than or
/// equal").

/// Edge lengths (measures::edge_length), each measured once: B-spline arc lengths are
/// costly and every edge is needed by the small-edge test and by two faces' perimeters.
class EdgeLengths {
  public:
    explicit EdgeLengths(const topology::Model& model);
    double operator()(topology::EdgeId e);
    /// measures::face_perimeter(model, f, Seams::exclude) from the cached lengths.
    double face_perimeter(topology::FaceId f);

  private:
    const topology::Model& model_;
    std::vector<double> length_;  ///< by edge index; negative: not measured yet
};

/// Model edges (seams and degenerate edges excluded) of length <= limit.
std::vector<NegativeItem> small_edges(const topology::Model& model,
                                      std::span<const topology::EdgeId> edges, double limit,
                                      const Provenance& provenance, const Tolerance& tol,
                                      EdgeLengths& lengths);

/// Faces whose hydraulic radius 4A/P (P: boundary length without seams) is <= limit. Faces
/// whose area cannot be measured go to `unmeasured`. Areas come from `measures` (of `model`)
/// when given, else each face is integrated here.
std::vector<NegativeItem> small_faces(const topology::Model& model,
                                      std::span<const topology::FaceId> faces, double limit,
                                      const Provenance& provenance, const Tolerance& tol,
                                      EdgeLengths& lengths, std::vector<NegativeItem>& unmeasured,
                                      const measures::FaceMeasures* measures = nullptr);

/// One boundary of a face as ACIS would see it: a loop, or one side of a loop that runs over
/// a seam twice (a seam splits a periodic band's two boundaries into one loop). Seam half-edges are
/// left out; a boundary made only of degenerate edges (a pole) is a point, not a loop, and is
/// dropped.
struct FaceBoundary {
    topology::LoopId loop;
    std::vector<topology::HalfEdgeId> half_edges;  ///< in loop order; empty for a vertex loop
    std::vector<topology::EdgeId> edges;           ///< their edges
    bool whole_loop = true;                        ///< the loop itself (no seam split it)
};
std::vector<FaceBoundary> face_boundaries(const topology::Model& model, topology::FaceId face);

/// Pairs of distinct boundaries of one face whose minimum 3D distance is <= limit, one item
/// per pair (value: the distance, at: the middle of the closest pair of points).
std::vector<NegativeItem> close_loops(const topology::Model& model,
                                      std::span<const topology::FaceId> faces, double limit,
                                      const Provenance& provenance, const Tolerance& tol);

}  // namespace brepscope::analysis
