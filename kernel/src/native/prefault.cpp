#include "brepscope/kernel/native/prefault.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace brepscope::native {

void prefault_for_writing(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    constexpr std::uintptr_t kPage = 4096, kHugePage = std::uintptr_t{2} << 20;
    if (bytes < 16 * kPage) {
        return;
    }
    const auto up = [](std::uintptr_t x, std::uintptr_t page) {
        return (x + page - 1) & ~(page - 1);
    };
    const auto down = [](std::uintptr_t x, std::uintptr_t page) { return x & ~(page - 1); };
    // Only whole pages inside the block: the pages at its ends may belong to others.
    const auto at = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t begin = up(at, kPage), end = down(at + bytes, kPage);
    if (end <= begin) {
        return;
    }
#if defined(MADV_HUGEPAGE)
    // Where the block spans whole 2 MB pages, ask for them: one fault and one clear per
    // 2 MB instead of 512 (first touches are most of a big load on a virtual machine).
    const std::uintptr_t huge_begin = up(begin, kHugePage), huge_end = down(end, kHugePage);
    if (huge_end > huge_begin) {
        ::madvise(reinterpret_cast<void*>(huge_begin), huge_end - huge_begin, MADV_HUGEPAGE);
    }
#endif
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
    (void)data;
    (void)bytes;
#endif
}

}  // namespace brepscope::native
