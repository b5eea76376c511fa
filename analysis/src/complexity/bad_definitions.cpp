#include "bad_definitions.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"

#include "negative_support.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

// The validator's inverted-shell rule reads a closed shell's volume for its sign, and for
// its magnitude only when the sign is wrong. A low-order rule without adaptive refinement
// (its error estimate the difference to a rule two points lower) settles the sign of a
// shell whose volume is this many estimated errors away from zero; a shell it finds
// inverted, or cannot settle, gets the full shell_volume, so the diagnostics are the same.
constexpr int kVolumeScreeningGaussPoints = 4;
constexpr double kVolumeScreeningMargin = 8.0;

std::optional<double> screened_shell_volume(const Model& m, ShellId s, const Tolerance& tol) {
    measures::MassOptions coarse;
    coarse.gauss_points = kVolumeScreeningGaussPoints;
    coarse.max_adaptive_levels = 0;
    coarse.max_quadrature_splits = 0;
    coarse.orient_by_loops = false;  // as shell_volume: same_sense as written
    const measures::MassProperties mp = measures::shell_mass_properties(m, s, tol, coarse);
    if (mp.ok() && mp.faces > 0 && std::isfinite(mp.volume) && std::isfinite(mp.volume_error)) {
        const bool want_positive = !m.shell(s).is_void;
        const bool settled = std::abs(mp.volume) > kVolumeScreeningMargin * mp.volume_error;
        if (settled && (mp.volume > 0.0) == want_positive)
            return mp.volume;
    }
    return measures::shell_volume(m, s, tol);
}

// Every entity of a solid, by kind: which validator findings are this solid's.
std::vector<std::vector<bool>> solid_members(const Model& m, SolidId solid) {
    std::vector<std::vector<bool>> in(kEntityKindCount);
    for (std::size_t k = 0; k < kEntityKindCount; ++k)
        in[k].assign(m.capacity(static_cast<EntityKind>(k)), false);
    auto mark = [&](EntityKind k, std::size_t i) {
        auto& v = in[static_cast<std::size_t>(k)];
        if (i < v.size())
            v[i] = true;
    };
    mark(EntityKind::solid, solid.index());
    for (const ShellId sh : solid_shells(m, solid)) {
        mark(EntityKind::shell, sh.index());
        for (const FaceId f : shell_faces(m, sh)) {
            mark(EntityKind::face, f.index());
            mark(EntityKind::surface, m.face(f).surface.index());
            for (const LoopId l : face_loops(m, f)) {
                mark(EntityKind::loop, l.index());
                if (m.contains(m.loop(l).vertex))
                    mark(EntityKind::vertex, m.loop(l).vertex.index());
                for (const HalfEdgeId h : loop_half_edges(m, l)) {
                    const HalfEdge& he = m.half_edge(h);
                    mark(EntityKind::half_edge, h.index());
                    if (he.pcurve.valid())
                        mark(EntityKind::pcurve, he.pcurve.index());
                    const Edge& ed = m.edge(he.edge);
                    mark(EntityKind::edge, he.edge.index());
                    if (ed.curve.valid())
                        mark(EntityKind::curve, ed.curve.index());
                    mark(EntityKind::vertex, ed.start.index());
                    mark(EntityKind::vertex, ed.end.index());
                }
            }
        }
    }
    return in;
}

std::optional<Point3> location(const Model& m, EntityRef e) {
    try {
        switch (e.kind) {
            case EntityKind::vertex:
                return m.vertex(VertexId(e.index)).point;
            case EntityKind::edge:
                return detail::edge_middle(m, EdgeId(e.index));
            case EntityKind::half_edge:
                return detail::edge_middle(m, m.half_edge(HalfEdgeId(e.index)).edge);
            case EntityKind::loop: {
                const Loop& l = m.loop(LoopId(e.index));
                if (m.contains(l.first))
                    return detail::edge_middle(m, m.half_edge(l.first).edge);
                if (m.contains(l.vertex))
                    return m.vertex(l.vertex).point;
                return std::nullopt;
            }
            case EntityKind::face:
                return detail::face_point(m, FaceId(e.index));
            case EntityKind::shell: {
                const Shell& s = m.shell(ShellId(e.index));
                if (m.contains(s.first_face))
                    return detail::face_point(m, s.first_face);
                return std::nullopt;
            }
            default:
                return std::nullopt;
        }
    } catch (const std::exception&) {
        // A structurally broken entity (what the validator reports) may have no location.
        return std::nullopt;
    }
}

}  // namespace

std::vector<Diagnostic> validate_for_complexity(const Model& file, const Tolerance& tol) {
    CheckOptions opt;
    opt.shell_volume = [&tol](const Model& m, ShellId s) {
        return screened_shell_volume(m, s, tol);
    };
    return check(file, tol, opt);
}

std::vector<Diagnostic> validate_for_complexity(const Model& file, const Tolerance& tol,
                                                const measures::FaceMeasures& measures) {
    CheckOptions opt;
    opt.shell_volume = [&measures](const Model&, ShellId s) {
        return measures.shell_volume_as_written(s);
    };
    opt.face_area = [&measures](const Model&, FaceId f) { return measures.area(f); };
    opt.loop_image = [&measures](const Model&, LoopId l) { return measures.loop_image(l); };
    return check(file, tol, opt);
}

std::vector<NegativeItem> bad_definition_items(const Model& file, SolidId solid,
                                               const std::vector<Diagnostic>& diagnostics) {
    const auto in = solid_members(file, solid);
    std::map<EntityRef, NegativeItem> by_entity;
    for (const Diagnostic& d : diagnostics) {
        const auto& v = in[static_cast<std::size_t>(d.entity.kind)];
        if (d.entity.index >= v.size() || !v[d.entity.index])
            continue;
        auto [pos, fresh] = by_entity.try_emplace(d.entity);
        NegativeItem& it = pos->second;
        const std::string kind(to_string(d.kind));
        if (fresh) {
            it.entities = {d.entity};
            if (d.step_id)
                it.step_ids = {*d.step_id};
            it.kind = kind;
            it.value = d.deviation;
            it.at = location(file, d.entity);
            it.message = d.message;
        } else {
            if (it.kind.find(kind) == std::string::npos)
                it.kind += "+" + kind;
            if (d.deviation && (!it.value || *d.deviation > *it.value))
                it.value = d.deviation;
            it.message += "; " + d.message;
        }
    }
    std::vector<NegativeItem> out;
    for (auto& [e, it] : by_entity)
        out.push_back(std::move(it));
    return out;
}

}  // namespace brepscope::analysis
