#pragma once

// Internal pieces of sweep detection shared by sweep_faces.cpp (procedures 1 and 2) and
// sweep_detection.cpp (procedures 3 and 4, primitives, the partial sweep).

#include <cstdint>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/topology/model.hpp"

#include "sweep_detection.hpp"

namespace brepscope::analysis::sweep {

/// No (i, j) side: a seam, a degenerate edge, an inner loop of a rectangle primitive, or a
/// face that is not structured.
inline constexpr int kNoSide = -1;

/// A boundary loop of a face as ACIS would see it: seams and degenerate edges taken out, the
/// pieces of a loop that ran over a seam joined where they meet (a cylinder side's one loop
/// over its seam becomes its two circles).
struct LogicalLoop {
    std::vector<topology::HalfEdgeId> half_edges;  ///< in travel order
    /// Vertex type (1, 0, −1, −2 for 90, 180, 270, 360 degrees) at the end of each
    /// half-edge, between it and the next one.
    std::vector<int> types;
    /// Interior angle in degrees at the same place (for corner picking).
    std::vector<double> angles;
    bool outer = true;
    bool seam_split = false;  ///< a piece of a loop that ran over a seam
};

/// Procedure 1 and the side assignment of procedure 2 for one face.
struct FaceSides {
    FaceScheme scheme = FaceScheme::unstructured;
    std::vector<LogicalLoop> loops;
    bool measured = true;   ///< every vertex angle could be measured
    std::size_t holes = 0;  ///< boundaries beyond the first (the face's loops less one)
    /// Side label per half-edge of the face (index: half-edge index), for structured faces:
    /// the direction of travel in the face's (i, j) space, 0 = +i, 1 = +j, 2 = −i, 3 = −j.
    /// A band's two loops are labelled 0 and 2 (crossed round its period along i).
    std::vector<std::pair<topology::HalfEdgeId, int>> labels;  ///< sorted by half-edge
    int label(topology::HalfEdgeId h) const;
};

/// Rounds an interior or dihedral angle (degrees, [0, 360)) to the nearest of 90, 180, 270,
/// 360 and returns its type 1, 0, −1, −2.
int cartesian_type(double degrees);

/// Procedure 1 (vertex types, schemes) and the (i, j) sides for a face, its vertex angles
/// about the outward normal `outward` gives it.
FaceSides face_sides(const topology::Model& m, topology::FaceId f, const Tolerance& tol,
                     const measures::FaceSides& outward);
/// Algorithm 2 steps 4-6: forces an unstructured face to the rectangle primitive by picking
/// the four outer-loop corners nearest 90 degrees; false when it has fewer than four.
bool force_rectangle(const topology::Model& m, FaceSides& sides);

/// Procedure 2 on a set of faces: the chains (connected sets of (face, axis) crossings
/// linked through opposite sides), complete or not.
struct ChainNode {
    topology::FaceId face;
    int axis = 0;  ///< 0: crossed along i (chain sides labelled 1, 3); 1: along j (0, 2)
};
struct Chains {
    std::vector<SweepChain> chains;
    /// Per face (index in the face list) and axis: the chain it belongs to, or −1.
    std::vector<std::array<int, 2>> chain_of;
};
/// `faces` sorted; `sides[k]` belongs to faces[k]; `outward` tells a hole's cylinder (its
/// material outside) from a boss's.
Chains find_chains(const topology::Model& m, const std::vector<topology::FaceId>& faces,
                   const std::vector<FaceSides>& sides, const measures::FaceSides& outward,
                   const Tolerance& tol);

/// Whether a label is a chain side of a crossing along `axis`.
inline bool chain_label(int label, int axis) {
    return label >= 0 && (label % 2 == 1) == (axis == 0);
}
/// The axis along which a face is crossed when a chain enters it through a side labelled
/// `label`.
inline int axis_entered_by(int label) {
    return label % 2 == 1 ? 0 : 1;
}

}  // namespace brepscope::analysis::sweep
