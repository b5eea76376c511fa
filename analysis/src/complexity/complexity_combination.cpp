#include "brepscope/analysis/complexity_combination.hpp"

#include <cmath>

namespace brepscope::analysis {

namespace {
// Algorithm 3's thresholds and weights.
constexpr double kCartesianStep1 = 0.4, kCartesianWeight1 = 0.1;
constexpr double kCartesianStep2 = 0.5, kCartesianWeight2 = 0.2;
constexpr double kCartesianStep3 = 0.6, kCartesianWeight3 = 0.6;
// Eq. (4): a part with no more topology than a box (6 faces, 12 edges) scores 1.
constexpr double kBoxFaces = 6.0, kBoxEdges = 12.0;
}  // namespace

double cartesian_edges_weight(double ce) {
    if (ce >= kCartesianStep3)
        return kCartesianWeight3;
    if (ce >= kCartesianStep2)
        return kCartesianWeight2;
    if (ce >= kCartesianStep1)
        return kCartesianWeight1;
    return 0.0;
}

double inverse_topology_count(std::size_t faces, std::size_t edges) {
    if (faces == 0 || edges == 0) {
        return 1.0;
    }
    const double sum =
        kBoxFaces / static_cast<double>(faces) + kBoxEdges / static_cast<double>(edges);
    return sum > 2.0 ? 1.0 : sum / 2.0;
}

Complexity combine(const BaseMetrics& b, const NegativeMetrics& n) {
    const double weighted = kInverseTopologyWeight * b.inverse_topology_count +
                            kSweepDetectionWeight * b.sweep_detection +
                            cartesian_edges_weight(b.cartesian_edges) * b.cartesian_edges;
    const std::size_t nsum = n.sum();
    const double denom = 1.0 + static_cast<double>(nsum);
    const double c = b.sweepable ? 1.0 : weighted / (denom * denom);
    return {c, std::log10(c), weighted, nsum};
}

}  // namespace brepscope::analysis
