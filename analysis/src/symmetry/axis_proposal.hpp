#pragma once

// Proposing the symmetry axis from the faces' surfaces (AxisCandidate, what it gives, is
// public: symmetry.hpp).

#include <span>
#include <vector>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// A face whose surface may vote for a symmetry axis, placed in the world.
struct AxisVoter {
    const topology::Model* model = nullptr;
    topology::FaceId face;
    Transform placement = Transform::Identity();
    double area = 0.0;
};

/// The axes shared by the most surface area: the rotation axes of cylinders, cones, tori
/// and surfaces of revolution (and offsets of them) are clustered within `tol` (parallel
/// directions, then the same line), each weighted by its face's area; spheres add their
/// area to every candidate through their centre. Best first: by support, then, among
/// supports equal to 1e-9 (the copies of one feature, whose areas differ by rounding only),
/// by canonical direction and origin, coordinate by coordinate to `tol`, so that rounding
/// never picks among tied candidates and two exports of one part pick alike; at most
/// kMaxAxisCandidates. Clustering sorts each
/// direction class by position, so it costs O(n log n) for n voters on few directions.
std::vector<AxisCandidate> propose_axes(std::span<const AxisVoter> voters, const Tolerance& tol);

}  // namespace brepscope::analysis
