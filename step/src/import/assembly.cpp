// The assembly tree: placements counted over the groups (cycles cut), the tree built from
// the roots, and the solids placed by walking it.

#include "importer.hpp"

namespace brepscope::step::import_detail {

void Importer::count_placements() {
    // Depth-first over the groups, iteratively (a hostile chain can be as long as the
    // file); a use that closes a cycle is named with the whole cycle and dropped.
    const std::size_t n = reps_.size();
    placements_.assign(n, 0);
    std::vector<std::uint8_t> state(n, 0);  // 0 not seen, 1 on the path, 2 counted
    struct Frame {
        std::size_t group;
        std::size_t next = 0;
    };
    std::vector<Frame> path;
    for (std::size_t start = 0; start < n; ++start) {
        if (find(start) != start || state[start])
            continue;
        path.push_back({start});
        state[start] = 1;
        while (!path.empty()) {
            Frame& f = path.back();
            if (f.next < children_[f.group].size()) {
                Child& c = children_[f.group][f.next++];
                if (state[c.child_group] == 0) {
                    state[c.child_group] = 1;
                    path.push_back({c.child_group});
                } else if (state[c.child_group] == 1) {
                    std::string cycle;
                    bool on = false;
                    for (const Frame& p : path) {
                        on = on || p.group == c.child_group;
                        if (on)
                            cycle += ref_name(t_[reps_[p.group].entity]) + " -> ";
                    }
                    cycle += ref_name(t_[reps_[c.child_group].entity]);
                    const Entity via = t_[c.via];
                    diag(ImportDiagnosticKind::structure, Severity::error, via,
                         "representations placed inside each other: " + cycle + "; " +
                             ref_name(via) + ", the use that closes the cycle, is ignored");
                    c.dropped = true;
                }
                continue;
            }
            std::uint64_t count = group_breps_[f.group].size();
            for (const Child& c : children_[f.group])
                if (!c.dropped)
                    count = saturating_add(count, placements_[c.child_group]);
            placements_[f.group] = count;
            state[f.group] = 2;
            path.pop_back();
        }
    }
}

std::vector<std::size_t> Importer::build_assembly(const std::vector<std::size_t>& roots) {
    // The groups reachable from the roots, numbered in file order; a post-order of the
    // depth-first walk, reversed, orders every user before what it uses.
    const std::size_t n = reps_.size();
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> node_of(n, kNone);
    std::vector<std::size_t> post;
    {
        std::vector<std::uint8_t> seen(n, 0);
        struct Frame {
            std::size_t group;
            std::size_t next = 0;
        };
        std::vector<Frame> path;
        for (std::size_t root : roots) {
            if (seen[root])
                continue;
            seen[root] = 1;
            path.push_back({root});
            while (!path.empty()) {
                Frame& f = path.back();
                if (f.next < children_[f.group].size()) {
                    const Child& c = children_[f.group][f.next++];
                    if (!c.dropped && !seen[c.child_group]) {
                        seen[c.child_group] = 1;
                        path.push_back({c.child_group});
                    }
                    continue;
                }
                post.push_back(f.group);
                path.pop_back();
            }
        }
    }
    std::vector<std::size_t> groups = post;
    std::sort(groups.begin(), groups.end());
    Assembly& a = r_.assembly;
    a = Assembly{};
    a.nodes.resize(groups.size());
    for (std::size_t k = 0; k < groups.size(); ++k)
        node_of[groups[k]] = static_cast<std::uint32_t>(k);
    for (std::size_t k = 0; k < groups.size(); ++k) {
        const std::size_t g = groups[k];
        AssemblyNode& node = a.nodes[k];
        node.step_id = t_[reps_[g].entity].id();
        node.name = group_name_[g];
        for (EntityIndex bi : group_breps_[g])
            node.breps.push_back(t_[bi].id());
        for (const Child& c : children_[g])
            if (!c.dropped)
                node.uses.push_back({node_of[c.child_group], c.placement, t_[c.via].id()});
        node.placements = placements_[g];
    }
    for (std::size_t root : roots) {
        a.roots.push_back(node_of[root]);
        a.nodes[node_of[root]].instances = 1;
        a.placements = saturating_add(a.placements, placements_[root]);
    }
    for (auto it = post.rbegin(); it != post.rend(); ++it) {
        const AssemblyNode& user = a.nodes[node_of[*it]];
        for (const AssemblyUse& u : user.uses)
            a.nodes[u.node].instances = saturating_add(a.nodes[u.node].instances, user.instances);
    }
    return groups;
}

void Importer::place(std::size_t group, const Transform& placement, std::string_view name,
                     int depth, bool first_only) {
    if (depth > kMaxNestingDepth) {
        if (!too_deep_reported_) {
            too_deep_reported_ = true;
            diag(ImportDiagnosticKind::structure, Severity::error, t_[reps_[group].entity],
                 ref_name(t_[reps_[group].entity]) + " is nested more than " +
                     std::to_string(kMaxNestingDepth) +
                     " levels deep; that branch is skipped, nothing of it placed");
        }
        return;
    }
    if (first_only) {
        if (expanded_[group])
            return;
        expanded_[group] = 1;
    }
    const std::string own = group_name_[group].empty() ? std::string(name) : group_name_[group];
    for (EntityIndex bi : group_breps_[group]) {
        const Entity be = t_[bi];
        if (first_only && brep_placed_[bi])
            continue;  // listed once, at its first placement, though in several groups
        brep_placed_[bi] = 1;
        const K k = kind_of(be);
        if (k == K::shell_based_surface_model || k == K::open_shell || k == K::closed_shell) {
            if (state_[bi] == kUnmapped || k == K::shell_based_surface_model) {
                // A sheet model is mapped once per placement (shells have no instances).
                for (ShellId s : shell_model(be))
                    r_.free_shells.push_back({s, be.id(), placement});
                if (k != K::shell_based_surface_model && state_[bi] == kUnmapped)
                    state_[bi] = kFailed;
            }
            continue;
        }
        const SolidId so = solid(be);
        if (!so.valid())
            continue;
        std::string sname = own;
        if (sname.empty() && !be.is_complex() && !be.parameters().empty())
            sname = text(be.parameters()[0]);
        const auto inst = r_.model.add_instance(so, placement, sname);
        r_.model.set_source_id(topology::ref(inst), static_cast<std::int64_t>(be.id()));
        r_.solids.push_back({so, inst, be.id(), std::move(sname), placement});
    }
    for (const Child& c : children_[group])
        if (!c.dropped)
            place(c.child_group, placement * c.placement, own, depth + 1, first_only);
}

}  // namespace brepscope::step::import_detail
