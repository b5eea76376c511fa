#pragma once

#include <array>
#include <cstddef>

namespace brepscope::analysis {

/// The three base metrics of the complexity paper (Section 3.1), each in [0, 1].
struct BaseMetrics {
    double inverse_topology_count = 0.0;  ///< B1, Eq. (3)-(4)
    double sweep_detection = 0.0;         ///< B2, Algorithms 1-2
    double cartesian_edges = 0.0;         ///< B3, Section 3.1.3
    /// Sweep detection found the part sweepable (B2 = 1), which forces C = 1 (Section 2.2).
    /// Kept as a flag, not read off B2 with ==, because it is a decision, not a measure.
    bool sweepable = false;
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

/// Base metric weights (Section 3.1.4): w1 for the inverse topology count, w2 for sweep
/// detection; w3 follows Algorithm 3.
inline constexpr double kInverseTopologyWeight = 0.1;
inline constexpr double kSweepDetectionWeight = 0.5;

/// Algorithm 3: the "stepping" weight of the Cartesian-edges metric, 0 below 0.4, 0.1 in
/// [0.4, 0.5), 0.2 in [0.5, 0.6), 0.6 from 0.6 up.
double cartesian_edges_weight(double cartesian_edges);

struct Complexity {
    double c;        ///< in [0, 1]: 1 trivial, towards 0 very hard
    double log10_c;  ///< the axis of the paper's Figure 9
    double weighted_base;
    std::size_t negative_sum;
};

/// Eq. (1) read as a ratio (the text's 0 <= C <= 1 and its worked example):
/// C = Σ w_i B_i / (1 + Σ N_j)², and C = 1 when the part is sweepable.
Complexity combine(const BaseMetrics& base, const NegativeMetrics& negative);

}  // namespace brepscope::analysis
