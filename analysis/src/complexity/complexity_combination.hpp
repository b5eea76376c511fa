#pragma once

#include "brepscope/analysis/complexity_report.hpp"

namespace brepscope::analysis {

/// Algorithm 3: the "stepping" weight of the Cartesian-edges metric, 0 below 0.4, 0.1 in
/// [0.4, 0.5), 0.2 in [0.5, 0.6), 0.6 from 0.6 up.
double cartesian_edges_weight(double cartesian_edges);

/// Eq. (1) read as a ratio (the text's 0 <= C <= 1 and its worked example):
/// C = Σ w_i B_i / (1 + Σ N_j)², and C = 1 when the part is sweepable.
Complexity combine(const BaseMetrics& base, const NegativeMetrics& negative);

}  // namespace brepscope::analysis
