#include "inverse_topology_count.hpp"

namespace brepscope::analysis {

namespace {
// Eq. (4): a part with no more topology than a box (6 faces, 12 edges) scores 1.
constexpr double kBoxFaces = 6.0, kBoxEdges = 12.0;
}  // namespace

double inverse_topology_count(std::size_t faces, std::size_t edges) {
    if (faces == 0 || edges == 0) {
        return 1.0;
    }
    const double sum =
        kBoxFaces / static_cast<double>(faces) + kBoxEdges / static_cast<double>(edges);
    return sum > 2.0 ? 1.0 : sum / 2.0;
}

}  // namespace brepscope::analysis
