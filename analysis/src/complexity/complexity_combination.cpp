#include "complexity_combination.hpp"

#include <cmath>

namespace brepscope::analysis {

namespace {
// Algorithm 3's thresholds and weights.
constexpr double kCartesianStep1 = 0.4, kCartesianWeight1 = 0.1;
constexpr double kCartesianStep2 = 0.5, kCartesianWeight2 = 0.2;
constexpr double kCartesianStep3 = 0.6, kCartesianWeight3 = 0.6;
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
