#pragma once

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis::measures {

/// Arc length of an edge over its range (the kernel's length(): closed form for lines and
/// circles, adaptive Gauss–Legendre otherwise); 0 for a degenerate edge.
double edge_length(const topology::Model& model, topology::EdgeId edge);

/// Whether seams count in a perimeter. The complexity paper's P ("total boundary length",
/// hydraulic radius 4A/P) is measured on ACIS faces, which have no seams: excluded by default.
enum class Seams { exclude, include };

/// Sum of the lengths of a loop's half-edges (a seam used twice counts twice when included).
double loop_perimeter(const topology::Model& model, topology::LoopId loop,
                      Seams seams = Seams::exclude);
/// Sum over the face's loops.
double face_perimeter(const topology::Model& model, topology::FaceId face,
                      Seams seams = Seams::exclude);

}  // namespace brepscope::analysis::measures
