#pragma once

// Units as a representation context declares them (ISO 10303-41): what a unit measures
// and its size in SI units.

#include <cstdint>
#include <string>

namespace brepscope::step::import_detail {

enum class UnitKind : std::uint8_t { none, length, angle, solid_angle, other };

struct Unit {
    UnitKind kind = UnitKind::none;
    double factor = 1.0;  // metres or radians per unit
    std::string name;
};

}  // namespace brepscope::step::import_detail
