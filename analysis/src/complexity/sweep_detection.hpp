#pragma once

#include <cstddef>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

// Sweep detection, the complexity paper's Section 3.1.2 (Algorithms 1 and 2) on the auto
// sweep detection of White and Tautges, with the choices the papers leave open made explicit below.
// Everything runs on the faces of one solid of the model it is given (a topology view).

/// Sweep detection's value for a sweepable part (Algorithm 1 step 3).
inline constexpr double kSweepableValue = 1.0;
/// For a primitive shape (Algorithm 1 step 6).
inline constexpr double kPrimitiveValue = 0.95;
/// The partial value ζ(V) is clamped to this: Table 2's largest
/// partial value is 0.8, below primitives and sweepable parts, while Eq. (5) with Mb = 4
/// can exceed 1.
inline constexpr double kPartialSweepCap = 0.8;
/// Algorithm 2 step 4, literally: an unstructured face with more than this many holes is
/// forced to the rectangle primitive.
inline constexpr std::size_t kRectanglePrimitiveMinHoles = 1;
/// Mh's lower bound (Section 3.1.2): holes still indicate some sweep direction.
inline constexpr double kHoleModifierFloor = 0.01;
/// Mc applies above this many chains.
inline constexpr std::size_t kManyChains = 10;
/// Mb compares the chains' box and the volume's box per axis: equal when both ends agree
/// within this fraction of the volume's extent along that axis
/// (docs/complexity.md#partial-sweep).
inline constexpr double kBoxAxisRelativeTolerance = 1e-3;

/// Algorithms 1 and 2 on the faces of `solid` (all its shells) in `model`, each face facing
/// as `sides` says (vertex types, edge types, the sweep direction, holes); the first
/// overload: as its loops say (measures::FaceSides of the model). The partial sweep's face
/// areas and boxes come from `measures` (of `model`) when given, else are measured here.
SweepResult detect_sweep(const topology::Model& model, topology::SolidId solid,
                         const Tolerance& tol);
SweepResult detect_sweep(const topology::Model& model, topology::SolidId solid,
                         const Tolerance& tol, const measures::FaceSides& sides,
                         const measures::FaceMeasures* measures = nullptr);

}  // namespace brepscope::analysis
