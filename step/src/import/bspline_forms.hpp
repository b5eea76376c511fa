#pragma once

// The B-spline forms of ISO 10303-42 (4.3.4-4.3.8) that curves and surfaces share: which
// form an entity is written in, and the knots of the forms whose knot vector is implied.

#include <cstddef>
#include <string_view>
#include <vector>

#include "brepscope/step/entity.hpp"

namespace brepscope::step::import_detail {

/// "KNOTS", "BEZIER", "UNIFORM" or "QUASI_UNIFORM", by which of the four type names `e`
/// is (or has as a partial); empty when none.
std::string_view bspline_form(const Entity& e, std::string_view simple_knots,
                              std::string_view bezier, std::string_view uniform,
                              std::string_view quasi);

/// Knots of the B-spline forms whose knot vector is implied (ISO 10303-42 4.3.6-4.3.8).
std::vector<double> implied_knots(std::string_view form, int degree, std::size_t poles);

}  // namespace brepscope::step::import_detail
