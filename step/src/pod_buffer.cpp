#include "brepscope/step/detail/pod_buffer.hpp"

#include <sys/mman.h>

#include <cstring>

#include <cstdlib>

namespace brepscope::step::detail {

namespace {
// Below this glibc's malloc serves (and reuses) blocks itself; above its largest mmap
// threshold (32 MB) it would map fresh 4 KB pages anyway, so we map huge-page-backed blocks.
constexpr std::size_t kMapFrom = std::size_t{32} << 20;
constexpr std::size_t kHugePage = std::size_t{2} << 20;
std::size_t round_up(std::size_t n) {
    return (n + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

void* pod_reallocate(void* old, std::size_t old_bytes, std::size_t keep_bytes,
                     std::size_t new_bytes, bool& mapped) {
    if (!mapped && new_bytes < kMapFrom) {
        void* p = std::realloc(old, new_bytes);
        if (p == nullptr)
            throw std::bad_alloc();
        return p;
    }
    const std::size_t bytes = round_up(new_bytes);
    void* p;
    if (mapped) {
        p = ::mremap(old, round_up(old_bytes), bytes, MREMAP_MAYMOVE);
        if (p == MAP_FAILED)
            throw std::bad_alloc();
    } else {
        p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED)
            throw std::bad_alloc();
        if (keep_bytes != 0)
            std::memcpy(p, old, keep_bytes);
        std::free(old);
        mapped = true;
    }
    ::madvise(p, bytes, MADV_HUGEPAGE);  // a hint; harmless where THP is off
    return p;
}

void pod_free(void* p, std::size_t bytes, bool mapped) noexcept {
    if (mapped)
        ::munmap(p, round_up(bytes));
    else
        std::free(p);
}

}  // namespace brepscope::step::detail
