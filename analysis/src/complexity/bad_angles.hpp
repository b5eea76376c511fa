#pragma once

#include <span>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/analysis/provenance.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

#include "tangential_intersections.hpp"

namespace brepscope::analysis {

/// Bad angles (Section 3.2.2): vertex and dihedral angles below / above these (degrees).
inline constexpr double kSmallAngleDegrees = 20.0;
inline constexpr double kLargeAngleDegrees = 340.0;

/// Section 3.2.2 on one solid's faces and model edges: the vertex angles per (face, vertex
/// use), then the dihedral angles per edge, each face facing as `sides` says. The small
/// vertex angles among them are appended to `small_angles`, where the tangential
/// intersections (Section 3.2.5) start.
std::vector<NegativeItem> bad_angles(const topology::Model& model,
                                     std::span<const topology::FaceId> faces,
                                     std::span<const topology::EdgeId> edges,
                                     const Provenance& provenance, const Tolerance& tol,
                                     const measures::FaceSides& sides,
                                     std::vector<SmallVertexAngle>& small_angles);

}  // namespace brepscope::analysis
