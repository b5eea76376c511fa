#include "brepscope/kernel/circle.hpp"

#include <cmath>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

Circle::Circle(const Frame& frame, double radius) : frame_(frame), radius_(radius) {
    if (!(radius > 0.0) || !std::isfinite(radius)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "circle radius must be positive, got " + std::to_string(radius));
    }
}

Point3 Circle::point(double t) const {
    return frame_.origin() + radius_ * (std::cos(t) * frame_.x() + std::sin(t) * frame_.y());
}

CurveDerivatives Circle::derivatives(double t) const {
    const double c = std::cos(t), s = std::sin(t);
    const Vector3 radial = radius_ * (c * frame_.x() + s * frame_.y());
    const Vector3 tangent = radius_ * (-s * frame_.x() + c * frame_.y());
    return {frame_.origin() + radial, tangent, -radial};
}

double Circle::parameter_of(const Point3& p) const {
    const Vector3 d = p - frame_.origin();
    double t = std::atan2(d.dot(frame_.y()), d.dot(frame_.x()));
    if (t < 0.0) {
        t += period();
    }
    return t;
}

Circle Circle::transformed(const Transform& t) const {
    return Circle(frame_.transformed(t), radius_);
}

}  // namespace brepscope
