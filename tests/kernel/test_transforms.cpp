#include <catch2/catch.hpp>
#include <random>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "test_support.hpp"

using namespace brepscope;

TEST_CASE("a rigidly moved curve evaluates to the moved points", "[transform][curves]") {
    std::mt19937 rng(51);
    const Tolerance tol;
    for (const auto& [name, c] : testing::all_curves()) {
        INFO(name);
        for (int trial = 0; trial < 5; ++trial) {
            const Transform t = testing::random_rigid_motion(rng);
            const Curve m = transformed(c, t);
            CHECK(kind_name(m) == kind_name(c));
            const Interval r = testing::sample_window(range(c));
            for (int i = 0; i <= 20; ++i) {
                const double s = r.lo + r.length() * i / 20.0;
                const CurveDerivatives a = derivatives(c, s), b = derivatives(m, s);
                CHECK((b.point - t * a.point).norm() <= 1e-11);
                CHECK((b.d1 - t.linear() * a.d1).norm() <= 1e-10 * std::max(1.0, a.d1.norm()));
                CHECK((b.d2 - t.linear() * a.d2).norm() <= 1e-9 * std::max(1.0, a.d2.norm()));
            }
            if (range(c).is_bounded()) {
                CHECK(length(m) == Approx(length(c)).epsilon(1e-12));
            }
            const Point3 p = point(c, r.lo + 0.3 * r.length()) + Vector3(0.3, -0.2, 0.1);
            const std::optional<Interval> w =
                range(c).is_bounded() ? std::nullopt : std::optional<Interval>(r);
            CHECK(project(m, t * p, tol, w).distance ==
                  Approx(project(c, p, tol, w).distance).margin(1e-9));
        }
    }
}

TEST_CASE("a rigidly moved surface evaluates to the moved points and normals",
          "[transform][surfaces]") {
    std::mt19937 rng(52);
    const Tolerance tol;
    for (const auto& [name, s] : testing::all_surfaces()) {
        INFO(name);
        for (int trial = 0; trial < 3; ++trial) {
            const Transform t = testing::random_rigid_motion(rng);
            const Surface m = transformed(s, t);
            CHECK(kind_name(m) == kind_name(s));
            const SurfaceDomain d = domain(s);
            const Interval du = testing::sample_window(d.u), dv = testing::sample_window(d.v);
            for (int i = 0; i <= 8; ++i) {
                for (int j = 0; j <= 8; ++j) {
                    const double u = du.lo + du.length() * (i + 0.25) / 9.0;
                    const double v = dv.lo + dv.length() * (j + 0.25) / 9.0;
                    const SurfaceDerivatives a = derivatives(s, u, v), b = derivatives(m, u, v);
                    CHECK((b.point - t * a.point).norm() <= 1e-11);
                    CHECK((b.du - t.linear() * a.du).norm() <= 1e-10 * std::max(1.0, a.du.norm()));
                    CHECK((b.dv - t.linear() * a.dv).norm() <= 1e-10 * std::max(1.0, a.dv.norm()));
                    // An offset's second derivatives are central differences (documented in
                    // offset_surface.hpp), so they carry that method's rounding noise.
                    const double second_accuracy =
                        std::holds_alternative<OffsetSurface>(s) ? 1e-6 : 1e-9;
                    CHECK((b.duv - t.linear() * a.duv).norm() <=
                          second_accuracy * std::max(1.0, a.duv.norm()));
                    CHECK((*unit_normal(m, u, v) - t.linear() * *unit_normal(s, u, v)).norm() <=
                          1e-10);
                }
            }
            const auto ax = rotation_axis(s);
            if (ax) {
                const auto max = rotation_axis(m);
                REQUIRE(max.has_value());
                CHECK((max->direction - t.linear() * ax->direction).norm() <= 1e-12);
                CHECK(max->distance(t * ax->origin) <= 1e-10);
            }
            const Point3 p = point(s, du.lo + 0.4 * du.length(), dv.lo + 0.6 * dv.length()) +
                             Vector3(0.05, 0.02, -0.04);
            CHECK(project(m, t * p, tol).distance ==
                  Approx(project(s, p, tol).distance).margin(1e-9));
        }
    }
}
