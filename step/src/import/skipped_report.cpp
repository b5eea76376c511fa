// What the file holds that is not imported, and why: shape items of types brepscope does
// not import, what they take with them, and the no-B-Rep error when nothing is left.

#include "importer.hpp"

#include "../table_access.hpp"

namespace brepscope::step::import_detail {

namespace {

// A representation whose items are shape (B-Rep, wireframe, tessellated) rather than
// presentation or PMI: SHAPE_REPRESENTATION and its *_SHAPE_REPRESENTATION subtypes.
bool is_shape_representation_type(std::string_view name) {
    constexpr std::string_view kSuffix = "_SHAPE_REPRESENTATION";
    return name == "SHAPE_REPRESENTATION" ||
           (name.size() > kSuffix.size() && name.substr(name.size() - kSuffix.size()) == kSuffix);
}

// Presentation and annotation items (styles, callouts, text) are not shape even when an
// exporter lists them among a shape representation's items.
bool is_presentation_type(std::string_view name) {
    for (std::string_view key : {"STYLED_ITEM", "ANNOTATION", "CALLOUT", "TEXT", "CAMERA"})
        if (name.find(key) != std::string_view::npos)
            return true;
    return false;
}

std::string type_label(const Entity& e) {
    if (!e.is_complex())
        return std::string(e.type());
    std::string name = "(";
    for (std::size_t p = 0; p < e.partial_count(); ++p) {
        if (p)
            name += ' ';
        name += e.partial(p).type_name;
    }
    return name + ")";
}

}  // namespace

void Importer::finish_report() {
    // Unmapped entities fall in two groups. Shape items brepscope does not import (an item
    // of a shape representation that is neither mapped nor a placement, e.g. a
    // TESSELLATED_SOLID or a wireframe GEOMETRIC_CURVE_SET), together with what is reachable
    // only through them, are `skipped`: shape the user loses. The rest (presentation, PMI,
    // product data, annotation geometry) is `not_brep`: none of it is B-Rep.
    const std::size_t n = t_.size();
    const detail::TableStorage& st = detail::TableAccess::storage(t_);
    auto unmapped = [&](EntityIndex i) { return !used_[i] && state_[i] == kUnmapped; };
    auto failed_shape = [&](EntityIndex i) {
        if (failure_root_[i] == 0 || state_[i] < kInProgress)
            return false;
        const K k = kind_of(t_[i]);
        return k >= K::cartesian_point && k <= K::shell_based_surface_model;
    };
    std::vector<std::uint8_t> lost(n, 0);
    std::vector<EntityIndex> stack;
    std::map<std::string, std::size_t> unsupported_roots;
    for (EntityIndex i = 0; i < n; ++i) {
        const Entity re = t_[i];
        // A complex DRAUGHTING_MODEL + SHAPE_REPRESENTATION (AP242 PMI) holds annotations.
        bool shape_rep = false, draughting = false;
        if (re.is_complex()) {
            for (std::size_t p = 0; p < re.partial_count(); ++p) {
                shape_rep = shape_rep || is_shape_representation_type(re.partial(p).type_name);
                draughting = draughting || re.partial(p).type_name == "DRAUGHTING_MODEL";
            }
        } else {
            shape_rep = is_shape_representation_type(re.type());
        }
        if (!shape_rep || draughting)
            continue;
        List p;
        try {
            p = re.is_complex() ? partial_params(re, "REPRESENTATION", 3) : params(re, 3);
        } catch (const MapError&) {
            continue;  // already reported when the structure was collected
        }
        if (!p[1].is_list())
            continue;
        for (const Value v : p[1].as_list()) {
            if (!v.is_reference())
                continue;
            const auto ii = v.referenced_index();
            if (!ii || !unmapped(*ii) || lost[*ii])
                continue;
            const K k = kind_of(t_[*ii]);
            if (k == K::axis2_placement_3d || k == K::axis2_placement_2d)
                continue;
            const std::string label = type_label(t_[*ii]);
            if (is_presentation_type(label))
                continue;
            lost[*ii] = 1;
            // A B-Rep left unplaced by the structure (a branch too deep) was diagnosed there.
            if (k != K::manifold_solid_brep && k != K::brep_with_voids && k != K::faceted_brep &&
                k != K::shell_based_surface_model)
                ++unsupported_roots[label];
            stack.push_back(*ii);
        }
    }
    // Geometry and topology that failed to map (a face dropped with its surface, the curve
    // through a bad point) is shape lost too, with what only it reaches (a dropped face's
    // loops and edges).
    for (EntityIndex i = 0; i < n; ++i)
        if (failed_shape(i) && !lost[i]) {
            lost[i] = 1;
            stack.push_back(i);
        }
    while (!stack.empty()) {
        const EntityIndex e = stack.back();
        stack.pop_back();
        const std::uint64_t end = e + 1 < n ? st.entities[e + 1].tape_begin : st.tape.size();
        for (std::uint64_t c = st.entities[e].tape_begin; c < end; ++c) {
            const std::uint64_t w = st.tape[c];
            if (detail::tag_of(w) != detail::Tag::entity)
                continue;
            const auto target = static_cast<EntityIndex>(detail::payload_of(w));
            if (target < n && unmapped(target) && !lost[target]) {
                lost[target] = 1;
                stack.push_back(target);
            }
        }
    }

    // A file has tens of thousands of entities of a few dozen types: simple ones are counted
    // by their interned type symbol and named once per type at the end; a complex entity's
    // label is built only for it.
    std::map<std::string, std::size_t, std::less<>> skipped, not_brep;
    std::vector<std::size_t> skipped_by_symbol, not_brep_by_symbol;
    const auto tally = [&](std::map<std::string, std::size_t, std::less<>>& by_type,
                           std::vector<std::size_t>& by_symbol, const Entity& e) {
        if (e.is_complex() || e.partial_count() == 0) {
            ++by_type[type_label(e)];
            return;
        }
        const std::size_t sym = e.type_symbol().index;
        if (sym >= by_symbol.size())
            by_symbol.resize(sym + 1, 0);
        ++by_symbol[sym];
    };
    for (EntityIndex i = 0; i < n; ++i) {
        if (failed_shape(i)) {
            tally(skipped, skipped_by_symbol, t_[i]);
            ++r_.skipped_entities;
            continue;
        }
        if (!unmapped(i))
            continue;
        if (lost[i]) {
            tally(skipped, skipped_by_symbol, t_[i]);
            ++r_.skipped_entities;
        } else {
            tally(not_brep, not_brep_by_symbol, t_[i]);
            ++r_.not_brep_entities;
        }
    }
    const auto name_counts = [&](const std::vector<std::size_t>& by_symbol,
                                 std::map<std::string, std::size_t, std::less<>>& by_type) {
        for (std::size_t sym = 0; sym < by_symbol.size(); ++sym)
            if (by_symbol[sym] > 0)
                by_type[std::string(st.symbols.name(Symbol{static_cast<std::uint32_t>(sym)}))] +=
                    by_symbol[sym];
    };
    name_counts(skipped_by_symbol, skipped);
    name_counts(not_brep_by_symbol, not_brep);
    r_.skipped.assign(skipped.begin(), skipped.end());
    r_.unsupported.assign(unsupported_roots.begin(), unsupported_roots.end());
    r_.not_brep.assign(not_brep.begin(), not_brep.end());
    // " 3 TYPE_A, 1 TYPE_B"
    const auto counted = [](const auto& by_type) {
        std::string t;
        for (const auto& [name, count] : by_type)
            t += (t.empty() ? " " : ", ") + std::to_string(count) + " " + name;
        return t;
    };
    if (!unsupported_roots.empty())
        diag(ImportDiagnosticKind::unsupported_entity, Severity::warning, std::nullopt,
             "shape items of unsupported types not imported:" + counted(unsupported_roots) + "; " +
                 std::to_string(r_.skipped_entities) + " entities skipped as a result");
    if (!r_.has_brep()) {
        std::string msg = "no B-Rep solid or shell in the file";
        if (!unsupported_roots.empty())
            msg +=
                "; its shape is held by items that are not imported:" + counted(unsupported_roots) +
                " (skipped with them:" + counted(skipped) + ")";
        diag(ImportDiagnosticKind::no_brep, Severity::error, std::nullopt, msg);
    }
}

}  // namespace brepscope::step::import_detail
