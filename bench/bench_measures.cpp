// Time per face of tessellation and of mass properties (triangulation + quadrature) on
// builder parts. Not yet wired into bench/CMakeLists.txt (owned elsewhere); to build it:
//   add_executable(brepscope_bench_measures bench_measures.cpp)
//   target_link_libraries(brepscope_bench_measures PRIVATE brepscope_analysis
//                         benchmark::benchmark_main)
//   brepscope_set_warnings(brepscope_bench_measures)
#include <benchmark/benchmark.h>

#include <functional>
#include <vector>

#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/kernel/topology/topology.hpp"

namespace {

using namespace brepscope;
using namespace brepscope::topology;
using namespace brepscope::analysis::measures;

Model part(int which) {
    Model m;
    switch (which) {
        case 0:
            make_box(m, Frame(), 1, 2, 3);
            break;
        case 1:
            make_cylinder(m, Frame(), 1, 2);
            break;
        case 2:
            make_sphere(m, Frame(), 1);
            break;
        case 3:
            make_torus(m, Frame(), 3, 1);
            break;
        default: {
            const ProfileLoop outer = {line_from({0, 0}), line_from({10, 0}), line_from({10, 6}),
                                       line_from({0, 6})};
            const ProfileLoop h1 = {arc_from({4, 3}, {3, 3})};
            const ProfileLoop h2 = {arc_from({7.5, 3}, {7, 3})};
            const ProfileLoop loops[] = {outer, h1, h2};
            make_extrusion(m, Frame(), loops, 1.0);
        }
    }
    return m;
}

const char* kNames[] = {"box", "cylinder", "sphere", "torus", "plate_with_holes"};

std::size_t face_count(const Model& m) {
    std::size_t n = 0;
    for (const FaceId f : m.faces()) {
        (void)f;
        ++n;
    }
    return n;
}

void BM_Tessellate(benchmark::State& state) {
    const Model m = part(static_cast<int>(state.range(0)));
    std::size_t tris = 0;
    for (auto _ : state) {
        const Mesh mesh = tessellate(m, Tolerance());
        tris = mesh.triangles.size();
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    state.SetLabel(kNames[state.range(0)]);
    state.counters["faces"] = static_cast<double>(face_count(m));
    state.counters["triangles"] = static_cast<double>(tris);
    state.counters["per_face"] = benchmark::Counter(
        static_cast<double>(face_count(m)),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Tessellate)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

void BM_MassProperties(benchmark::State& state) {
    const Model m = part(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const MassProperties mp = solid_mass_properties(m, SolidId(0), Tolerance());
        benchmark::DoNotOptimize(mp.volume);
    }
    state.SetLabel(kNames[state.range(0)]);
    state.counters["faces"] = static_cast<double>(face_count(m));
    state.counters["per_face"] = benchmark::Counter(
        static_cast<double>(face_count(m)),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MassProperties)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

}  // namespace
