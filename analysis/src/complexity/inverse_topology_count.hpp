#pragma once

#include <cstddef>

namespace brepscope::analysis {

/// Eq. (4), with the paper's cap made explicit: I = (6/F + 12/E) / 2, and I = 1 when
/// 6/F + 12/E > 2 or E = 0 (or F = 0: nothing to mesh is trivial to mesh).
double inverse_topology_count(std::size_t faces, std::size_t edges);

}  // namespace brepscope::analysis
