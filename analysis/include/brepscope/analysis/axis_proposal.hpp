#pragma once

#include <span>
#include <vector>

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

/// One proposed axis and the surface area that supports it.
struct AxisCandidate {
    Axis axis;                      ///< canonical_axis form
    double support_area = 0.0;      ///< area of the faces on this axis (spheres: centred on it)
    double support_fraction = 0.0;  ///< support_area / total area of all voters
    std::size_t faces = 0;          ///< faces supporting it
    /// Other candidates whose support ties with this one (counted among all of them, not
    /// only the kMaxAxisCandidates reported): the first of a tie is taken by position
    /// alone, so a tie says the choice is one of ties + 1 equally supported axes.
    std::size_t ties = 0;
};

/// Most candidates propose_axes reports.
inline constexpr std::size_t kMaxAxisCandidates = 5;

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
