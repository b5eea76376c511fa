// Curves: lines, conics, B-splines, trimmed, composite and surface curves, each mapped once.

#include "importer.hpp"

#include "brepscope/kernel/knot_vector.hpp"
#include "bspline_forms.hpp"

namespace brepscope::step::import_detail {

CurveId Importer::curve(const Entity& e) {
    const K ck = kind_of(e);
    require_kind(e, ck == K::other || (ck >= K::line && ck <= K::composite_curve), "a curve");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return CurveId(s);
    if (s == kFailed || s == kInProgress)
        return CurveId();
    s = kInProgress;
    used_[e.index()] = 1;
    CurveId id;
    const bool ok = guarded(e, [&] {
        const K k = kind_of(e);
        if (k == K::surface_curve) {
            const List p = params(e, 2);
            const Entity c3e = deref(p[1], "curve_3d");
            const CurveId c3 = curve(c3e);
            if (!c3.valid())
                throw follow_on(c3e, "its 3D curve " + ref_name(c3e) + " failed");
            id = c3;
            // The associated p-curves are read for the record (their 2D geometry is not
            // attached yet: see the import note).
            if (p.size() > 2 && p[2].is_list()) {
                for (const Value v : p[2].as_list()) {
                    if (!v.is_reference())
                        continue;
                    auto pc = v.referenced_entity();
                    if (!pc)
                        continue;
                    used_[pc->index()] = 1;
                    // A p-curve must lie on a surface; one "on" a curve or a point is named
                    // (and never attached to a face).
                    if (kind_of(*pc) != K::pcurve || pc->is_complex() ||
                        pc->parameters().size() < 2 || !pc->parameters()[1].is_reference())
                        continue;
                    const auto basis = pc->parameters()[1].referenced_entity();
                    if (!basis)
                        continue;
                    const K bk = kind_of(*basis);
                    if (bk != K::other && (bk < K::plane || bk > K::rectangular_trimmed_surface))
                        diag(ImportDiagnosticKind::wrong_entity_type, Severity::warning, *pc,
                             "its basis surface " + ref_name(*basis) +
                                 " is not a surface; the p-curve is ignored");
                }
            }
            return;
        }
        if (k == K::trimmed_curve) {
            const List p = params(e, 6);
            const Entity be = deref(p[1], "basis_curve");
            id = curve(be);
            if (!id.valid())
                throw follow_on(be, "its basis curve " + ref_name(be) + " failed");
            return;
        }
        id = r_.model.add_curve(make_curve(e));
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : CurveId();
}

Curve Importer::make_curve(const Entity& e) {
    const K k = kind_of(e);
    switch (k) {
        case K::line: {
            const List p = params(e, 3);
            const Point3 o = point(deref(p[1], "pnt"));
            const Entity ve = deref(p[2], "dir");
            expect(ve, K::vector, "dir");
            const List vp = params(ve, 3);
            const Vector3 d = direction(deref(vp[1], "orientation"));
            return Line(o, d * length(vp[2], "magnitude"));
        }
        case K::circle: {
            const List p = params(e, 3);
            return Circle(frame(deref(p[1], "position")), length(p[2], "radius"));
        }
        case K::ellipse: {
            const List p = params(e, 4);
            return Ellipse(frame(deref(p[1], "position")), length(p[2], "semi_axis_1"),
                           length(p[3], "semi_axis_2"));
        }
        case K::parabola: {
            const List p = params(e, 3);
            return Parabola(frame(deref(p[1], "position")), length(p[2], "focal_dist"));
        }
        case K::hyperbola: {
            const List p = params(e, 4);
            return Hyperbola(frame(deref(p[1], "position")), length(p[2], "semi_axis"),
                             length(p[3], "semi_imag_axis"));
        }
        case K::bspline_curve:
            return make_bspline_curve(e);
        case K::polyline: {
            const List pts = list(params(e, 2)[1], "points");
            if (pts.size() < 2)
                throw MapError{ImportDiagnosticKind::invalid_geometry, "a polyline needs 2 points"};
            std::vector<Point3> poles;
            poles.reserve(pts.size());
            for (const Value v : pts)
                poles.push_back(point(deref(v, "point")));
            // ISO 10303-42: segment i is parametrised over [i - 1, i].
            std::vector<double> kn;
            kn.reserve(poles.size() + 2);
            kn.push_back(0.0);
            for (std::size_t i = 0; i < poles.size(); ++i)
                kn.push_back(static_cast<double>(i));
            kn.push_back(static_cast<double>(poles.size() - 1));
            return BSplineCurve(1, std::move(kn), std::move(poles));
        }
        case K::composite_curve:
            throw MapError{ImportDiagnosticKind::unsupported_entity,
                           "COMPOSITE_CURVE as edge geometry is not supported"};
        default:
            break;
    }
    throw MapError{e.is_complex() || kind_of(e) != K::other
                       ? ImportDiagnosticKind::wrong_entity_type
                       : ImportDiagnosticKind::unsupported_entity,
                   "curve: " + ref_name(e) + " is not a supported curve"};
}

Curve Importer::make_bspline_curve(const Entity& e) {
    const std::string_view form = bspline_form(e, "B_SPLINE_CURVE_WITH_KNOTS", "BEZIER_CURVE",
                                               "UNIFORM_CURVE", "QUASI_UNIFORM_CURVE");
    if (form.empty())
        throw MapError{ImportDiagnosticKind::unsupported_entity,
                       "B-spline curve without a knot form"};
    // Simple: (name, degree, poles, form, closed, self_intersect, [mults, knots, spec]).
    // Complex: B_SPLINE_CURVE(degree, poles, form, closed, si) + the form's partial.
    List base;
    std::size_t o = 0;
    if (e.is_complex()) {
        base = partial_params(e, "B_SPLINE_CURVE", 5);
    } else {
        base = params(e, form == "KNOTS" ? 9 : 6);
        o = 1;
    }
    const std::int64_t degree = integer(base[o], "degree");
    if (degree < 1 || degree > kMaxBSplineDegree)
        throw MapError{ImportDiagnosticKind::invalid_nurbs,
                       "degree " + std::to_string(degree) + " out of range"};
    const List cps = list(base[o + 1], "control_points_list");
    std::vector<Point3> poles;
    poles.reserve(cps.size());
    for (const Value v : cps)
        poles.push_back(point(deref(v, "control point")));
    std::vector<double> kn;
    if (form == "KNOTS") {
        const List kp = e.is_complex() ? partial_params(e, "B_SPLINE_CURVE_WITH_KNOTS", 2) : base;
        const std::size_t ko = e.is_complex() ? 0 : 6;
        const List ml = list(kp[ko], "knot_multiplicities");
        const List kl = list(kp[ko + 1], "knots");
        if (ml.size() != kl.size())
            throw MapError{ImportDiagnosticKind::invalid_nurbs,
                           std::to_string(ml.size()) + " multiplicities for " +
                               std::to_string(kl.size()) + " knots"};
        std::vector<double> values;
        std::vector<int> mults;
        for (std::size_t i = 0; i < kl.size(); ++i) {
            values.push_back(number(kl[i], "knot"));
            const std::int64_t m = integer(ml[i], "multiplicity");
            if (m < 1 || m > degree + 1)
                throw MapError{ImportDiagnosticKind::invalid_nurbs,
                               "knot multiplicity " + std::to_string(m) + " out of range"};
            mults.push_back(static_cast<int>(m));
        }
        kn = knots::expand(values, mults);
    } else {
        kn = implied_knots(form, static_cast<int>(degree), poles.size());
    }
    std::vector<double> weights;
    if (e.is_complex() && e.find_partial("RATIONAL_B_SPLINE_CURVE")) {
        const List w = list(partial_params(e, "RATIONAL_B_SPLINE_CURVE", 1)[0], "weights_data");
        for (const Value v : w)
            weights.push_back(number(v, "weight"));
    }
    const auto problems =
        topology::check_bspline_curve_data(static_cast<int>(degree), kn, poles.size(), weights);
    if (!problems.empty())
        throw MapError{ImportDiagnosticKind::invalid_nurbs, problems.front().message};
    return BSplineCurve(static_cast<int>(degree), std::move(kn), std::move(poles),
                        std::move(weights));
}

}  // namespace brepscope::step::import_detail
