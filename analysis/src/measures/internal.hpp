#pragma once

// Internal helpers shared by the measures sources.

#include <limits>

#include "brepscope/analysis/measures/face_domain.hpp"

namespace brepscope::analysis::measures {

inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

// Segments of a degenerate edge, or of a jump along a singular line (the (u, v) image of a
// pole): enough that the triangles fanning into the pole are not slivers in (u, v).
inline constexpr int kDegenerateEdgeSegments = 16;

inline bool same_uv(const Point2& a, const Point2& b, const Tolerance& tol) {
    return tol.same_parameter(a.x(), b.x()) && tol.same_parameter(a.y(), b.y());
}

}  // namespace brepscope::analysis::measures
