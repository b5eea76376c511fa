#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace brepscope {

/// Points and vectors are Eigen's fixed-size types: value semantics, no allocation.
using Point3 = Eigen::Vector3d;
using Vector3 = Eigen::Vector3d;
using Point2 = Eigen::Vector2d;
using Vector2 = Eigen::Vector2d;

/// A rigid motion (rotation + translation). Curves and surfaces are only ever moved by
/// rigid motions, which keeps radii, lengths and NURBS weights unchanged.
using Transform = Eigen::Isometry3d;

}  // namespace brepscope
