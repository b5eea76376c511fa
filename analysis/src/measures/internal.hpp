#pragma once

// Internal helpers shared by the measures sources.

#include <limits>

#include "brepscope/analysis/measures/face_domain.hpp"

namespace brepscope::analysis::measures {

inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

}  // namespace brepscope::analysis::measures
