#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "brepscope/step/diagnostic.hpp"
#include "brepscope/step/entity_table.hpp"

namespace brepscope::step {

/// Entities that reach themselves: path[0] refers to path[1], ..., the last to path[0].
struct ReferenceCycle {
    std::vector<EntityIndex> path;
};

/// Cycles reachable from `roots` (depth-first, iterative: no recursion however deep the
/// graph), at most `max_cycles` of them, in a deterministic order. Reading does not check
/// cycles: only the stages to which one matters (e.g. resolving a geometry tree) should ask.
std::vector<ReferenceCycle> find_reference_cycles(const EntityTable& table,
                                                  std::span<const EntityIndex> roots,
                                                  std::size_t max_cycles = 100);
/// Cycles anywhere in the table.
std::vector<ReferenceCycle> find_reference_cycles(const EntityTable& table,
                                                  std::size_t max_cycles = 100);

/// A reference_cycle diagnostic: `#5 A -> #7 B -> #5 A`, located at the first entity.
Diagnostic to_diagnostic(const ReferenceCycle& cycle, const EntityTable& table,
                         std::string_view file_name = {});

}  // namespace brepscope::step
