#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "brepscope/kernel/bspline_projector.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "test_support.hpp"

using namespace brepscope;
using testing::all_surfaces;
using testing::sample_window;

namespace {
constexpr double kPi = std::numbers::pi;

SurfaceDomain window(const Surface& s) {
    const SurfaceDomain d = domain(s);
    return {sample_window(d.u), sample_window(d.v)};
}

double brute_force_distance(const Surface& s, const Point3& p, const SurfaceDomain& d,
                            int n = 200) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
            const double u = d.u.lo + d.u.length() * i / n, v = d.v.lo + d.v.length() * j / n;
            best = std::min(best, (point(s, u, v) - p).norm());
        }
    }
    return best;
}
}  // namespace

TEST_CASE("analytic surfaces evaluate to their closed forms", "[surfaces]") {
    const Frame f = testing::tilted_frame();
    const Point3& o = f.origin();
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> a(0.0, 2 * kPi), h(-3.0, 3.0), lat(-kPi / 2, kPi / 2);
    const Plane plane(f);
    const CylindricalSurface cyl(f, 2.0);
    const ConicalSurface cone(f, 1.5, 0.4);
    const SphericalSurface sph(f, 3.0);
    const ToroidalSurface tor(f, 5.0, 1.5);
    for (int i = 0; i < 200; ++i) {
        const double u = a(rng), v = h(rng), phi = lat(rng), w = a(rng);
        const Vector3 e = std::cos(u) * f.x() + std::sin(u) * f.y();
        CHECK((plane.point(v, phi) - (o + v * f.x() + phi * f.y())).norm() <= 1e-12);
        CHECK((cyl.point(u, v) - (o + 2.0 * e + v * f.z())).norm() <= 1e-12);
        CHECK((cone.point(u, v) - (o + (1.5 + v * std::tan(0.4)) * e + v * f.z())).norm() <= 1e-12);
        CHECK((sph.point(u, phi) - (o + 3.0 * std::cos(phi) * e + 3.0 * std::sin(phi) * f.z()))
                  .norm() <= 1e-12);
        CHECK((tor.point(u, w) - (o + (5.0 + 1.5 * std::cos(w)) * e + 1.5 * std::sin(w) * f.z()))
                  .norm() <= 1e-12);
        // Geometric invariants independent of the parametrisation.
        CHECK(std::abs(cyl.axis().distance(cyl.point(u, v)) - 2.0) <= 1e-12);
        CHECK(std::abs((sph.point(u, phi) - o).norm() - 3.0) <= 1e-12);
    }
    CHECK((cone.apex() - (o - 1.5 / std::tan(0.4) * f.z())).norm() <= 1e-12);
    CHECK((cone.point(1.234, cone.apex_parameter()) - cone.apex()).norm() <= 1e-12);
}

TEST_CASE("surface partial derivatives agree with central finite differences", "[surfaces]") {
    for (const auto& [name, s] : all_surfaces()) {
        INFO(name);
        const SurfaceDomain d = window(s);
        const double hu = 1e-5 * d.u.length(), hv = 1e-5 * d.v.length();
        for (int i = 1; i < 12; ++i) {
            for (int j = 1; j < 12; ++j) {
                const double u = d.u.lo + d.u.length() * (i + 0.31) / 13.0;
                const double v = d.v.lo + d.v.length() * (j + 0.17) / 13.0;
                const SurfaceDerivatives c = derivatives(s, u, v);
                const SurfaceDerivatives up = derivatives(s, u + hu, v),
                                         um = derivatives(s, u - hu, v);
                const SurfaceDerivatives vp = derivatives(s, u, v + hv),
                                         vm = derivatives(s, u, v - hv);
                const double s1 = std::max({1.0, c.du.norm(), c.dv.norm()});
                const double s2 = std::max({1.0, c.duu.norm(), c.duv.norm(), c.dvv.norm()});
                CHECK(((up.point - um.point) / (2 * hu) - c.du).norm() <= 1e-6 * s1);
                CHECK(((vp.point - vm.point) / (2 * hv) - c.dv).norm() <= 1e-6 * s1);
                CHECK(((up.du - um.du) / (2 * hu) - c.duu).norm() <= 1e-5 * s2);
                CHECK(((vp.dv - vm.dv) / (2 * hv) - c.dvv).norm() <= 1e-5 * s2);
                CHECK(((vp.du - vm.du) / (2 * hv) - c.duv).norm() <= 1e-5 * s2);
                CHECK(((up.dv - um.dv) / (2 * hu) - c.duv).norm() <= 1e-5 * s2);
                // The unit normal is Su × Sv normalised, wherever that is defined.
                const auto n = unit_normal(s, u, v);
                REQUIRE(n.has_value());
                CHECK(std::abs(n->norm() - 1.0) <= 1e-14);
                CHECK((*n - c.du.cross(c.dv).normalized()).norm() <= 1e-10);
            }
        }
    }
}

TEST_CASE("analytic normals point away from the axis or centre", "[surfaces]") {
    const Frame f = testing::tilted_frame();
    const SphericalSurface sph(f, 3.0);
    const CylindricalSurface cyl(f, 2.0);
    const ToroidalSurface tor(f, 5.0, 1.5);
    for (int i = 0; i < 50; ++i) {
        const double u = 0.13 * i, v = -1.5 + 0.06 * i;
        CHECK((*sph.unit_normal(u, v) - (sph.point(u, v) - f.origin()) / 3.0).norm() <= 1e-12);
        const Vector3 radial =
            cyl.point(u, v) - f.origin() - (cyl.point(u, v) - f.origin()).dot(f.z()) * f.z();
        CHECK((*cyl.unit_normal(u, v) - radial / 2.0).norm() <= 1e-12);
        const Vector3 tube =
            tor.point(u, v) - (f.origin() + 5.0 * (std::cos(u) * f.x() + std::sin(u) * f.y()));
        CHECK((*tor.unit_normal(u, v) - tube / 1.5).norm() <= 1e-12);
    }
    // Sphere poles: the normal is defined there too (the limit), pointing along the axis.
    CHECK((*sph.unit_normal(0.7, kPi / 2) - f.z()).norm() <= 1e-12);
    CHECK((*sph.unit_normal(0.7, -kPi / 2) + f.z()).norm() <= 1e-12);
}

TEST_CASE("projection round trips recover (u, v) and the offset distance",
          "[surfaces][projection]") {
    const Tolerance tol;
    std::mt19937 rng(41);
    for (const auto& [name, s] : all_surfaces()) {
        INFO(name);
        const SurfaceDomain nat = domain(s);
        SurfaceDomain d = window(s);
        // Stay clear of the poles and of the far nappe: there (u, v) is not unique.
        if (std::holds_alternative<SphericalSurface>(s))
            d.v = {-1.3, 1.3};
        if (std::holds_alternative<ConicalSurface>(s))
            d.v = {-1.0, 3.0};
        const bool bspline = std::holds_alternative<BSplineSurface>(s);
        if (bspline)
            d = {{0.05, 0.95}, {0.05, 0.95}};
        const std::optional<SurfaceDomain> search =
            nat.u.is_bounded() && nat.v.is_bounded() ? std::nullopt
            : std::holds_alternative<SurfaceOfExtrusion>(s) || std::holds_alternative<Plane>(s) ||
                    std::holds_alternative<CylindricalSurface>(s) ||
                    std::holds_alternative<ConicalSurface>(s)
                ? std::nullopt
                : std::optional<SurfaceDomain>(d);
        std::uniform_real_distribution<double> U(d.u.lo, d.u.hi), V(d.v.lo, d.v.hi),
            off(-0.05, 0.05);
        for (int i = 0; i < 40; ++i) {
            const double u0 = U(rng), v0 = V(rng);
            const Point3 on = point(s, u0, v0);
            const SurfaceProjection p = project(s, on, tol, search);
            CHECK(p.distance <= tol.linear());
            CHECK(tol.same_point(point(s, p.u, p.v), on));
            auto same_param = [](double a, double b, bool periodic, double per) {
                if (periodic) {
                    const double k = std::round((a - b) / per);
                    return std::abs(a - b - k * per) <= 1e-7;
                }
                return std::abs(a - b) <= 1e-7;
            };
            CHECK(same_param(p.u, u0, is_u_periodic(s), u_period(s)));
            CHECK(same_param(p.v, v0, is_v_periodic(s), v_period(s)));
            // Offsetting along the normal by less than the radius of curvature projects back.
            const double h = off(rng);
            const Point3 q = on + h * *unit_normal(s, u0, v0);
            const SurfaceProjection pq = project(s, q, tol, search);
            CHECK(std::abs(pq.distance - std::abs(h)) <= 1e-9);
            CHECK((pq.point - on).norm() <= 1e-7);
        }
    }
}

TEST_CASE("projection onto a wavy B-spline surface is the global minimum",
          "[surfaces][projection]") {
    const Tolerance tol;
    std::mt19937 rng(43);
    std::uniform_real_distribution<double> c(-1.0, 7.0), z(-2.0, 2.0);
    for (const auto& [name, s] : all_surfaces()) {
        if (!std::holds_alternative<BSplineSurface>(s))
            continue;
        INFO(name);
        for (int i = 0; i < 4; ++i) {
            const Point3 p(c(rng), c(rng), z(rng));
            const SurfaceProjection proj = project(s, p, tol);
            const double brute = brute_force_distance(s, p, domain(s));
            CHECK(proj.distance <= brute + 1e-12);
            // The 200² grid is ~0.035 apart in space: near a minimum at distance ~0.2 it
            // overestimates by up to ~0.003, so it can only bound the answer that loosely.
            CHECK(proj.distance >= brute - 1e-2);
            CHECK(std::abs((point(s, proj.u, proj.v) - p).norm() - proj.distance) <= 1e-12);
        }
    }
}

TEST_CASE("a B-spline surface's prepared projector answers exactly as project() does",
          "[surfaces][projection]") {
    const Tolerance tol;
    std::mt19937 rng(53);
    std::uniform_real_distribution<double> t(0.0, 1.0), off(-0.5, 0.5), c(-1.0, 7.0);
    std::vector<BSplineSurface> surfaces;
    for (const auto& [name, s] : all_surfaces())
        if (const auto* b = std::get_if<BSplineSurface>(&s))
            surfaces.push_back(*b);
    for (const bool rational : {false, true})
        surfaces.push_back(testing::wavy_bspline_surface(3, 7, rational));
    REQUIRE(surfaces.size() >= 3);
    for (const BSplineSurface& b : surfaces) {
        const Surface s = b;
        const SurfaceDomain d = b.domain();
        // One projector for all the points, as a face's boundary samples share one: its
        // buffers carried from point to point must not leak into the next answer.
        const BSplineProjector projector(b);
        for (int i = 0; i < 60; ++i) {
            const double u = d.u.lo + t(rng) * d.u.length(), v = d.v.lo + t(rng) * d.v.length();
            const SurfaceDerivatives sd = b.derivatives(u, v);
            const Vector3 n = sd.du.cross(sd.dv).normalized();
            // On the surface, just off it, and anywhere around it.
            const Point3 p = i % 3 == 0   ? sd.point
                             : i % 3 == 1 ? Point3(sd.point + off(rng) * n)
                                          : Point3(c(rng), c(rng), c(rng));
            const SurfaceProjection want = project(s, p, tol);
            const SurfaceProjection got = projector.project(p, tol);
            CHECK(got.u == want.u);
            CHECK(got.v == want.v);
            CHECK(got.point == want.point);
            CHECK(got.distance == want.distance);
        }
    }
}

TEST_CASE("projection from a guess: local Newton for points near the surface, else global",
          "[surfaces][projection]") {
    const Tolerance tol;
    const Tolerance tight = tol.with_parametric(1e-15).with_linear(1e-9);
    for (const bool rational : {false, true}) {
        const BSplineSurface b = testing::wavy_bspline_surface(3, 7, rational);
        const Surface s = b;
        std::mt19937 rng(rational ? 47 : 46);
        std::uniform_real_distribution<double> t(0.05, 0.95), off(-0.3, 0.3);
        for (int i = 0; i < 20; ++i) {
            // A point within the tolerance of the surface, the guess a little away from its
            // foot point (as a chord's point is from its boundary's).
            const double u = t(rng), v = t(rng);
            const SurfaceDerivatives d = b.derivatives(u, v);
            const Vector3 n = d.du.cross(d.dv).normalized();
            const Point3 p = d.point + 0.5 * tol.linear() * n;
            const SurfaceProjection near =
                project_near(s, p, u + 0.02 * off(rng), v + 0.02 * off(rng), tight, tol.linear());
            const SurfaceProjection global = project(s, p, tight);
            CHECK(std::abs(near.u - global.u) < 1e-9);
            CHECK(std::abs(near.v - global.v) < 1e-9);
            CHECK(std::abs(near.distance - global.distance) < 1e-12);
            // Far from the surface, and from a guess in another basin, the global answer.
            const Point3 far = d.point + 2.0 * n;
            const SurfaceProjection g = project(s, far, tight);
            const SurfaceProjection fall =
                project_near(s, far, 1.0 - g.u, 1.0 - g.v, tight, tol.linear());
            CHECK(fall.u == g.u);
            CHECK(fall.v == g.v);
        }
    }
}

TEST_CASE("projection from a guess on a surface of revolution: its Newton, the global answer",
          "[surfaces][projection]") {
    // A B-spline profile swept about z: points within the tolerance of the surface, guesses a
    // little off their feet, across the seam of the angle too, give the global search's foot;
    // a point far off it, from a guess in another basin, the global answer itself.
    const Tolerance tol;
    const Tolerance tight = tol.with_parametric(1e-15).with_linear(1e-9);
    std::optional<Surface> found;
    for (const testing::NamedSurface& k : testing::all_surfaces()) {
        if (std::holds_alternative<SurfaceOfRevolution>(k.surface))
            found = k.surface;
    }
    REQUIRE(found);
    const Surface& s = *found;
    const SurfaceDomain d = domain(s);
    std::mt19937 rng(48);
    std::uniform_real_distribution<double> t(0.05, 0.95), off(-1.0, 1.0);
    for (int i = 0; i < 40; ++i) {
        const double u = d.u.lo + d.u.length() * t(rng);
        // Half the angles near the seam, the guess on its other side.
        const double v = i % 2 == 0 ? d.v.lo + d.v.length() * t(rng) : d.v.lo + 1e-3 * t(rng);
        const SurfaceDerivatives sd = derivatives(s, u, v);
        const Vector3 n = sd.du.cross(sd.dv).normalized();
        const Point3 p = sd.point + 0.5 * tol.linear() * n;
        const double gu = u + 0.01 * d.u.length() * off(rng);
        const double gv = i % 2 == 0 ? v + 0.01 * off(rng) : d.v.hi - 1e-3 * t(rng);
        const SurfaceProjection near = project_near(s, p, gu, gv, tight, tol.linear());
        const SurfaceProjection global = project(s, p, tight);
        INFO("u " << u << " v " << v);
        CHECK((point(s, near.u, near.v) - point(s, global.u, global.v)).norm() < 1e-9);
        CHECK(std::abs(near.distance - global.distance) < 1e-12);
        const NearFoot foot = near_foot(s, p, gu, gv, tight, tol.linear());
        CHECK((foot.projection.point - near.point).norm() < 1e-12);
        CHECK((foot.derivatives.point - foot.projection.point).norm() < 1e-9);
    }
    const Point3 far = point(s, d.u.lo + 0.5 * d.u.length(), 0.3) + Vector3(0.0, 0.0, 5.0);
    const SurfaceProjection g = project(s, far, tight);
    const SurfaceProjection fall = project_near(s, far, d.u.lo, d.v.lo + 3.0, tight, tol.linear());
    CHECK(fall.u == g.u);
    CHECK(fall.v == g.v);
}

TEST_CASE(
    "projection from a guess: the foot point far inside the tolerance, also for points "
    "off the surface",
    "[surfaces][projection]") {
    // Edges written a little off their surfaces are inverted point by point: each foot point
    // must be the foot point, not merely within the tolerance of it (the boundary's image
    // feeds the face's quadrature). The distance cannot judge the last Newton step there (its
    // change is below the distance's rounding), so a line search on it stops anywhere within
    // the tolerance; the tangential residual says where the foot is.
    const Tolerance tight = Tolerance().with_parametric(1e-15).with_linear(1e-7);
    // A file's tolerance can be large against its curvature (0.09 mm on parts with 1 mm
    // blends): the last step must still be judged, not assumed converged, wherever the
    // distance can judge it.
    const Tolerance loose = Tolerance().with_parametric(1e-15).with_linear(0.1);
    double worst = 0.0, worst_loose = 0.0;
    for (const bool rational : {false, true}) {
        const BSplineSurface b = testing::wavy_bspline_surface(3, 7, rational);
        const Surface s = b;
        std::mt19937 rng(rational ? 49 : 48);
        std::uniform_real_distribution<double> t(0.05, 0.95), off(-1.0, 1.0);
        for (int i = 0; i < 400; ++i) {
            const double u = t(rng), v = t(rng);
            const SurfaceDerivatives d = b.derivatives(u, v);
            const Vector3 n = d.du.cross(d.dv).normalized();
            const Point3 p = d.point + 0.03 * off(rng) * n;
            const SurfaceProjection foot =
                project_near(s, p, u + 1e-3 * off(rng), v + 1e-3 * off(rng), tight, 0.1);
            const SurfaceDerivatives f = b.derivatives(foot.u, foot.v);
            const Vector3 r = f.point - p;
            worst = std::max(
                {worst, std::abs(r.dot(f.du.normalized())), std::abs(r.dot(f.dv.normalized()))});
            const SurfaceProjection lf =
                project_near(s, p, u + 0.05 * off(rng), v + 0.05 * off(rng), loose, 0.1);
            const SurfaceDerivatives l = b.derivatives(lf.u, lf.v);
            const Vector3 lr = l.point - p;
            worst_loose = std::max({worst_loose, std::abs(lr.dot(l.du.normalized())),
                                    std::abs(lr.dot(l.dv.normalized()))});
        }
    }
    CHECK(worst <= 1e-5 * tight.linear());
    CHECK(worst_loose <= 1e-3 * loose.linear());
}

TEST_CASE("closed-form projections onto the analytic surfaces", "[surfaces][projection]") {
    const Tolerance tol;
    const Frame w;  // world frame for readable numbers
    // Cone of semi-angle 45°, radius 1 at v = 0 (apex at v = -1): a point on the axis above
    // the apex is at distance (h + 1) sin 45° from the generators.
    const Surface cone = ConicalSurface(w, 1.0, kPi / 4);
    const SurfaceProjection pc = project(cone, Point3(0, 0, 2), tol);
    CHECK(pc.distance == Approx(3.0 * std::sin(kPi / 4)).margin(1e-12));
    // A point below the apex, inside the lower nappe, projects onto that nappe.
    const SurfaceProjection pl = project(cone, Point3(0.1, 0, -3), tol);
    CHECK(pl.v < -1.0);
    CHECK(pl.distance <= (Point3(0.1, 0, -3) - Point3(0, 0, -1)).norm());
    CHECK(pl.distance ==
          Approx(brute_force_distance(cone, Point3(0.1, 0, -3), {{0, 2 * kPi}, {-6, 4}}, 1500))
              .margin(1e-4));
    // Torus from a point inside the hole.
    const Surface torus = ToroidalSurface(w, 4.0, 1.0);
    const SurfaceProjection pt = project(torus, Point3(0.5, 0, 0.3), tol);
    CHECK(pt.distance == Approx(std::hypot(3.5, 0.3) - 1.0).margin(1e-12));
    // A restricted window on a cylinder: the nearest point is on the window's edge.
    const Surface cyl = CylindricalSurface(w, 1.0);
    const SurfaceProjection pw =
        project(cyl, Point3(-2, 0, 0.5), tol, SurfaceDomain{{0, kPi / 2}, {0, 1}});
    CHECK(pw.u == Approx(kPi / 2).margin(1e-7));
    CHECK(pw.distance == Approx(std::hypot(2.0, 1.0)).margin(1e-9));
}

TEST_CASE("surfaces of revolution and extrusion match the analytic surfaces they generate",
          "[surfaces]") {
    const Tolerance tol;
    // A circle of radius 1 centred 4 from the z axis, in the xz plane, revolved about z,
    // is the torus R = 4, r = 1 (u = circle angle = torus v, v = rotation = torus u).
    const Circle profile(Frame(Point3(4, 0, 0), Vector3(0, -1, 0), Vector3(1, 0, 0)), 1.0);
    const SurfaceOfRevolution rev(profile, Axis{Point3::Zero(), Vector3::UnitZ()});
    const ToroidalSurface tor(Frame(), 4.0, 1.0);
    for (int i = 0; i < 30; ++i) {
        const double a = 0.21 * i, b = 0.37 * i;
        CHECK((rev.point(a, b) - tor.point(b, a)).norm() <= 1e-12);
        // Swapping the roles of u and v reverses Su × Sv: the normals are opposite.
        CHECK((*rev.unit_normal(a, b) + *tor.unit_normal(b, a)).norm() <= 1e-12);
    }
    const Point3 q(1.0, 2.0, 0.7);
    CHECK(project(Surface(rev), q, tol).distance ==
          Approx(project(Surface(tor), q, tol).distance).margin(1e-12));

    // A circle extruded along its axis is a cylinder.
    const Circle base(Frame(), 2.0);
    const SurfaceOfExtrusion ext(base, Vector3(0, 0, 3));
    const CylindricalSurface cyl(Frame(), 2.0);
    for (int i = 0; i < 30; ++i) {
        const double a = 0.21 * i, v = -1.0 + 0.1 * i;
        CHECK((ext.point(a, v) - cyl.point(a, 3.0 * v)).norm() <= 1e-12);
    }
    const SurfaceProjection pe = project(Surface(ext), Point3(3, 1, 5), tol);
    CHECK(pe.distance == Approx(std::hypot(3.0, 1.0) - 2.0).margin(1e-12));
    CHECK(pe.v == Approx(5.0 / 3.0).margin(1e-12));

    // A line revolved about a parallel axis is a cylinder; about a skew axis a hyperboloid.
    const SurfaceOfRevolution rl(Line(Point3(2, 0, 0), Vector3(0, 0, 1)),
                                 Axis{Point3::Zero(), Vector3::UnitZ()});
    CHECK(project(Surface(rl), Point3(0, 5, 7), tol).distance == Approx(3.0).margin(1e-12));
}

TEST_CASE("projection onto a revolved profile that crosses the axis finds the point itself",
          "[surfaces][projection]") {
    // An end cap written as a nearly flat arc (radius 200.5, centre 15 off the axis) revolved
    // about z: the full profile circle crosses the axis near the cap, so the radius |q(u)|
    // folds there and the mirrored branch has a false minimum 0.4 away. Every point of the
    // cap (its arc from radius 0.5 to 2.25) must project onto itself.
    const Tolerance tol;
    const double R = 200.5;
    const Circle profile(Frame(Point3(-15, 0, 200), Vector3(0, -1, 0), Vector3(1, 0, 0)), R);
    const Surface rev = SurfaceOfRevolution(profile, Axis{Point3::Zero(), Vector3::UnitZ()});
    const double u0 = 2 * kPi - std::acos(15.5 / R), u1 = 2 * kPi - std::acos(17.25 / R);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> fu(0.0, 1.0);
    int far = 0;
    for (int i = 0; i < 200; ++i) {
        const double u = u0 + (u1 - u0) * fu(rng), v = 2 * kPi * fu(rng);
        const Point3 p = point(rev, u, v);
        const SurfaceProjection pr = project(rev, p, tol);
        far += pr.distance > 1e-9 ? 1 : 0;
        CHECK(pr.distance <= 1e-9);
        CHECK((pr.point - p).norm() <= 1e-9);
    }
    CHECK(far == 0);
    // Off the surface, the nearest point is still the global one (against a fine grid over
    // the cap's piece of the surface and a band of the profile either side of it).
    const SurfaceDomain band{{u0 - 0.01, u1 + 0.01}, {0, 2 * kPi}};
    for (const Point3& q :
         {Point3(1.0, 0.5, 0.4), Point3(-1.2, 0.3, -0.2), Point3(0.2, 2.0, 0.6)}) {
        const SurfaceProjection pr = project(rev, q, tol);
        CHECK(pr.distance <= brute_force_distance(rev, q, band, 400) + 1e-9);
    }
}

TEST_CASE("singular points: poles, apices and revolved curve ends on the axis", "[surfaces]") {
    const Frame f = testing::tilted_frame();
    const Singularities sp = SphericalSurface(f, 2.0).singularities();
    REQUIRE(sp.size() == 2);
    CHECK(sp[0].iso == Singularity::Iso::v_constant);
    CHECK(sp[0].parameter == Approx(-kPi / 2));
    CHECK((sp[0].point - (f.origin() - 2.0 * f.z())).norm() <= 1e-12);
    CHECK((sp[1].point - (f.origin() + 2.0 * f.z())).norm() <= 1e-12);

    const ConicalSurface cone(f, 1.0, 0.3);
    const Singularities sc = cone.singularities();
    REQUIRE(sc.size() == 1);
    CHECK((sc[0].point - cone.apex()).norm() <= 1e-12);

    CHECK(CylindricalSurface(f, 1.0).singularities().empty());
    CHECK(ToroidalSurface(f, 5.0, 1.0).singularities().empty());
    CHECK(ToroidalSurface(f, 1.0, 2.0).singularities().size() == 2);  // spindle torus

    // A segment from the axis outwards, revolved: a cone whose apex is the segment's start.
    const SurfaceOfRevolution cone_like(
        BSplineCurve(1, {0, 0, 1, 1}, {Point3(0, 0, 1), Point3(1, 0, 0)}),
        Axis{Point3::Zero(), Vector3::UnitZ()});
    const Singularities sr = cone_like.singularities();
    REQUIRE(sr.size() == 1);
    CHECK(sr[0].iso == Singularity::Iso::u_constant);
    CHECK(sr[0].parameter == 0.0);
    CHECK((sr[0].point - Point3(0, 0, 1)).norm() <= 1e-15);
}

TEST_CASE("surfaces expose their placement and periodicity", "[surfaces]") {
    const Frame f = testing::tilted_frame();
    const Surface cone = ConicalSurface(f, 1.0, 0.3);
    const auto ax = rotation_axis(cone);
    REQUIRE(ax.has_value());
    CHECK((ax->direction - f.z()).norm() <= 1e-15);
    CHECK((ax->origin - f.origin()).norm() <= 1e-15);
    CHECK_FALSE(rotation_axis(Surface(Plane(f))).has_value());
    CHECK(kind_name(cone) == "cone");
    CHECK(is_u_periodic(cone));
    CHECK_FALSE(is_v_periodic(cone));
    const Surface torus = ToroidalSurface(f, 3.0, 1.0);
    CHECK(is_v_periodic(torus));
    CHECK(u_period(torus) == Approx(2 * kPi));
    for (const auto& [name, s] : all_surfaces()) {
        INFO(name);
        const SurfaceDomain d = window(s);
        for (int i = 0; i < 10; ++i) {
            const double u = d.u.lo + d.u.length() * i / 10.0,
                         v = d.v.lo + d.v.length() * (i + 0.5) / 10.0;
            if (is_u_periodic(s))
                CHECK((point(s, u + u_period(s), v) - point(s, u, v)).norm() <= 1e-11);
            if (is_v_periodic(s))
                CHECK((point(s, u, v - v_period(s)) - point(s, u, v)).norm() <= 1e-11);
        }
    }
}

TEST_CASE("offsets of analytic surfaces are the analytic surfaces they should be",
          "[surfaces][offset]") {
    const Tolerance tol;
    const Frame f = testing::tilted_frame();
    const Surface sph = offset(SphericalSurface(f, 2.0), 0.5);
    const Surface cyl = offset(CylindricalSurface(f, 2.0), -0.5);
    const Surface tor = offset(ToroidalSurface(f, 5.0, 1.0), 0.25);
    const Surface pla = offset(Plane(f), 1.5);
    const Surface con = offset(ConicalSurface(f, 1.0, 0.5), 0.3);
    CHECK(kind_name(sph) == "offset");
    for (int i = 0; i < 40; ++i) {
        const double u = 0.157 * i, v = -1.4 + 0.07 * i;
        CHECK((point(sph, u, v) - SphericalSurface(f, 2.5).point(u, v)).norm() <= 1e-12);
        CHECK((point(cyl, u, v) - CylindricalSurface(f, 1.5).point(u, v)).norm() <= 1e-12);
        CHECK((point(tor, u, v) - ToroidalSurface(f, 5.0, 1.25).point(u, v)).norm() <= 1e-12);
        CHECK((point(pla, u, v) - (Plane(f).point(u, v) + 1.5 * f.z())).norm() <= 1e-12);
        const SurfaceDerivatives ds = derivatives(sph, u, v),
                                 de = SphericalSurface(f, 2.5).derivatives(u, v);
        CHECK((ds.du - de.du).norm() <= 1e-12);
        CHECK((ds.dv - de.dv).norm() <= 1e-12);
        CHECK((ds.duu - de.duu).norm() <= 1e-6);
        // The offset cone keeps its semi-angle: its points are 0.3 from the basis cone.
        const Point3 q = point(con, u, v);
        CHECK(project(Surface(ConicalSurface(f, 1.0, 0.5)), q, tol).distance ==
              Approx(0.3).margin(1e-12));
    }
    // Closed-form projection onto each offset, against the known analytic answer.
    const Point3 p = f.to_world(Vector3(0.7, -0.4, 3.1));
    CHECK(project(sph, p, tol).distance ==
          Approx(std::abs((p - f.origin()).norm() - 2.5)).margin(1e-12));
    CHECK(project(cyl, p, tol).distance ==
          Approx(std::abs(std::hypot(0.7, 0.4) - 1.5)).margin(1e-12));
    CHECK(project(pla, p, tol).distance == Approx(1.6).margin(1e-12));
    const SurfaceProjection pc = project(con, p, tol);
    CHECK((point(con, pc.u, pc.v) - pc.point).norm() <= 1e-12);
    // Parallel surfaces: the distance to the offset is |signed distance to the basis − d|.
    const Surface base_cone = ConicalSurface(f, 1.0, 0.5);
    const SurfaceProjection pb = project(base_cone, p, tol);
    const double signed_base = (p - pb.point).dot(*unit_normal(base_cone, pb.u, pb.v));
    CHECK(signed_base < 0.0);  // p is inside the cone, so the outward offset is farther
    CHECK(pc.distance == Approx(std::abs(signed_base - 0.3)).margin(1e-10));
    // Singularities: the offset sphere keeps its poles; the offset cone's apex opens up.
    const Singularities ss = singularities(sph);
    REQUIRE(ss.size() == 2);
    CHECK((ss[1].point - (f.origin() + 2.5 * f.z())).norm() <= 1e-12);
    CHECK(singularities(con).empty());
    REQUIRE(rotation_axis(tor).has_value());
    CHECK((rotation_axis(tor)->direction - f.z()).norm() <= 1e-15);
}
