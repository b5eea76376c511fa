// Geometric queries per query on builder parts and on a B-spline fixture: containment,
// closest point and ray casting (QueryIndex), and the index build, per part kind. Points are
// drawn once per part in its box; the per_query counter is the time per query.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <vector>

#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/query_index.hpp"
#include "brepscope/step/import.hpp"

namespace {

using namespace brepscope;
using namespace brepscope::topology;

struct Part {
    Model model;
    SolidId solid;
    Vector3 lo, hi;
};

// 0 box, 1 cylinder, 2 sphere, 3 torus, 4 plate with holes, 5 a B-spline blade hub fixture.
const Part& part(int which) {
    static std::vector<Part> parts = [] {
        std::vector<Part> out(6);
        out[0].solid = make_box(out[0].model, Frame(), 10, 20, 30);
        out[0].lo = Vector3(-5, -5, -5), out[0].hi = Vector3(15, 25, 35);
        out[1].solid = make_cylinder(out[1].model, Frame(), 5, 10);
        out[1].lo = Vector3(-7, -7, -2), out[1].hi = Vector3(7, 7, 12);
        out[2].solid = make_sphere(out[2].model, Frame(), 5);
        out[2].lo = Vector3(-7, -7, -7), out[2].hi = Vector3(7, 7, 7);
        out[3].solid = make_torus(out[3].model, Frame(), 10, 3);
        out[3].lo = Vector3(-14, -14, -4), out[3].hi = Vector3(14, 14, 4);
        out[4].solid = fixtures::make_two_hole_plate(out[4].model, Frame());
        out[4].lo = Vector3(-1, -1, -1), out[4].hi = Vector3(11, 7, 2);
        step::ImportResult r = step::import_file(std::filesystem::path(BREPSCOPE_SOURCE_DIR) /
                                                 "fixtures" / "step" / "blade_hub_5.step");
        out[5].model = std::move(r.model);
        out[5].solid = r.solids.empty() ? SolidId{} : r.solids.front().solid;
        out[5].lo = Vector3(-45, -45, -5), out[5].hi = Vector3(45, 45, 25);
        return out;
    }();
    return parts[static_cast<std::size_t>(which)];
}

const char* kNames[] = {"box", "cylinder", "sphere", "torus", "plate_with_holes", "blade_hub_5"};

std::vector<Point3> points(const Part& p, int n) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Point3> out;
    for (int i = 0; i < n; ++i)
        out.push_back(p.lo + (p.hi - p.lo).cwiseProduct(Vector3(unit(rng), unit(rng), unit(rng))));
    return out;
}

constexpr int kPoints = 256;

void BM_QueryIndexBuild(benchmark::State& state) {
    const Part& p = part(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        QueryIndex q(p.model, Tolerance());
        benchmark::DoNotOptimize(q.stats().nodes);
    }
    state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_QueryIndexBuild)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);

template <class Query>
void per_query(benchmark::State& state, Query&& query) {
    const Part& p = part(static_cast<int>(state.range(0)));
    const QueryIndex q(p.model, Tolerance());
    const std::vector<Point3> pts = points(p, kPoints);
    for (auto _ : state)
        for (const Point3& x : pts)
            query(q, p, x);
    state.counters["per_query"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * kPoints,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetLabel(kNames[state.range(0)]);
}

void BM_Classify(benchmark::State& state) {
    per_query(state, [](const QueryIndex& q, const Part& p, const Point3& x) {
        benchmark::DoNotOptimize(q.classify(p.solid, x).containment);
    });
}
BENCHMARK(BM_Classify)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);

void BM_Closest(benchmark::State& state) {
    per_query(state, [](const QueryIndex& q, const Part& p, const Point3& x) {
        benchmark::DoNotOptimize(q.closest(p.solid, x));
    });
}
BENCHMARK(BM_Closest)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);

void BM_RayCastAll(benchmark::State& state) {
    const Vector3 d = Vector3(0.31, 0.52, 0.79).normalized();
    per_query(state, [&](const QueryIndex& q, const Part& p, const Point3& x) {
        benchmark::DoNotOptimize(q.ray_cast(p.solid, x, d, true).size());
    });
}
BENCHMARK(BM_RayCastAll)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond);

}  // namespace
