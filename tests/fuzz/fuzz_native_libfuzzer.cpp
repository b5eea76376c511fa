// libFuzzer entry point of the native file loader: the input is the file (seed the corpus
// with `fuzz_native_run --write-seeds DIR`).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_native.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static brepscope::fuzz::NativeCounts counts;
    brepscope::fuzz::run_native({reinterpret_cast<const char*>(data), size}, counts);
    return 0;
}
