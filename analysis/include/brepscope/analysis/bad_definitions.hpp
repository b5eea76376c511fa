#pragma once

#include <vector>

#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/negative_item.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// The validator run the bad-definitions metric uses: check() with the inverted-shell rule
/// fed by the measured enclosed volume; in the second form both that volume and the
/// zero-area rule's face areas come from `measures` (of `file`), so no face is integrated
/// again for the validator.
std::vector<topology::Diagnostic> validate_for_complexity(const topology::Model& file,
                                                          const Tolerance& tol);
std::vector<topology::Diagnostic> validate_for_complexity(const topology::Model& file,
                                                          const Tolerance& tol,
                                                          const measures::FaceMeasures& measures);

/// Bad CAD definitions of one solid: one item per distinct flagged entity of the solid
/// (several findings on one entity are one item, their messages joined).
std::vector<NegativeItem> bad_definition_items(
    const topology::Model& file, topology::SolidId solid,
    const std::vector<topology::Diagnostic>& diagnostics);

}  // namespace brepscope::analysis
