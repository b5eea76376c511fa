#pragma once
// Structure-aware mutation of STEP files for fuzzing past the parser: a valid part's entity
// graph (its types and arities kept) with hostile values and references chosen by the
// fuzzer's bytes, so that most mutants parse and import and reach the kernel, the validator,
// the measures and the analyses.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brepscope::fuzz {

/// One DATA-section instance, `#id=REST;`, with REST split into tokens.
struct Instance {
    std::uint64_t id = 0;
    std::vector<std::string> tokens;  ///< type names, numbers, #refs, enums, strings, ( , ) $ *
};

/// A STEP file as header text and instances (the parts that are mutated).
struct EntityGraph {
    std::string header;  ///< everything up to and including `DATA;`
    std::vector<Instance> instances;
};

/// Splits a Part 21 file written one instance per line (the fixtures are); lines it cannot
/// split are kept as one opaque token.
EntityGraph parse_graph(std::string_view text);
std::string write_graph(const EntityGraph& g);

/// Applies the mutations `bytes` encode, a few bytes each: the first picks the base graph
/// out of `bases`, then each group one edit (a number made hostile, a reference moved to
/// another or a missing entity, a boolean or enumeration flipped, a list item dropped or
/// repeated, an instance removed, or one duplicated under a new id and referenced).
std::string mutate(std::span<const EntityGraph> bases, std::span<const std::uint8_t> bytes);

}  // namespace brepscope::fuzz
