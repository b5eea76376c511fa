#pragma once

#include <cstddef>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// Section 3.1.3: an edge between two planar faces is Cartesian when its dihedral angle is
/// within this many degrees of 90, 180 or 270.
inline constexpr double kCartesianAngleDegrees = 3.0;
/// Below this ratio the Cartesian-edges metric is "inaccurate and arbitrary" and set to 0.
inline constexpr double kCartesianRatioFloor = 0.4;

/// Section 3.1.3 on the given edges: the number of Cartesian edges among them, each face
/// facing the way its loops say, or as `sides` says.
std::size_t count_cartesian_edges(const topology::Model& model,
                                  const std::vector<topology::EdgeId>& edges, const Tolerance& tol);
std::size_t count_cartesian_edges(const topology::Model& model,
                                  const std::vector<topology::EdgeId>& edges, const Tolerance& tol,
                                  const measures::FaceSides& sides);

}  // namespace brepscope::analysis
