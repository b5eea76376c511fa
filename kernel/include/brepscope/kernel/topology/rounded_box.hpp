#pragma once

#include <span>

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::topology {

// Boxes with constant-radius fillets on their straight edges: each rounded edge becomes a
// quarter cylinder tangent to its two faces, a corner where three rounded edges meet a
// sphere octant tangent to the three cylinders. Faces point out; no seam crosses a face
// (every cylinder and sphere frame puts u = 0 away from its patch), sphere octants have
// their pole at the corner of the top or bottom face, with a degenerate edge there unless
// `degenerate_pole_edges` is off.

/// The box [0, dx] × [0, dy] × [0, dz] in `frame` with all 12 edges rounded with `radius`
/// (0 < radius < half the smallest side): 6 planar faces, 12 quarter cylinders, 8 sphere
/// octants; 48 model edges (24 lines, 24 quarter circles), 24 vertices.
SolidId make_rounded_box(Model& m, const Frame& frame, double dx, double dy, double dz,
                         double radius, const BuildOptions& options = {});

/// One edge of the box: parallel to frame axis `axis` (0 x, 1 y, 2 z), at the low (0) or
/// high (1) side of the other two axes taken in increasing order.
struct BoxEdge {
    int axis = 0;
    int side_a = 0;  ///< side of the first other axis
    int side_b = 0;  ///< side of the second other axis
};

/// The box with the given edges rounded with `radius`; no two of them may share a corner
/// (throws GeometryError otherwise, or on a bad edge, or radius not in (0, half the
/// smallest side)). Each rounded edge adds a quarter-cylinder face, 3 edges and 2
/// vertices to the box's 6 faces, 12 edges and 8 vertices; the end faces get a quarter
/// circle in their corner.
SolidId make_box_with_rounded_edges(Model& m, const Frame& frame, double dx, double dy, double dz,
                                    double radius, std::span<const BoxEdge> edges,
                                    const BuildOptions& options = {});

}  // namespace brepscope::topology
