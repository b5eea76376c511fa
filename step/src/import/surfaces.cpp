// Surfaces: elementary, swept, offset, trimmed and B-spline surfaces, each mapped once.

#include "importer.hpp"

#include "brepscope/kernel/knot_vector.hpp"
#include "bspline_forms.hpp"

namespace brepscope::step::import_detail {

SurfaceId Importer::surface(const Entity& e) {
    const K sk = kind_of(e);
    require_kind(e, sk == K::other || (sk >= K::plane && sk <= K::rectangular_trimmed_surface),
                 "a surface");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return SurfaceId(s);
    if (s == kFailed || s == kInProgress)
        return SurfaceId();
    s = kInProgress;
    used_[e.index()] = 1;
    SurfaceId id;
    const bool ok = guarded(e, [&] {
        if (kind_of(e) == K::rectangular_trimmed_surface) {
            // The face's loops bound it; the trim box is implied by them.
            const Entity be = deref(params(e, 2)[1], "basis_surface");
            id = surface(be);
            if (!id.valid())
                throw follow_on(be, "its basis surface " + ref_name(be) + " failed");
            return;
        }
        id = r_.model.add_surface(make_surface(e));
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : SurfaceId();
}

Surface Importer::make_surface(const Entity& e) {
    switch (kind_of(e)) {
        case K::plane:
            return Plane(frame(deref(params(e, 2)[1], "position")));
        case K::cylindrical_surface: {
            const List p = params(e, 3);
            return CylindricalSurface(frame(deref(p[1], "position")), length(p[2], "radius"));
        }
        case K::conical_surface: {
            const List p = params(e, 4);
            return ConicalSurface(frame(deref(p[1], "position")), length(p[2], "radius"),
                                  angle(p[3], "semi_angle"));
        }
        case K::spherical_surface: {
            const List p = params(e, 3);
            return SphericalSurface(frame(deref(p[1], "position")), length(p[2], "radius"));
        }
        case K::toroidal_surface:
        case K::degenerate_toroidal_surface: {
            const List p = params(e, 4);
            const double major = length(p[2], "major_radius");
            const double minor = length(p[3], "minor_radius");
            // A tube wider than its distance from the axis passes through itself (a spindle
            // torus); STEP writes it as a DEGENERATE_TOROIDAL_SURFACE, whose faces keep to
            // one side. One that just reaches the axis (a horn torus: a wire bent round a
            // point) is regular but there, like a sphere's pole.
            const bool degenerate = kind_of(e) == K::degenerate_toroidal_surface;
            const double lin = r_.tolerance.linear();
            if (!degenerate && minor - major > lin)
                diag(ImportDiagnosticKind::invalid_geometry, Severity::warning, e,
                     "torus minor radius " + shortest(minor) + " exceeds its major radius " +
                         shortest(major) +
                         ": the surface passes through itself (a DEGENERATE_TOROIDAL_SURFACE "
                         "is the entity for that)");
            else if (degenerate && !(minor - major > lin))
                diag(ImportDiagnosticKind::invalid_geometry, Severity::warning, e,
                     "degenerate torus minor radius " + shortest(minor) +
                         " does not exceed its major radius " + shortest(major) +
                         " (a TOROIDAL_SURFACE is the entity for that)");
            return ToroidalSurface(frame(deref(p[1], "position")), major, minor);
        }
        case K::bspline_surface:
            return make_bspline_surface(e);
        case K::surface_of_revolution: {
            const List p = params(e, 3);
            const Entity ce = deref(p[1], "swept_curve");
            const CurveId c = curve(ce);
            if (!c.valid())
                throw follow_on(ce, "its swept curve " + ref_name(ce) + " failed");
            return SurfaceOfRevolution(r_.model.curve(c), axis1(deref(p[2], "axis_position")));
        }
        case K::surface_of_linear_extrusion: {
            const List p = params(e, 3);
            const Entity ce = deref(p[1], "swept_curve");
            const CurveId c = curve(ce);
            if (!c.valid())
                throw follow_on(ce, "its swept curve " + ref_name(ce) + " failed");
            const Entity ve = deref(p[2], "extrusion_axis");
            expect(ve, K::vector, "extrusion_axis");
            const List vp = params(ve, 3);
            const Vector3 d = direction(deref(vp[1], "orientation"));
            return SurfaceOfExtrusion(r_.model.curve(c), d * length(vp[2], "magnitude"));
        }
        case K::offset_surface: {
            const List p = params(e, 3);
            const Entity be = deref(p[1], "basis_surface");
            const SurfaceId b = surface(be);
            if (!b.valid())
                throw follow_on(be, "its basis surface " + ref_name(be) + " failed");
            return offset(r_.model.surface(b), length(p[2], "distance"));
        }
        default:
            break;
    }
    throw MapError{ImportDiagnosticKind::unsupported_entity,
                   "surface: " + ref_name(e) + " is not a supported surface"};
}

Surface Importer::make_bspline_surface(const Entity& e) {
    const std::string_view form = bspline_form(e, "B_SPLINE_SURFACE_WITH_KNOTS", "BEZIER_SURFACE",
                                               "UNIFORM_SURFACE", "QUASI_UNIFORM_SURFACE");
    if (form.empty())
        throw MapError{ImportDiagnosticKind::unsupported_entity,
                       "B-spline surface without a knot form"};
    List base;
    std::size_t o = 0;
    if (e.is_complex()) {
        base = partial_params(e, "B_SPLINE_SURFACE", 7);
    } else {
        base = params(e, form == "KNOTS" ? 13 : 8);
        o = 1;
    }
    const std::int64_t ud = integer(base[o], "u_degree");
    const std::int64_t vd = integer(base[o + 1], "v_degree");
    if (ud < 1 || ud > kMaxBSplineDegree || vd < 1 || vd > kMaxBSplineDegree)
        throw MapError{ImportDiagnosticKind::invalid_nurbs, "degree out of range"};
    const List rows = list(base[o + 2], "control_points_list");
    const std::size_t nu = rows.size();
    std::size_t nv = 0;
    std::vector<Point3> poles;
    for (const Value row : rows) {
        const List r = list(row, "control point row");
        if (nv == 0)
            nv = r.size();
        if (r.size() != nv || nv == 0)
            throw MapError{ImportDiagnosticKind::invalid_nurbs,
                           "control point rows of unequal length"};
        for (const Value v : r)
            poles.push_back(point(deref(v, "control point")));
    }
    std::vector<double> uk, vk;
    if (form == "KNOTS") {
        const List kp = e.is_complex() ? partial_params(e, "B_SPLINE_SURFACE_WITH_KNOTS", 4) : base;
        const std::size_t ko = e.is_complex() ? 0 : 8;
        auto expand_one = [&](const Value& mv, const Value& kv, std::int64_t deg) {
            const List ml = list(mv, "multiplicities");
            const List kl = list(kv, "knots");
            if (ml.size() != kl.size())
                throw MapError{ImportDiagnosticKind::invalid_nurbs,
                               "multiplicity and knot counts differ"};
            std::vector<double> values;
            std::vector<int> mults;
            for (std::size_t i = 0; i < kl.size(); ++i) {
                values.push_back(number(kl[i], "knot"));
                const std::int64_t m = integer(ml[i], "multiplicity");
                if (m < 1 || m > deg + 1)
                    throw MapError{ImportDiagnosticKind::invalid_nurbs,
                                   "knot multiplicity out of range"};
                mults.push_back(static_cast<int>(m));
            }
            return knots::expand(values, mults);
        };
        uk = expand_one(kp[ko], kp[ko + 2], ud);
        vk = expand_one(kp[ko + 1], kp[ko + 3], vd);
    } else {
        uk = implied_knots(form, static_cast<int>(ud), nu);
        vk = implied_knots(form, static_cast<int>(vd), nv);
    }
    std::vector<double> weights;
    if (e.is_complex() && e.find_partial("RATIONAL_B_SPLINE_SURFACE")) {
        const List w = list(partial_params(e, "RATIONAL_B_SPLINE_SURFACE", 1)[0], "weights_data");
        if (w.size() != nu)
            throw MapError{ImportDiagnosticKind::invalid_nurbs,
                           "weight rows differ from pole rows"};
        for (const Value row : w) {
            const List r = list(row, "weight row");
            if (r.size() != nv)
                throw MapError{ImportDiagnosticKind::invalid_nurbs,
                               "weight row of the wrong length"};
            for (const Value v : r)
                weights.push_back(number(v, "weight"));
        }
    }
    const auto problems = topology::check_bspline_surface_data(
        static_cast<int>(ud), static_cast<int>(vd), uk, vk, nu, nv, weights);
    if (!problems.empty())
        throw MapError{ImportDiagnosticKind::invalid_nurbs, problems.front().message};
    return BSplineSurface(static_cast<int>(ud), static_cast<int>(vd), std::move(uk), std::move(vk),
                          static_cast<int>(nu), static_cast<int>(nv), std::move(poles),
                          std::move(weights));
}

}  // namespace brepscope::step::import_detail
