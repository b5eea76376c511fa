#include "brepscope/kernel/line.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

Line::Line(const Point3& origin, const Vector3& direction)
    : origin_(origin), direction_(direction) {
    const double n = direction.squaredNorm();
    if (!(n > 0.0) || !std::isfinite(n)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "line direction is a zero vector");
    }
}

double Line::parameter_of(const Point3& p) const {
    return (p - origin_).dot(direction_) / direction_.squaredNorm();
}

Line Line::transformed(const Transform& t) const {
    return Line(t * origin_, t.linear() * direction_);
}

}  // namespace brepscope
