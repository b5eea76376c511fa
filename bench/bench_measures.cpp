// Time per face of tessellation and of mass properties (triangulation + quadrature) on
// builder parts and on corpus files (skipped, saying so, without ../shared/corpus). The
// per_face counter is the time per face (an inverted rate).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <vector>

#include "bench_support.hpp"
#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/topology.hpp"
#include "brepscope/step/import.hpp"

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
        default:
            fixtures::make_two_hole_plate(m, Frame());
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

// Corpus files of different kinds: analytic faces with p-curves (ctc_01 AP203), projected
// boundaries with seamless periodic bands (ftc_06 rd), planar and curved B-spline faces
// (dm1), a large part (ctc_05 AP242).
const char* kCorpusFiles[] = {"nist_ctc_01_asme1_ap203.stp", "nist_ftc_06_asme1_rd.stp",
                              "dm1-id-214.stp", "nist_ctc_05_asme1_ap242-e1.stp"};

struct CorpusPart {
    step::ImportResult r;
    std::vector<FaceId> faces;  // of the solid definitions
    std::vector<SolidId> solids;
};

const CorpusPart* corpus_part(std::size_t i) {
    static std::map<std::size_t, CorpusPart> cache;
    if (auto it = cache.find(i); it != cache.end()) {
        return it->second.faces.empty() ? nullptr : &it->second;
    }
    CorpusPart& p = cache[i];
    const std::filesystem::path f = bench::corpus_dir(BREPSCOPE_SOURCE_DIR) / kCorpusFiles[i];
    if (!std::filesystem::exists(f)) {
        return nullptr;
    }
    step::ImportOptions opt;
    opt.attach_pcurves = true;
    opt.target_length_unit_m = 1e-3;
    p.r = step::import_file(f, opt);
    for (const step::ImportedSolid& s : p.r.solids) {
        if (std::find(p.solids.begin(), p.solids.end(), s.solid) != p.solids.end()) {
            continue;
        }
        p.solids.push_back(s.solid);
        for (const ShellId sh : solid_shells(p.r.model, s.solid)) {
            for (const FaceId fc : shell_faces(p.r.model, sh)) {
                p.faces.push_back(fc);
            }
        }
    }
    return p.faces.empty() ? nullptr : &p;
}

void BM_CorpusTessellate(benchmark::State& state) {
    const CorpusPart* p = corpus_part(static_cast<std::size_t>(state.range(0)));
    if (!p) {
        state.SkipWithError("corpus file not found (../shared/corpus/step)");
        return;
    }
    std::size_t tris = 0;
    for (auto _ : state) {
        const Mesh mesh = tessellate_faces(p->r.model, p->faces, p->r.tolerance);
        tris = mesh.triangles.size();
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    const auto faces = static_cast<double>(p->faces.size());
    state.SetLabel(kCorpusFiles[state.range(0)]);
    state.counters["faces"] = faces;
    state.counters["triangles"] = static_cast<double>(tris);
    state.counters["per_face"] = benchmark::Counter(
        faces, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CorpusTessellate)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_CorpusMassProperties(benchmark::State& state) {
    const CorpusPart* p = corpus_part(static_cast<std::size_t>(state.range(0)));
    if (!p) {
        state.SkipWithError("corpus file not found (../shared/corpus/step)");
        return;
    }
    for (auto _ : state) {
        for (const SolidId s : p->solids) {
            const MassProperties mp = solid_mass_properties(p->r.model, s, p->r.tolerance);
            benchmark::DoNotOptimize(mp.volume);
        }
    }
    const auto faces = static_cast<double>(p->faces.size());
    state.SetLabel(kCorpusFiles[state.range(0)]);
    state.counters["faces"] = faces;
    state.counters["per_face"] = benchmark::Counter(
        faces, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CorpusMassProperties)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
