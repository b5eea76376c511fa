#pragma once

#include <span>
#include <vector>

namespace brepscope::analysis {

/// Ranks 1..n with ties given their average rank (fractional ranking).
std::vector<double> fractional_ranks(std::span<const double> values);

/// Spearman's rank correlation: Pearson's correlation of the fractional ranks. Used to say
/// how well the complexity metric orders parts by their time to mesh. NaN when either side
/// is constant or the sizes differ.
double spearman(std::span<const double> x, std::span<const double> y);

}  // namespace brepscope::analysis
