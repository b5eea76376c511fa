#pragma once

#include <vector>

#include "brepscope/analysis/complexity_combination.hpp"
#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/negative_item.hpp"
#include "brepscope/analysis/provenance.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

struct NegativeOptions {
    /// The analyst's element size, in model units (> 0).
    double element_size = 1.0;
    Tolerance tolerance;
    /// The analysed model's faces measured once (measures::FaceMeasures of it, or of the file
    /// model seen through the view), for the small-face rule; null: each face is integrated
    /// for the rule.
    const measures::FaceMeasures* measures = nullptr;
};

/// The negative metrics of one solid with every counted item. Items are in a deterministic
/// order (by entity id, then rule).
struct NegativeMetricsResult {
    std::vector<NegativeItem> small_edges;  ///< length <= size/5 (value: the length)
    std::vector<NegativeItem> small_faces;  ///< 4A/P <= size/5 (value: 4A/P)
    std::vector<NegativeItem> close_loops;  ///< boundary pairs within size/5 (value: distance)
    std::vector<NegativeItem> bad_angles;   ///< vertex / dihedral angles (value: degrees)
    /// Distinct entities the kernel validator flags. These name entities of the FILE model
    /// (the definitions as the file states them; a derived view can hide or add problems),
    /// kind = the validator rule, value = its measured deviation.
    std::vector<NegativeItem> bad_definitions;
    std::vector<NegativeItem> blend_groups;  ///< the group's faces (value: face count)
    /// value: the small vertex angle; message: the tangential edge's dihedral angle.
    std::vector<NegativeItem> tangential_intersections;
    /// Faces whose area could not be measured (so the small-face rule could not run on them).
    std::vector<NegativeItem> unmeasured;

    std::size_t small_items() const {
        return small_edges.size() + small_faces.size() + close_loops.size();
    }
    NegativeMetrics counts() const;
};

/// All negative metrics of `solid` of the analysed view `model` (the file model or its
/// maximal view, as `provenance` says). `file_diagnostics` are the validator's findings on
/// the whole file model (check()); those naming entities of `file_solid` are counted.
/// Angles are measured with each face facing the way its loops say (measures::FaceSides of
/// `model`, built for the call), or as `sides` (of `model`) says: one FaceSides shared by
/// every metric of a model measures each face's side once.
NegativeMetricsResult compute_negative_metrics(
    const topology::Model& model, topology::SolidId solid, const Provenance& provenance,
    topology::SolidId file_solid, const std::vector<topology::Diagnostic>& file_diagnostics,
    const NegativeOptions& options);
NegativeMetricsResult compute_negative_metrics(
    const topology::Model& model, topology::SolidId solid, const Provenance& provenance,
    topology::SolidId file_solid, const std::vector<topology::Diagnostic>& file_diagnostics,
    const NegativeOptions& options, const measures::FaceSides& sides);

}  // namespace brepscope::analysis
