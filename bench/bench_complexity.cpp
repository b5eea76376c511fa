// Base metrics of the meshing-complexity paper per solid: builder parts and, when
// ../shared/corpus is present, NIST parts. Each benchmark is one compute_base_metrics()
// call on a view built once (the maximal view's own cost is the ViewBuild ones), so the
// ratios say what the sweep detection costs against the counts alone.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/step/import.hpp"

namespace {

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;

struct Part {
    Model model;
    SolidId solid;
    Tolerance tol;
};

Part builder_part(int which) {
    Part p;
    switch (which) {
        case 0:
            p.solid = make_box(p.model, Frame(), 1, 2, 3);
            break;
        case 1: {
            const ProfileLoop l = {line_from({0, 0}), line_from({5, 0}), line_from({5, 1}),
                                   line_from({1, 1}), line_from({1, 4}), line_from({0, 4})};
            p.solid = make_extrusion(p.model, Frame(), std::span(&l, 1), 3.0);
            break;
        }
        case 2: {
            const ProfileLoop loops[] = {
                {line_from({0, 0}), line_from({10, 0}), line_from({10, 6}), line_from({0, 6})},
                {arc_from({4, 3}, {3, 3})},
                {arc_from({7.5, 3}, {7, 3})}};
            p.solid = make_extrusion(p.model, Frame(), loops, 1.0);
            break;
        }
        default:  // not sweepable: the partial sweep with areas and boxes
            p.solid = make_revolution(p.model, Frame(),
                                      {line_from({0, 0}), line_from({1, 0}),
                                       arc_from({1, 2}, {0, 2}), line_from({0, 3})});
    }
    return p;
}

const char* kBuilderNames[] = {"box", "l_bracket", "plate_with_holes", "domed_cylinder"};

void BM_BaseMetricsBuilder(benchmark::State& state) {
    const Part p = builder_part(static_cast<int>(state.range(0)));
    const ViewedModel view(p.model, TopologyView::maximal, p.tol);
    for (auto _ : state) {
        benchmark::DoNotOptimize(compute_base_metrics(view, p.solid, p.tol));
    }
    state.SetLabel(kBuilderNames[state.range(0)]);
}
BENCHMARK(BM_BaseMetricsBuilder)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

std::filesystem::path corpus_dir() {
    if (const char* d = std::getenv("BREPSCOPE_CORPUS_DIR")) {
        return d;
    }
    return std::filesystem::path(BREPSCOPE_SOURCE_DIR) / ".." / "shared" / "corpus" / "step";
}

// Small, middle and large NIST parts (file view and maximal view each).
const char* kCorpusFiles[] = {"nist_ctc_05_asme1_ap203.stp", "nist_ctc_03_asme1_ap242-e2.stp",
                              "nist_ctc_04_asme1_ap242-e1.stp", "nist_ctc_02_asme1_rc.stp"};

void BM_BaseMetricsCorpus(benchmark::State& state) {
    const auto path = corpus_dir() / kCorpusFiles[state.range(0)];
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("corpus absent");
        return;
    }
    const step::ImportResult imp = step::import_file(path);
    if (imp.solids.empty()) {
        state.SkipWithError("no solid");
        return;
    }
    const TopologyView v = state.range(1) == 0 ? TopologyView::file : TopologyView::maximal;
    const ViewedModel view(imp.model, v, imp.tolerance);
    for (auto _ : state) {
        benchmark::DoNotOptimize(compute_base_metrics(view, imp.solids[0].solid, imp.tolerance));
    }
    state.SetLabel(std::string(kCorpusFiles[state.range(0)]) + " " + std::string(to_string(v)));
}
BENCHMARK(BM_BaseMetricsCorpus)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

void BM_ViewBuild(benchmark::State& state) {
    const auto path = corpus_dir() / kCorpusFiles[state.range(0)];
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("corpus absent");
        return;
    }
    const step::ImportResult imp = step::import_file(path);
    for (auto _ : state) {
        benchmark::DoNotOptimize(ViewedModel(imp.model, TopologyView::maximal, imp.tolerance));
    }
    state.SetLabel(kCorpusFiles[state.range(0)]);
}
BENCHMARK(BM_ViewBuild)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
