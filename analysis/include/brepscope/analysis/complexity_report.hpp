#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/analysis/complexity_combination.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/analysis/topology_view.hpp"
#include "brepscope/analysis/viewed_model.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

struct ComplexityOptions {
    /// The analyst's element size in model units (> 0).
    double element_size = 1.0;
    TopologyView view = TopologyView::maximal;
    /// The model's tolerance (a STEP import's ImportResult::tolerance).
    Tolerance tolerance;
    /// The model's faces measured once, shared with the other analyses of the model (it must
    /// outlive the analysis); null: the analysis measures them itself.
    const measures::FaceMeasures* measures = nullptr;
};

/// The meshing complexity of one solid: the base side, the negative side with
/// every counted item, and their combination C (Eq. 1 as a ratio, log10 beside it).
struct SolidComplexity {
    topology::SolidId solid;  ///< same id in the file model and the view
    BaseMetricsResult base;
    NegativeMetricsResult negative;
    Complexity complexity{};
};

/// One model, analysed solid by solid: the view is built and the validator run once.
class ComplexityAnalysis {
  public:
    /// `model` must outlive this object.
    ComplexityAnalysis(const topology::Model& model, const ComplexityOptions& options);

    SolidComplexity analyze(topology::SolidId solid) const;

    const ViewedModel& view() const { return view_; }
    const std::vector<topology::Diagnostic>& diagnostics() const { return diagnostics_; }
    /// The file model's faces, measured once for every metric (and the validator).
    const measures::FaceMeasures& measures() const { return *file_measures_; }

  private:
    const topology::Model* model_;
    ComplexityOptions options_;
    ViewedModel view_;
    Provenance provenance_;
    std::shared_ptr<const measures::FaceMeasures> own_measures_;  ///< when none was given
    const measures::FaceMeasures* file_measures_;
    measures::FaceMeasures view_measures_;  ///< the view's faces, from the file's
    std::vector<topology::Diagnostic> diagnostics_;
};

/// A reading aid for C, from the paper's 24 parts (Tables 1-3, Figure 9): sweepable parts
/// (C = 1) mesh in minutes; C >= 0.1 took under half an hour; 1e-3 <= C < 0.1 up to about
/// an hour; 1e-5 <= C < 1e-3 hours; below 1e-5 the parts of 7 to 14 hours.
inline constexpr double kEasyComplexity = 1e-1;
inline constexpr double kModerateComplexity = 1e-3;
inline constexpr double kHardComplexity = 1e-5;
/// "sweepable", "easy", "moderate", "hard", "very hard".
std::string_view verdict(const SolidComplexity& c);

}  // namespace brepscope::analysis
