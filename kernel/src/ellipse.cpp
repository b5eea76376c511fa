#include "brepscope/kernel/ellipse.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

Ellipse::Ellipse(const Frame& frame, double semi_axis_1, double semi_axis_2)
    : frame_(frame), a_(semi_axis_1), b_(semi_axis_2) {
    if (!(a_ > 0.0) || !(b_ > 0.0) || !std::isfinite(a_) || !std::isfinite(b_)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "ellipse semi-axes must be positive");
    }
}

Point3 Ellipse::point(double t) const {
    return frame_.origin() + a_ * std::cos(t) * frame_.x() + b_ * std::sin(t) * frame_.y();
}

CurveDerivatives Ellipse::derivatives(double t) const {
    const double c = std::cos(t), s = std::sin(t);
    const Vector3 radial = a_ * c * frame_.x() + b_ * s * frame_.y();
    return {frame_.origin() + radial, -a_ * s * frame_.x() + b_ * c * frame_.y(), -radial};
}

Ellipse Ellipse::transformed(const Transform& t) const {
    return Ellipse(frame_.transformed(t), a_, b_);
}

}  // namespace brepscope
