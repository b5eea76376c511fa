// Vertices and edges: an EDGE_CURVE's curve, the range its vertices trim it to, and its sense.

#include "importer.hpp"

#include <numbers>
#include "brepscope/kernel/curve_projection.hpp"

namespace brepscope::step::import_detail {

VertexId Importer::vertex(const Entity& e) {
    require_kind(e, kind_of(e) == K::vertex_point, "a VERTEX_POINT");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return VertexId(s);
    if (s == kFailed)
        return VertexId();
    used_[e.index()] = 1;
    VertexId id;
    const bool ok = guarded(e, [&] {
        expect(e, K::vertex_point, "vertex");
        id = r_.model.add_vertex(point(deref(params(e, 2)[1], "vertex_geometry")));
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : VertexId();
}

double Importer::parameter_on(const Curve& c, const Point3& p) {
    const Tolerance& tol = r_.tolerance;
    return std::visit(
        [&](const auto& g) -> double {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, Line> || std::is_same_v<G, Circle>) {
                return g.parameter_of(p);
            } else if constexpr (std::is_same_v<G, Ellipse>) {
                const Vector3 l = g.frame().to_local(p);
                double t = std::atan2(l.y() / g.semi_axis_2(), l.x() / g.semi_axis_1());
                if (t < 0.0)
                    t += 2.0 * std::numbers::pi;
                return t;
            } else if constexpr (std::is_same_v<G, Parabola>) {
                return g.frame().to_local(p).y() / (2.0 * g.focal_distance());
            } else if constexpr (std::is_same_v<G, Hyperbola>) {
                return std::asinh(g.frame().to_local(p).y() / g.semi_imag_axis());
            } else {
                // Vertices usually sit on the spline's ends: take the nearer end when it is
                // within tolerance (a short edge can have both ends within it).
                const Interval d = g.range();
                const Point3 a = g.point(d.lo), b = g.point(d.hi);
                const bool lo_nearer = (a - p).squaredNorm() <= (b - p).squaredNorm();
                if (tol.same_point(lo_nearer ? a : b, p))
                    return lo_nearer ? d.lo : d.hi;
                return project(c, p, tol).parameter;
            }
        },
        c);
}

std::optional<Interval> Importer::trimmed_range(const Entity& tc, const Curve& basis, bool& sense) {
    // TRIMMED_CURVE(name, basis, trim_1, trim_2, sense_agreement, master_representation):
    // each trim is a set of a CARTESIAN_POINT and/or a PARAMETER_VALUE; parameters of conics
    // are angles in the file's angle unit.
    const List p = params(tc, 6);
    sense = boolean(p[4], "sense_agreement");
    const bool conic =
        std::holds_alternative<Circle>(basis) || std::holds_alternative<Ellipse>(basis);
    const bool lengthy = std::holds_alternative<Line>(basis);
    auto trim = [&](const Value& v) -> std::optional<double> {
        std::optional<double> from_point;
        for (const Value x : list(v, "trim")) {
            if (x.is_typed() && x.typed_name() == "PARAMETER_VALUE") {
                double t = number(x, "parameter");
                if (conic)
                    t *= angle_;
                else if (lengthy)
                    t *= scale_;
                return t;
            }
            if (x.is_reference())
                from_point = parameter_on(basis, point(deref(x, "trim point")));
        }
        return from_point;
    };
    const auto t1 = trim(p[2]);
    const auto t2 = trim(p[3]);
    if (!t1 || !t2)
        return std::nullopt;
    double lo = sense ? *t1 : *t2;
    double hi = sense ? *t2 : *t1;
    if (is_periodic(basis)) {
        const double per = period(basis);
        while (hi <= lo)
            hi += per;
    }
    if (!(lo < hi))
        return std::nullopt;
    return Interval{lo, hi};
}

EdgeId Importer::edge(const Entity& e) {
    require_kind(e, kind_of(e) == K::edge_curve, "an EDGE_CURVE");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return EdgeId(s);
    if (s == kFailed)
        return EdgeId();
    used_[e.index()] = 1;
    EdgeId id;
    const bool ok = guarded(e, [&] {
        expect(e, K::edge_curve, "edge");
        const List p = params(e, 5);
        const Entity ve1 = deref(p[1], "edge_start");
        const Entity ve2 = deref(p[2], "edge_end");
        const VertexId v1 = vertex(ve1);
        const VertexId v2 = vertex(ve2);
        if (!v1.valid() || !v2.valid()) {
            const Entity& bad = v1.valid() ? ve2 : ve1;
            throw follow_on(bad, "its end vertex " + ref_name(bad) + " failed");
        }
        const Entity ge = deref(p[3], "edge_geometry");
        const bool same_sense = boolean(p[4], "same_sense");
        const CurveId c = curve(ge);
        if (!c.valid())
            throw follow_on(ge, "its curve " + ref_name(ge) + " failed");
        const Curve& cv = r_.model.curve(c);
        const Point3 p1 = r_.model.vertex(v1).point;
        const Point3 p2 = r_.model.vertex(v2).point;
        // The edge runs v1 → v2: along the curve (lo → hi) when same_sense.
        double t1 = parameter_on(cv, p1);
        double t2 = parameter_on(cv, p2);
        // A vertex far off its edge's curve leaves the edge's extent unknown: its range,
        // found from the vertex, would run anywhere. Exporters' vertices sit within tens of
        // tolerances of their curves; a thousand is no such slack.
        for (const auto& [vp, t, ve] : {std::tuple{p1, t1, ve1}, std::tuple{p2, t2, ve2}}) {
            const double off = (brepscope::point(cv, t) - vp).norm();
            if (!(off <= kMaxVertexOffCurveFactor * r_.tolerance.linear()))
                throw MapError{ImportDiagnosticKind::invalid_geometry,
                               "its vertex " + ref_name(ve) + " lies " + shortest(off) +
                                   " off its curve " + ref_name(ge) +
                                   ", more than 1000 times the linear tolerance; edge dropped"};
        }
        if (kind_of(ge) == K::trimmed_curve) {
            bool sense = true;
            if (auto tr = trimmed_range(ge, cv, sense)) {
                // Use the trims when they agree with the vertices (they carry the exact
                // parameters; a degree file's angles come out in radians).
                const bool fwd = (sense == same_sense);
                const double a = fwd ? tr->lo : tr->hi, b = fwd ? tr->hi : tr->lo;
                if (r_.tolerance.same_point(brepscope::point(cv, a), p1) &&
                    r_.tolerance.same_point(brepscope::point(cv, b), p2)) {
                    t1 = a;
                    t2 = b;
                }
            }
        }
        double lo = same_sense ? t1 : t2;
        double hi = same_sense ? t2 : t1;
        if (is_periodic(cv)) {
            const double per = period(cv);
            if (v1 == v2 || ve1.index() == ve2.index()) {
                hi = lo + per;
            } else {
                while (hi <= lo)
                    hi += per;
                while (hi - lo > per)
                    hi -= per;
            }
        } else if (v1 == v2 && !(lo < hi)) {
            const Interval d = range(cv);  // a closed B-spline edge runs over the whole curve
            lo = d.lo;
            hi = d.hi;
        } else if (v1 != v2 && r_.tolerance.same_parameter(lo, hi)) {
            // Two vertices within tolerance of one curve end (an edge shorter than the
            // tolerance on a spline's last sliver of span) snapped to the same parameter:
            // project both finely to tell their order.
            const Tolerance fine = r_.tolerance.with_linear(r_.tolerance.linear() * 1e-6);
            const double f1 = project(cv, p1, fine).parameter;
            const double f2 = project(cv, p2, fine).parameter;
            lo = same_sense ? f1 : f2;
            hi = same_sense ? f2 : f1;
        }
        CurveId edge_curve = c;
        if (!(lo < hi) && v1 != v2) {
            // A closed B-spline written in its unclamped, non-periodic form (its ends meet):
            // an edge across the closure runs from near the end on over the start. Give it
            // the curve's periodic reading, whose parameter wraps.
            if (const auto* b = std::get_if<BSplineCurve>(&cv)) {
                const Interval d = b->range();
                if (!b->is_periodic() && r_.tolerance.same_point(b->point(d.lo), b->point(d.hi))) {
                    BSplineCurve wrapped(b->degree(), b->knots(), b->poles(), b->weights(), true);
                    hi += wrapped.period();
                    edge_curve = r_.model.add_curve(std::move(wrapped));
                }
            }
        }
        if (!(lo < hi)) {
            diag(
                ImportDiagnosticKind::invalid_geometry, Severity::warning, e,
                "edge runs against its curve's parameter (same_sense disagrees with the vertices); "
                "range reordered");
            std::swap(lo, hi);
        }
        if (!(lo < hi) || !Interval{lo, hi}.is_bounded())
            throw MapError{ImportDiagnosticKind::invalid_geometry,
                           "edge has an empty parameter range"};
        id = r_.model.add_edge(v1, v2, edge_curve, {lo, hi}, same_sense);
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        if (edge_geometry_.size() <= id.index())
            edge_geometry_.resize(id.index() + 1, kNoGeometry);
        edge_geometry_[id.index()] = ge.index();
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : EdgeId();
}

VertexId Importer::vertex_at_point(const Entity& pe) {
    // POLY_LOOP vertices: one per CARTESIAN_POINT (shared by the facets that use it). The
    // point itself is cached in points_; the vertex is kept in a separate map.
    (void)point(pe);
    const auto it = poly_vertices_.find(pe.index());
    if (it != poly_vertices_.end())
        return it->second;
    const VertexId v = r_.model.add_vertex(point(pe));
    r_.model.set_source_id(topology::ref(v), static_cast<std::int64_t>(pe.id()));
    poly_vertices_.emplace(pe.index(), v);
    return v;
}

}  // namespace brepscope::step::import_detail
