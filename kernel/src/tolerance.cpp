#include "brepscope/kernel/tolerance.hpp"

#include <cmath>
#include <numbers>

namespace brepscope {

Tolerance Tolerance::for_model_size(double model_size) {
    // A zero-size model (a single point) still needs a usable linear tolerance.
    const double size = std::isfinite(model_size) && model_size > 0.0 ? model_size : 1.0;
    return {kDefaultRelativeLinear * size, kDefaultAngular, kDefaultParametric};
}

bool Tolerance::is_zero(double length) const {
    return std::abs(length) <= linear_;
}

bool Tolerance::same_length(double a, double b) const {
    return std::abs(a - b) <= linear_;
}

bool Tolerance::same_point(const Point3& a, const Point3& b) const {
    return (a - b).norm() <= linear_;
}

bool Tolerance::same_point(const Point2& a, const Point2& b) const {
    return (a - b).norm() <= linear_;
}

bool Tolerance::is_zero_vector(const Vector3& v) const {
    return v.norm() <= linear_;
}

double angle_between(const Vector3& a, const Vector3& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

namespace {
bool nonzero(const Vector3& v) {
    return v.squaredNorm() > 0.0;
}
}  // namespace

bool Tolerance::same_direction(const Vector3& a, const Vector3& b) const {
    return nonzero(a) && nonzero(b) && angle_between(a, b) <= angular_;
}

bool Tolerance::opposite_direction(const Vector3& a, const Vector3& b) const {
    return nonzero(a) && nonzero(b) && std::numbers::pi - angle_between(a, b) <= angular_;
}

bool Tolerance::parallel(const Vector3& a, const Vector3& b) const {
    return same_direction(a, b) || opposite_direction(a, b);
}

bool Tolerance::perpendicular(const Vector3& a, const Vector3& b) const {
    return nonzero(a) && nonzero(b) &&
           std::abs(angle_between(a, b) - std::numbers::pi / 2) <= angular_;
}

bool Tolerance::same_angle(double a, double b) const {
    return std::abs(a - b) <= angular_;
}

bool Tolerance::same_angle_mod_2pi(double a, double b) const {
    const double turn = 2.0 * std::numbers::pi;
    double d = std::fmod(a - b, turn);
    if (d < 0.0) {
        d += turn;
    }
    return std::min(d, turn - d) <= angular_;
}

bool Tolerance::same_parameter(double a, double b) const {
    return std::abs(a - b) <= parametric_;
}

}  // namespace brepscope
