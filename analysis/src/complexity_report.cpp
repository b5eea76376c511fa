#include "brepscope/analysis/complexity_report.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

Provenance provenance_of(const Model& model, const ViewedModel& view) {
    if (view.maximal() != nullptr)
        return Provenance(model, *view.maximal());
    return Provenance(model);
}

std::shared_ptr<const measures::FaceMeasures> own_measures(const Model& model,
                                                           const ComplexityOptions& options) {
    if (options.measures != nullptr)
        return nullptr;
    return std::make_shared<const measures::FaceMeasures>(model, options.tolerance);
}

}  // namespace

ComplexityAnalysis::ComplexityAnalysis(const Model& model, const ComplexityOptions& options)
    : model_(&model),
      options_(options),
      view_(model, options.view, options.tolerance),
      provenance_(provenance_of(model, view_)),
      own_measures_(own_measures(model, options)),
      file_measures_(options.measures != nullptr ? options.measures : own_measures_.get()),
      view_measures_(view_.model(), *file_measures_,
                     [view = view_](FaceId f) { return view.original_faces(f); }),
      diagnostics_(validate_for_complexity(model, options.tolerance, *file_measures_)) {
    options_.measures = file_measures_;
}

SolidComplexity ComplexityAnalysis::analyze(SolidId solid) const {
    SolidComplexity r;
    r.solid = solid;
    // One reading of every face's side for both halves: each face's (u, v) domain is built
    // once for it, on first use.
    const measures::FaceSides sides(view_.model(), options_.tolerance);
    r.base = compute_base_metrics(view_, solid, options_.tolerance, sides, &view_measures_);
    NegativeOptions no;
    no.element_size = options_.element_size;
    no.tolerance = options_.tolerance;
    no.measures = &view_measures_;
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
