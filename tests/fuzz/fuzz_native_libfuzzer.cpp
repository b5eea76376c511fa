// libFuzzer entry point of the native file loader: the input is the file (seed the corpus
// with `fuzz_native_run --write-seeds DIR`). The full validator runs on one input in eight
// (chosen by the input's bytes, so a replay does the same): under the sanitizers its
// geometric rules take 10-100 times the load, and the loader is what this target is for.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_native.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static brepscope::fuzz::NativeCounts counts;
    std::uint32_t h = 2166136261u;  // FNV-1a
    for (std::size_t i = 0; i < size; ++i) {
        h = (h ^ data[i]) * 16777619u;
    }
    brepscope::fuzz::run_native({reinterpret_cast<const char*>(data), size}, counts, (h & 7u) == 0);
    return 0;
}
