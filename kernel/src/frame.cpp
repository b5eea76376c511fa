#include "brepscope/kernel/frame.hpp"

#include <cmath>
#include <limits>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope {

namespace {
// What is left of a reference direction after removing its axial part is pure rounding
// noise below this fraction of its length: the two were parallel as written.
constexpr double kParallelReferenceNoise = 1e3 * std::numeric_limits<double>::epsilon();
}  // namespace

Frame::Frame()
    : origin_(Point3::Zero()), x_(Vector3::UnitX()), y_(Vector3::UnitY()), z_(Vector3::UnitZ()) {}

Frame::Frame(const Point3& origin, const Vector3& axis, const Vector3& ref_direction)
    : origin_(origin) {
    const double axis_norm = axis.norm();
    if (!(axis_norm > 0.0) || !std::isfinite(axis_norm)) {
        throw GeometryError(GeometryErrorKind::degenerate_frame, "frame axis is a zero vector");
    }
    z_ = axis / axis_norm;
    const Vector3 x = ref_direction - ref_direction.dot(z_) * z_;
    const double x_norm = x.norm();
    // A reference direction parallel to the axis leaves nothing orthogonal to normalise;
    // compare against the rounding noise of the subtraction above.
    if (!(x_norm > kParallelReferenceNoise * ref_direction.norm())) {
        throw GeometryError(GeometryErrorKind::degenerate_frame,
                            "frame reference direction is zero or parallel to the axis");
    }
    x_ = x / x_norm;
    y_ = z_.cross(x_);
}

Frame Frame::from_axis(const Point3& origin, const Vector3& axis) {
    // The world axis least aligned with `axis` is never parallel to it.
    const Vector3 a = axis.cwiseAbs();
    Vector3 ref = Vector3::UnitX();
    if (a.y() <= a.x() && a.y() <= a.z()) {
        ref = Vector3::UnitY();
    } else if (a.z() <= a.x() && a.z() <= a.y()) {
        ref = Vector3::UnitZ();
    }
    return Frame(origin, axis, ref);
}

Frame Frame::from_axes(const Point3& origin, const Vector3& x, const Vector3& y, const Vector3& z,
                       const Tolerance& tol) {
    if (!origin.allFinite() || !x.allFinite() || !y.allFinite() || !z.allFinite()) {
        throw GeometryError(GeometryErrorKind::degenerate_frame, "frame has a non-finite value");
    }
    const double a = tol.angular();
    // |v|² - 1 ≈ 2 (|v| - 1): unit within a, without the square roots.
    const bool unit = std::abs(x.squaredNorm() - 1.0) <= 2.0 * a &&
                      std::abs(y.squaredNorm() - 1.0) <= 2.0 * a &&
                      std::abs(z.squaredNorm() - 1.0) <= 2.0 * a;
    const bool orthogonal =
        std::abs(x.dot(y)) <= a && std::abs(y.dot(z)) <= a && std::abs(z.dot(x)) <= a;
    if (!unit || !orthogonal || !(x.cross(y).dot(z) > 0.0)) {
        throw GeometryError(GeometryErrorKind::degenerate_frame,
                            "frame axes are not unit, orthogonal and right-handed");
    }
    Frame f;
    f.origin_ = origin;
    f.x_ = x;
    f.y_ = y;
    f.z_ = z;
    return f;
}

Frame Frame::transformed(const Transform& t) const {
    Frame f;
    f.origin_ = t * origin_;
    f.x_ = t.linear() * x_;
    f.y_ = t.linear() * y_;
    f.z_ = t.linear() * z_;
    return f;
}

Axis Axis::make(const Point3& origin, const Vector3& direction) {
    const double n = direction.norm();
    if (!(n > 0.0) || !std::isfinite(n)) {
        throw GeometryError(GeometryErrorKind::degenerate_frame, "axis direction is a zero vector");
    }
    return {origin, direction / n};
}

double Axis::distance(const Point3& p) const {
    const Vector3 d = p - origin;
    return (d - d.dot(direction) * direction).norm();
}

}  // namespace brepscope
