#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "brepscope/fixtures/builders/bspline_parts.hpp"
#include "symmetry/rotation_match.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using brepscope::fixtures::twisted_blade;

namespace {
constexpr double kPi = std::numbers::pi;
const Tolerance kTol(1e-6, 1e-9, 1e-9);
const Axis kZ{Point3::Zero(), Vector3::UnitZ()};

BSplineSurface with_poles(const BSplineSurface& s, std::vector<Point3> poles) {
    return BSplineSurface(s.u_degree(), s.v_degree(), s.u_knots(), s.v_knots(), s.u_count(),
                          s.v_count(), std::move(poles), s.weights());
}

bool has_angle(const RotationMatch& m, double a) {
    return std::any_of(m.angles.begin(), m.angles.end(), [&](double x) {
        return kTol.same_angle_mod_2pi(x, a) || std::abs(x - a) <= 1e-9;
    });
}
}  // namespace

TEST_CASE("a NURBS blade matches its copy rotated by 360/17 degrees", "[symmetry][nurbs]") {
    const Surface a = twisted_blade();
    const double step = 2 * kPi / 17;
    for (int k = 1; k < 17; ++k) {
        const Surface b = transformed(a, rotation_about(kZ, k * step));
        const RotationMatch m = rotations_between(a, b, kZ, kTol);
        REQUIRE(m.angles.size() == 1);
        CHECK_FALSE(m.any_angle);
        CHECK(m.angles[0] == Approx(k * step).margin(1e-12));
    }
    CHECK_FALSE(rotations_between(a, a, kZ, kTol).any_angle);
    CHECK(rotations_between(a, a, kZ, kTol).angles == std::vector<double>{0.0});
}

TEST_CASE("NURBS equivalence is exact to the tolerance", "[symmetry][nurbs]") {
    const BSplineSurface a = twisted_blade();
    const double step = 2 * kPi / 17;
    const BSplineSurface b =
        std::get<BSplineSurface>(transformed(Surface(a), rotation_about(kZ, step)));
    const Vector3 dir = Vector3(1, -2, 2) / 3.0;
    auto moved = [&](double by) {
        auto poles = b.poles();
        poles[7] += by * dir;
        return with_poles(b, poles);
    };
    CHECK(rotations_between(a, moved(kTol.linear() / 10), kZ, kTol).matches());
    CHECK_FALSE(rotations_between(a, moved(10 * kTol.linear()), kZ, kTol).matches());
    // The first pole fixes the candidate angle; moving it must also break the match.
    auto first = b.poles();
    first[0] += 10 * kTol.linear() * dir;
    CHECK_FALSE(rotations_between(a, with_poles(b, first), kZ, kTol).matches());
    // One weight changed.
    auto w = b.weights();
    w[5] *= 1.0 + 1e-6;
    CHECK_FALSE(rotations_between(
                    a, BSplineSurface(3, 3, b.u_knots(), b.v_knots(), 5, 4, b.poles(), w), kZ, kTol)
                    .matches());
    // One interior knot shifted (the poles left as they were).
    auto ku = b.u_knots();
    ku[4] += 1e-6;
    CHECK_FALSE(
        rotations_between(a, BSplineSurface(3, 3, ku, b.v_knots(), 5, 4, b.poles(), b.weights()),
                          kZ, kTol)
            .matches());
}

TEST_CASE("analytic surfaces: invariants and the recovered angle", "[symmetry]") {
    const double step = 2 * kPi / 7;
    const Transform r = rotation_about(kZ, step);
    // An off-axis bolt-hole cylinder parallel to the axis.
    const Surface hole =
        CylindricalSurface(Frame(Point3(5, 1, 0), Vector3::UnitZ(), Vector3::UnitX()), 0.5);
    const RotationMatch mh = rotations_between(hole, transformed(hole, r), kZ, kTol);
    REQUIRE(mh.angles.size() == 1);
    CHECK(mh.angles[0] == Approx(step).margin(1e-12));
    // Another radius, or another distance from the axis, never matches.
    CHECK_FALSE(rotations_between(
                    hole,
                    CylindricalSurface(Frame(Point3(5, 1, 0), Vector3::UnitZ(), Vector3::UnitX()),
                                       0.5 + 2e-6)
                        .transformed(r),
                    kZ, kTol)
                    .matches());
    CHECK_FALSE(
        rotations_between(
            hole,
            CylindricalSurface(Frame(Point3(5.1, 1, 0), Vector3::UnitZ(), Vector3::UnitX()), 0.5)
                .transformed(r),
            kZ, kTol)
            .matches());
    // A radial strut: a cylinder whose axis crosses the rotation axis matches at two angles
    // (its axis line has no direction of its own).
    const Surface strut =
        CylindricalSurface(Frame(Point3(0, 0, 2), Vector3::UnitX(), Vector3::UnitY()), 0.3);
    const RotationMatch ms = rotations_between(strut, transformed(strut, r), kZ, kTol);
    CHECK(has_angle(ms, step));
    CHECK(has_angle(ms, step + kPi));
    // A plane containing the axis, a sphere off the axis, a cone leaning outwards.
    const Surface wall = Plane(Frame(Point3::Zero(), Vector3(0, 1, 0), Vector3(1, 0, 0)));
    CHECK(has_angle(rotations_between(wall, transformed(wall, r), kZ, kTol), step));
    CHECK(rotations_between(wall, transformed(wall, r), kZ, kTol).angles.size() == 1);
    const Surface ball =
        SphericalSurface(Frame(Point3(3, 0, 1), Vector3::UnitZ(), Vector3::UnitX()), 0.4);
    CHECK(has_angle(rotations_between(ball, transformed(ball, r), kZ, kTol), step));
    const Surface cone =
        ConicalSurface(Frame(Point3(4, 0, 0), Vector3(1, 0, 1), Vector3(0, 1, 0)), 0.5, 0.2);
    CHECK(has_angle(rotations_between(cone, transformed(cone, r), kZ, kTol), step));
    CHECK_FALSE(
        rotations_between(cone,
                          ConicalSurface(Frame(Point3(4, 0, 0), Vector3(1, 0, 1), Vector3(0, 1, 0)),
                                         0.5, 0.2 + 1e-8)
                              .transformed(r),
                          kZ, kTol)
            .matches());
    // Different kinds never match.
    CHECK_FALSE(rotations_between(hole, ball, kZ, kTol).matches());
}

TEST_CASE("axisymmetric surfaces match at any angle", "[symmetry]") {
    const Surface shaft =
        CylindricalSurface(Frame(Point3(0, 0, -3), -Vector3::UnitZ(), Vector3::UnitY()), 2.0);
    CHECK(is_axisymmetric(shaft, kZ, kTol));
    const RotationMatch m = rotations_between(shaft, CylindricalSurface(Frame(), 2.0), kZ, kTol);
    CHECK(m.any_angle);
    CHECK(m.matches());
    CHECK_FALSE(rotations_between(shaft, CylindricalSurface(Frame(), 2.1), kZ, kTol).matches());
    CHECK(is_axisymmetric(
        Surface(Plane(Frame(Point3(1, 2, 5), Vector3::UnitZ(), Vector3::UnitX()))), kZ, kTol));
    CHECK(is_axisymmetric(
        Surface(SphericalSurface(Frame(Point3(0, 0, 4), Vector3::UnitX(), Vector3::UnitY()), 1.0)),
        kZ, kTol));
    CHECK(
        is_axisymmetric(Surface(ToroidalSurface(
                            Frame(Point3(0, 0, 1), Vector3::UnitZ(), Vector3::UnitX()), 5.0, 1.0)),
                        kZ, kTol));
    CHECK(is_axisymmetric(Surface(offset(ConicalSurface(Frame(), 1.0, 0.3), 0.2)), kZ, kTol));
    CHECK_FALSE(is_axisymmetric(
        Surface(ToroidalSurface(Frame(Point3(0, 1e-5, 1), Vector3::UnitZ(), Vector3::UnitX()), 5.0,
                                1.0)),
        kZ, kTol));
    CHECK_FALSE(is_axisymmetric(
        Surface(CylindricalSurface(
            Frame(Point3::Zero(), Vector3(0, std::sin(2e-9), std::cos(2e-9)), Vector3::UnitX()),
            1.0)),
        kZ, kTol));
    CHECK(is_axisymmetric(
        Curve(Circle(Frame(Point3(0, 0, 7), -Vector3::UnitZ(), Vector3::UnitX()), 3.0)), kZ, kTol));
    CHECK_FALSE(is_axisymmetric(
        Curve(Circle(Frame(Point3(1, 0, 7), Vector3::UnitZ(), Vector3::UnitX()), 3.0)), kZ, kTol));
}

TEST_CASE("edge curves match under the same rotation", "[symmetry]") {
    const double step = 2 * kPi / 12;
    const Transform r = rotation_about(kZ, step);
    const Curve rim = Circle(Frame(Point3(6, 0, 1), Vector3(0, 0.2, 1), Vector3(1, 0, 0)), 0.75);
    CHECK(has_angle(rotations_between(rim, transformed(rim, r), kZ, kTol), step));
    const Curve edge = Line(Point3(5, 1, 0), Vector3(0, 0, 2));
    CHECK(has_angle(rotations_between(edge, transformed(edge, r), kZ, kTol), step));
    // A B-spline edge and its rotated copy, also when the copy runs the other way.
    std::vector<Point3> poles = {{3, 0, 0}, {3.5, 0.4, 0.3}, {4, 0.2, 0.9}, {4.2, -0.1, 1.4}};
    const BSplineCurve spline(3, {0, 0, 0, 0, 1, 1, 1, 1}, poles);
    std::vector<Point3> back;
    for (auto it = poles.rbegin(); it != poles.rend(); ++it)
        back.push_back(r * *it);
    const BSplineCurve reversed(3, {0, 0, 0, 0, 1, 1, 1, 1}, back);
    CHECK(
        has_angle(rotations_between(Curve(spline), transformed(Curve(spline), r), kZ, kTol), step));
    CHECK(has_angle(rotations_between(Curve(spline), Curve(reversed), kZ, kTol), step));
    CHECK(rotations_between(
              Curve(Circle(Frame(), 3.0)),
              Curve(Circle(Frame(Point3(0, 0, 0), -Vector3::UnitZ(), Vector3::UnitY()), 3.0)), kZ,
              kTol)
              .any_angle);
    CHECK(rotations_between(Curve(Line(Point3(0, 0, 1), Vector3(0, 0, 1))),
                            Curve(Line(Point3(0, 0, -4), Vector3(0, 0, -3))), kZ, kTol)
              .any_angle);
}

TEST_CASE("matching is independent of where the part and its axis are", "[symmetry]") {
    std::mt19937 rng(61);
    std::normal_distribution<double> n(0.0, 1.0);
    const double step = 2 * kPi / 5;
    const Surface a = twisted_blade();
    const Surface b = transformed(a, rotation_about(kZ, 2 * step));
    for (int trial = 0; trial < 5; ++trial) {
        Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
        q.normalize();
        Transform t = Transform::Identity();
        t.rotate(q);
        t.pretranslate(10.0 * Vector3(n(rng), n(rng), n(rng)));
        const Axis moved = kZ.transformed(t);
        const RotationMatch m =
            rotations_between(transformed(a, t), transformed(b, t), moved, kTol);
        REQUIRE(m.angles.size() == 1);
        CHECK(m.angles[0] == Approx(2 * step).margin(1e-9));
        // An axis tilted by more than the angular tolerance finds no rotation.
        const Axis tilted{moved.origin,
                          (moved.direction + 1e-6 * moved.direction.unitOrthogonal()).normalized()};
        CHECK_FALSE(
            rotations_between(transformed(a, t), transformed(b, t), tilted, kTol).matches());
    }
}
