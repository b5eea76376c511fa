#pragma once

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis::measures {

using Box3 = Eigen::AlignedBox3d;

/// Tight axis-aligned boxes from the geometry (not control points): the extremes of every
/// boundary curve along each axis (sampled, then refined by golden-section search) and the
/// interior extremes of the surface (critical points of x, y, z over the trimmed domain,
/// found by Newton iteration from the best interior samples). Empty for nothing to bound.
Box3 face_box(const topology::Model& model, topology::FaceId face, const Tolerance& tol);
Box3 faces_box(const topology::Model& model, std::span<const topology::FaceId> faces,
               const Tolerance& tol);
/// Boxes of many faces (same order), sampling the model's edges once.
std::vector<Box3> face_boxes(const topology::Model& model, std::span<const topology::FaceId> faces,
                             const Tolerance& tol);
Box3 shell_box(const topology::Model& model, topology::ShellId shell, const Tolerance& tol);
Box3 solid_box(const topology::Model& model, topology::SolidId solid, const Tolerance& tol);
/// Box of one edge.
Box3 edge_box(const topology::Model& model, topology::EdgeId edge, const Tolerance& tol);

/// The box of the points of `box`'s content moved by `motion`, when the motion takes each
/// axis onto an axis (quarter turns and mirrors of the axes, within the angular tolerance, and
/// any translation): the moved box is then the box moved, its sides permuted, to within the
/// angular tolerance times its size. Nullopt for any other motion, whose moved content needs
/// its extremes found again (an empty box tells which by the motion alone).
std::optional<Box3> moved_box(const Box3& box, const Transform& motion, const Tolerance& tol);

}  // namespace brepscope::analysis::measures
