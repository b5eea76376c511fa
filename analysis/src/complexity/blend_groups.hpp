#pragma once

#include <optional>
#include <span>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// "Dihedral angle of 180" and "Cartesian angle" in the blend and tangential rules are
/// within this of the exact value (degrees; the papers leave it open: 3 degrees, as for
/// Cartesian edges).
inline constexpr double kBlendAngleToleranceDegrees = 3.0;
/// The opposite-edge search (Section 3.2.4) tests no edge before it has passed a vertex
/// whose angle is below this (degrees).
inline constexpr double kOppositeSearchVertexAngleDegrees = 135.0;

/// A face the three rules of Section 3.2.4 call a blend.
struct BlendFace {
    topology::FaceId face;
    /// Rule 1: an edge whose two faces meet at 180 degrees. Invalid for a three-curve face.
    topology::EdgeId parallel;
    /// Rule 2: the edge found by the counter-clockwise search (closest and most parallel to
    /// the parallel edge), whose dihedral angle is Cartesian (90, 180, 270).
    topology::EdgeId opposite;
    double opposite_dihedral = 0.0;  ///< degrees
    /// Rule 3: the angle between the face normals at the parallel and opposite edges (at
    /// their closest points), Cartesian: 90 or 180 degrees.
    double normal_angle = 0.0;
    /// Admitted by the three-curve rule: three model edges, all at 180 degrees, each shared
    /// with another blend face.
    bool three_curve = false;
};

/// The blend faces among `faces` (all faces of one solid), by increasing face id.
///
/// How brepscope reads the search: from the parallel edge, the face's boundary is walked
/// in loop order (counter-clockwise about the face normal for an outer loop); an edge is a
/// candidate once a vertex with an angle below 135 degrees has been passed, and until the
/// last such vertex before the walk returns to the parallel edge (edges continuing the
/// parallel edge smoothly at either end are not its opposite). Edges of the face's other
/// boundaries (an inner loop, the other rim of a periodic band) are candidates too: no
/// vertex joins them to the parallel edge. Among candidates the most parallel one wins
/// (tangents at the closest points), ties within the rule's angle tolerance going to the
/// closest, then to the first in the walk. A three-curve face is a blend only by the
/// three-curve rule, applied until nothing changes. Every vertex and dihedral angle and
/// normal is measured with each face facing as `sides` says (the first overload: as its
/// loops say, measures::FaceSides of the model).
std::vector<BlendFace> detect_blend_faces(const topology::Model& model,
                                          std::span<const topology::FaceId> faces,
                                          const Tolerance& tol);
std::vector<BlendFace> detect_blend_faces(const topology::Model& model,
                                          std::span<const topology::FaceId> faces,
                                          const Tolerance& tol, const measures::FaceSides& sides);

/// Union-find over blend faces that share a model edge: each group's faces ascending,
/// groups ordered by their first face.
std::vector<std::vector<topology::FaceId>> group_blend_faces(const topology::Model& model,
                                                             std::span<const BlendFace> blends);

}  // namespace brepscope::analysis
