#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "brepscope/kernel/nurbs_construction.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_join.hpp"
#include "brepscope/kernel/surface_projection.hpp"

using namespace brepscope;

namespace {

constexpr double kPi = std::numbers::pi;

// A piece of the cylinder of radius r about z from angle a0 to a1, z in [0, h]: a ruled
// surface between two exact NURBS arcs.
BSplineSurface cylinder_piece(double r, double a0, double a1, double h, const Tolerance& tol) {
    const BSplineCurve low = nurbs_arc(Frame(), r, a0, a1, tol);
    const BSplineCurve high =
        nurbs_arc(Frame(Point3(0, 0, h), Vector3::UnitZ(), Vector3::UnitX()), r, a0, a1, tol);
    return ruled_surface(low, high, tol);
}

double worst_distance(const Surface& to, const BSplineSurface& piece, const Tolerance& tol) {
    double worst = 0.0;
    const SurfaceDomain d = piece.domain();
    for (int i = 0; i <= 10; ++i) {
        for (int j = 0; j <= 10; ++j) {
            const Point3 p =
                piece.point(d.u.lo + d.u.length() * i / 10.0, d.v.lo + d.v.length() * j / 10.0);
            worst = std::max(worst, project(to, p, tol).distance);
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("join_surfaces puts two pieces of one cylinder back together", "[nurbs][join]") {
    const Tolerance tol;
    const BSplineSurface a = cylinder_piece(10.0, 0.0, kPi / 3, 5.0, tol);
    const BSplineSurface b = cylinder_piece(10.0, kPi / 3, 0.8 * kPi, 5.0, tol);
    for (const bool b_first : {false, true}) {
        const auto j = b_first ? join_surfaces(b, a, tol) : join_surfaces(a, b, tol);
        REQUIRE(j);
        const BSplineSurface& kept = b_first ? b : a;
        // Both pieces lie on the result, the result on the cylinder.
        CHECK(worst_distance(*j, a, tol) <= 1e-9);
        CHECK(worst_distance(*j, b, tol) <= 1e-9);
        const SurfaceDomain d = j->domain();
        for (int i = 0; i <= 20; ++i) {
            for (int k = 0; k <= 4; ++k) {
                const Point3 p =
                    j->point(d.u.lo + d.u.length() * i / 20.0, d.v.lo + d.v.length() * k / 4.0);
                CHECK(std::abs(std::hypot(p.x(), p.y()) - 10.0) <= 1e-12);
            }
        }
        // The first argument keeps its parametrisation over its part.
        const SurfaceDomain dk = kept.domain();
        for (int i = 0; i <= 8; ++i) {
            const double u = dk.u.lo + dk.u.length() * i / 8.0, v = dk.v.lo + 0.3 * dk.v.length();
            CHECK(tol.same_point(j->point(u, v), kept.point(u, v)));
        }
    }
    // The second piece written the other way round along the shared side, and turned.
    const BSplineSurface bt = cylinder_piece(10.0, kPi / 3, 0.8 * kPi, 5.0, tol);
    std::vector<Point3> poles;
    std::vector<double> weights;
    for (int j = 0; j < bt.v_count(); ++j) {
        for (int i = 0; i < bt.u_count(); ++i) {
            poles.push_back(bt.pole(i, bt.v_count() - 1 - j));
            weights.push_back(bt.weight(i, bt.v_count() - 1 - j));
        }
    }
    const BSplineSurface turned(bt.v_degree(), bt.u_degree(), bt.v_knots(), bt.u_knots(),
                                bt.v_count(), bt.u_count(), poles, weights);
    const auto j = join_surfaces(a, turned, tol);
    REQUIRE(j);
    CHECK(worst_distance(*j, bt, tol) <= 1e-9);
}

TEST_CASE("join_surfaces keeps tangent but different surfaces apart", "[nurbs][join]") {
    const Tolerance tol;
    // Radius 10 up to angle 0, then radius 20 about a centre 10 further along -x: the arcs
    // meet at (10, 0) with one tangent, but the curvature jumps from 1/10 to 1/20.
    const BSplineSurface a = cylinder_piece(10.0, -kPi / 2, 0.0, 5.0, tol);
    const BSplineCurve low = nurbs_arc(Frame(Point3(-10, 0, 0), Vector3::UnitZ(), Vector3::UnitX()),
                                       20.0, 0.0, kPi / 4, tol);
    const BSplineCurve high = nurbs_arc(
        Frame(Point3(-10, 0, 5), Vector3::UnitZ(), Vector3::UnitX()), 20.0, 0.0, kPi / 4, tol);
    const BSplineSurface b = ruled_surface(low, high, tol);
    CHECK_FALSE(join_surfaces(a, b, tol));
    // A crease: the next piece of cylinder turned about the shared line.
    const BSplineSurface c =
        cylinder_piece(10.0, 0.0, kPi / 4, 5.0, tol)
            .transformed(Eigen::Translation3d(10, 0, 0) * Eigen::AngleAxisd(0.5, Vector3::UnitZ()) *
                         Eigen::Translation3d(-10, 0, 0));
    CHECK_FALSE(join_surfaces(a, c, tol));
    // Pieces that do not share a whole side.
    const BSplineSurface d = cylinder_piece(10.0, 0.0, kPi / 4, 2.5, tol);
    CHECK_FALSE(join_surfaces(a, d, tol));
    // The genuine continuation joins.
    CHECK(join_surfaces(a, cylinder_piece(10.0, 0.0, kPi / 4, 5.0, tol), tol));
}

TEST_CASE("join_surfaces joins pieces fitted apart by less than the tolerance can see",
          "[nurbs][join]") {
    // The next piece of cylinder turned about the shared line by a hair: writers that fit
    // each face on its own leave such kinks. Over the pieces' reach (about 20) a kink of
    // 1e-5 moves the far piece by 2e-4, under a linear tolerance of 1e-3; 1e-3 moves it by
    // 0.02, which that tolerance sees.
    const BSplineSurface a = cylinder_piece(10.0, -kPi / 2, 0.0, 5.0, Tolerance());
    const auto turned = [](double angle) {
        return cylinder_piece(10.0, 0.0, kPi / 4, 5.0, Tolerance())
            .transformed(Eigen::Translation3d(10, 0, 0) *
                         Eigen::AngleAxisd(angle, Vector3::UnitZ()) *
                         Eigen::Translation3d(-10, 0, 0));
    };
    const Tolerance coarse(1e-3, 1e-9, 1e-9);
    const auto j = join_surfaces(a, turned(1e-5), coarse);
    REQUIRE(j);
    CHECK(worst_distance(Surface(*j), a, Tolerance()) <= 1e-9);
    CHECK(worst_distance(Surface(*j), turned(1e-5), Tolerance()) <= 1e-9);
    CHECK_FALSE(join_surfaces(a, turned(1e-3), coarse));
    // The default tolerance (1e-6) sees the hair's kink too.
    CHECK_FALSE(join_surfaces(a, turned(1e-5), Tolerance()));
}
