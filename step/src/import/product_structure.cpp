// Product structure: shape representations, the products they shape, and what places what
// (mapped items, representation relationships, assembly usages), gathered into groups.

#include "importer.hpp"

namespace brepscope::step::import_detail {

Transform Importer::transformation(const Entity& from_item, const Entity& to_item) {
    // Maps coordinates relative to `from_item` onto `to_item`: T = F_to · F_from⁻¹.
    auto iso = [&](const Frame& f) {
        Transform t = Transform::Identity();
        t.linear().col(0) = f.x();
        t.linear().col(1) = f.y();
        t.linear().col(2) = f.z();
        t.translation() = f.origin();
        return t;
    };
    return iso(frame(to_item)) * iso(frame(from_item)).inverse(Eigen::Isometry);
}

std::string Importer::product_name(const Entity& start) {
    // PRODUCT_DEFINITION_SHAPE → PRODUCT_DEFINITION → ..._FORMATION → PRODUCT(id, name, ...)
    Entity e = start;
    for (int depth = 0; depth < 4; ++depth) {
        used_[e.index()] = 1;
        const K k = kind_of(e);
        if (e.is_complex())
            return {};
        const List p = e.parameters();
        if (k == K::product)
            return p.size() > 1 ? text(p[1]) : std::string();
        std::size_t slot = 0;
        if (k == K::product_definition_shape)
            slot = 2;
        else if (k == K::product_definition)
            slot = 2;
        else if (k == K::product_definition_formation)
            slot = 2;
        else
            return {};
        if (p.size() <= slot || !p[slot].is_reference())
            return {};
        auto next = p[slot].referenced_entity();
        if (!next)
            return {};
        e = *next;
    }
    return {};
}

void Importer::collect_structure() {
    const std::size_t n = t_.size();
    rep_of_entity_.assign(n, 0);
    std::vector<EntityIndex> relationships, sdrs, all_breps;
    bool first_context_done = false;
    for (EntityIndex i = 0; i < n; ++i) {
        const Entity e = t_[i];
        const K k = kind_of(e);
        switch (k) {
            case K::representation: {
                RepNode node;
                node.entity = i;
                reps_.push_back(node);
                rep_of_entity_[i] = static_cast<std::uint32_t>(reps_.size());
                break;
            }
            case K::representation_relationship:
                relationships.push_back(i);
                break;
            case K::shape_definition_representation:
                sdrs.push_back(i);
                break;
            case K::manifold_solid_brep:
            case K::brep_with_voids:
            case K::faceted_brep:
            case K::shell_based_surface_model:
                all_breps.push_back(i);
                break;
            default:
                break;
        }
    }
    parent_.resize(reps_.size());
    product_rep_.assign(reps_.size(), 0);
    for (std::size_t g = 0; g < reps_.size(); ++g)
        parent_[g] = g;
    children_.resize(reps_.size());
    has_parent_.assign(reps_.size(), 0);
    group_name_.assign(reps_.size(), {});

    auto rep_index = [&](const Value& v) -> std::optional<std::size_t> {
        if (!v.is_reference())
            return std::nullopt;
        auto i = v.referenced_index();
        if (!i || rep_of_entity_[*i] == 0)
            return std::nullopt;
        used_[*i] = 1;
        return rep_of_entity_[*i] - 1;
    };
    auto rep_list = [&](const Entity& e) -> List {
        return e.is_complex() ? partial_params(e, "REPRESENTATION", 3) : params(e, 3);
    };

    // Items: B-Reps, and MAPPED_ITEMs (directed edges); the context gives the units.
    struct Directed {
        std::size_t parent, child;
        Transform placement;
        EntityIndex via;  // the MAPPED_ITEM or relationship that places child in parent
    };
    std::vector<Directed> directed;
    for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
        const Entity re = t_[reps_[ri].entity];
        guarded(re, [&] {
            const List p = rep_list(re);
            bool has_brep = false;
            for (const Value v : list(p[1], "items")) {
                if (!v.is_reference())
                    continue;
                auto ie = v.referenced_entity();
                if (!ie)
                    throw MapError{ImportDiagnosticKind::dangling_reference,
                                   "item #" + std::to_string(v.reference_id()) + " does not exist"};
                const K ik = kind_of(*ie);
                if (ik == K::manifold_solid_brep || ik == K::brep_with_voids ||
                    ik == K::faceted_brep || ik == K::shell_based_surface_model ||
                    ik == K::open_shell || ik == K::closed_shell) {
                    reps_[ri].breps.push_back(ie->index());
                    has_brep = true;
                } else if (ik == K::mapped_item) {
                    used_[ie->index()] = 1;
                    guarded(*ie, [&] {
                        const List mp = params(*ie, 3);
                        const Entity map = deref(mp[1], "mapping_source");
                        expect(map, K::representation_map, "mapping_source");
                        const List rm = params(map, 2);
                        const auto child = rep_index(rm[1]);
                        if (!child)
                            throw MapError{ImportDiagnosticKind::wrong_entity_type,
                                           "mapped_representation is not a shape representation"};
                        const Entity origin = deref(rm[0], "mapping_origin");
                        const Entity target = deref(mp[2], "mapping_target");
                        if (kind_of(origin) != K::axis2_placement_3d ||
                            kind_of(target) != K::axis2_placement_3d) {
                            // e.g. a presentation view mapped onto a CAMERA_MODEL_D3: valid
                            // STEP, but no placement of a shape.
                            diag(ImportDiagnosticKind::structure, Severity::warning, *ie,
                                 "MAPPED_ITEM from " + ref_name(origin) + " to " +
                                     ref_name(target) + " is not a 3D placement; not placed");
                            return;
                        }
                        const Transform tr = transformation(origin, target);
                        directed.push_back({ri, *child, tr, ie->index()});
                    });
                    has_brep = true;
                }
            }
            if (has_brep && p[2].is_reference()) {
                if (auto ctx = p[2].referenced_entity()) {
                    resolve_context(*ctx);
                    first_context_done = true;
                }
            }
        });
    }
    if (!first_context_done) {
        // No B-Rep representation: still report the file's units from any context.
        for (std::size_t ri = 0; ri < reps_.size() && !units_resolved_; ++ri) {
            const Entity re = t_[reps_[ri].entity];
            guarded(re, [&] {
                const List p = rep_list(re);
                if (p[2].is_reference())
                    if (auto ctx = p[2].referenced_entity())
                        resolve_context(*ctx);
            });
        }
    }

    // Relationships: with a transformation, rep_1 is placed in rep_2 (AP214 / AP242
    // assembly convention); without one, the two describe the same shape.
    for (EntityIndex ri : relationships) {
        const Entity re = t_[ri];
        used_[ri] = 1;
        guarded(re, [&] {
            const List p = re.is_complex() ? partial_params(re, "REPRESENTATION_RELATIONSHIP", 4)
                                           : params(re, 4);
            const auto r1 = rep_index(p[2]);
            const auto r2 = rep_index(p[3]);
            if (!r1 || !r2)
                return;  // e.g. relationships between PMI representations
            std::optional<Transform> tr;
            if (re.is_complex()) {
                if (auto wt = re.find_partial("REPRESENTATION_RELATIONSHIP_WITH_TRANSFORMATION")) {
                    if (wt->parameters.empty())
                        throw MapError{ImportDiagnosticKind::wrong_parameter, "no transformation"};
                    const Entity te = deref(wt->parameters[0], "transformation_operator");
                    if (kind_of(te) != K::item_defined_transformation)
                        throw MapError{ImportDiagnosticKind::unsupported_entity,
                                       "transformation " + ref_name(te) + " is not supported"};
                    const List tp = params(te, 4);
                    tr = transformation(deref(tp[2], "transform_item_1"),
                                        deref(tp[3], "transform_item_2"));
                }
            }
            if (tr)
                directed.push_back({*r2, *r1, *tr, ri});
            else {
                const std::size_t a = find(*r1), b = find(*r2);
                if (a != b)
                    parent_[std::max(a, b)] = std::min(a, b);
            }
        });
    }

    // Names: SHAPE_DEFINITION_REPRESENTATION(definition, used_representation).
    for (EntityIndex si : sdrs) {
        const Entity se = t_[si];
        used_[si] = 1;
        guarded(se, [&] {
            const List p = params(se, 2);
            const auto r = rep_index(p[1]);
            if (!r || !p[0].is_reference())
                return;
            auto def = p[0].referenced_entity();
            if (!def)
                return;
            const std::string name = product_name(*def);
            const std::size_t g = find(*r);
            // The shape of a product (PRODUCT_DEFINITION_SHAPE of a PRODUCT_DEFINITION), as
            // opposed to a property's representation (validation properties repeat the solid).
            if (kind_of(*def) == K::product_definition_shape && !def->is_complex()) {
                const List dp = def->parameters();
                if (dp.size() > 2 && dp[2].is_reference())
                    if (auto pd = dp[2].referenced_entity();
                        pd && kind_of(*pd) == K::product_definition)
                        product_rep_[*r] = 1;
            }
            if (group_name_[g].empty())
                group_name_[g] = name;
        });
    }

    for (const Directed& d : directed) {
        const std::size_t pg = find(d.parent), cg = find(d.child);
        if (pg == cg) {
            // A representation placed inside itself, or inside a representation that
            // describes the same shape: no placement can come of it.
            const Entity via = t_[d.via];
            if (d.parent == d.child)
                diag(ImportDiagnosticKind::structure, Severity::error, via,
                     ref_name(via) + " places " + ref_name(t_[reps_[d.parent].entity]) +
                         " inside itself; ignored");
            else
                diag(ImportDiagnosticKind::structure, Severity::warning, via,
                     ref_name(via) + " places " + ref_name(t_[reps_[d.child].entity]) + " inside " +
                         ref_name(t_[reps_[d.parent].entity]) +
                         ", which describes the same shape; ignored");
            continue;
        }
        children_[pg].push_back({cg, d.placement, {}, d.via});
        has_parent_[cg] = 1;
    }

    // Each group's B-Reps in file order; one listed by several of its representations is
    // one shape.
    group_breps_.assign(reps_.size(), {});
    {
        std::vector<std::set<EntityIndex>> seen(reps_.size());
        for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
            const std::size_t g = find(ri);
            for (EntityIndex bi : reps_[ri].breps)
                if (seen[g].insert(bi).second)
                    group_breps_[g].push_back(bi);
        }
    }
    count_placements();
    // A cycle's closing use is gone: the group it pointed back to may now be a root.
    has_parent_.assign(reps_.size(), 0);
    for (const auto& uses : children_)
        for (const Child& c : uses)
            if (!c.dropped)
                has_parent_[c.child_group] = 1;

    // Expand from the roots, in file order of their first representation. Roots are the
    // parentless groups that are a product's shape; files without product structure use
    // every parentless group.
    std::vector<std::uint8_t> product_group(reps_.size(), 0);
    bool any_product = false;
    for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
        if (product_rep_[ri]) {
            product_group[find(ri)] = 1;
            any_product = true;
        }
    }
    brep_placed_.assign(n, 0);
    std::vector<std::size_t> roots;
    std::uint64_t total = 0;
    for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
        const std::size_t g = find(ri);
        if (g != ri || has_parent_[g] || (any_product && !product_group[g]))
            continue;
        roots.push_back(g);
        total = saturating_add(total, placements_[g]);
    }
    // The groups the roots reach, each once: the assembly's nodes.
    const std::vector<std::size_t> reachable = build_assembly(roots);
    // Listing every use of a shared sub-assembly costs memory and time in the number of
    // placements, which nesting makes exponential in the file's size; past the limit, or
    // when asked, each B-Rep is listed once, at its first placement (the Assembly keeps
    // every placement, so nothing of the structure is lost).
    const bool too_many = total > kMaxListedPlacements;
    const bool first_only = too_many || options_.placements == PlacementListing::first;
    r_.every_placement = !first_only;
    if (too_many && options_.placements == PlacementListing::every && !roots.empty())
        diag(ImportDiagnosticKind::structure, Severity::warning, t_[reps_[roots.front()].entity],
             "the assembly places " +
                 (total == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64")
                                                                     : std::to_string(total)) +
                 " B-Reps, more than the " + std::to_string(kMaxListedPlacements) +
                 " listed one by one; each B-Rep is listed once, at its first placement, with "
                 "its number of placements (the assembly structure keeps every one)");
    expanded_.assign(reps_.size(), 0);
    for (std::size_t g : roots)
        place(g, Transform::Identity(), group_name_[g], 0, first_only);
    // B-Reps reached through the roots were placed or deliberately skipped (too deep);
    // the others, in no representation or only in unreachable groups, are placed where
    // they are.
    std::vector<std::uint8_t> reached(n, 0);
    for (const std::size_t g : reachable)
        for (EntityIndex bi : group_breps_[g])
            reached[bi] = 1;
    if (first_only) {
        std::map<EntityId, std::uint64_t> times;
        for (const AssemblyNode& node : r_.assembly.nodes)
            for (EntityId b : node.breps)
                times[b] = saturating_add(times[b], node.instances);
        for (ImportedSolid& s : r_.solids)
            s.placements = times[s.step_id];
        for (ImportedShell& s : r_.free_shells)
            s.placements = times[s.step_id];
    }
    for (EntityIndex bi : all_breps) {
        if (brep_placed_[bi] || reached[bi])
            continue;
        const Entity be = t_[bi];
        diag(ImportDiagnosticKind::structure, Severity::warning, be,
             ref_name(be) + " is in no placed shape representation; imported in place");
        brep_placed_[bi] = 1;
        const K k = kind_of(be);
        if (k == K::shell_based_surface_model) {
            for (ShellId s : shell_model(be))
                r_.free_shells.push_back({s, be.id(), Transform::Identity()});
        } else {
            const SolidId so = solid(be);
            if (so.valid()) {
                const auto inst = r_.model.add_instance(so, Transform::Identity(), {});
                r_.solids.push_back({so, inst, be.id(), {}, Transform::Identity()});
            }
        }
    }
}

}  // namespace brepscope::step::import_detail
