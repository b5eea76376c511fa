#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/kernel/topology/ids.hpp"
#include "brepscope/kernel/types.hpp"

namespace brepscope::analysis {

/// One counted occurrence of a negative metric (a small edge, a 5-degree corner, a blend
/// group, ...), with what the analyst needs to find it in their CAD system: the kernel
/// entities involved (ids of the analysed topology view, except where the metric says
/// otherwise), their source STEP #ids, the measured value that made it count, and a point.
struct NegativeItem {
    /// Entities involved, in the order the metric names them (e.g. the face, then its vertex).
    std::vector<topology::EntityRef> entities;
    /// Distinct source STEP #ids of those entities (through the view's origins), ascending.
    std::vector<std::int64_t> step_ids;
    /// Which rule counted it, where a metric has several ("vertex_angle", "dihedral_angle",
    /// a validator rule name); empty otherwise.
    std::string kind;
    /// The measured value: a length, a hydraulic radius, a distance, an angle in degrees, a
    /// group size; nullopt where the rule measures nothing.
    std::optional<double> value;
    /// A point of the item in model coordinates (nullopt when it has no location, e.g. a
    /// surface definition).
    std::optional<Point3> at;
    /// A readable explanation (validator diagnostics carry theirs).
    std::string message;
};

}  // namespace brepscope::analysis
