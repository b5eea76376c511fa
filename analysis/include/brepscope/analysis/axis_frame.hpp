#pragma once

#include <span>
#include <vector>

#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// The canonical form of an axis line, so that the same line always prints the same way:
/// unit direction with its largest component positive (the first of equal ones), origin the
/// foot of the perpendicular from the world origin.
Axis canonical_axis(const Axis& axis);

/// Cylindrical coordinates about an axis: polar angles are measured from `x` (the world x
/// axis projected on the plane normal to the axis, or the world y axis when x is along it),
/// right-handed about the axis direction.
struct AxisFrame {
    Axis axis;
    Vector3 x = Vector3::UnitX();
    Vector3 y = Vector3::UnitY();

    static AxisFrame about(const Axis& axis);
    double radius(const Point3& p) const;
    double height(const Point3& p) const;
    /// In [0, 2π).
    double polar_angle(const Point3& p) const;
};

/// An arc of directions about the axis: from `start` counter-clockwise by `span`, both in
/// radians, start in [0, 2π).
struct AngularArc {
    double start = 0.0;
    double span = 0.0;
};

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
