#pragma once

#include <vector>

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// The faces of a solid (every shell), increasing ids.
std::vector<topology::FaceId> solid_faces(const topology::Model& model, topology::SolidId solid);
/// Every distinct edge of a solid's faces, seams and degenerate edges included, increasing
/// ids.
std::vector<topology::EdgeId> all_solid_edges(const topology::Model& model,
                                              topology::SolidId solid);
/// The model edges of a solid's faces (seams and degenerate edges excluded), increasing ids.
std::vector<topology::EdgeId> solid_model_edges(const topology::Model& model,
                                                topology::SolidId solid);

}  // namespace brepscope::analysis
