#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "brepscope/kernel/curve_join.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/nurbs_construction.hpp"

using namespace brepscope;

namespace {

constexpr double kPi = std::numbers::pi;

// Largest distance from points of `piece` (sampled along its range) to the joined curve.
double worst_gap(const BSplineCurve& joined, const CurvePiece& piece, const Tolerance& tol) {
    const Curve j = joined;
    double worst = 0.0;
    for (int i = 0; i <= 40; ++i) {
        const double t = piece.range.lo + piece.range.length() * i / 40.0;
        const Point3 p = point(*piece.curve, t);
        worst = std::max(worst, project(j, p, tol).distance);
    }
    return worst;
}

}  // namespace

TEST_CASE("join_curves: a line, a circle arc and a cubic B-spline as one exact B-spline",
          "[nurbs][join]") {
    const Tolerance tol;
    // Line from (-10, 0, 0) to (0, 0, 0); quarter circle of radius 5 about (0, 5, 0) from
    // (0, 0, 0) to (5, 5, 0); a cubic from (5, 5, 0) onwards.
    const Curve line = Line(Point3(-10, 0, 0), Vector3(1, 0, 0));
    const Curve arc = Circle(Frame(Point3(0, 5, 0), Vector3::UnitZ(), Vector3::UnitX()), 5.0);
    const Curve cubic = BSplineCurve(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1},
                                     {Point3(5, 5, 0), Point3(5, 8, 1), Point3(7, 9, 2),
                                      Point3(9, 12, 0), Point3(12, 12, 3)});
    const CurvePiece pieces[3] = {{&line, {0.0, 10.0}, false},
                                  {&arc, {-0.5 * kPi, 0.0}, false},
                                  {&cubic, {0.0, 1.0}, false}};
    const auto j = join_curves(pieces, tol);
    REQUIRE(j);
    CHECK(j->degree() == 3);
    CHECK(j->is_rational());
    CHECK(j->range().lo == Approx(0.0));
    CHECK(j->range().hi == Approx(10.0 + 0.5 * kPi + 1.0));
    CHECK(tol.same_point(j->point(j->range().lo), Point3(-10, 0, 0)));
    CHECK(tol.same_point(j->point(j->range().hi), Point3(12, 12, 3)));
    for (const CurvePiece& p : pieces) {
        CHECK(worst_gap(*j, p, tol) <= 1e-9);
    }
    // The elevated arc stays on its circle at every parameter of its share, not only near
    // the sampled points (degree elevation is exact).
    double worst = 0.0;
    for (int i = 0; i <= 400; ++i) {
        const double t = 10.0 + 0.5 * kPi * i / 400.0;
        worst = std::max(worst, std::abs((j->point(t) - Point3(0, 5, 0)).norm() - 5.0));
    }
    CHECK(worst <= 1e-12);
}

TEST_CASE("join_curves: two pieces of one B-spline arc, one run backwards", "[nurbs][join]") {
    const Tolerance tol;
    const Frame f(Point3(1, 2, 3), Vector3::UnitZ(), Vector3::UnitX());
    // The arc from -30 to 0 degrees and from 0 to 40, the second written from its far end.
    const Curve a = nurbs_arc(f, 20.0, -kPi / 6, 0.0, tol);
    const Curve b = nurbs_arc(f, 20.0, 0.0, 2 * kPi / 9, tol);
    const CurvePiece forward[2] = {{&a, {0.0, 1.0}, false}, {&b, {0.0, 1.0}, false}};
    const CurvePiece backward[2] = {{&b, {0.0, 1.0}, true}, {&a, {0.0, 1.0}, true}};
    for (const auto* pieces : {forward, backward}) {
        const auto j = join_curves(std::span<const CurvePiece>(pieces, 2), tol);
        REQUIRE(j);
        CHECK(j->degree() == 2);
        for (int i = 0; i <= 200; ++i) {
            const double t = j->range().lo + j->range().length() * i / 200.0;
            CHECK(std::abs((j->point(t) - f.origin()).norm() - 20.0) <= 1e-12);
        }
        for (int k = 0; k < 2; ++k) {
            CHECK(worst_gap(*j, pieces[k], tol) <= 1e-9);
        }
    }
    CHECK(tol.same_point(join_curves(forward, tol)->point(0.0), point(a, 0.0)));
    CHECK(tol.same_point(join_curves(backward, tol)->point(0.0), point(b, 1.0)));
}

TEST_CASE("join_curves refuses pieces that do not meet or cannot be made exact",
          "[nurbs][join]") {
    const Tolerance tol;
    const Curve l1 = Line(Point3(0, 0, 0), Vector3(1, 0, 0));
    const Curve l2 = Line(Point3(1.5, 0, 0), Vector3(0, 1, 0));
    const CurvePiece gap[2] = {{&l1, {0.0, 1.0}, false}, {&l2, {0.0, 1.0}, false}};
    CHECK_FALSE(join_curves(gap, tol));
    const Curve par = Parabola(Frame(), 2.0);
    const CurvePiece parabola[2] = {{&l1, {-1.0, 0.0}, false}, {&par, {0.0, 1.0}, false}};
    CHECK_FALSE(join_curves(parabola, tol));
    // Two lines meeting at a corner: degree 1, the corner a pole.
    const Curve l3 = Line(Point3(1, 0, 0), Vector3(0, 1, 0));
    const CurvePiece corner[2] = {{&l1, {0.0, 1.0}, false}, {&l3, {0.0, 2.0}, false}};
    const auto j = join_curves(corner, tol);
    REQUIRE(j);
    CHECK(j->degree() == 1);
    CHECK_FALSE(j->is_rational());
    CHECK(tol.same_point(j->point(1.0), Point3(1, 0, 0)));
    CHECK(tol.same_point(j->point(3.0), Point3(1, 2, 0)));
}
