#include "brepscope/analysis/viewed_model.hpp"

namespace brepscope::analysis {

using namespace topology;

ViewedModel::ViewedModel(const Model& model, TopologyView view, const Tolerance& tol)
    : original_(&model), view_(view) {
    if (view == TopologyView::maximal) {
        maximal_ = std::make_shared<const MaximalView>(maximal_view(model, tol));
    }
}

ViewedModel::ViewedModel(const Model& model, std::shared_ptr<const MaximalView> maximal)
    : original_(&model), view_(TopologyView::maximal), maximal_(std::move(maximal)) {}

const Model& ViewedModel::model() const {
    return maximal_ ? maximal_->model : *original_;
}

std::vector<FaceId> ViewedModel::original_faces(FaceId f) const {
    if (!maximal_) {
        return {f};
    }
    if (!f.valid() || f.index() >= maximal_->face_origins.size()) {
        return {};
    }
    return maximal_->face_origins[f.index()];
}

std::vector<EdgeId> ViewedModel::original_edges(EdgeId e) const {
    if (!maximal_) {
        return {e};
    }
    if (!e.valid() || e.index() >= maximal_->edge_origins.size()) {
        return {};
    }
    return maximal_->edge_origins[e.index()];
}

}  // namespace brepscope::analysis
