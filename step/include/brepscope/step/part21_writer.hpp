#pragma once

#include <string>

#include "brepscope/step/entity_table.hpp"
#include "brepscope/step/header.hpp"

namespace brepscope::step {

/// A real in Part 21 form, shortest text that reads back to the same double: `1.`, `-2.5E-3`.
std::string format_real(double v);

/// Appends one value in Part 21 form (references as `#id`).
void write_value(const Value& v, std::string& out);

/// Appends `#12=CARTESIAN_POINT('',(0.,0.,1.));` (or the complex form) and a newline. A
/// malformed entity is written with the parameters that were kept: none.
void write_entity(const Entity& e, std::string& out);

/// The whole exchange structure in canonical form: one entity per line, in table order,
/// strings re-encoded with only printable ASCII. Deterministic: reading it back and writing
/// again gives the same bytes.
std::string write_part21(const Header& header, const EntityTable& entities);

}  // namespace brepscope::step
