#include <cmath>
#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/nurbs_construction.hpp"
#include "support.hpp"

using namespace topo_test;

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

TEST_CASE("nurbs_arc: exact circle points, quarter-turn segments; ruled_surface",
          "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    const Frame f = tilted_frame();
    for (const double span : {0.3, kPi / 2, 2.5, 2 * kPi}) {
        const BSplineCurve c = nurbs_arc(f, 3.0, 0.25, 0.25 + span, tol);
        INFO("span " << span);
        const int segments = static_cast<int>(std::ceil(span / (kPi / 2) - 1e-9));
        CHECK(c.poles().size() == static_cast<std::size_t>(2 * segments + 1));
        CHECK(c.degree() == 2);
        for (int i = 0; i <= 40; ++i) {
            const Point3 p = c.point(i / 40.0);
            const Vector3 l = f.to_local(p);
            CHECK(std::abs(std::hypot(l.x(), l.y()) - 3.0) < 1e-12);
            CHECK(std::abs(l.z()) < 1e-12);
        }
        CHECK(tol.same_point(c.point(0.0),
                             f.to_world(Vector3(3 * std::cos(0.25), 3 * std::sin(0.25), 0))));
        CHECK(tol.same_point(c.point(1.0), f.to_world(Vector3(3 * std::cos(0.25 + span),
                                                              3 * std::sin(0.25 + span), 0))));
    }
    CHECK_THROWS_AS(nurbs_arc(f, 0.0, 0, 1), GeometryError);
    CHECK_THROWS_AS(nurbs_arc(f, 1.0, 1, 1), GeometryError);

    const BSplineCurve c0 = nurbs_arc(Frame(), 2.0, 0.0, 1.0);
    const BSplineCurve c1 = c0.transformed(Transform(Eigen::Translation3d(0.5, 0, 4)));
    const BSplineSurface s = ruled_surface(c0, c1, tol);
    for (const double u : {0.0, 0.3, 1.0}) {
        for (const double v : {0.0, 0.5, 1.0}) {
            CHECK(tol.same_point(s.point(u, v), (1 - v) * c0.point(u) + v * c1.point(u)));
        }
    }
    CHECK_THROWS_AS(ruled_surface(c0, nurbs_arc(Frame(), 2.0, 0.0, 2.0)), GeometryError);
}
