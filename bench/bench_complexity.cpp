// Base metrics of the meshing-complexity paper per solid: builder parts and, when
// ../shared/corpus is present, NIST parts. Each benchmark is one compute_base_metrics()
// call on a view built once (the maximal view's own cost is the ViewBuild ones), so the
// ratios say what the sweep detection costs against the counts alone.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/fixtures/builders/revolved.hpp"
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
        case 1:
            p.solid = fixtures::make_l_bracket(p.model, Frame(), 5, 4, 1, 3);
            break;
        case 2:
            p.solid = fixtures::make_two_hole_plate(p.model, Frame());
            break;
        default:  // not sweepable: the partial sweep with areas and boxes
            p.solid = fixtures::make_domed_cylinder(p.model, Frame(), 1, 2);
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
                              "nist_ctc_04_asme1_ap242-e1.stp", "nist_ctc_02_asme1_rc.stp",
                              // the analysis-session benchmark's reference part
                              "nist_ctc_02_asme1_ap203.stp"};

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

// What `analyze` computes after the import (info's solid measures and boxes, the complexity
// of every solid with the validator, the symmetry about z) with the faces measured once for
// all of it (range 1 = 1), or by each analysis on its own (0: the per-call measures the
// analyses fall back to without a FaceMeasures, which is how they all ran before it). The
// counter is triangulate_face() calls per face of the file.
void BM_AnalyzeCorpus(benchmark::State& state) {
    const auto path = corpus_dir() / kCorpusFiles[state.range(0)];
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("corpus absent");
        return;
    }
    const step::ImportResult imp = step::import_file(path);
    const bool shared = state.range(1) == 1;
    std::size_t faces = 0;
    for (const FaceId f : imp.model.faces()) {
        (void)f;
        ++faces;
    }
    std::vector<PlacedSolid> placed;
    for (const auto& s : imp.solids)
        placed.push_back({s.solid, s.placement});
    const std::uint64_t before = measures::triangulations_performed();
    for (auto _ : state) {
        if (shared) {
            const PartAnalysis part(imp.model, imp.tolerance);
            const measures::FaceMeasures& fm = part.measures();
            for (const auto& s : imp.solids) {
                benchmark::DoNotOptimize(fm.solid_table(s.solid));
                benchmark::DoNotOptimize(fm.solid_box(s.solid));
            }
            ComplexityOptions o;
            o.tolerance = imp.tolerance;
            o.part = &part;
            const ComplexityAnalysis ca(imp.model, o);
            for (const auto& s : imp.solids)
                benchmark::DoNotOptimize(ca.analyze(s.solid));
            SymmetryOptions so;
            so.part = &part;
            benchmark::DoNotOptimize(analyze_symmetry(imp.model, placed, so, imp.tolerance));
        } else {
            for (const auto& s : imp.solids) {
                benchmark::DoNotOptimize(
                    measures::solid_mass_table(imp.model, s.solid, imp.tolerance));
                benchmark::DoNotOptimize(measures::solid_box(imp.model, s.solid, imp.tolerance));
            }
            const std::vector<topology::Diagnostic> diags =
                validate_for_complexity(imp.model, imp.tolerance);
            const ViewedModel view(imp.model, TopologyView::maximal, imp.tolerance);
            const Provenance prov(imp.model, *view.maximal());
            for (const auto& s : imp.solids) {
                const measures::FaceSides sides(view.model(), imp.tolerance);
                benchmark::DoNotOptimize(compute_base_metrics(view, s.solid, imp.tolerance, sides));
                NegativeOptions no;
                no.tolerance = imp.tolerance;
                benchmark::DoNotOptimize(compute_negative_metrics(view.model(), s.solid, prov,
                                                                  s.solid, diags, no, sides));
            }
            benchmark::DoNotOptimize(
                analyze_symmetry(imp.model, placed, SymmetryOptions{}, imp.tolerance));
        }
    }
    state.counters["triangulations_per_face"] =
        static_cast<double>(measures::triangulations_performed() - before) /
        static_cast<double>(faces * state.iterations());
    state.SetLabel(std::string(kCorpusFiles[state.range(0)]) + (shared ? " shared" : " per call"));
}
BENCHMARK(BM_AnalyzeCorpus)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
