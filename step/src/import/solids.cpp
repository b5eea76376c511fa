// Faces into shells, shells into solids (with voids) and shell-based surface models.

#include "importer.hpp"

#include "brepscope/kernel/topology/natural_boundary.hpp"

namespace brepscope::step::import_detail {

void Importer::face(const Entity& e, ShellId sh, bool flip) {
    used_[e.index()] = 1;
    guarded(e, [&] {
        if (kind_of(e) != K::advanced_face)
            throw MapError{ImportDiagnosticKind::unsupported_entity,
                           "face: " + ref_name(e) + " is not an ADVANCED_FACE or FACE_SURFACE"};
        if (state_[e.index()] != kUnmapped)
            diag(ImportDiagnosticKind::structure, Severity::warning, e,
                 "face used by more than one shell; mapped again");
        const List p = params(e, 4);
        const List bounds = list(p[1], "bounds");
        const Entity se = deref(p[2], "face_geometry");
        const SurfaceId s = surface(se);
        if (!s.valid())
            throw follow_on(se, "face surface " + ref_name(se) + " failed; face dropped");
        const bool same_sense = boolean(p[3], "same_sense") != flip;
        const FaceId f = r_.model.add_face(sh, s, same_sense);
        r_.model.set_source_id(topology::ref(f), static_cast<std::int64_t>(e.id()));
        state_[e.index()] = f.value();
        ++r_.brep_entities;
        for (const Value b : bounds) {
            const Entity be = deref(b, "bound");
            guarded(be, [&] { add_bound(be, f, flip, bounds.size() == 1, se.index()); });
        }
        // A whole sphere or torus bounded by a vertex loop (or by nothing) gets the seams the
        // rest of brepscope reads; see natural_boundary.hpp.
        topology::bound_closed_surface_face(r_.model, f, r_.tolerance);
    });
}

ShellId Importer::shell(const Entity& e, SolidId so, bool is_void, bool flip) {
    used_[e.index()] = 1;
    ShellId id;
    guarded(e, [&] {
        const K k = kind_of(e);
        if (k == K::oriented_closed_shell || k == K::oriented_open_shell) {
            const List p = params(e, 4);
            const Entity inner = deref(p[2], "shell_element");
            const bool orientation = boolean(p[3], "orientation");
            ++r_.brep_entities;
            id = shell(inner, so, is_void, flip != !orientation);
            return;
        }
        if (k != K::closed_shell && k != K::open_shell)
            throw MapError{ImportDiagnosticKind::unsupported_entity,
                           "shell: " + ref_name(e) + " is not a supported shell"};
        if (state_[e.index()] != kUnmapped) {
            diag(ImportDiagnosticKind::structure, Severity::warning, e,
                 "shell used by more than one solid; mapped again");
        }
        const List faces = list(params(e, 2)[1], "cfs_faces");
        id = r_.model.add_shell(so, k == K::closed_shell, is_void);
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        state_[e.index()] = id.value();
        ++r_.brep_entities;
        for (const Value fv : faces) {
            guarded(e, [&] { face(deref(fv, "face"), id, flip); });
        }
        if (faces.size() == 0)
            diag(ImportDiagnosticKind::structure, Severity::error, e,
                 ref_name(e) + " lists no faces: it bounds nothing");
    });
    return id;
}

SolidId Importer::solid(const Entity& e) {
    if (auto it = solid_defs_.find(e.index()); it != solid_defs_.end())
        return it->second;
    used_[e.index()] = 1;
    SolidId id;
    const bool ok = guarded(e, [&] {
        const K k = kind_of(e);
        const List p = params(e, k == K::brep_with_voids ? 3 : 2);
        const Entity outer = deref(p[1], "outer");
        id = r_.model.add_solid();
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
        shell(outer, id, false, false);
        if (k == K::brep_with_voids) {
            for (const Value v : list(p[2], "voids"))
                shell(deref(v, "void"), id, true, false);
        }
    });
    if (!ok && !id.valid())
        id = SolidId();
    solid_defs_.emplace(e.index(), id);
    if (id.valid())
        ++r_.solid_definitions;
    return id;
}

std::vector<ShellId> Importer::shell_model(const Entity& e) {
    std::vector<ShellId> out;
    used_[e.index()] = 1;
    guarded(e, [&] {
        const K k = kind_of(e);
        if (k == K::open_shell || k == K::closed_shell || k == K::oriented_open_shell ||
            k == K::oriented_closed_shell) {
            const ShellId s = shell(e, SolidId(), false, false);
            if (s.valid())
                out.push_back(s);
            return;
        }
        ++r_.brep_entities;
        for (const Value v : list(params(e, 2)[1], "sbsm_boundary")) {
            const Entity se = deref(v, "shell");
            const ShellId s = shell(se, SolidId(), false, false);
            if (s.valid())
                out.push_back(s);
        }
    });
    return out;
}

}  // namespace brepscope::step::import_detail
