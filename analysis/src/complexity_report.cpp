#include "brepscope/analysis/complexity_report.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

Provenance provenance_of(const Model& model, const ViewedModel& view) {
    if (view.maximal() != nullptr)
        return Provenance(model, *view.maximal());
    return Provenance(model);
}

}  // namespace

ComplexityAnalysis::ComplexityAnalysis(const Model& model, const ComplexityOptions& options)
    : model_(&model),
      options_(options),
      view_(model, options.view, options.tolerance),
      provenance_(provenance_of(model, view_)),
      diagnostics_(validate_for_complexity(model, options.tolerance)) {}

SolidComplexity ComplexityAnalysis::analyze(SolidId solid) const {
    SolidComplexity r;
    r.solid = solid;
    // One reading of every face's side for both halves: each face's (u, v) domain is built
    // once for it, on first use.
    const measures::FaceSides sides(view_.model(), options_.tolerance);
    r.base = compute_base_metrics(view_, solid, options_.tolerance, sides);
    NegativeOptions no;
    no.element_size = options_.element_size;
    no.tolerance = options_.tolerance;
    r.negative =
        compute_negative_metrics(view_.model(), solid, provenance_, solid, diagnostics_, no, sides);
    r.complexity = combine(r.base.metrics, r.negative.counts());
    return r;
}

std::string_view verdict(const SolidComplexity& c) {
    if (c.base.metrics.sweepable)
        return "sweepable";
    const double v = c.complexity.c;
    if (v >= kEasyComplexity)
        return "easy";
    if (v >= kModerateComplexity)
        return "moderate";
    if (v >= kHardComplexity)
        return "hard";
    return "very hard";
}

}  // namespace brepscope::analysis
