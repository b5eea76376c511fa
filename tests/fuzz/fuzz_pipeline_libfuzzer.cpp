// libFuzzer entry point: the fuzzer's bytes choose a fixture and the edits made to its
// entity graph; the pipeline runs on the result.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_pipeline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::vector<brepscope::fuzz::EntityGraph> bases =
        brepscope::fuzz::load_bases(BREPSCOPE_FIXTURE_DIR);
    static brepscope::fuzz::PipelineCounts counts;
    brepscope::fuzz::run_pipeline(brepscope::fuzz::mutate(bases, {data, size}), counts);
    return 0;
}
