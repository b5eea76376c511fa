#pragma once

#include <memory>
#include <vector>

#include "brepscope/analysis/topology_view.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/maximal_view.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// A model seen through a topology view: the file view is the
/// model itself (seams and degenerate edges are skipped by every metric, not removed), the
/// maximal view is topology::maximal_view() of it. Metrics run on model(); ids they report
/// are the view's, mapped back to the original model's with original_faces / _edges.
///
/// The file view refers to the caller's model, which must outlive it; the maximal view owns
/// its model. Solids keep their ids in both views (the maximal view removes no solid).
class ViewedModel {
  public:
    ViewedModel(const topology::Model& model, TopologyView view, const Tolerance& tol);
    /// The maximal view `maximal` (of `model`), built once and shared.
    ViewedModel(const topology::Model& model, std::shared_ptr<const topology::MaximalView> maximal);

    TopologyView view() const { return view_; }
    const topology::Model& model() const;
    const topology::Model& original() const { return *original_; }
    /// Null for the file view.
    const topology::MaximalView* maximal() const { return maximal_.get(); }

    /// The original faces / edges a face / edge of the view stands for (itself in the file
    /// view), increasing ids.
    std::vector<topology::FaceId> original_faces(topology::FaceId view_face) const;
    std::vector<topology::EdgeId> original_edges(topology::EdgeId view_edge) const;

  private:
    const topology::Model* original_;
    TopologyView view_;
    std::shared_ptr<const topology::MaximalView> maximal_;
};

}  // namespace brepscope::analysis
