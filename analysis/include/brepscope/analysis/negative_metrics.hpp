#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/provenance.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/ids.hpp"
#include "brepscope/kernel/topology/model.hpp"
#include "brepscope/kernel/types.hpp"

namespace brepscope::analysis {

/// One counted occurrence of a negative metric (a small edge, a 5-degree corner, a blend
/// group, ...), with what the analyst needs to find it in their CAD system: the kernel
/// entities involved (ids of the analysed topology view, except where the metric says
/// otherwise), their source STEP #ids, the measured value that made it count, and a point.
struct NegativeItem {
    /// Entities involved, in the order the metric names them (e.g. the face, then its vertex).
    std::vector<topology::EntityRef> entities;
    /// Distinct source STEP #ids of those entities (through the view's origins), ascending.
    std::vector<std::int64_t> step_ids;
    /// Which rule counted it, where a metric has several ("vertex_angle", "dihedral_angle",
    /// a validator rule name); empty otherwise.
    std::string kind;
    /// The measured value: a length, a hydraulic radius, a distance, an angle in degrees, a
    /// group size; nullopt where the rule measures nothing.
    std::optional<double> value;
    /// A point of the item in model coordinates (nullopt when it has no location, e.g. a
    /// surface definition).
    std::optional<Point3> at;
    /// A readable explanation (validator diagnostics carry theirs).
    std::string message;
};

/// The five negative metrics of Table 3 (Section 3.2), as counts.
struct NegativeMetrics {
    std::size_t small_items = 0;  ///< N1 = small edges + small faces + close loops
    std::size_t bad_angles = 0;
    std::size_t bad_definitions = 0;
    std::size_t blend_groups = 0;
    std::size_t tangential_intersections = 0;

    std::size_t sum() const {
        return small_items + bad_angles + bad_definitions + blend_groups + tangential_intersections;
    }
};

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

/// The validator run the bad-definitions metric uses: check() with the inverted-shell rule
/// fed by the measured enclosed volume; in the second form both that volume and the
/// zero-area rule's face areas come from `measures` (of `file`), so no face is integrated
/// again for the validator.
std::vector<topology::Diagnostic> validate_for_complexity(const topology::Model& file,
                                                          const Tolerance& tol);
std::vector<topology::Diagnostic> validate_for_complexity(const topology::Model& file,
                                                          const Tolerance& tol,
                                                          const measures::FaceMeasures& measures);

}  // namespace brepscope::analysis
