#include "brepscope/step/reference_cycles.hpp"

#include <cstdint>
#include <numeric>

#include "table_access.hpp"

namespace brepscope::step {

namespace {

enum class Color : std::uint8_t { white, grey, black };

}  // namespace

std::vector<ReferenceCycle> find_reference_cycles(const EntityTable& table,
                                                  std::span<const EntityIndex> roots,
                                                  std::size_t max_cycles) {
    const detail::TableStorage& st = detail::TableAccess::storage(table);
    const std::size_t n = st.entities.size();
    std::vector<Color> color(n, Color::white);
    std::vector<ReferenceCycle> cycles;
    struct Frame {
        EntityIndex entity;
        std::uint64_t cursor;  // next tape word to look at
        std::uint64_t end;
    };
    std::vector<Frame> stack;
    auto range_end = [&](EntityIndex i) {
        return i + 1 < n ? st.entities[i + 1].tape_begin : st.tape.size();
    };
    for (EntityIndex root : roots) {
        if (root >= n || color[root] != Color::white)
            continue;
        color[root] = Color::grey;
        stack.push_back({root, st.entities[root].tape_begin, range_end(root)});
        while (!stack.empty()) {
            Frame& f = stack.back();
            if (f.cursor == f.end) {
                color[f.entity] = Color::black;
                stack.pop_back();
                continue;
            }
            const std::uint64_t w = st.tape[f.cursor++];
            if (detail::tag_of(w) != detail::Tag::entity)
                continue;
            const auto target = static_cast<EntityIndex>(detail::payload_of(w));
            if (color[target] == Color::white) {
                color[target] = Color::grey;
                stack.push_back({target, st.entities[target].tape_begin, range_end(target)});
            } else if (color[target] == Color::grey) {
                ReferenceCycle c;
                std::size_t k = stack.size();
                while (k > 0 && stack[k - 1].entity != target)
                    --k;
                for (std::size_t j = k - 1; j < stack.size(); ++j)
                    c.path.push_back(stack[j].entity);
                cycles.push_back(std::move(c));
                if (cycles.size() >= max_cycles)
                    return cycles;
            }
        }
    }
    return cycles;
}

std::vector<ReferenceCycle> find_reference_cycles(const EntityTable& table,
                                                  std::size_t max_cycles) {
    std::vector<EntityIndex> all(table.size());
    std::iota(all.begin(), all.end(), EntityIndex{0});
    return find_reference_cycles(table, all, max_cycles);
}

Diagnostic to_diagnostic(const ReferenceCycle& cycle, const EntityTable& table,
                         std::string_view file_name) {
    Diagnostic d;
    d.kind = DiagnosticKind::reference_cycle;
    d.severity = Severity::error;
    d.file = std::string(file_name);
    std::string path;
    constexpr std::size_t kShown = 12;  // a long cycle is named by its ends
    auto label = [&](EntityIndex i) {
        const Entity e = table[i];
        return "#" + std::to_string(e.id()) + (e.type().empty() ? "" : " " + std::string(e.type()));
    };
    for (std::size_t i = 0; i < cycle.path.size(); ++i) {
        if (i == kShown && cycle.path.size() > kShown + 1) {
            path += "... -> ";
            i = cycle.path.size() - 1;
        }
        path += label(cycle.path[i]) + " -> ";
    }
    if (!cycle.path.empty()) {
        const Entity first = table[cycle.path.front()];
        path += label(cycle.path.front());
        d.entity = first.id();
        d.line = first.line();
        d.column = 1;
        d.offset = first.source_offset();
    }
    d.message = "reference cycle: " + path;
    return d;
}

}  // namespace brepscope::step
