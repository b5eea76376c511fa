#pragma once

// Angles about the axis and the angular extent of faces (AxisFrame itself is public:
// symmetry.hpp).

#include <span>
#include <vector>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// The shortest arc covering every angle: the complement of the largest gap between
/// consecutive angles. An empty input gives a zero arc at 0.
AngularArc covering_arc(std::vector<double> angles);

/// Whether `angle` lies on `arc` (ends included, within `tol`'s angular tolerance).
bool arc_contains(const AngularArc& arc, double angle, const Tolerance& tol);

/// The tolerance for angles about the axis at distance `radius` from it: a point known to
/// the linear tolerance fixes its angle only to linear / radius.
Tolerance angle_tolerance_at(const Tolerance& tol, double radius);

/// An edge's end vertices and points inside it, appended to `out`.
void edge_samples(const topology::Model& model, topology::EdgeId edge, std::vector<Point3>& out);

/// Points on the boundary of some faces (vertices and points inside every edge), the
/// "discretised boundary" the paper projects on the plane normal to the axis.
std::vector<Point3> boundary_samples(const topology::Model& model,
                                     std::span<const topology::FaceId> faces);

/// The angular extent of faces about the axis, from their boundary samples (points on the
/// axis have no angle and are skipped).
AngularArc angular_extent(const topology::Model& model, std::span<const topology::FaceId> faces,
                          const AxisFrame& frame, const Tolerance& tol);

}  // namespace brepscope::analysis
