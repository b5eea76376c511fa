#pragma once

#include <cstddef>

namespace brepscope::native {

/// Asks the operating system to back fresh memory that is about to be written with pages at
/// once: one call instead of a page fault per 4 KB page, which for a big model's arenas or a
/// file's bytes costs more than decoding them. The whole 2 MB pages inside the block are
/// asked for as transparent huge pages (one fault and one clear per 2 MB). A hint: where
/// the calls are unknown (before Linux 5.14, other systems) or refused, nothing happens and
/// the faults come as usual. Blocks under 64 KB are left alone.
void prefault_for_writing(const void* data, std::size_t bytes);

}  // namespace brepscope::native
