#pragma once

// Geometric measures on trimmed faces: (u, v) domains, tessellation, mass properties,
// lengths, angles, distances, bounding boxes, mesh export.
#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/analysis/measures/distances.hpp"
#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/measures/lengths.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/measures/mesh_io.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"
