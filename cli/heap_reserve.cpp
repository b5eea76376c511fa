#include "heap_reserve.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

#include "brepscope/kernel/native/prefault.hpp"

namespace brepscope::cli {

namespace {

// Heap a command takes per byte of its input files, about: `analyze` of nist_ctc_02 (3.4 MB
// of STEP) peaks near 2 bytes of heap per byte of file; a native file is denser.
constexpr std::uintmax_t kHeapPerInputByte = 2;
// Inputs smaller than this are served by page faults as they come: the reserve would cost
// more than it saves.
constexpr std::uintmax_t kMinReserve = std::uintmax_t{1} << 20;
constexpr std::uintmax_t kMaxReserve = std::uintmax_t{1} << 30;
// Blocks up to this size come from the heap and stay there when freed (glibc otherwise maps
// big ones afresh, and faults them in again, on every allocation, and gives back the top of
// the heap as soon as it is free).
constexpr int kKeptBlock = 1 << 30;

}  // namespace

void reserve_heap(std::span<const std::string_view> args) {
#if defined(__GLIBC__)
    std::uintmax_t input = 0;
    for (const std::string_view a : args) {
        std::error_code ec;
        const std::filesystem::path p{std::string(a)};
        if (std::filesystem::is_regular_file(p, ec)) {
            const std::uintmax_t size = std::filesystem::file_size(p, ec);
            if (!ec) {
                input += size;
            }
        }
    }
    // One arena for every thread: the worker threads reuse what the others freed (with an
    // arena each, memory kept in one is no use to the rest: 30 % more at the peak for a
    // two-thread analysis). Their small blocks come from per-thread caches without the lock.
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_MMAP_THRESHOLD, kKeptBlock);
    mallopt(M_TRIM_THRESHOLD, kKeptBlock);
    std::uintmax_t reserve = std::min(input * kHeapPerInputByte, kMaxReserve);
    // Never more than a quarter of the memory the system has free: backing pages that are not
    // there would only push the command out of memory sooner.
    const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) {
        reserve = std::min(
            reserve, static_cast<std::uintmax_t>(pages) * static_cast<std::uintmax_t>(page) / 4);
    }
    if (reserve < kMinReserve) {
        return;
    }
    if (void* block = std::malloc(static_cast<std::size_t>(reserve))) {
        native::prefault_for_writing(block, static_cast<std::size_t>(reserve));
        std::free(block);
    }
#else
    (void)args;
#endif
}

}  // namespace brepscope::cli
