#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::topology {

/// A closed polyhedron: one solid whose faces are planar polygons on `points`. Each face
/// lists point indices counter-clockwise about its outward normal; every side must be used
/// by exactly two faces, in opposite directions (a closed, oriented, manifold shell).
/// Throws GeometryError (invalid_parameter) on a non-planar face (a point farther than the
/// linear tolerance from the face's plane), a face of fewer than 3 points, an index out of
/// range, or a side not used exactly twice oppositely. Planes, lines and p-curves as
/// make_box writes them; edges are created in the order faces first use them.
SolidId make_polyhedron(Model& m, std::span<const Point3> points,
                        std::span<const std::vector<std::size_t>> faces,
                        const BuildOptions& options = {});

}  // namespace brepscope::topology
