#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "brepscope/kernel/same_geometry.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "test_support.hpp"

using namespace brepscope;

namespace {
const Tolerance kTol(1e-6, 1e-9, 1e-9);
const Vector3 kUnit = Vector3(1, 2, 2) / 3.0;
}  // namespace

TEST_CASE("same_curve ignores parametrisation but not geometry", "[same-geometry]") {
    const Frame f = testing::tilted_frame();
    // A circle with its frame turned about its axis is the same circle.
    const Frame turned(f.origin(), f.z(), f.y());
    CHECK(same_curve(Circle(f, 2.0), Circle(turned, 2.0), kTol));
    CHECK(same_curve(Circle(f, 2.0), Circle(turned, 2.0 + 0.9e-6), kTol));
    CHECK_FALSE(same_curve(Circle(f, 2.0), Circle(turned, 2.0 + 1.1e-6), kTol));
    CHECK(same_curve(Circle(f, 2.0), Circle(Frame(f.origin(), -f.z(), f.x()), 2.0), kTol));
    CHECK_FALSE(same_curve(Circle(f, 2.0),
                           Circle(Frame(f.origin() + 1.1e-6 * kUnit, f.z(), f.x()), 2.0), kTol));
    // Lines: the same carrier whatever the origin, direction sign or speed.
    const Line l(Point3(1, 2, 3), Vector3(1, 1, 0));
    CHECK(same_curve(l, Line(Point3(4, 5, 3), Vector3(-3, -3, 0)), kTol));
    CHECK_FALSE(same_curve(l, Line(Point3(4, 5, 3.0 + 2e-6), Vector3(-3, -3, 0)), kTol));
    // Ellipses may swap their semi-axes along with the frame's x.
    CHECK(same_curve(Ellipse(f, 3.0, 1.0), Ellipse(turned, 1.0, 3.0), kTol));
    CHECK_FALSE(same_curve(Ellipse(f, 3.0, 1.0), Ellipse(turned, 3.0, 1.0), kTol));
    CHECK(same_curve(Ellipse(f, 2.0, 2.0), Ellipse(turned, 2.0, 2.0), kTol));
    // Kinds never compare equal across the variant.
    CHECK_FALSE(same_curve(Circle(Frame(), 3.0), testing::nurbs_circle(3.0), kTol));
}

TEST_CASE("same_curve on B-splines: reparametrised and reversed copies match",
          "[same-geometry][nurbs]") {
    const BSplineCurve c = testing::wavy_bspline(3, 8, true);
    CHECK(same_curve(c, c, kTol));
    std::vector<double> scaled;
    for (double k : c.knots())
        scaled.push_back(5.0 + 3.0 * k);
    CHECK(same_curve(c, BSplineCurve(3, scaled, c.poles(), c.weights()), kTol));
    std::vector<double> rk;
    for (auto it = c.knots().rbegin(); it != c.knots().rend(); ++it)
        rk.push_back(1.0 - *it);
    const BSplineCurve reversed(3, rk, {c.poles().rbegin(), c.poles().rend()},
                                {c.weights().rbegin(), c.weights().rend()});
    CHECK(same_curve(c, reversed, kTol));
    for (int i = 0; i < 4; ++i)
        CHECK((reversed.point(1.0 - 0.3 * i) - c.point(0.3 * i)).norm() <= 1e-12);
    auto poles = c.poles();
    poles[3] += 0.9e-6 * kUnit;
    CHECK(same_curve(c, BSplineCurve(3, c.knots(), poles, c.weights()), kTol));
    poles[3] += 0.2e-6 * kUnit;
    CHECK_FALSE(same_curve(c, BSplineCurve(3, c.knots(), poles, c.weights()), kTol));
    auto weights = c.weights();
    weights[2] *= 1.0 + 1e-6;
    CHECK_FALSE(same_curve(c, BSplineCurve(3, c.knots(), c.poles(), weights), kTol));
    CHECK_FALSE(same_curve(c, BSplineCurve(3, c.knots(), c.poles()), kTol));  // rational vs not
}

TEST_CASE("same_surface compares oriented surfaces, not their frames", "[same-geometry]") {
    const Frame f = testing::tilted_frame();
    const Frame shifted(f.origin() + 3.0 * f.z() + 2.0 * f.x(), f.z(), f.y());
    // A plane through another point of itself, with another x: same plane, same normal.
    CHECK(same_surface(Plane(f), Plane(Frame(f.origin() + 2.0 * f.x() - 5.0 * f.y(), f.z(), f.y())),
                       kTol));
    CHECK_FALSE(same_surface(Plane(f), Plane(shifted), kTol));  // parallel, 3 apart
    CHECK_FALSE(same_surface(Plane(f), Plane(Frame(f.origin(), -f.z(), f.x())), kTol));
    CHECK(
        same_surface(Plane(f), Plane(Frame(f.origin(), -f.z(), f.x())), kTol, Orientation::ignore));
    CHECK_FALSE(
        same_surface(Plane(f), Plane(Frame(f.origin() + 1.1e-6 * f.z(), f.z(), f.x())), kTol));
    // Cylinders: any point of the axis, either axis direction (the normal is outward anyway).
    const Frame along(f.origin() - 7.0 * f.z(), -f.z(), f.y());
    CHECK(same_surface(CylindricalSurface(f, 2.0), CylindricalSurface(along, 2.0), kTol));
    CHECK_FALSE(same_surface(CylindricalSurface(f, 2.0), CylindricalSurface(along, 2.1), kTol));
    CHECK_FALSE(same_surface(CylindricalSurface(f, 2.0), CylindricalSurface(shifted, 2.0), kTol));
    // Cones: the same apex and opening, placed at a different height with its radius there.
    const double a = 0.4;
    const ConicalSurface c1(f, 1.0, a);
    const ConicalSurface c2(Frame(f.origin() + 2.0 * f.z(), f.z(), f.y()), 1.0 + 2.0 * std::tan(a),
                            a);
    CHECK(same_surface(c1, c2, kTol));
    CHECK_FALSE(same_surface(c1, ConicalSurface(f, 1.0, a + 1e-8), kTol));
    CHECK_FALSE(same_surface(c1, ConicalSurface(Frame(f.origin(), -f.z(), f.x()), 1.0, a), kTol));
    // The same double cone placed from the other side of its apex, frame axis reversed.
    const double apex_v = -1.0 / std::tan(a);
    const ConicalSurface c3(Frame(f.origin() + 2.0 * apex_v * f.z(), -f.z(), f.x()), 1.0, a);
    CHECK((c3.apex() - c1.apex()).norm() <= 1e-12);
    CHECK(same_surface(c1, c3, kTol));
    const Point3 on = c1.point(0.4, 1.0);
    const SurfaceProjection pr = project(Surface(c3), on, kTol);
    CHECK(pr.distance <= 1e-12);
    CHECK((*c3.unit_normal(pr.u, pr.v) - *c1.unit_normal(0.4, 1.0)).norm() <= 1e-12);
    CHECK(same_surface(
        SphericalSurface(f, 2.0),
        SphericalSurface(
            shifted.transformed(Transform(Eigen::Translation3d(-(shifted.origin() - f.origin())))),
            2.0),
        kTol));
    CHECK(same_surface(ToroidalSurface(f, 5.0, 1.0),
                       ToroidalSurface(Frame(f.origin(), -f.z(), f.y()), 5.0, 1.0), kTol));
    CHECK_FALSE(same_surface(ToroidalSurface(f, 5.0, 1.0), ToroidalSurface(f, 5.0, 1.01), kTol));
    // B-splines pole by pole; offsets by basis and distance; never across kinds.
    const BSplineSurface s = testing::wavy_bspline_surface(3, 6, true);
    CHECK(same_surface(s, s, kTol));
    auto poles = s.poles();
    poles[10] += 2e-6 * kUnit;
    CHECK_FALSE(same_surface(
        s, BSplineSurface(3, 3, s.u_knots(), s.v_knots(), 6, 6, poles, s.weights()), kTol));
    CHECK(same_surface(offset(s, 0.1), offset(s, 0.1), kTol));
    CHECK_FALSE(same_surface(offset(s, 0.1), offset(s, 0.2), kTol));
    CHECK_FALSE(same_surface(Plane(f), CylindricalSurface(f, 1.0), kTol));
    const Circle profile(Frame(Point3(4, 0, 0), Vector3(0, -1, 0), Vector3(1, 0, 0)), 1.0);
    CHECK(same_surface(SurfaceOfRevolution(profile, Axis{Point3::Zero(), Vector3::UnitZ()}),
                       SurfaceOfRevolution(profile, Axis{Point3(0, 0, 5), -Vector3::UnitZ()}),
                       kTol));
}
