#pragma once

#include <vector>

#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// Bad CAD definitions of one solid: one item per distinct flagged entity of the solid
/// (several findings on one entity are one item, their messages joined).
std::vector<NegativeItem> bad_definition_items(
    const topology::Model& file, topology::SolidId solid,
    const std::vector<topology::Diagnostic>& diagnostics);

}  // namespace brepscope::analysis
