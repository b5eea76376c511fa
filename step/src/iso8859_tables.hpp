#pragma once

#include <cstdint>

namespace brepscope::step::detail {

/// Code points of bytes 0xA0..0xFF in ISO 8859-2 .. -9 (part 1 is the identity); 0 where a
/// part leaves a byte undefined.
extern const std::uint16_t kIso8859High[8][96];

}  // namespace brepscope::step::detail
