#include <catch2/catch.hpp>
#include <numbers>

#include "brepscope/kernel/tolerance.hpp"

using brepscope::Point3;
using brepscope::Tolerance;
using brepscope::Vector3;

TEST_CASE("same_point is inclusive at the linear tolerance and false just past it", "[tolerance]") {
    const Tolerance tol(1e-3, 1e-6, 1e-9);
    const Vector3 dir = Vector3(1.0, 2.0, -2.0).normalized();
    const Point3 a(10.0, -4.0, 3.0);
    CHECK(tol.same_point(a, a));
    CHECK(tol.same_point(a, a + 0.999e-3 * dir));
    CHECK_FALSE(tol.same_point(a, a + 1.001e-3 * dir));
    CHECK(tol.same_length(5.0, 5.0 + 0.999e-3));
    CHECK_FALSE(tol.same_length(5.0, 5.0 - 1.001e-3));
    CHECK(tol.is_zero(-0.999e-3));
    CHECK_FALSE(tol.is_zero(1.001e-3));
    CHECK(tol.is_zero_vector(0.999e-3 * dir));
    CHECK_FALSE(tol.is_zero_vector(1.001e-3 * dir));
}

TEST_CASE("direction comparisons use the angular tolerance", "[tolerance]") {
    const double ang = 1e-6;
    const Tolerance tol(1e-3, ang, 1e-9);
    const Vector3 x = Vector3::UnitX();
    auto rotated = [](double a) { return Vector3(std::cos(a), std::sin(a), 0.0); };
    CHECK(tol.same_direction(x, 7.0 * rotated(0.9 * ang)));
    CHECK_FALSE(tol.same_direction(x, rotated(1.1 * ang)));
    CHECK(tol.opposite_direction(x, -rotated(0.9 * ang)));
    CHECK_FALSE(tol.opposite_direction(x, -rotated(1.1 * ang)));
    CHECK(tol.parallel(x, -3.0 * rotated(0.5 * ang)));
    CHECK(tol.parallel(x, rotated(0.5 * ang)));
    CHECK_FALSE(tol.parallel(x, rotated(2.0 * ang)));
    CHECK(tol.perpendicular(x, rotated(std::numbers::pi / 2 + 0.9 * ang)));
    CHECK_FALSE(tol.perpendicular(x, rotated(std::numbers::pi / 2 + 1.1 * ang)));
}

TEST_CASE("a zero vector has no direction", "[tolerance]") {
    const Tolerance tol;
    CHECK_FALSE(tol.same_direction(Vector3::Zero(), Vector3::UnitX()));
    CHECK_FALSE(tol.parallel(Vector3::Zero(), Vector3::Zero()));
    CHECK_FALSE(tol.perpendicular(Vector3::UnitZ(), Vector3::Zero()));
}

TEST_CASE("angles compare modulo a full turn", "[tolerance]") {
    const Tolerance tol(1e-6, 1e-9, 1e-9);
    const double turn = 2.0 * std::numbers::pi;
    CHECK(tol.same_angle_mod_2pi(0.0, turn - 0.5e-9));
    CHECK(tol.same_angle_mod_2pi(3.0 * turn + 1.0, 1.0 + 0.5e-9));
    CHECK_FALSE(tol.same_angle_mod_2pi(0.0, turn - 2e-9));
    CHECK(tol.same_angle(1.0, 1.0 + 0.9e-9));
    CHECK_FALSE(tol.same_angle(1.0, 1.0 + 1.1e-9));
}

TEST_CASE("parametric tolerance is its own scale", "[tolerance]") {
    const Tolerance tol(1e-3, 1e-6, 1e-7);
    CHECK(tol.same_parameter(0.25, 0.25 + 0.99e-7));
    CHECK_FALSE(tol.same_parameter(0.25, 0.25 + 1.01e-7));
}

TEST_CASE("default tolerance scales its linear part with the model size", "[tolerance]") {
    const Tolerance unit;
    CHECK(unit.linear() == Tolerance::kDefaultRelativeLinear);
    const Tolerance big = Tolerance::for_model_size(250.0);
    CHECK(big.linear() == Approx(250.0 * Tolerance::kDefaultRelativeLinear));
    CHECK(big.angular() == unit.angular());
    // Degenerate sizes fall back to a unit model rather than a zero tolerance.
    CHECK(Tolerance::for_model_size(0.0).linear() == unit.linear());
    CHECK(Tolerance::for_model_size(std::nan("")).linear() == unit.linear());
    const Tolerance custom = unit.with_linear(0.01).with_angular(0.1).with_parametric(0.2);
    CHECK(custom.linear() == 0.01);
    CHECK(custom.angular() == 0.1);
    CHECK(custom.parametric() == 0.2);
}
