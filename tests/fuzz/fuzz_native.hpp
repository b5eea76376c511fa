#pragma once
// The native file loader under fuzzing: any bytes go to step::read_native, as they are and
// with their checksums recomputed (so that mutations reach the section decoders behind
// them). A finding is a crash, a sanitizer report, a hang, an exception out of the reader,
// or a loaded model that breaks what the loader promises: structurally sound (the structural
// rules, run without check_structure's screen, find nothing but vertex gaps), written and read
// back to the same bytes and the same arenas, and
// checked by the full validator without an escaping exception.

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace brepscope::fuzz {

struct NativeCounts {
    std::uint64_t runs = 0;
    std::uint64_t loaded = 0;            ///< inputs (as given or resealed) that loaded a model
    std::uint64_t validator_errors = 0;  ///< loaded models on which the validator threw
};

/// Native files of the small fixtures under `fixture_dir` (the STEP files), the seeds.
std::vector<std::string> native_seeds(const std::string& fixture_dir);

/// Runs one input; aborts (after printing why) on a finding. `validate`: also run the full
/// validator on what loads (its geometric rules dominate the time of an input).
void run_native(std::string_view bytes, NativeCounts& counts, bool validate = true);

/// A seed edited as a fuzzer would, with structure: bytes flipped, ids, counts and reals
/// replaced by hostile values, truncated or repeated pieces; resealed most of the time.
std::string mutate_native(const std::vector<std::string>& seeds, std::mt19937_64& rng);

}  // namespace brepscope::fuzz
