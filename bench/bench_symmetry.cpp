// Cyclic-symmetry analysis (maximal view, face areas, classes, signature bucketing, exact
// pairing, patterns) on generated parts of growing size: rings of n NURBS blades and
// flanges with n bolt holes. Report: time per face at each size; the growth exponent is the
// slope of log(time) against log(faces) between sizes.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numbers>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/builders/bspline_parts.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"

namespace {

using namespace brepscope;
using namespace brepscope::topology;
using fixtures::hole_circle;
using fixtures::make_blade_ring;
using fixtures::make_flange;
using fixtures::twisted_blade;

void run(benchmark::State& state, const topology::Model& m, topology::SolidId s,
         std::size_t expected_n) {
    const std::vector<analysis::PlacedSolid> solids{{s, Transform::Identity()}};
    const analysis::SymmetryOptions options;
    std::size_t faces = 0, n = 0;
    for (auto _ : state) {
        const analysis::ModelSymmetry r = analysis::analyze_symmetry(m, solids, options, {});
        faces = r.solids[0].faces.size();
        n = r.solids[0].groups.empty() ? 0 : r.solids[0].groups.front().n;
        benchmark::DoNotOptimize(r.solids[0].groups.data());
    }
    if (n != expected_n)
        state.SkipWithError("the expected group was not found");
    state.counters["faces"] = static_cast<double>(faces);
    // Seconds per face per iteration (printed in the counter's own column).
    state.counters["s_per_face"] = benchmark::Counter(
        static_cast<double>(faces),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The symmetry steps alone (classes, bucketing, pairing, patterns, interactions) on the
// maximal view, with the face areas given: what remains once measuring is paid for.
void run_symmetry_only(benchmark::State& state, const topology::Model& m) {
    const topology::MaximalView view = topology::maximal_view(m, {});
    const topology::SolidId vs = *view.model.solids().begin();
    const std::vector<double> areas(view.model.face_capacity(), 1.0);
    std::size_t faces = 0;
    for (auto _ : state) {
        const analysis::SolidSymmetry r =
            analysis::analyze_solid_symmetry(view.model, vs, Axis{}, {}, areas);
        faces = r.faces.size();
        benchmark::DoNotOptimize(r.groups.data());
    }
    state.counters["faces"] = static_cast<double>(faces);
    state.counters["s_per_face"] = benchmark::Counter(
        static_cast<double>(faces),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_BladeRingSymmetryOnly(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    topology::Model m;
    make_blade_ring(m, Frame(), n, twisted_blade(), Tolerance());
    run_symmetry_only(state, m);
}

void BM_BoltCircleSymmetryOnly(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const double r = std::min(0.6, 0.3 * 2 * std::numbers::pi * 6.0 / n);
    topology::Model m;
    make_flange(m, Frame(), hole_circle(n, 6.0, r, 0.1));
    run_symmetry_only(state, m);
}

void BM_BladeRing(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    topology::Model m;
    const topology::SolidId s = make_blade_ring(m, Frame(), n, twisted_blade(), Tolerance());
    run(state, m, s, static_cast<std::size_t>(n));
}

void BM_BoltCircle(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    // Holes shrink with n so that they fit the pitch circle of radius 6.
    const double r = std::min(0.6, 0.3 * 2 * std::numbers::pi * 6.0 / n);
    topology::Model m;
    const topology::SolidId s = make_flange(m, Frame(), hole_circle(n, 6.0, r, 0.1));
    run(state, m, s, static_cast<std::size_t>(n));
}

}  // namespace

BENCHMARK(BM_BladeRing)
    ->Arg(10)
    ->Arg(30)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoltCircle)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BladeRingSymmetryOnly)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoltCircleSymmetryOnly)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond);
