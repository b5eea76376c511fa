#pragma once

#include <optional>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis::measures {

// Definitions (reading-the-seeds items 8, 9, 13).
//
// Interior angle of a face at a vertex of a loop, in [0, 360) degrees, measured in the
// face's tangent plane at the vertex, about the face normal n (outward), from the outgoing
// edge's tangent t_out to the reversed incoming tangent −t_in, counter-clockwise about n.
// Loops run with the material on their left, so this sweeps through the material:
//
//          −t_in                     −t_in ◀────── v ─────▶ ...
//            ▲                                     │
//            │ material                  material  │ t_out        270 at the inner
//            │ (90)                     (270: all  ▼              corner of an L
//   ─────────v────────▶ t_out            but this quadrant)
//     t_in ──▶
//
// Dihedral angle of an edge at a parameter, in [0, 360) degrees, through the material:
// with the edge tangent t of the first half-edge, d_i = n_i × t_i the direction into face i
// perpendicular to the edge (t_i each half-edge's direction of travel, n_i its face's
// outward normal), the angle from d_1 to d_2 about −t_1:
//
//        d_1 ◀──────── edge (t_1 into the page)       90: convex box edge
//                 │  material                          180: tangent faces
//                 │                                    270: concave edge
//                 ▼ d_2
//
// Neither is measured across a seam or a degenerate edge (nullopt), nor where a face
// normal is undefined (a pole, an apex).

/// Interior angle at the end vertex of `incoming` between it and the next half-edge of its
/// loop, in degrees.
std::optional<double> vertex_angle(const topology::Model& model, topology::HalfEdgeId incoming,
                                   const Tolerance& tol);

struct VertexAngle {
    topology::HalfEdgeId incoming, outgoing;
    topology::VertexId vertex;
    double degrees = 0.0;
};
/// Every measurable vertex angle of a loop, in loop order.
std::vector<VertexAngle> loop_vertex_angles(const topology::Model& model, topology::LoopId loop,
                                            const Tolerance& tol);

/// Dihedral angle of a manifold edge at edge-curve parameter t, in degrees.
std::optional<double> dihedral_angle(const topology::Model& model, topology::EdgeId edge,
                                     double t, const Tolerance& tol);
/// At the middle of the edge's range (where the complexity paper measures bad angles).
std::optional<double> dihedral_angle(const topology::Model& model, topology::EdgeId edge,
                                     const Tolerance& tol);

}  // namespace brepscope::analysis::measures
