#include <cmath>
#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/nurbs_construction.hpp"
#include "brepscope/kernel/topology/bladed_hub.hpp"
#include "support.hpp"

using namespace topo_test;

namespace {

constexpr double kPi = std::numbers::pi;

BladedHubSpec hub_spec(int blades) {
    BladedHubSpec s;
    s.hub_radius = 40;
    s.hub_height = 10;
    s.blade_height = 15;
    s.blades = blades;
    const double mean = std::hypot(10.0, 20.0);
    s.section = {Point2(25, -20), mean - 1, mean + 1, std::atan2(20.0, 10.0),
                 std::atan2(20.0, -10.0)};
    return s;
}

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

TEST_CASE("bladed hub: counts, valid, blades are exact rotated copies", "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    for (const int n : {1, 5, 17}) {
        INFO(n << " blades");
        Model m;
        BuildOptions o;
        o.tolerance = tol;
        make_bladed_hub(m, tilted_frame(), hub_spec(n), o);
        const auto bn = static_cast<std::size_t>(n);
        const TopologyCounts c = counts(m);
        CHECK(c.faces == 3 + 5 * bn);
        CHECK(c.model_edges == 2 + 12 * bn);
        CHECK(c.seam_edges == 1);
        CHECK(c.vertices == 2 + 8 * bn);
        REQUIRE_VALID(m, tol);
        CHECK(shell_euler(m, *m.shells().begin()).genus == 0);
        // Faces 3 + 5k .. are blade k; its NURBS sides have blade 0's knots and weights and
        // its poles turned by 2πk/n about the hub axis.
        std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
        const Frame f = tilted_frame();
        for (int k = 0; k < n; ++k) {
            const Transform rot = turn_about(f, 2 * kPi * k / n);
            for (const std::size_t side : {std::size_t{0}, std::size_t{1}}) {
                const auto& s0 = std::get<BSplineSurface>(m.face_surface(faces[3 + side]));
                const auto& sk = std::get<BSplineSurface>(
                    m.face_surface(faces[3 + 5 * static_cast<std::size_t>(k) + side]));
                CHECK(sk.u_knots() == s0.u_knots());
                CHECK(sk.v_knots() == s0.v_knots());
                CHECK(sk.weights() == s0.weights());
                REQUIRE(sk.poles().size() == s0.poles().size());
                for (std::size_t i = 0; i < s0.poles().size(); ++i) {
                    CHECK(tol.same_point(sk.poles()[i], rot * s0.poles()[i]));
                }
            }
        }
    }
    Model m;
    CHECK_THROWS_AS(make_bladed_hub(m, Frame(), hub_spec(40)), GeometryError);  // too wide
    BladedHubSpec out = hub_spec(3);
    out.hub_radius = 30;  // the blades' outer corners reach r = 35.5
    CHECK_THROWS_AS(make_bladed_hub(m, Frame(), out), GeometryError);
}
