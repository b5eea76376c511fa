#pragma once
// The whole pipeline on one (mutated) file: import, then on what imports the validator, the
// face measures and both analyses, with the checks that make a wrong answer a finding: no
// exception out of the import, and no complete measure or complexity that is not finite.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "entity_graph_mutator.hpp"

namespace brepscope::fuzz {

struct PipelineCounts {
    std::uint64_t runs = 0;
    std::uint64_t with_brep = 0;        ///< imported a placed solid or shell
    std::uint64_t analysis_errors = 0;  ///< an analysis refused the model with an exception
};

/// Small fixtures whose entity graphs the mutator starts from.
std::vector<EntityGraph> load_bases(const std::filesystem::path& fixture_dir);

/// Runs the pipeline on `text`; aborts (a finding) when a check fails.
void run_pipeline(std::string_view text, PipelineCounts& counts);

}  // namespace brepscope::fuzz
