#include "brepscope/analysis/complexity_report.hpp"

#include "complexity_combination.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

std::shared_ptr<const PartAnalysis> own_part(const Model& model, const ComplexityOptions& options) {
    if (options.part != nullptr)
        return nullptr;
    return std::make_shared<const PartAnalysis>(model, options.tolerance);
}

}  // namespace

ComplexityAnalysis::ComplexityAnalysis(const Model& model, const ComplexityOptions& options)
    : options_(options),
      own_part_(own_part(model, options)),
      part_(options.part != nullptr ? options.part : own_part_.get()) {
    options_.part = part_;
    options_.tolerance = part_->tolerance();
    // Built here, so that a view or validation failure is the constructor's.
    (void)part_->viewed(options_.view);
    (void)part_->diagnostics();
}

SolidComplexity ComplexityAnalysis::analyze(SolidId solid) const {
    SolidComplexity r;
    r.solid = solid;
    const ViewedModel& view = part_->viewed(options_.view);
    const measures::FaceMeasures& view_measures = part_->measures(options_.view);
    // One reading of every face's side for both halves (and the symmetry): each face's
    // (u, v) domain is built once for it, on first use.
    const measures::FaceSides& sides = part_->sides(options_.view);
    r.base = compute_base_metrics(view, solid, options_.tolerance, sides, &view_measures);
    NegativeOptions no;
    no.element_size = options_.element_size;
    no.tolerance = options_.tolerance;
    no.measures = &view_measures;
    r.negative = compute_negative_metrics(view.model(), solid, part_->provenance(options_.view),
                                          solid, part_->diagnostics(), no, sides);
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
