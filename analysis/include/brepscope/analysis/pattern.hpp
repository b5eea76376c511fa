#pragma once

#include <span>
#include <utility>
#include <vector>

#include "brepscope/analysis/axis_frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// A group G(n, i) of faces equivalent by rotation about the axis.
struct CyclicGroup {
    /// In angle order: faces[k] is faces[0] rotated by angles[k] (radians, ascending, in
    /// [0, 2π), angles[0] = 0). A full circle starts at its smallest face id, an arc at its
    /// first face counter-clockwise after the gap.
    std::vector<topology::FaceId> faces;
    std::vector<double> angles;
    /// Repetitions: the number of faces (for a self-symmetric face, its order).
    std::size_t n = 0;
    /// The angular step (radians): 2π/n for a full circle, 2π/order when the faces stand on
    /// a circle of `order` positions, else the constant spacing of an arc or the smallest
    /// spacing of an irregular group.
    double step = 0.0;
    bool full_circle = false;  ///< n · step = 2π with equal spacing
    /// Equal spacing (a full circle or a partial arc). A group with gaps inside its run of
    /// positions (10 of 12 holes, two left out) is not regular: its `missing` says where.
    bool regular = false;
    /// The number of positions of the full circle the faces stand on, every angle being a
    /// multiple of 2π/order (within the angular tolerance): n for a full circle, more for
    /// an arc or a circle with gaps, 0 when no circle with a step of at least the smallest
    /// spacing (and at most kMaxLatticeOrder positions) fits.
    std::size_t order = 0;
    /// The positions of that circle with no face, as angles from faces[0] (radians,
    /// ascending, in (0, 2π)).
    std::vector<double> missing;
    /// One face invariant under rotation by step (an end face with n teeth): the cyclic
    /// axisymmetric faces the paper cuts through, never part of a pattern instance.
    bool self_symmetric = false;
    /// How precisely its angles are known (radians): the angular tolerance make_group used.
    double angle_tolerance = 0.0;
};

/// Most positions make_group tries for the circle a group's faces stand on (a step of a
/// tenth of a degree): bounds the search, whose cost is the faces times the positions.
inline constexpr std::size_t kMaxLatticeOrder = 3600;

/// A group from its members: (angle taking the first member onto it, face), the first
/// member's angle 0. Spacing is compared with `angle_tol`. The faces' positions are fitted
/// to the circle with the fewest positions (the largest step 2π/N, N >= the member count)
/// on which every angle falls, so that 10 holes of a 12-hole circle read as 10 of 12 at
/// 30 degrees with two missing, not as an irregular group.
CyclicGroup make_group(std::vector<std::pair<double, topology::FaceId>> members,
                       const Tolerance& angle_tol);

/// A repeated sector: one face from each of several groups with the same n and step.
struct Pattern {
    std::size_t n = 0;
    double step = 0.0;
    bool full_circle = false;
    /// Indices into the groups passed to find_patterns, ascending.
    std::vector<std::size_t> groups;
    /// instances[k][i] is the face of groups[i] in instance k; instance k + 1 is instance k
    /// rotated by `step`. A full circle has n instances; a partial arc those that fit.
    std::vector<std::vector<topology::FaceId>> instances;
    /// Edges shared by two faces of one instance (maximised by the optimisation loop).
    std::size_t shared_edges = 0;
    /// Angular extent of instances[0].
    AngularArc extent;
    /// Half-plane angles (radians, ascending, in [0, 2π)) midway between consecutive
    /// instances; empty when the instances overlap angularly (extent.span >= step), where
    /// no half-plane separates them.
    std::vector<double> cut_angles;
};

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
