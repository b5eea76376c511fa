#include "demo.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface_projection.hpp"

namespace brepscope::cli {

namespace {

template <class... Args>
std::string format(const char* f, Args... args) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, args...);
    return buf;
}

// A full circle as a rational quadratic B-spline with 9 control points (a square's corners
// and edge midpoints, corner weights √2/2).
BSplineCurve nurbs_circle(double r) {
    const double w = std::numbers::sqrt2 / 2;
    std::vector<Point3> poles = {{r, 0, 0},   {r, r, 0},  {0, r, 0},  {-r, r, 0}, {-r, 0, 0},
                                 {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
    std::vector<double> weights = {1, w, 1, w, 1, w, 1, w, 1};
    std::vector<double> knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    return BSplineCurve(2, std::move(knots), std::move(poles), std::move(weights));
}

}  // namespace

int run_demo(std::ostream& out) {
    const Tolerance tol;
    const double r = 2.5;
    const Curve circle = nurbs_circle(r);
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        worst = std::max(worst, std::abs(point(circle, i / 1000.0).norm() - r));
    }
    const double len = length(circle);
    out << "rational quadratic NURBS circle, r = " << r << "\n";
    out << format("  max |distance from centre - r| over 1001 samples: %.3e\n", worst);
    out << format("  length %.15f   2*pi*r %.15f   rel. error %.2e\n", len,
                  2 * std::numbers::pi * r, std::abs(len / (2 * std::numbers::pi * r) - 1));

    const Point3 p(0.3, 0.1, 0.0);  // near the centre: the distance is multimodal
    const CurveProjection cp = project(circle, p, tol);
    out << format("  nearest point to (%g, %g, %g): t = %.12f, distance %.12f (exact %.12f)\n",
                  p.x(), p.y(), p.z(), cp.parameter, cp.distance, r - p.norm());

    const Surface torus = ToroidalSurface(Frame(), 10.0, 2.0);
    const Point3 q(3.0, 4.0, 5.0);
    const SurfaceProjection sp = project(torus, q, tol);
    out << "torus R = 10, r = 2\n";
    out << format("  nearest point to (3, 4, 5): (u, v) = (%.12f, %.12f), distance %.12f\n", sp.u,
                  sp.v, sp.distance);
    out << format("  exact distance %.12f\n", std::hypot(5.0 - 10.0, 5.0) - 2.0);
    const bool ok = worst <= 1e-12 && std::abs(len / (2 * std::numbers::pi * r) - 1) <= 1e-10 &&
                    tol.same_length(cp.distance, r - p.norm()) &&
                    tol.same_length(sp.distance, std::hypot(5.0 - 10.0, 5.0) - 2.0);
    out << (ok ? "geometry self-check: ok\n" : "geometry self-check: FAILED\n");
    return ok ? 0 : 1;
}

}  // namespace brepscope::cli
