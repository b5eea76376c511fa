#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/bspline_patches.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/knot_vector.hpp"
#include "test_support.hpp"

using namespace brepscope;

namespace {
constexpr double kPi = std::numbers::pi;

GeometryErrorKind error_kind(const std::function<void()>& make) {
    try {
        make();
    } catch (const GeometryError& e) {
        return e.kind();
    }
    FAIL("expected a GeometryError");
    return GeometryErrorKind::invalid_parameter;
}
}  // namespace

TEST_CASE("the 9-pole rational quadratic circle is exact", "[nurbs]") {
    const double r = 3.7;
    const BSplineCurve c = testing::nurbs_circle(r);
    CHECK(c.is_rational());
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i) {
        const double t = i / 4000.0;
        const CurveDerivatives d = c.derivatives(t);
        worst = std::max(worst, std::abs(d.point.norm() - r));
        CHECK(std::abs(d.point.z()) <= 1e-15);
        // Tangent orthogonal to the radius everywhere, as on a true circle.
        CHECK(std::abs(d.d1.dot(d.point)) <= 1e-12 * d.d1.norm() * r);
    }
    CHECK(worst <= 1e-12);
    const double len = length(Curve(c));
    CHECK(std::abs(len - 2 * kPi * r) <= 1e-10 * 2 * kPi * r);
    CHECK(std::abs(length(Curve(c), Interval{0.0, 0.25}) - kPi * r / 2) <= 1e-10 * kPi * r / 2);
}

TEST_CASE("knot insertion leaves the curve unchanged", "[nurbs]") {
    const Tolerance tol;
    for (bool rational : {false, true}) {
        for (int degree : {2, 3, 5}) {
            INFO("degree " << degree << (rational ? " rational" : ""));
            const BSplineCurve c = testing::wavy_bspline(degree, degree + 6, rational);
            // A new knot, the same knot again, and an existing interior knot.
            const double existing = c.knots()[static_cast<std::size_t>(degree + 2)];
            BSplineCurve refined =
                c.insert_knot(0.4137).insert_knot(0.4137, 2).insert_knot(existing);
            CHECK(refined.poles().size() > c.poles().size());
            CHECK(refined.knots().size() ==
                  refined.poles().size() + static_cast<std::size_t>(degree) + 1);
            for (int i = 0; i <= 500; ++i) {
                const double t = i / 500.0;
                CHECK((refined.point(t) - c.point(t)).norm() <= 1e-12);
            }
            // Multiplicity is capped at the degree.
            BSplineCurve capped = c.insert_knot(0.61, degree + 4);
            const knots::Distinct dk = knots::distinct(capped.knots(), tol);
            int mult = 0;
            for (std::size_t k = 0; k < dk.values.size(); ++k) {
                if (tol.same_parameter(dk.values[k], 0.61))
                    mult = dk.multiplicities[k];
            }
            CHECK(mult == degree);
            CHECK((capped.point(0.61) - c.point(0.61)).norm() <= 1e-12);
            CHECK((capped.point(0.3) - c.point(0.3)).norm() <= 1e-12);
        }
    }
}

TEST_CASE("a B-spline restricted to part of its domain is the same curve or surface there",
          "[nurbs]") {
    const Tolerance tol;
    for (bool rational : {false, true}) {
        for (int degree : {1, 2, 3, 5}) {
            INFO("degree " << degree << (rational ? " rational" : ""));
            const BSplineCurve c = testing::wavy_bspline(degree, degree + 6, rational);
            const double existing = c.knots()[static_cast<std::size_t>(degree + 2)];
            for (const Interval r : {Interval{0.2137, 0.8123}, Interval{0.0, 0.5},
                                     Interval{existing, 1.0}, Interval{0.0, 1.0}}) {
                INFO("range " << r.lo << " .. " << r.hi);
                const BSplineCurve piece = c.restricted(r, tol);
                CHECK(piece.range().lo == r.lo);
                CHECK(piece.range().hi == r.hi);
                // Clamped at both ends: the end poles are the end points.
                CHECK((piece.poles().front() - c.point(r.lo)).norm() <= 1e-12);
                CHECK((piece.poles().back() - c.point(r.hi)).norm() <= 1e-12);
                for (int i = 0; i <= 200; ++i) {
                    const double t = r.lo + r.length() * i / 200.0;
                    CHECK((piece.point(t) - c.point(t)).norm() <= 1e-12);
                }
            }
        }
    }
    const BSplineSurface s = testing::wavy_bspline_surface(3, 7, true);
    const BSplineSurface piece = s.restricted({0.1, 0.7}, {0.35, 1.0}, tol);
    CHECK(piece.domain().u.lo == 0.1);
    CHECK(piece.domain().v.lo == 0.35);
    CHECK(piece.u_count() * piece.v_count() == static_cast<int>(piece.poles().size()));
    for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
            const double u = 0.1 + 0.6 * i / 20.0, v = 0.35 + 0.65 * j / 20.0;
            CHECK((piece.point(u, v) - s.point(u, v)).norm() <= 1e-12);
        }
    }
    // A periodic curve, and a range outside the domain, are refused.
    CHECK_THROWS_AS(BSplineCurve::periodic_uniform(
                        3, {Point3(0, 0, 0), Point3(1, 0, 0), Point3(1, 1, 0), Point3(0, 1, 0)})
                        .restricted({0.1, 0.2}, tol),
                    GeometryError);
    CHECK_THROWS_AS(testing::wavy_bspline(3, 9, false).restricted({0.5, 1.5}, tol), GeometryError);
}

TEST_CASE("a bicubic B-spline surface reproduces a bilinear patch exactly", "[nurbs][surfaces]") {
    const Point3 p00(0, 0, 0), p10(4, 0.5, 1), p01(-0.5, 3, 0.2), p11(4.5, 3.5, -2);
    auto bilinear = [&](double u, double v) {
        return Point3((1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + (1 - u) * v * p01 +
                      u * v * p11);
    };
    // Non-uniform knots; poles at the Greville abscissae, where the linear precision of
    // B-splines makes the tensor product reproduce any bilinear map.
    const std::vector<double> k = {0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1};
    const int n = 6, p = 3;
    std::vector<double> greville(n);
    for (int i = 0; i < n; ++i) {
        greville[i] = (k[i + 1] + k[i + 2] + k[i + 3]) / p;
    }
    std::vector<Point3> poles;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            poles.push_back(bilinear(greville[i], greville[j]));
    const BSplineSurface s(p, p, k, k, n, n, poles);
    for (int i = 0; i <= 30; ++i) {
        for (int j = 0; j <= 30; ++j) {
            const double u = i / 30.0, v = j / 30.0;
            const SurfaceDerivatives d = s.derivatives(u, v);
            CHECK((d.point - bilinear(u, v)).norm() <= 1e-12);
            CHECK((d.du - ((1 - v) * (p10 - p00) + v * (p11 - p01))).norm() <= 1e-12);
            CHECK((d.dv - ((1 - u) * (p01 - p00) + u * (p11 - p10))).norm() <= 1e-12);
            CHECK((d.duv - (p11 - p10 - p01 + p00)).norm() <= 1e-11);
            CHECK(d.duu.norm() <= 1e-11);
            CHECK(d.dvv.norm() <= 1e-11);
        }
    }
    // A plane is the special case of coplanar corners.
    const Point3 q11 = p10 + p01 - p00;
    std::vector<Point3> plane_poles;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            plane_poles.push_back(p00 + greville[i] * (p10 - p00) + greville[j] * (p01 - p00));
    const BSplineSurface plane(p, p, k, k, n, n, plane_poles);
    const Vector3 normal = (p10 - p00).cross(p01 - p00).normalized();
    for (int i = 0; i <= 10; ++i) {
        const double u = i / 10.0, v = 1.0 - i / 10.0;
        CHECK(std::abs((plane.point(u, v) - p00).dot(normal)) <= 1e-12);
        CHECK((*plane.unit_normal(u, v) - normal).norm() <= 1e-12);
    }
    CHECK((plane.point(1, 1) - q11).norm() <= 1e-12);
}

TEST_CASE("a rational quadratic surface patch lies on its cylinder", "[nurbs][surfaces]") {
    // Quarter circle of radius 2 (weights 1, √2/2, 1) extruded linearly along z.
    const double w = std::numbers::sqrt2 / 2, r = 2.0;
    const std::vector<Point3> arc = {{r, 0, 0}, {r, r, 0}, {0, r, 0}};
    std::vector<Point3> poles;
    std::vector<double> weights;
    for (int i = 0; i < 3; ++i) {
        for (double z : {0.0, 5.0}) {
            poles.push_back(arc[i] + Vector3(0, 0, z));
            weights.push_back(i == 1 ? w : 1.0);
        }
    }
    const BSplineSurface s(2, 1, {0, 0, 0, 1, 1, 1}, {0, 0, 1, 1}, 3, 2, poles, weights);
    for (int i = 0; i <= 40; ++i) {
        for (int j = 0; j <= 4; ++j) {
            const Point3 x = s.point(i / 40.0, j / 4.0);
            CHECK(std::abs(std::hypot(x.x(), x.y()) - r) <= 1e-12);
            CHECK(x.z() == Approx(5.0 * j / 4.0).margin(1e-12));
            const Vector3 n = *s.unit_normal(i / 40.0, j / 4.0);
            CHECK((n - Vector3(x.x(), x.y(), 0).normalized()).norm() <= 1e-12);
        }
    }
}

TEST_CASE("knot vectors normalise and compare within the parametric tolerance", "[nurbs]") {
    const Tolerance tol(1e-6, 1e-9, 1e-9);
    const std::vector<double> a = {0, 0, 0, 0, 0.25, 0.5, 0.5, 1, 1, 1, 1};
    std::vector<double> b;  // the same vector on [10, 30]
    for (double k : a)
        b.push_back(10.0 + 20.0 * k);
    CHECK(knots::same_knot_vector(a, b, 3, tol));
    CHECK_FALSE(knots::same_knot_vector(a, b, 3, tol, /*normalize=*/false));
    const std::vector<double> nb = knots::normalized(b, 3);
    for (std::size_t i = 0; i < a.size(); ++i)
        CHECK(nb[i] == Approx(a[i]).margin(1e-15));

    std::vector<double> inside = a, outside = a;
    inside[4] += 0.9e-9;
    outside[4] += 1.1e-9;
    CHECK(knots::same_knot_vector(a, inside, 3, tol));
    CHECK_FALSE(knots::same_knot_vector(a, outside, 3, tol));
    // Same distinct values but a different multiplicity.
    const std::vector<double> c = {0, 0, 0, 0, 0.25, 0.25, 0.5, 1, 1, 1, 1};
    CHECK_FALSE(knots::same_knot_vector(a, c, 3, tol));
    CHECK_FALSE(knots::same_knot_vector(a, std::vector<double>(a.begin(), a.end() - 1), 3, tol));

    const knots::Distinct d = knots::distinct(a, tol);
    CHECK(d.values == std::vector<double>{0, 0.25, 0.5, 1});
    CHECK(d.multiplicities == std::vector<int>{4, 1, 2, 4});
    CHECK(knots::expand(d.values, d.multiplicities) == a);
}

TEST_CASE("find_span and the basis functions partition unity", "[nurbs]") {
    const std::vector<double> k = {0, 0, 0, 1, 2, 2, 3, 4, 4, 4};  // degree 2, 7 poles
    CHECK(knots::find_span(k, 2, 0.0) == 2);
    CHECK(knots::find_span(k, 2, 0.5) == 2);
    CHECK(knots::find_span(k, 2, 1.0) == 3);
    CHECK(knots::find_span(k, 2, 2.0) == 5);
    CHECK(knots::find_span(k, 2, 3.999) == 6);
    CHECK(knots::find_span(k, 2, 4.0) == 6);  // the right end belongs to the last span
    // Out of the domain, infinite or NaN: still a span whose poles exist (a NaN once gave
    // the span past the last, and evaluation read beyond the poles).
    CHECK(knots::find_span(k, 2, 9.0) == 6);
    CHECK(knots::find_span(k, 2, -9.0) == 2);
    CHECK(knots::find_span(k, 2, std::numeric_limits<double>::infinity()) == 6);
    CHECK(knots::find_span(k, 2, std::numeric_limits<double>::quiet_NaN()) == 6);
    for (int i = 0; i <= 40; ++i) {
        const double u = i / 10.0;
        double ders[3 * 3];
        knots::basis_derivatives(k, 2, knots::find_span(k, 2, u), u, 2, ders);
        CHECK(ders[0] + ders[1] + ders[2] == Approx(1.0).margin(1e-15));
        CHECK(ders[3] + ders[4] + ders[5] == Approx(0.0).margin(1e-13));
        CHECK(ders[6] + ders[7] + ders[8] == Approx(0.0).margin(1e-12));
        for (int j = 0; j < 3; ++j)
            CHECK(ders[j] >= -1e-15);
    }
}

TEST_CASE("find_span: the span whose knots hold the parameter, on any knot vector", "[nurbs]") {
    // Random clamped knot vectors with repeated interior knots, parameters on knots, between
    // them and at the ends: the span is the last i with knots[i] <= u < knots[i + 1] (at the
    // right end, the last non-empty span), as a scan from the left finds it.
    std::mt19937 rng(17);
    for (int trial = 0; trial < 400; ++trial) {
        const int degree = 1 + static_cast<int>(rng() % 5);
        std::vector<double> k(static_cast<std::size_t>(degree + 1), 0.0);
        const int interior = static_cast<int>(rng() % 40);
        double x = 0.0;
        for (int i = 0; i < interior; ++i) {
            if (i == 0 || rng() % 3 != 0) {
                x += 0.125 * static_cast<double>(1 + rng() % 4);
            }
            k.push_back(x);
            if (static_cast<int>(std::count(k.begin(), k.end(), x)) > degree) {
                k.pop_back();
            }
        }
        const double end = x + 0.125 * static_cast<double>(1 + rng() % 4);
        k.insert(k.end(), static_cast<std::size_t>(degree + 1), end);
        const int last = static_cast<int>(k.size()) - degree - 2;
        const auto scan = [&](double u) {
            if (u >= end) {
                int i = last;
                while (!(k[static_cast<std::size_t>(i)] < k[static_cast<std::size_t>(i + 1)])) {
                    --i;
                }
                return i;
            }
            int i = degree;
            while (i < last && k[static_cast<std::size_t>(i + 1)] <= u) {
                ++i;
            }
            return i;
        };
        std::vector<double> us = {0.0, end, 0.5 * end};
        for (const double knot : k) {
            us.push_back(knot);
            us.push_back(std::nextafter(knot, 0.0));
            us.push_back(std::nextafter(knot, 2.0 * end));
        }
        for (int i = 0; i < 20; ++i) {
            us.push_back(end * static_cast<double>(rng() % 100000) / 100000.0);
        }
        for (const double u : us) {
            if (u < 0.0 || u > end) {
                continue;
            }
            INFO("degree " << degree << ", " << k.size() << " knots, u " << u);
            CHECK(knots::find_span(k, degree, u) == scan(u));
        }
    }
}

TEST_CASE("invalid NURBS are rejected with the reason", "[nurbs]") {
    const std::vector<Point3> p4 = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 0, 0}};
    CHECK(error_kind([&] {
              BSplineCurve(3, {0, 0, 0, 1, 1, 1, 1}, p4);
          }) == GeometryErrorKind::invalid_knots);
    CHECK(error_kind([&] {
              BSplineCurve(3, {0, 0, 0, 0, 1, 0.5, 1, 1}, p4);
          }) == GeometryErrorKind::invalid_knots);
    CHECK(error_kind([&] {
              BSplineCurve(3, {1, 1, 1, 1, 1, 1, 1, 1}, p4);
          }) == GeometryErrorKind::invalid_knots);
    CHECK(error_kind([&] {
              BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1, 1}, p4, {1, 0, 1, 1});
          }) == GeometryErrorKind::invalid_weights);
    CHECK(error_kind([&] {
              BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1, 1}, p4, {1, 1, 1});
          }) == GeometryErrorKind::invalid_weights);
    CHECK(error_kind([&] {
              BSplineCurve(4, {0, 0, 0, 0, 0, 1, 1, 1, 1}, p4);
          }) == GeometryErrorKind::invalid_poles);
    CHECK(error_kind([&] {
              BSplineCurve(0, {0, 1, 2, 3}, p4);
          }) == GeometryErrorKind::unsupported_degree);
    CHECK(error_kind([&] {
              BSplineSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2,
                             {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
          }) == GeometryErrorKind::invalid_poles);
    CHECK(error_kind([&] {
              BSplineSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2,
                             {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {1, 1, -1, 1});
          }) == GeometryErrorKind::invalid_weights);
}

TEST_CASE("a B-spline surface with a collapsed pole row reports its singularity",
          "[nurbs][surfaces]") {
    // Half a sphere-like dome: the u = 0 row of poles is one point (the apex).
    std::vector<Point3> poles;
    const int nu = 4, nv = 4;
    for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
            const double rad = i / 3.0, ang = j * std::numbers::pi / 3.0;
            poles.emplace_back(rad * std::cos(ang), rad * std::sin(ang), 1.0 - rad * rad);
        }
    }
    const std::vector<double> k = {0, 0, 0, 0, 1, 1, 1, 1};
    const BSplineSurface s(3, 3, k, k, nu, nv, poles);
    const Singularities sing = s.singularities();
    REQUIRE(sing.size() == 1);
    CHECK(sing[0].iso == Singularity::Iso::u_constant);
    CHECK(sing[0].parameter == 0.0);
    CHECK((sing[0].point - Point3(0, 0, 1)).norm() <= 1e-15);
    // Sv vanishes at the apex; the normal is its limit from inside the patch.
    const auto n = s.unit_normal(0.0, 0.5);
    REQUIRE(n.has_value());
    const auto inside = s.unit_normal(1e-6, 0.5);
    REQUIRE(inside.has_value());
    CHECK((*n - *inside).norm() <= 1e-4);
}

TEST_CASE("a regular B-spline point with a short derivative is no pole", "[nurbs][surfaces]") {
    // A twisted bilinear strip 10 long and 0.04 wide over a v range of 10: |Sv| = 0.004
    // everywhere, below the 0.005 linear tolerance (a derivative is a length per unit of
    // parameter), but no pole row is collapsed and the strip is regular: its normal is
    // Su x Sv, not a limit normal at a collapsed iso-line.
    const double width = 0.04, twist = 0.01;
    const Tolerance tol(0.005, Tolerance::kDefaultAngular, Tolerance::kDefaultParametric);
    const std::vector<double> ku = {0, 0, 1, 1}, kv = {0, 0, 10, 10};
    const std::vector<Point3> poles = {{0, 0, 0}, {0, width, 0}, {10, 0, 0}, {10, width, twist}};
    const BSplineSurface s(1, 1, ku, kv, 2, 2, poles);
    CHECK(s.singularities(tol).empty());
    for (const double u : {0.0, 0.25, 0.5, 1.0}) {
        for (const double v : {0.0, 5.0, 10.0}) {
            const SurfaceDerivatives d = s.derivatives(u, v);
            REQUIRE(d.dv.norm() < tol.linear());
            const Vector3 expected = d.du.cross(d.dv).normalized();
            const auto n = s.unit_normal(u, v, tol);
            REQUIRE(n.has_value());
            CHECK((*n - expected).norm() <= 1e-12);
        }
    }
    // The same for a surface of extrusion along a vector shorter than the tolerance, and the
    // offset of a strip whose |Sv| is below the default tolerance lies along its normal.
    const SurfaceOfExtrusion ext(Line(Point3(0, 0, 0), Vector3(1, 0, 0)), Vector3(0, 0, 0.004));
    const auto ne = ext.unit_normal(0.3, 0.5, tol);
    CHECK(ne.has_value());
    CHECK((ne.value_or(Vector3::Zero()) - Vector3(0, -1, 0)).norm() <= 1e-12);
    const std::vector<double> long_v = {0, 0, 100, 100};
    const BSplineSurface narrow(1, 1, ku, long_v, 2, 2,
                                {{0, 0, 0}, {0, 1e-5, 0}, {10, 0, 0}, {10, 1e-5, 1e-6}});
    const Surface off = offset(Surface(narrow), 2.0);
    const SurfaceDerivatives d = narrow.derivatives(0.5, 50.0);
    REQUIRE(d.dv.norm() < Tolerance().linear());
    const Point3 expected = d.point + 2.0 * d.du.cross(d.dv).normalized();
    CHECK((point(off, 0.5, 50.0) - expected).norm() <= 1e-9);
}

TEST_CASE("de Boor evaluation agrees with the basis-function evaluation", "[nurbs]") {
    for (bool rational : {false, true}) {
        for (int degree : {1, 2, 3, 5, 7}) {
            INFO("degree " << degree << (rational ? " rational" : ""));
            const BSplineCurve c = testing::wavy_bspline(degree, degree + 8, rational, 17);
            for (int i = 0; i <= 333; ++i) {
                const double t = i / 333.0;
                CHECK((c.point(t) - c.derivatives(t).point).norm() <= 1e-13);
            }
        }
    }
}

TEST_CASE("basis_functions equals the zeroth row of basis_derivatives", "[nurbs]") {
    const std::vector<double> k = {0, 0, 0, 0, 0.2, 0.2, 0.5, 0.9, 1, 1, 1, 1};  // degree 3
    for (int i = 0; i <= 50; ++i) {
        const double u = i / 50.0;
        const int span = knots::find_span(k, 3, u);
        double n[4], d[3 * 4];
        knots::basis_functions(k, 3, span, u, n);
        knots::basis_derivatives(k, 3, span, u, 2, d);
        for (int j = 0; j < 4; ++j)
            CHECK(n[j] == Approx(d[j]).margin(1e-15));
    }
}

TEST_CASE("first_derivatives is derivatives' point and first derivatives, bit for bit",
          "[nurbs][surfaces]") {
    // The mass-property quadratures use the cheaper first_derivatives(); their results must
    // not depend on which of the two they call.
    for (bool rational : {false, true}) {
        for (int degree : {1, 2, 3, 5}) {
            INFO("degree " << degree << (rational ? " rational" : ""));
            const Surface s = testing::wavy_bspline_surface(degree, degree + 5, rational, 23);
            const SurfaceDomain d = domain(s);
            for (int i = 0; i <= 20; ++i) {
                for (int j = 0; j <= 20; ++j) {
                    const double u = d.u.lo + d.u.length() * i / 20.0;
                    const double v = d.v.lo + d.v.length() * j / 20.0;
                    const SurfaceDerivatives full = derivatives(s, u, v);
                    const SurfaceDerivatives first = first_derivatives(s, u, v);
                    CHECK(first.point == full.point);  // exact: the same operations
                    CHECK(first.du == full.du);
                    CHECK(first.dv == full.dv);
                }
            }
        }
    }
    // Other kinds: the full derivatives.
    const Surface cyl = CylindricalSurface(Frame(), 2.0);
    CHECK(first_derivatives(cyl, 0.3, 0.7).du == derivatives(cyl, 0.3, 0.7).du);
}

TEST_CASE("first_derivatives_grid gives first_derivatives at every grid point, to round-off",
          "[nurbs][surfaces]") {
    // Degrees up to the kernel's limit, rational or not, grids within one span and across
    // several.
    for (const bool rational : {false, true}) {
        for (const int degree : {1, 3, 7, 15, 31}) {
            INFO("degree " << degree << (rational ? " rational" : ""));
            const BSplineSurface b = testing::wavy_bspline_surface(degree, degree + 6, rational, 7);
            const SurfaceDomain d = b.domain();
            double size = 0.0;
            for (const Point3& p : b.poles()) {
                size = std::max(size, p.norm());
            }
            for (const double spread : {0.01, 1.0}) {
                std::vector<double> us, vs;
                for (int i = 0; i < 7; ++i) {
                    us.push_back(d.u.lo + d.u.length() * spread * (0.3 + i) / 7.3);
                }
                for (int j = 0; j < 5; ++j) {
                    vs.push_back(d.v.lo + d.v.length() * spread * (0.1 + j) / 5.2);
                }
                std::vector<SurfaceDerivatives> grid(us.size() * vs.size());
                b.first_derivatives_grid(us, vs, grid);
                double worst = 0.0;
                for (std::size_t j = 0; j < vs.size(); ++j) {
                    for (std::size_t i = 0; i < us.size(); ++i) {
                        const SurfaceDerivatives one = b.first_derivatives(us[i], vs[j]);
                        const SurfaceDerivatives& g = grid[j * us.size() + i];
                        const double scale = size * (1.0 + one.du.norm() + one.dv.norm());
                        worst = std::max({worst, (g.point - one.point).norm() / scale,
                                          (g.du - one.du).norm() / scale,
                                          (g.dv - one.dv).norm() / scale});
                    }
                }
                CHECK(worst <= 1e-13);
            }
        }
    }
    std::vector<SurfaceDerivatives> wrong(3);
    const BSplineSurface b = testing::wavy_bspline_surface(3, 9, false, 7);
    CHECK_THROWS_AS(b.first_derivatives_grid(std::vector<double>{0.1, 0.2},
                                             std::vector<double>{0.3, 0.4}, wrong),
                    std::invalid_argument);
}

TEST_CASE(
    "span patches in power form evaluate as the surface does, second derivatives too, to "
    "round-off",
    "[nurbs][surfaces]") {
    // Knot vectors with a short span and a double knot (a kink in the first derivative
    // there): each side of a knot, and the knot itself, belong to the span find_span says,
    // whichever span the point before fell in (the points are walked forward and back, the
    // patches trying the last span first).
    const auto check = [](const BSplineSurface& b, bool power_form) {
        const BSplinePatches patches(b);
        const SurfaceDomain d = b.domain();
        double size = 0.0;
        for (const Point3& p : b.poles()) {
            size = std::max(size, p.norm());
        }
        double worst = 0.0;
        std::vector<double> us, vs;
        for (int i = 0; i <= 40; ++i) {
            us.push_back(d.u.lo + d.u.length() * i / 40.0);
            vs.push_back(d.v.lo + d.v.length() * i / 40.0);
        }
        for (const double k : b.u_knots()) {
            us.insert(us.end(), {k, std::nextafter(k, -1e9), std::nextafter(k, 1e9)});
        }
        for (const double k : b.v_knots()) {
            vs.insert(vs.end(), {k, std::nextafter(k, -1e9), std::nextafter(k, 1e9)});
        }
        for (int pass = 0; pass < 2; ++pass) {
            for (const double u : us) {
                for (const double v : vs) {
                    const SurfaceDerivatives a = b.first_derivatives(u, v);
                    const SurfaceDerivatives p = patches.first_derivatives(u, v);
                    const SurfaceDerivatives a2 = b.derivatives(u, v);
                    const SurfaceDerivatives p2 = patches.derivatives(u, v);
                    const double scale = size * (1.0 + a2.du.norm() + a2.dv.norm() + a2.duu.norm() +
                                                 a2.duv.norm() + a2.dvv.norm());
                    for (const auto& [x, y] :
                         {std::pair{a.point, p.point}, std::pair{a.du, p.du}, std::pair{a.dv, p.dv},
                          std::pair{a2.point, p2.point}, std::pair{a2.du, p2.du},
                          std::pair{a2.dv, p2.dv}, std::pair{a2.duu, p2.duu},
                          std::pair{a2.duv, p2.duv}, std::pair{a2.dvv, p2.dvv}}) {
                        worst = std::max(worst, (x - y).norm() / scale);
                    }
                    if (!power_form) {
                        CHECK(p.point == a.point);  // the surface's own evaluation
                        CHECK(p.du == a.du);
                        CHECK(p2.duu == a2.duu);
                    }
                }
            }
            std::reverse(us.begin(), us.end());
            std::reverse(vs.begin(), vs.end());
        }
        return worst;
    };
    for (const bool rational : {false, true}) {
        for (const int degree : {1, 2, 3}) {
            INFO("degree " << degree << (rational ? " rational" : ""));
            const BSplineSurface w =
                testing::wavy_bspline_surface(degree, degree + 6, rational, 31);
            CHECK(check(w, true) <= 1e-13);
            // The same poles on uneven knots: a span of 1e-4 and a double knot.
            std::vector<double> k(static_cast<std::size_t>(degree + 1), 0.0);
            for (const double x : {0.1, 0.1001, 0.4, 0.4, 0.8}) {
                k.push_back(x);
            }
            while (k.size() < static_cast<std::size_t>(w.u_count() + 1)) {
                k.push_back(0.9);
            }
            k.insert(k.end(), static_cast<std::size_t>(degree + 1), 1.0);
            k.resize(static_cast<std::size_t>(w.u_count() + degree + 1), 1.0);
            const BSplineSurface uneven(degree, degree, k, w.v_knots(), w.u_count(), w.v_count(),
                                        w.poles(), w.weights());
            CHECK(check(uneven, true) <= 1e-13);
        }
    }
    // Beyond the power form's degrees: the surface's own evaluation, bit for bit.
    check(testing::wavy_bspline_surface(5, 8, true, 31), false);
}
