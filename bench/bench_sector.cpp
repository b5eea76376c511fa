// `brepscope sector`'s cut on blade hubs of growing size (fixtures::blade_hub(n): a hub
// disc with n NURBS blades), next to the symmetry analysis that finds its pattern, timed in
// the same process: the cut (split the crossed edges and faces, drop the faces outside,
// close the two sections) should cost a small fraction of finding the pattern, and grow
// linearly with the face count (the slope of log time against log faces).

#include <benchmark/benchmark.h>

#include "brepscope/analysis/sector.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/families.hpp"

namespace {

using namespace brepscope;

const Axis kZ{Point3::Zero(), Vector3::UnitZ()};

struct Hub {
    topology::Model model;
    topology::SolidId solid;
};

Hub hub(int blades) {
    Hub h{fixtures::blade_hub(blades).build_as_imported(), {}};
    h.solid = *h.model.solids().begin();
    return h;
}

analysis::SolidSymmetry symmetry(const Hub& h) {
    analysis::SymmetryOptions o;
    o.axis = kZ;
    const std::vector<analysis::PlacedSolid> solids{{h.solid, Transform::Identity()}};
    return analysis::analyze_symmetry(h.model, solids, o, {}).solids.at(0);
}

void faces_counter(benchmark::State& state, const Hub& h) {
    const auto n = std::distance(h.model.faces().begin(), h.model.faces().end());
    state.counters["faces"] = static_cast<double>(n);
}

void BM_BladeHubSector(benchmark::State& state) {
    const Hub h = hub(static_cast<int>(state.range(0)));
    const auto plan = analysis::plan_sector(symmetry(h), std::nullopt);
    if (!plan) {
        state.SkipWithError("no sector plan");
        return;
    }
    std::size_t kept = 0;
    for (auto _ : state) {
        const analysis::SectorResult r =
            analysis::cut_planned_sector(h.model, h.solid, kZ, *plan, {});
        if (!r.sector) {
            state.SkipWithError(r.problem.reason.c_str());
            return;
        }
        kept = r.sector->faces_inside + r.sector->faces_crossed;
        benchmark::DoNotOptimize(r.sector->model.face_capacity());
    }
    faces_counter(state, h);
    state.counters["sector_faces"] = static_cast<double>(kept);
}

void BM_BladeHubSymmetry(benchmark::State& state) {
    const Hub h = hub(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const analysis::SolidSymmetry s = symmetry(h);
        benchmark::DoNotOptimize(s.groups.data());
    }
    faces_counter(state, h);
}

}  // namespace

BENCHMARK(BM_BladeHubSector)
    ->Arg(50)
    ->Arg(125)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BladeHubSymmetry)
    ->Arg(50)
    ->Arg(125)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
