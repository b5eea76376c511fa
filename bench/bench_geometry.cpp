// Curve and surface evaluation and projection cost, ns per call, per geometry kind.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "brepscope/kernel/bspline_patches.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface_projection.hpp"

using namespace brepscope;

namespace {

BSplineCurve random_bspline(int degree, int poles, bool rational) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> d(-1.0, 1.0), w(0.5, 2.0);
    std::vector<Point3> p;
    std::vector<double> ws;
    for (int i = 0; i < poles; ++i) {
        p.emplace_back(i, d(rng), d(rng));
        if (rational)
            ws.push_back(w(rng));
    }
    std::vector<double> k;
    for (int i = 0; i <= degree; ++i)
        k.push_back(0.0);
    for (int i = 1; i < poles - degree; ++i)
        k.push_back(i);
    for (int i = 0; i <= degree; ++i)
        k.push_back(poles - degree);
    return BSplineCurve(degree, k, p, ws);
}

BSplineSurface random_bspline_surface(int degree, int n, bool rational) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-0.3, 0.3), w(0.5, 2.0);
    std::vector<Point3> p;
    std::vector<double> ws;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            p.emplace_back(i, j, d(rng));
            if (rational)
                ws.push_back(w(rng));
        }
    std::vector<double> k;
    for (int i = 0; i <= degree; ++i)
        k.push_back(0.0);
    for (int i = 1; i < n - degree; ++i)
        k.push_back(i);
    for (int i = 0; i <= degree; ++i)
        k.push_back(n - degree);
    return BSplineSurface(degree, degree, k, k, n, n, p, ws);
}

Curve curve_of_kind(int kind) {
    switch (kind) {
        case 0:
            return Line(Point3::Zero(), Vector3(1, 2, 3));
        case 1:
            return Circle(Frame(), 2.0);
        case 2:
            return Ellipse(Frame(), 3.0, 1.0);
        case 3:
            return random_bspline(3, 20, false);
        case 4:
            return random_bspline(3, 20, true);
        case 5:
            return random_bspline(5, 20, true);
        case 6:
            return Parabola(Frame(), 0.5);
        default:
            return Hyperbola(Frame(), 2.0, 1.0);
    }
}

/// Where unbounded curves (lines, parabolas, hyperbolas) are evaluated and projected.
constexpr Interval kUnboundedCurveRange{-2.0, 2.0};

const char* curve_name(int kind) {
    static const char* names[] = {"line",   "circle", "ellipse",  "bspline3",
                                  "nurbs3", "nurbs5", "parabola", "hyperbola"};
    return names[kind];
}

Surface surface_of_kind(int kind) {
    switch (kind) {
        case 0:
            return Plane(Frame());
        case 1:
            return CylindricalSurface(Frame(), 2.0);
        case 2:
            return ConicalSurface(Frame(), 2.0, 0.3);
        case 3:
            return SphericalSurface(Frame(), 2.0);
        case 4:
            return ToroidalSurface(Frame(), 5.0, 1.0);
        case 5:
            return random_bspline_surface(3, 8, false);
        case 6:
            return random_bspline_surface(3, 8, true);
        case 7:
            return random_bspline_surface(5, 8, true);
        case 8:
            return SurfaceOfRevolution(
                random_bspline(3, 8, true).transformed(Transform(Eigen::Translation3d(0, 3, 0))),
                Axis{Point3::Zero(), Vector3::UnitX()});
        case 9:
            return SurfaceOfExtrusion(random_bspline(3, 8, false), Vector3(0, 0, 1));
        default:  // offset of a rational cubic patch, as exporters write shelled parts
            return offset(random_bspline_surface(3, 8, true), 0.05);
    }
}

const char* surface_name(int kind) {
    static const char* names[] = {"plane",      "cylinder",  "cone",         "sphere",
                                  "torus",      "bspline3",  "nurbs3",       "nurbs5",
                                  "revolution", "extrusion", "offset_nurbs3"};
    return names[kind];
}

void BM_CurveDerivatives(benchmark::State& state) {
    const Curve c = curve_of_kind(static_cast<int>(state.range(0)));
    state.SetLabel(curve_name(static_cast<int>(state.range(0))));
    const Interval r = range(c).is_bounded() ? range(c) : kUnboundedCurveRange;
    double t = r.lo;
    const double dt = r.length() / 997.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(derivatives(c, t));
        t = t + dt > r.hi ? r.lo : t + dt;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CurveDerivatives)->DenseRange(0, 7);

void BM_CurveProjection(benchmark::State& state) {
    const Curve c = curve_of_kind(static_cast<int>(state.range(0)));
    state.SetLabel(curve_name(static_cast<int>(state.range(0))));
    const Tolerance tol;
    const Interval r = range(c).is_bounded() ? range(c) : kUnboundedCurveRange;
    std::mt19937 rng(1);
    // Conics other than lines have no closed-form global minimum over an unbounded range.
    const std::optional<Interval> limit = range(c).is_bounded() || std::holds_alternative<Line>(c)
                                              ? std::nullopt
                                              : std::optional<Interval>(r);
    std::uniform_real_distribution<double> d(-0.2, 0.2), t(r.lo, r.hi);
    std::vector<Point3> pts;
    for (int i = 0; i < 64; ++i)
        pts.push_back(point(c, t(rng)) + Vector3(d(rng), d(rng), d(rng)));
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(project(c, pts[i++ & 63], tol, limit));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CurveProjection)->DenseRange(0, 7);

void BM_SurfaceDerivatives(benchmark::State& state) {
    const Surface s = surface_of_kind(static_cast<int>(state.range(0)));
    state.SetLabel(surface_name(static_cast<int>(state.range(0))));
    const SurfaceDomain d = domain(s);
    const Interval du = d.u.is_bounded() ? d.u : Interval{0.0, 1.0};
    const Interval dv = d.v.is_bounded() ? d.v : Interval{0.0, 1.0};
    double u = du.lo, v = dv.lo;
    for (auto _ : state) {
        benchmark::DoNotOptimize(derivatives(s, u, v));
        u = u + du.length() / 97.0 > du.hi ? du.lo : u + du.length() / 97.0;
        v = v + dv.length() / 89.0 > dv.hi ? dv.lo : v + dv.length() / 89.0;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SurfaceDerivatives)->DenseRange(0, 10);

// The quadratures' evaluation, S, Su and Sv, on B-spline surfaces of degree 1-3 (rational
// or not, 8 x 8 poles): the surface's own (patches 0) against its span patches in power form
// (patches 1, their conversion included: the cache starts empty for each benchmark run).
void BM_BSplineFirstDerivatives(benchmark::State& state) {
    const int degree = static_cast<int>(state.range(0));
    const bool rational = state.range(1) != 0, patched = state.range(2) != 0;
    const BSplineSurface b = random_bspline_surface(degree, 8, rational);
    state.SetLabel(std::string(rational ? "rational " : "") + "degree " + std::to_string(degree) +
                   (patched ? " patches" : " surface"));
    const BSplinePatches patches(b);
    const SurfaceDomain d = b.domain();
    double u = d.u.lo, v = d.v.lo;
    for (auto _ : state) {
        if (patched) {
            benchmark::DoNotOptimize(patches.first_derivatives(u, v));
        } else {
            benchmark::DoNotOptimize(b.first_derivatives(u, v));
        }
        u = u + d.u.length() / 97.0 > d.u.hi ? d.u.lo : u + d.u.length() / 97.0;
        v = v + d.v.length() / 89.0 > d.v.hi ? d.v.lo : v + d.v.length() / 89.0;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BSplineFirstDerivatives)->ArgsProduct({{1, 2, 3}, {0, 1}, {0, 1}});

void BM_SurfaceProjection(benchmark::State& state) {
    const Surface s = surface_of_kind(static_cast<int>(state.range(0)));
    state.SetLabel(surface_name(static_cast<int>(state.range(0))));
    const Tolerance tol;
    const SurfaceDomain d = domain(s);
    const Interval du = d.u.is_bounded() ? d.u : Interval{0.0, 1.0};
    const Interval dv = d.v.is_bounded() ? d.v : Interval{0.0, 1.0};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> off(-0.1, 0.1), U(du.lo, du.hi), V(dv.lo, dv.hi);
    std::vector<Point3> pts;
    for (int i = 0; i < 64; ++i) {
        pts.push_back(point(s, U(rng), V(rng)) + Vector3(off(rng), off(rng), off(rng)));
    }
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(project(s, pts[i++ & 63], tol));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SurfaceProjection)->DenseRange(0, 10);

// project_near against project on the B-spline kinds and a surface of revolution: points
// within the tolerance of the surface and a guess 1 % of the domain away, as the measures'
// boundary inversion sees them.
void BM_SurfaceProjectionNear(benchmark::State& state) {
    const int kind = static_cast<int>(state.range(0));
    const bool near = state.range(1) != 0;
    const Surface s = surface_of_kind(kind);
    state.SetLabel(std::string(surface_name(kind)) + (near ? " project_near" : " project"));
    const Tolerance tol;
    const SurfaceDomain d = domain(s);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> U(d.u.lo, d.u.hi), V(d.v.lo, d.v.hi), g(-0.01, 0.01);
    struct Query {
        Point3 p;
        double u, v;
    };
    std::vector<Query> qs;
    for (int i = 0; i < 64; ++i) {
        const double u = U(rng), v = V(rng);
        qs.push_back({point(s, u, v), d.u.clamp(u + g(rng) * d.u.length()),
                      d.v.clamp(v + g(rng) * d.v.length())});
    }
    std::size_t i = 0;
    for (auto _ : state) {
        const Query& q = qs[i++ & 63];
        if (near) {
            benchmark::DoNotOptimize(project_near(s, q.p, q.u, q.v, tol, tol.linear()));
        } else {
            benchmark::DoNotOptimize(project(s, q.p, tol));
        }
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SurfaceProjectionNear)->ArgsProduct({{5, 6, 7, 8}, {0, 1}});

}  // namespace
