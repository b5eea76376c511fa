#pragma once

// Shared helpers of the kernel tests: sample geometry of every kind, random rigid motions,
// and central finite differences.

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"

namespace testing {

using namespace brepscope;

inline Transform random_rigid_motion(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    q.normalize();
    Transform t = Transform::Identity();
    t.rotate(q);
    t.pretranslate(Vector3(n(rng), n(rng), n(rng)) * 10.0);
    return t;
}

/// A frame that is neither the world frame nor axis-aligned.
inline Frame tilted_frame() {
    return Frame(Point3(1.0, -2.0, 0.5), Vector3(0.3, -0.4, 0.866), Vector3(1.0, 0.2, 0.1));
}

inline BSplineCurve clamped_bspline(int degree, std::vector<Point3> poles,
                                    std::vector<double> weights = {},
                                    std::vector<double> interior = {}) {
    std::vector<double> k(static_cast<std::size_t>(degree + 1), 0.0);
    if (interior.empty()) {
        const int n = static_cast<int>(poles.size()) - degree;
        for (int i = 1; i < n; ++i)
            interior.push_back(static_cast<double>(i) / n);
    }
    k.insert(k.end(), interior.begin(), interior.end());
    k.insert(k.end(), static_cast<std::size_t>(degree + 1), 1.0);
    return BSplineCurve(degree, k, std::move(poles), std::move(weights));
}

/// A wavy, non-planar cubic (or other degree) B-spline with `n` poles; rational when asked.
inline BSplineCurve wavy_bspline(int degree, int n, bool rational, unsigned seed = 5) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0), w(0.5, 2.0);
    std::vector<Point3> p;
    std::vector<double> ws;
    for (int i = 0; i < n; ++i) {
        p.emplace_back(2.0 * i, d(rng), d(rng));
        if (rational)
            ws.push_back(w(rng));
    }
    return clamped_bspline(degree, p, ws);
}

/// Rational quadratic full circle with 9 poles in the xy plane, centred at the origin.
inline BSplineCurve nurbs_circle(double r) {
    const double w = std::numbers::sqrt2 / 2;
    std::vector<Point3> poles = {{r, 0, 0},   {r, r, 0},  {0, r, 0},  {-r, r, 0}, {-r, 0, 0},
                                 {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
    std::vector<double> weights = {1, w, 1, w, 1, w, 1, w, 1};
    std::vector<double> knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    return BSplineCurve(2, knots, poles, weights);
}

/// A bicubic, gently curved B-spline surface over [0, 1]², rational when asked.
inline BSplineSurface wavy_bspline_surface(int degree, int n, bool rational, unsigned seed = 9) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-0.3, 0.3), w(0.6, 1.6);
    std::vector<Point3> p;
    std::vector<double> ws;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            p.emplace_back(i, j, d(rng));
            if (rational)
                ws.push_back(w(rng));
        }
    }
    std::vector<double> k(static_cast<std::size_t>(degree + 1), 0.0);
    for (int i = 1; i < n - degree; ++i)
        k.push_back(static_cast<double>(i) / (n - degree));
    k.insert(k.end(), static_cast<std::size_t>(degree + 1), 1.0);
    return BSplineSurface(degree, degree, k, k, n, n, p, ws);
}

struct NamedCurve {
    std::string name;
    Curve curve;
};

inline std::vector<NamedCurve> all_curves() {
    return {
        {"line", Line(Point3(1, 2, 3), Vector3(0.5, -1.0, 2.0))},
        {"circle", Circle(tilted_frame(), 2.5)},
        {"ellipse", Ellipse(tilted_frame(), 4.0, 1.5)},
        {"parabola", Parabola(tilted_frame(), 0.75)},
        {"hyperbola", Hyperbola(tilted_frame(), 2.0, 1.25)},
        {"bspline cubic", wavy_bspline(3, 9, false)},
        {"nurbs cubic", wavy_bspline(3, 9, true)},
        {"nurbs quintic", wavy_bspline(5, 11, true)},
        {"nurbs circle", nurbs_circle(3.0)},
        {"periodic cubic", BSplineCurve::periodic_uniform(
                               3, {{2, 0, 0}, {0, 2, 1}, {-2, 0, 0}, {0, -2, -1}, {1, -1, 0}})},
    };
}

struct NamedSurface {
    std::string name;
    Surface surface;
};

inline std::vector<NamedSurface> all_surfaces() {
    const BSplineCurve profile =
        clamped_bspline(3, {{3, 0, -1}, {4, 0, -0.5}, {3.5, 0, 0.5}, {4.5, 0, 1}, {3.8, 0, 2}});
    return {
        {"plane", Plane(tilted_frame())},
        {"cylinder", CylindricalSurface(tilted_frame(), 2.0)},
        {"cone", ConicalSurface(tilted_frame(), 1.5, 0.4)},
        {"sphere", SphericalSurface(tilted_frame(), 3.0)},
        {"torus", ToroidalSurface(tilted_frame(), 5.0, 1.5)},
        {"bspline bicubic", wavy_bspline_surface(3, 7, false)},
        {"nurbs bicubic", wavy_bspline_surface(3, 7, true)},
        {"nurbs biquintic", wavy_bspline_surface(5, 8, true)},
        {"revolution", SurfaceOfRevolution(profile, Axis{Point3::Zero(), Vector3::UnitZ()})},
        {"extrusion", SurfaceOfExtrusion(wavy_bspline(3, 6, true), Vector3(0.2, 0.3, 1.5))},
        {"offset nurbs", offset(wavy_bspline_surface(3, 6, true, 13), 0.15)},
        {"offset torus", offset(ToroidalSurface(tilted_frame(), 5.0, 1.5), -0.5)},
    };
}

/// Parameters in the interior of a range (a finite window for unbounded ranges).
inline Interval sample_window(const Interval& r) {
    return r.is_bounded() ? r : Interval{-2.0, 3.0};
}

}  // namespace testing
