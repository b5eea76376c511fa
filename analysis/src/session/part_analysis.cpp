#include "brepscope/analysis/part_analysis.hpp"

#include <optional>

#include "brepscope/analysis/negative_metrics.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

// A view face's side as the quadrature read it on the file face whose surface and sense the
// view face has: its first origin (topology::MaximalView::face_origins; the maximal view
// renumbers faces and surfaces, and a merged face may lie on its pieces' joined surface,
// parametrised as that first face's). The same surface kind and sense are checked, else the
// side is read afresh.
measures::FaceSides::KnownSide file_sides(const Model& file, const ViewedModel& viewed,
                                          const measures::FaceMeasures& file_measures) {
    return [&file, &viewed, &file_measures](FaceId f) -> std::optional<bool> {
        const Model& view = viewed.model();
        const std::vector<FaceId> origins = viewed.original_faces(f);
        if (origins.empty() || !file.contains(origins[0])) {
            return std::nullopt;
        }
        const FaceId g = origins[0];
        if (view.face(f).same_sense != file.face(g).same_sense ||
            view.face_surface(f).index() != file.face_surface(g).index()) {
            return std::nullopt;
        }
        const measures::FaceIntegrals fi = file_measures.integrals(g);
        if (!fi.ok()) {
            return std::nullopt;
        }
        return fi.normal_along_uv;
    };
}

}  // namespace

struct PartAnalysis::PerView {
    ViewedModel viewed;
    measures::FaceMeasures measures;
    measures::FaceSides sides;
    Provenance provenance;

    PerView(const Model& file, ViewedModel v, const measures::FaceMeasures& file_measures,
            const Tolerance& tol)
        : viewed(std::move(v)),
          measures(viewed.model(), file_measures,
                   [view = viewed](FaceId f) { return view.original_faces(f); }),
          sides(viewed.model(), tol, file_sides(file, viewed, file_measures)),
          provenance(viewed.maximal() != nullptr ? Provenance(file, *viewed.maximal())
                                                 : Provenance(file)) {}
};

PartAnalysis::PartAnalysis(const Model& model, const Tolerance& tol)
    : model_(&model), tol_(tol), file_measures_(model, tol) {}

PartAnalysis::~PartAnalysis() = default;

const std::shared_ptr<const MaximalView>& PartAnalysis::maximal_view() const {
    if (!maximal_) {
        maximal_ = std::make_shared<const MaximalView>(topology::maximal_view(*model_, tol_));
    }
    return maximal_;
}

PartAnalysis::PerView& PartAnalysis::per_view(TopologyView view) const {
    std::unique_ptr<PerView>& slot = views_[view == TopologyView::maximal ? 1 : 0];
    if (!slot) {
        ViewedModel v = view == TopologyView::maximal ? ViewedModel(*model_, maximal_view())
                                                      : ViewedModel(*model_, view, tol_);
        slot = std::make_unique<PerView>(*model_, std::move(v), file_measures_, tol_);
    }
    return *slot;
}

const ViewedModel& PartAnalysis::viewed(TopologyView view) const {
    return per_view(view).viewed;
}

const measures::FaceMeasures& PartAnalysis::measures(TopologyView view) const {
    return per_view(view).measures;
}

const measures::FaceSides& PartAnalysis::sides(TopologyView view) const {
    return per_view(view).sides;
}

const Provenance& PartAnalysis::provenance(TopologyView view) const {
    return per_view(view).provenance;
}

const std::vector<Diagnostic>& PartAnalysis::diagnostics() const {
    if (!diagnostics_) {
        diagnostics_ = std::make_unique<std::vector<Diagnostic>>(
            validate_for_complexity(*model_, tol_, file_measures_));
    }
    return *diagnostics_;
}

}  // namespace brepscope::analysis
