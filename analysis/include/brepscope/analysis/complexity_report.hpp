#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/analysis/part_analysis.hpp"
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
    /// The model's shared analysis state (its face measures, views, face sides, validator
    /// diagnostics), shared with the model's other analyses; it must outlive the analysis,
    /// and its tolerance is the one used. Null: the analysis builds its own.
    const PartAnalysis* part = nullptr;
};

struct Complexity {
    double c;        ///< in [0, 1]: 1 trivial, towards 0 very hard
    double log10_c;  ///< the axis of the paper's Figure 9
    double weighted_base;
    std::size_t negative_sum;
};

/// The meshing complexity of one solid: the base side, the negative side with
/// every counted item, and their combination C (Eq. 1 as a ratio, log10 beside it).
struct SolidComplexity {
    topology::SolidId solid;  ///< same id in the file model and the view
    BaseMetricsResult base;
    NegativeMetricsResult negative;
    Complexity complexity{};
};

/// One model, analysed solid by solid: the view is built and the validator run once (by
/// the PartAnalysis, which the model's other analyses may share).
class ComplexityAnalysis {
  public:
    /// `model` must outlive this object.
    ComplexityAnalysis(const topology::Model& model, const ComplexityOptions& options);

    SolidComplexity analyze(topology::SolidId solid) const;

    const ViewedModel& view() const { return part_->viewed(options_.view); }
    const std::vector<topology::Diagnostic>& diagnostics() const { return part_->diagnostics(); }
    /// The file model's faces, measured once for every metric (and the validator).
    const measures::FaceMeasures& measures() const { return part_->measures(); }
    const PartAnalysis& part() const { return *part_; }

  private:
    ComplexityOptions options_;
    std::shared_ptr<const PartAnalysis> own_part_;  ///< when none was given
    const PartAnalysis* part_;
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
