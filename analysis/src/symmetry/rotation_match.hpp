#pragma once

#include <vector>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/same_geometry.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::analysis {

/// The rigid rotation by `angle` radians, right-handed about `axis.direction`.
Transform rotation_about(const Axis& axis, double angle);

/// Whether a surface is invariant under every rotation about `axis`: a cylinder, cone,
/// torus or surface of revolution on that axis, a sphere centred on it, a plane normal to
/// it, or an offset of one of these; a B-spline surface whose iso-curves of one direction
/// are all circles about the axis (sampled; rows on the axis allowed), as exporters write
/// such surfaces as NURBS.
bool is_axisymmetric(const Surface& s, const Axis& axis, const Tolerance& tol);

/// Whether a curve is invariant under every rotation about `axis`: a circle centred on the
/// axis in a plane normal to it (also written as a NURBS arc), or the axis line itself.
bool is_axisymmetric(const Curve& c, const Axis& axis, const Tolerance& tol);

/// The rotations about an axis that carry one surface (or curve) onto another.
struct RotationMatch {
    /// Both are axisymmetric and the same: every angle works.
    bool any_angle = false;
    /// Verified angles in [0, 2π), ascending. A surface with a symmetry of its own (a torus
    /// whose axis crosses the rotation axis) can match at two angles.
    std::vector<double> angles;

    bool matches() const { return any_angle || !angles.empty(); }
};

/// The paper's Table 1 test, exactly: candidate angles come from rotation-equivariant
/// features (poles, centres, apices, the feet of perpendiculars from the axis origin), and
/// each candidate is verified by rotating `a` and comparing it with `b` through
/// same_surface (so radii, half-angles, knot vectors, weights and every pole are compared
/// within `tol`). With Orientation::ignore a plane matches its reversed copy: callers that
/// compare faces then check the face normals themselves (a face's sense may flip it back).
RotationMatch rotations_between(const Surface& a, const Surface& b, const Axis& axis,
                                const Tolerance& tol,
                                Orientation orientation = Orientation::respect);
RotationMatch rotations_between(const Curve& a, const Curve& b, const Axis& axis,
                                const Tolerance& tol);

/// Whether rotating `a` by `angle` about `axis` gives `b`, within `tol`.
bool rotates_onto(const Surface& a, const Surface& b, const Axis& axis, double angle,
                  const Tolerance& tol, Orientation orientation = Orientation::respect);
bool rotates_onto(const Curve& a, const Curve& b, const Axis& axis, double angle,
                  const Tolerance& tol);

}  // namespace brepscope::analysis
