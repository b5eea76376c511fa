#pragma once

#include <cstddef>

namespace brepscope::native {

/// Asks the operating system to back fresh memory that is about to be written with pages at
/// once: one call instead of a page fault per 4 KB page, which for a big model's arenas or a
/// file's bytes costs more than decoding them. A hint: where the call is unknown (before
/// Linux 5.14, other systems) or refused, nothing happens and the faults come as usual.
/// Blocks under 64 KB are left alone.
void prefault_for_writing(const void* data, std::size_t bytes);

}  // namespace brepscope::native
