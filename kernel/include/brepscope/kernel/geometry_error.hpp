#pragma once

#include <stdexcept>
#include <string>

namespace brepscope {

/// Why a geometric object could not be built. Kept coarse so callers (the STEP importer,
/// the validator) can map it to their own diagnostics.
enum class GeometryErrorKind {
    invalid_parameter,   ///< a radius, angle or length outside its valid range
    degenerate_frame,    ///< zero axis, or a reference direction parallel to the axis
    invalid_knots,       ///< knot vector decreasing, too short, or of the wrong length
    invalid_poles,       ///< wrong number of control points
    invalid_weights,     ///< non-positive or wrong number of NURBS weights
    unsupported_degree,  ///< B-spline degree outside [1, kMaxBSplineDegree]
};

class GeometryError : public std::runtime_error {
  public:
    GeometryError(GeometryErrorKind kind, const std::string& message)
        : std::runtime_error(message), kind_(kind) {}
    GeometryErrorKind kind() const { return kind_; }

  private:
    GeometryErrorKind kind_;
};

}  // namespace brepscope
