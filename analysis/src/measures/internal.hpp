#pragma once

// Internal helpers shared by the measures sources.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/kernel/gauss_legendre.hpp"

namespace brepscope::analysis::measures {

inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

namespace detail {

/// The kernel's Gauss–Legendre rules (on [0, 1], weights summing to 1).
using GaussRule = GaussLegendre;
using brepscope::gauss_legendre;

}  // namespace detail
}  // namespace brepscope::analysis::measures
