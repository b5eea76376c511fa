#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "test_support.hpp"

using namespace brepscope;
using testing::all_curves;
using testing::sample_window;

namespace {
constexpr double kPi = std::numbers::pi;

// Brute-force minimum distance over a dense sample, as an independent reference for the
// global-minimum property of projection.
double brute_force_distance(const Curve& c, const Point3& p, const Interval& r, int n = 20000) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
        best = std::min(best, (point(c, r.lo + r.length() * i / n) - p).norm());
    }
    return best;
}
}  // namespace

TEST_CASE("analytic curves evaluate to their closed forms", "[curves]") {
    const Frame f = testing::tilted_frame();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> t(-10.0, 10.0);
    const Line line(Point3(1, 2, 3), Vector3(0.5, -1, 2));
    const Circle circle(f, 2.5);
    const Ellipse ellipse(f, 4.0, 1.5);
    for (int i = 0; i < 200; ++i) {
        const double s = t(rng);
        const Point3 l = Point3(1, 2, 3) + s * Vector3(0.5, -1, 2);
        CHECK((line.point(s) - l).norm() <= 1e-12 * 30);
        const Point3 c = f.origin() + 2.5 * std::cos(s) * f.x() + 2.5 * std::sin(s) * f.y();
        CHECK((circle.point(s) - c).norm() <= 1e-12);
        const Point3 e = f.origin() + 4.0 * std::cos(s) * f.x() + 1.5 * std::sin(s) * f.y();
        CHECK((ellipse.point(s) - e).norm() <= 1e-12);
        // The frame is orthonormal, so the circle stays at its radius from the centre.
        CHECK(std::abs((circle.point(s) - f.origin()).norm() - 2.5) <= 1e-12);
    }
}

TEST_CASE("B-spline curves of degree 1 and Bezier form match closed forms", "[curves][nurbs]") {
    // Degree 1: the control polygon itself.
    const std::vector<Point3> poly = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {4, 2, 1}};
    const BSplineCurve polyline(1, {0, 0, 1, 3, 6, 6}, poly);
    CHECK((polyline.point(0.5) - Point3(0.5, 0, 0)).norm() <= 1e-15);
    CHECK((polyline.point(2.0) - Point3(1, 1, 0)).norm() <= 1e-15);
    CHECK((polyline.point(4.5) - Point3(2.5, 2, 0.5)).norm() <= 1e-15);
    CHECK((polyline.point(6.0) - Point3(4, 2, 1)).norm() <= 1e-15);

    // One span of degree 3 is a cubic Bezier: compare with the Bernstein form.
    const std::vector<Point3> b = {{0, 0, 0}, {1, 3, 0}, {3, -1, 2}, {4, 1, 1}};
    const BSplineCurve bez(3, {0, 0, 0, 0, 1, 1, 1, 1}, b);
    for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0, w = 1 - u;
        const Point3 ref =
            w * w * w * b[0] + 3 * u * w * w * b[1] + 3 * u * u * w * b[2] + u * u * u * b[3];
        const Vector3 d1 =
            3 * (w * w * (b[1] - b[0]) + 2 * u * w * (b[2] - b[1]) + u * u * (b[3] - b[2]));
        const Vector3 d2 = 6 * (w * (b[2] - 2 * b[1] + b[0]) + u * (b[3] - 2 * b[2] + b[1]));
        const CurveDerivatives d = bez.derivatives(u);
        CHECK((d.point - ref).norm() <= 1e-12);
        CHECK((d.d1 - d1).norm() <= 1e-12);
        CHECK((d.d2 - d2).norm() <= 1e-12);
    }
}

TEST_CASE("curve derivatives agree with central finite differences", "[curves]") {
    for (const auto& [name, c] : all_curves()) {
        INFO(name);
        const Interval r = sample_window(range(c));
        const double h = 1e-5 * r.length();
        for (int i = 1; i < 40; ++i) {
            const double t = r.lo + r.length() * (i + 0.37) / 41.0;
            const CurveDerivatives d = derivatives(c, t);
            const CurveDerivatives dp = derivatives(c, t + h), dm = derivatives(c, t - h);
            const Vector3 fd1 = (dp.point - dm.point) / (2 * h);
            const Vector3 fd2 = (dp.d1 - dm.d1) / (2 * h);
            const double scale1 = std::max(1.0, d.d1.norm());
            const double scale2 = std::max(1.0, d.d2.norm());
            CHECK((fd1 - d.d1).norm() <= 1e-6 * scale1);
            CHECK((fd2 - d.d2).norm() <= 1e-5 * scale2);
            CHECK((d.point - point(c, t)).norm() <= 1e-14 * std::max(1.0, d.point.norm()));
        }
    }
}

TEST_CASE("projection of points on and near a curve recovers the parameter",
          "[curves][projection]") {
    const Tolerance tol;
    std::mt19937 rng(21);
    for (const auto& [name, c] : all_curves()) {
        INFO(name);
        const Interval r = sample_window(range(c));
        const std::optional<Interval> window =
            range(c).is_bounded() ? std::nullopt : std::optional<Interval>(r);
        std::uniform_real_distribution<double> t(r.lo, r.hi);
        for (int i = 0; i < 60; ++i) {
            const double t0 = t(rng);
            const Point3 on = point(c, t0);
            const CurveProjection p = project(c, on, tol, window);
            CHECK(p.distance <= tol.linear());
            CHECK(tol.same_point(p.point, on));
            CHECK(tol.same_point(point(c, p.parameter), p.point));
            if (is_periodic(c)) {
                CHECK(tol.same_angle_mod_2pi((p.parameter - t0) * 2 * kPi / period(c), 0.0));
                CHECK(range(c).contains(p.parameter));
            } else {
                CHECK(std::abs(p.parameter - t0) <= 1e-7);
            }
        }
    }
}

TEST_CASE("projection of points off a curve finds the global minimum", "[curves][projection]") {
    const Tolerance tol;
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> off(-1.5, 1.5);
    for (const auto& [name, c] : all_curves()) {
        if (std::holds_alternative<Line>(c))
            continue;  // closed form, checked separately
        INFO(name);
        const Interval r = sample_window(range(c));
        const std::optional<Interval> window =
            range(c).is_bounded() ? std::nullopt : std::optional<Interval>(r);
        std::uniform_real_distribution<double> t(r.lo, r.hi);
        for (int i = 0; i < 8; ++i) {
            const Point3 p = point(c, t(rng)) + Vector3(off(rng), off(rng), off(rng));
            const CurveProjection proj = project(c, p, tol, window);
            const double brute = brute_force_distance(c, p, r);
            // Never worse than the dense sample, and not better than it by more than the
            // sample spacing allows.
            CHECK(proj.distance <= brute + 1e-12);
            CHECK(proj.distance >= brute - 1e-4);
            CHECK(std::abs((point(c, proj.parameter) - p).norm() - proj.distance) <= 1e-12);
        }
    }
}

TEST_CASE("projection from near the centre of an arc picks the right branch",
          "[curves][projection]") {
    const Tolerance tol;
    // Every point of a circle is almost equidistant from a point near its centre: the
    // distance has one shallow minimum, which sampling plus Newton must still find.
    const double r = 3.0;
    const Point3 p(0.01, 0.02, 0.0);
    const double expected_t = std::atan2(0.02, 0.01);
    const Curve circle = Circle(Frame(), r);
    const CurveProjection a = project(circle, p, tol, Interval{0.0, kPi / 2});
    CHECK(a.parameter == Approx(expected_t).margin(1e-9));
    CHECK(a.distance == Approx(r - p.norm()).margin(1e-12));

    // The same arc as a rational quadratic B-spline: the first quarter of the NURBS circle.
    const Curve nurbs = testing::nurbs_circle(r);
    const CurveProjection b = project(nurbs, p, tol, Interval{0.0, 0.25});
    CHECK(b.distance == Approx(r - p.norm()).margin(1e-10));
    CHECK(std::atan2(b.point.y(), b.point.x()) == Approx(expected_t).margin(1e-9));

    // Outside the arc's angular window the nearest point is an arc end.
    const CurveProjection e = project(circle, Point3(-1.0, -0.2, 0.0), tol, Interval{0.0, kPi / 2});
    CHECK(e.parameter == Approx(kPi / 2).margin(1e-12));

    // Near an ellipse's centre the nearest points are the minor-axis vertices.
    const Curve ellipse = Ellipse(Frame(), 3.0, 1.0);
    const CurveProjection el = project(ellipse, Point3(0.01, 0.001, 0.0), tol);
    CHECK(el.distance ==
          Approx(brute_force_distance(ellipse, Point3(0.01, 0.001, 0), range(ellipse), 400000))
              .margin(1e-9));
    CHECK(std::abs(el.point.y()) == Approx(1.0).margin(1e-3));
}

TEST_CASE("a line projects in closed form and respects a parameter window",
          "[curves][projection]") {
    const Tolerance tol;
    const Curve line = Line(Point3(0, 0, 0), Vector3(2, 0, 0));
    const CurveProjection free = project(line, Point3(3, 4, 0), tol);
    CHECK(free.parameter == Approx(1.5));
    CHECK(free.distance == Approx(4.0));
    const CurveProjection clamped = project(line, Point3(3, 4, 0), tol, Interval{-1.0, 0.5});
    CHECK(clamped.parameter == Approx(0.5));
    CHECK(clamped.distance == Approx(std::hypot(2.0, 4.0)));
}

TEST_CASE("periodic curves wrap their parameter", "[curves]") {
    for (const auto& [name, c] : all_curves()) {
        if (!is_periodic(c))
            continue;
        INFO(name);
        const Interval r = range(c);
        const double per = period(c);
        CHECK(per == Approx(r.length()));
        for (int i = 0; i < 25; ++i) {
            const double t = r.lo + r.length() * i / 25.0;
            CHECK((point(c, t + per) - point(c, t)).norm() <= 1e-12);
            CHECK((point(c, t - 3 * per) - point(c, t)).norm() <= 1e-11);
            CHECK((derivatives(c, t + per).d1 - derivatives(c, t).d1).norm() <= 1e-10);
        }
    }
    // The periodic B-spline is closed and C2 across its seam.
    const BSplineCurve per =
        BSplineCurve::periodic_uniform(3, {{2, 0, 0}, {0, 2, 1}, {-2, 0, 0}, {0, -2, -1}});
    const CurveDerivatives lo = per.derivatives(per.range().lo);
    const CurveDerivatives hi = per.derivatives(per.range().hi - 1e-13);
    CHECK((lo.point - hi.point).norm() <= 1e-11);
    CHECK((lo.d1 - hi.d1).norm() <= 1e-10);
    CHECK((lo.d2 - hi.d2).norm() <= 1e-9);
    CHECK_FALSE(
        BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1, 1}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}})
            .is_periodic());
}

TEST_CASE("invalid analytic curves are rejected with a typed error", "[curves]") {
    auto kind_of = [](auto&& make) {
        try {
            make();
        } catch (const GeometryError& e) {
            return e.kind();
        }
        FAIL("no GeometryError");
        return GeometryErrorKind::invalid_parameter;
    };
    CHECK(kind_of([] { Circle(Frame(), 0.0); }) == GeometryErrorKind::invalid_parameter);
    CHECK(kind_of([] { Circle(Frame(), -1.0); }) == GeometryErrorKind::invalid_parameter);
    CHECK(kind_of([] { Ellipse(Frame(), 1.0, std::nan("")); }) ==
          GeometryErrorKind::invalid_parameter);
    CHECK(kind_of([] { Line(Point3::Zero(), Vector3::Zero()); }) ==
          GeometryErrorKind::invalid_parameter);
    CHECK(kind_of([] { Frame(Point3::Zero(), Vector3::Zero(), Vector3::UnitX()); }) ==
          GeometryErrorKind::degenerate_frame);
    CHECK(kind_of([] { Frame(Point3::Zero(), Vector3::UnitZ(), Vector3(0, 0, 2)); }) ==
          GeometryErrorKind::degenerate_frame);
}

TEST_CASE("a frame orthonormalises its reference direction as ISO 10303-42 does", "[curves]") {
    const Frame f(Point3(1, 1, 1), Vector3(0, 0, 2), Vector3(1, 0, 1));
    CHECK((f.z() - Vector3::UnitZ()).norm() <= 1e-15);
    CHECK((f.x() - Vector3::UnitX()).norm() <= 1e-15);
    CHECK((f.y() - Vector3::UnitY()).norm() <= 1e-15);
    const Frame g = Frame::from_axis(Point3::Zero(), Vector3(1, 1, 1));
    CHECK(std::abs(g.x().dot(g.z())) <= 1e-15);
    CHECK((g.x().cross(g.y()) - g.z()).norm() <= 1e-15);
    const Vector3 local(0.3, -2.0, 5.0);
    CHECK((f.to_local(f.to_world(local)) - local).norm() <= 1e-14);
}

TEST_CASE("parabola and hyperbola follow ISO 10303-42", "[curves]") {
    const Frame f = testing::tilted_frame();
    const Parabola par(f, 0.75);
    const Hyperbola hyp(f, 2.0, 1.25);
    for (int i = -20; i <= 20; ++i) {
        const double t = 0.17 * i;
        CHECK((par.point(t) - (f.origin() + 0.75 * (t * t * f.x() + 2 * t * f.y()))).norm() <=
              1e-12);
        // Every parabola point is as far from the focus as from the directrix x = -f.
        const Vector3 l = f.to_local(par.point(t));
        CHECK(std::hypot(l.x() - 0.75, l.y()) == Approx(l.x() + 0.75).epsilon(1e-13));
        const Vector3 h = f.to_local(hyp.point(t));
        CHECK(h.x() * h.x() / 4.0 - h.y() * h.y() / (1.25 * 1.25) == Approx(1.0).epsilon(1e-12));
        CHECK(h.x() > 0.0);
    }
    const Tolerance tol;
    // Closed-form parabola projection against a dense sample: the point inside the
    // parabola's bowl has three stationary points.
    const Curve pc = par;
    const Point3 inside = f.to_world(Vector3(5.0, 0.3, 0.2));
    const CurveProjection pp = project(pc, inside, tol, Interval{-10.0, 10.0});
    CHECK(pp.distance ==
          Approx(brute_force_distance(pc, inside, {-10.0, 10.0}, 400000)).margin(1e-8));
    CHECK(std::abs(f.to_local(pp.point).y()) > 1.0);  // not the vertex: one of the side minima
    // Length of a parabola arc in closed form against quadrature of |C'|.
    const double l = length(pc, Interval{-1.0, 2.0});
    double chord = 0.0;
    for (int i = 0; i < 30000; ++i)
        chord +=
            (par.point(-1.0 + 3.0 * (i + 1) / 30000) - par.point(-1.0 + 3.0 * i / 30000)).norm();
    CHECK(l == Approx(chord).epsilon(1e-8));
    CHECK(length(Curve(hyp), Interval{0.0, 1.0}) > (hyp.point(1.0) - hyp.point(0.0)).norm());
}
