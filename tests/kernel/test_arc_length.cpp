#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/quadrature.hpp"
#include "test_support.hpp"

using namespace brepscope;

namespace {
constexpr double kPi = std::numbers::pi;

// Ellipse perimeter by the arithmetic-geometric mean (Gauss–Kummer form), an independent
// high-precision reference: C = 2π/M(a,b) · (a² − Σ 2^(n−1) c_n²) in long double.
double ellipse_perimeter_agm(double a_in, double b_in) {
    long double a = a_in, b = b_in;
    long double c2 = a * a - b * b;
    long double sum = 0.5L * c2;  // n = 0 term: 2^-1 c_0²
    long double pow2 = 0.5L;
    for (int n = 1; n < 40; ++n) {
        const long double an = (a + b) / 2, bn = std::sqrt(a * b);
        const long double cn = (a - b) / 2;
        pow2 *= 2;
        sum += pow2 * cn * cn;
        a = an;
        b = bn;
    }
    return static_cast<double>(2.0L * std::numbers::pi_v<long double> / a *
                               (a_in * static_cast<long double>(a_in) - sum));
}
}  // namespace

TEST_CASE("Gauss-Legendre quadrature integrates smooth functions to full precision",
          "[quadrature]") {
    const auto poly =
        integrate([](double x) { return 3 * x * x * x * x - x + 2; }, -1.0, 2.0, 1e-14);
    CHECK(poly.value == Approx(3.0 * 33.0 / 5.0 - 1.5 + 6.0).epsilon(1e-14));
    const auto e = integrate([](double x) { return std::exp(x); }, 0.0, 5.0, 1e-14);
    CHECK(e.value == Approx(std::exp(5.0) - 1.0).epsilon(1e-14));
    // A kink needs subdivision; the adaptive rule still converges.
    const auto kink =
        integrate([](double x) { return std::sqrt(std::abs(x - 0.3)); }, 0.0, 1.0, 1e-12);
    const double exact = (2.0 / 3.0) * (std::pow(0.3, 1.5) + std::pow(0.7, 1.5));
    CHECK(kink.value == Approx(exact).epsilon(1e-9));
    CHECK(kink.intervals > 1);
    CHECK(integrate([](double) { return 1.0; }, 2.0, 2.0, 1e-12).value == 0.0);
}

TEST_CASE("adaptive quadrature stops at the integrand's own round-off", "[quadrature]") {
    // 1 + noise of 1e-12 (a deterministic hash of x, as a B-spline's derivative evaluated far
    // from the parameter origin is noisy): no halving brings the halves closer than the
    // noise, so asking for 1e-14 must not split the interval to the cap.
    const auto noisy = [](double x) {
        std::uint64_t h = 0;
        std::memcpy(&h, &x, sizeof h);
        h ^= h >> 33;
        h *= 0xff51afd7ed558ccdULL;
        h ^= h >> 33;
        return 1.0 + 1e-12 * (static_cast<double>(h % 2001) / 1000.0 - 1.0);
    };
    const QuadratureResult r = integrate(noisy, 28.0, 28.003, 1e-14);
    CHECK(r.intervals < 100);
    CHECK(std::abs(r.value - 0.003) < 1e-14);
    CHECK(r.error_estimate < 1e-14);
    // A smooth integrand still gets the accuracy asked for.
    const QuadratureResult s =
        integrate([](double x) { return std::sin(40.0 * x); }, 0.0, 3.0, 1e-14);
    CHECK(std::abs(s.value - (1.0 - std::cos(120.0)) / 40.0) < 1e-15);
}

TEST_CASE("line and circle arc lengths are exact", "[arc-length]") {
    const Curve line = Line(Point3(1, 1, 1), Vector3(3, 4, 12));
    CHECK(length(line, Interval{-1.0, 2.0}) == Approx(39.0).epsilon(1e-15));
    CHECK(length(line, Interval{2.0, -1.0}) == Approx(-39.0).epsilon(1e-15));
    const Curve circle = Circle(testing::tilted_frame(), 2.5);
    CHECK(length(circle) == Approx(5.0 * kPi).epsilon(1e-15));
    CHECK(length(circle, Interval{1.0, 2.5}) == Approx(3.75).epsilon(1e-15));
    CHECK_THROWS_AS(length(line), GeometryError);  // unbounded
}

TEST_CASE("ellipse arc length matches the AGM reference to 1e-10", "[arc-length]") {
    for (auto [a, b] :
         {std::pair{4.0, 1.5}, std::pair{10.0, 0.1}, std::pair{1.0, 1.0}, std::pair{3.0, 2.999}}) {
        INFO("a = " << a << ", b = " << b);
        const Curve e = Ellipse(testing::tilted_frame(), a, b);
        const double ref = ellipse_perimeter_agm(a, b);
        CHECK(std::abs(length(e) - ref) <= 1e-10 * ref);
        // Symmetric halves and quarters.
        CHECK(std::abs(length(e, Interval{0.0, kPi}) - ref / 2) <= 1e-10 * ref);
        CHECK(std::abs(length(e, Interval{kPi / 2, kPi}) - ref / 4) <= 1e-10 * ref);
        // A window across the period boundary equals its wrapped counterpart.
        CHECK(length(e, Interval{-0.5, 0.7}) ==
              Approx(length(e, Interval{2 * kPi - 0.5, 2 * kPi + 0.7})).epsilon(1e-12));
    }
    CHECK(ellipse_perimeter_agm(1.0, 1.0) == Approx(2 * kPi).epsilon(1e-15));
}

TEST_CASE("a range of many turns is measured turn by turn, not piece by piece", "[arc-length]") {
    // Stepping through a million periods (or 1e300 / 2π, where k + 1 == k) never ended.
    const Curve e = Ellipse(testing::tilted_frame(), 4.0, 1.5);
    const double ref = ellipse_perimeter_agm(4.0, 1.5);
    CHECK(length(e, Interval{0.25, 0.25 + 1e6 * 2 * kPi}) == Approx(1e6 * ref).epsilon(1e-9));
    CHECK(length(e, Interval{0.0, 2.5 * 2 * kPi}) == Approx(2.5 * ref).epsilon(1e-10));
    const double huge = length(e, Interval{0.0, 1e300});
    CHECK(std::isfinite(huge));
    CHECK(huge > 1e299);
}

TEST_CASE("B-spline arc lengths", "[arc-length][nurbs]") {
    // Degree 1: exactly the polygon's length.
    const Curve polyline =
        BSplineCurve(1, {0, 0, 1, 2, 3, 3}, {{0, 0, 0}, {3, 4, 0}, {3, 4, 12}, {0, 0, 12}});
    CHECK(length(polyline) == Approx(5.0 + 12.0 + 5.0).epsilon(1e-14));
    CHECK(length(polyline, Interval{0.5, 1.5}) == Approx(2.5 + 6.0).epsilon(1e-14));
    // Collinear poles with a non-uniform parametrisation: a straight segment.
    const Curve straight =
        testing::clamped_bspline(3, {{0, 0, 0}, {0.5, 1, 0}, {2, 4, 0}, {2.2, 4.4, 0}, {3, 6, 0}});
    CHECK(std::abs(length(straight) - std::hypot(3.0, 6.0)) <= 1e-10 * std::hypot(3.0, 6.0));
    // Rational: the NURBS circle (also in the NURBS tests) and a half of it.
    const Curve circle = testing::nurbs_circle(2.0);
    CHECK(std::abs(length(circle) - 4 * kPi) <= 1e-10 * 4 * kPi);
    CHECK(std::abs(length(circle, Interval{0.25, 0.75}) - 2 * kPi) <= 1e-10 * 2 * kPi);
    // Additivity over a split at a non-knot parameter.
    const Curve wavy = testing::wavy_bspline(5, 11, true);
    const double whole = length(wavy);
    CHECK(length(wavy, Interval{0.0, 0.3141}) + length(wavy, Interval{0.3141, 1.0}) ==
          Approx(whole).epsilon(1e-12));
    // Never shorter than the chord polygon through many samples, and close to it.
    double chord = 0.0;
    for (int i = 0; i < 20000; ++i)
        chord += (point(wavy, (i + 1) / 20000.0) - point(wavy, i / 20000.0)).norm();
    CHECK(whole >= chord);
    CHECK(whole == Approx(chord).epsilon(1e-6));
}
