// What an ImportResult and its Assembly answer about themselves: placements, errors, lines.

#include <algorithm>

#include "brepscope/step/import.hpp"
#include "importer.hpp"

namespace brepscope::step {

using import_detail::saturating_add;

std::uint64_t Assembly::placements_of(EntityId brep) const {
    std::uint64_t n = 0;
    for (const AssemblyNode& node : nodes)
        for (EntityId b : node.breps)
            if (b == brep)
                n = saturating_add(n, node.instances);
    return n;
}

bool Assembly::shares_nodes() const {
    return std::any_of(nodes.begin(), nodes.end(),
                       [](const AssemblyNode& n) { return n.instances > 1; });
}

std::uint64_t ImportResult::placements_total() const {
    std::uint64_t n = 0;
    for (const ImportedSolid& s : solids)
        n = saturating_add(n, s.placements);
    for (const ImportedShell& s : free_shells)
        n = saturating_add(n, s.placements);
    return n;
}

std::size_t ImportResult::error_count() const {
    return static_cast<std::size_t>(
        std::count_if(diagnostics.begin(), diagnostics.end(),
                      [](const ImportDiagnostic& d) { return d.severity == Severity::error; }));
}

std::uint64_t ImportResult::line_of(EntityId id) const {
    const auto it = std::lower_bound(entity_lines.begin(), entity_lines.end(),
                                     std::pair<EntityId, std::uint64_t>{id, 0});
    return it != entity_lines.end() && it->first == id ? it->second : 0;
}

}  // namespace brepscope::step
