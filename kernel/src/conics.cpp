#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/hyperbola.hpp"
#include "brepscope/kernel/parabola.hpp"

namespace brepscope {

Parabola::Parabola(const Frame& frame, double focal_distance)
    : frame_(frame), focal_(focal_distance) {
    if (!(focal_distance > 0.0) || !std::isfinite(focal_distance)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "parabola focal distance must be positive");
    }
}

Point3 Parabola::point(double t) const {
    return frame_.origin() + focal_ * (t * t * frame_.x() + 2.0 * t * frame_.y());
}

CurveDerivatives Parabola::derivatives(double t) const {
    return {point(t), focal_ * (2.0 * t * frame_.x() + 2.0 * frame_.y()),
            2.0 * focal_ * frame_.x()};
}

Parabola Parabola::transformed(const Transform& t) const {
    return Parabola(frame_.transformed(t), focal_);
}

Hyperbola::Hyperbola(const Frame& frame, double semi_axis, double semi_imag_axis)
    : frame_(frame), a_(semi_axis), b_(semi_imag_axis) {
    if (!(a_ > 0.0) || !(b_ > 0.0) || !std::isfinite(a_) || !std::isfinite(b_)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "hyperbola semi-axes must be positive");
    }
}

Point3 Hyperbola::point(double t) const {
    return frame_.origin() + a_ * std::cosh(t) * frame_.x() + b_ * std::sinh(t) * frame_.y();
}

CurveDerivatives Hyperbola::derivatives(double t) const {
    const double c = std::cosh(t), s = std::sinh(t);
    const Vector3 p = a_ * c * frame_.x() + b_ * s * frame_.y();
    return {frame_.origin() + p, a_ * s * frame_.x() + b_ * c * frame_.y(), p};
}

Hyperbola Hyperbola::transformed(const Transform& t) const {
    return Hyperbola(frame_.transformed(t), a_, b_);
}

}  // namespace brepscope
