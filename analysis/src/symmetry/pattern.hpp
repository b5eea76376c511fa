#pragma once

// Building cyclic groups and finding patterns among them (CyclicGroup and Pattern, what
// they give, are public: symmetry.hpp).

#include <span>
#include <utility>
#include <vector>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// A group from its members: (angle taking the first member onto it, face), the first
/// member's angle 0. Spacing is compared with `angle_tol`. The faces' positions are fitted
/// to the circle with the fewest positions (the largest step 2π/N, N >= the member count)
/// on which every angle falls, so that 10 holes of a 12-hole circle read as 10 of 12 at
/// 30 degrees with two missing, not as an irregular group.
CyclicGroup make_group(std::vector<std::pair<double, topology::FaceId>> members,
                       const Tolerance& angle_tol);

/// The paper's Figure 4: GroupSameNumberOfRepetition (regular groups with the same n and
/// step that share an edge, through connected components), FindPatterns (front propagation
/// from the face sharing most edges with the other groups, taking one face per group, each
/// adjacent to the pattern so far) and the optimisation loop that swaps a group's face for
/// one sharing more edges with the pattern until no swap helps, so that one instance is a
/// connected sector. Self-symmetric and irregular groups form no pattern.
std::vector<Pattern> find_patterns(const topology::Model& model,
                                   std::span<const CyclicGroup> groups, const AxisFrame& frame,
                                   const Tolerance& tol);

}  // namespace brepscope::analysis
