#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "heap_reserve.hpp"

namespace {

[[maybe_unused]] std::filesystem::path file_of(std::size_t bytes, const char* name) {
    const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
    std::ofstream out(p, std::ios::binary);
    const std::string block(4096, 'x');
    for (std::size_t n = 0; n < bytes; n += block.size()) {
        out.write(block.data(), static_cast<std::streamsize>(std::min(block.size(), bytes - n)));
    }
    return p;
}

}  // namespace

TEST_CASE("a command's heap is reserved for its input and kept for its blocks") {
#if defined(__SANITIZE_ADDRESS__)
    WARN("AddressSanitizer replaces the allocator: glibc's heap is not the one in use");
#elif defined(__GLIBC__)
    constexpr std::size_t kInput = 3u << 20;
    const std::filesystem::path small = file_of(10000, "brepscope_heap_small.bin");
    const std::filesystem::path big = file_of(kInput, "brepscope_heap_big.bin");
    const std::string small_arg = small.string(), big_arg = big.string();
    {
        // A small input: no reserve.
        const struct mallinfo2 before = mallinfo2();
        const std::vector<std::string_view> args{small_arg, "--json"};
        brepscope::cli::reserve_heap(args);
        const struct mallinfo2 after = mallinfo2();
        CHECK(after.arena < before.arena + (1u << 20));
    }
    const struct mallinfo2 before = mallinfo2();
    const std::vector<std::string_view> args{big_arg, "--json", "no-such-file"};
    brepscope::cli::reserve_heap(args);
    const struct mallinfo2 after = mallinfo2();
    // Two bytes of heap per byte of input, backed and free for the command's blocks.
    CHECK(after.arena >= before.arena + 2 * kInput - (64u << 10));
    CHECK(after.fordblks >= 2 * kInput - (64u << 10));
    // A block of megabytes now comes from that heap, not from a fresh mapping.
    void* block = std::malloc(4u << 20);
    REQUIRE(block);
    const struct mallinfo2 holding = mallinfo2();
    CHECK(holding.hblkhd == after.hblkhd);
    CHECK(holding.arena == after.arena);
    std::free(block);
    // Freed, it stays.
    CHECK(mallinfo2().arena == after.arena);
    std::filesystem::remove(small);
    std::filesystem::remove(big);
#else
    WARN("not glibc: reserve_heap does nothing here");
#endif
}
