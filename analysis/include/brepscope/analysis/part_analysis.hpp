#pragma once

#include <memory>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/provenance.hpp"
#include "brepscope/analysis/topology_view.hpp"
#include "brepscope/analysis/viewed_model.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/maximal_view.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// One model under analysis: what its analyses (info's measures, the complexity of every
/// solid, the symmetry) share, each built once, when first asked for: the file faces'
/// measures (one sampling, one quadrature triangulation and one set of integrals per face),
/// the maximal view, per view the measures and face sides of its faces and the provenance of
/// its entities, and the validator's diagnostics (fed by those measures).
///
/// The first read of each part fills it, so an object is not for concurrent use, except
/// that measures().measure_all() may fill the file measures on several threads first.
class PartAnalysis {
  public:
    /// `model` must outlive this object.
    PartAnalysis(const topology::Model& model, const Tolerance& tol);
    ~PartAnalysis();
    PartAnalysis(const PartAnalysis&) = delete;
    PartAnalysis& operator=(const PartAnalysis&) = delete;

    const topology::Model& model() const { return *model_; }
    const Tolerance& tolerance() const { return tol_; }

    /// The file model's faces.
    const measures::FaceMeasures& measures() const { return file_measures_; }
    /// The maximal view of the model (topology::maximal_view), built on first use.
    const std::shared_ptr<const topology::MaximalView>& maximal_view() const;
    /// The model seen through `view` (the maximal one shares maximal_view()).
    const ViewedModel& viewed(TopologyView view) const;
    /// The faces of `view`, each the sum of the file faces it stands for.
    const measures::FaceMeasures& measures(TopologyView view) const;
    /// Which side of its surface each face of `view` points to.
    const measures::FaceSides& sides(TopologyView view) const;
    const Provenance& provenance(TopologyView view) const;
    /// The validator's findings on the file model, its shell volumes and face areas from
    /// measures() (validate_for_complexity).
    const std::vector<topology::Diagnostic>& diagnostics() const;

  private:
    struct PerView;
    PerView& per_view(TopologyView view) const;

    const topology::Model* model_;
    Tolerance tol_;
    measures::FaceMeasures file_measures_;
    mutable std::shared_ptr<const topology::MaximalView> maximal_;
    mutable std::unique_ptr<PerView> views_[2];  ///< by TopologyView, built on first use
    mutable std::unique_ptr<std::vector<topology::Diagnostic>> diagnostics_;
};

}  // namespace brepscope::analysis
