// P-curves (ImportOptions::attach_pcurves): a coedge's curve in its face's (u, v), taken
// from the file's PCURVE or SURFACE_CURVE when it agrees with the edge.

#include "importer.hpp"

#include "brepscope/kernel/knot_vector.hpp"
#include "bspline_forms.hpp"

namespace brepscope::step::import_detail {

std::pair<double, double> Importer::uv_scale(const Surface& s) const {
    // Factors from the file's (u, v) to the kernel's: angles to radians, lengths to the model
    // unit, B-spline parameters unchanged; a swept surface's u is its curve's parameter.
    return std::visit(
        [&](const auto& g) -> std::pair<double, double> {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, Plane>)
                return {scale_, scale_};
            else if constexpr (std::is_same_v<G, CylindricalSurface> ||
                               std::is_same_v<G, ConicalSurface>)
                return {angle_, scale_};
            else if constexpr (std::is_same_v<G, SphericalSurface> ||
                               std::is_same_v<G, ToroidalSurface>)
                return {angle_, angle_};
            else if constexpr (std::is_same_v<G, BSplineSurface>)
                return {1.0, 1.0};
            else if constexpr (std::is_same_v<G, SurfaceOfRevolution>)
                return {param_scale(g.swept_curve()), angle_};
            else if constexpr (std::is_same_v<G, SurfaceOfExtrusion>)
                return {param_scale(g.swept_curve()), scale_};
            else
                return uv_scale(basis(g));
        },
        s);
}

std::optional<topology::PCurve> Importer::pcurve_2d(const Entity& c2d, const Surface& s,
                                                    const Curve& c3d) {
    // The kernel evaluates p-curves at the edge's 3D parameter t; the file at its own, t_f,
    // with t = ps * t_f (conic parameters are angles in the file's unit).
    const std::pair<double, double> scale = uv_scale(s);
    const double su = scale.first, sv = scale.second;
    const double ps = param_scale(c3d);
    auto raw2 = [&](const Entity& e, K k) {
        expect(e, k, "2D point or direction");
        const List c = list(params(e, 2)[1], "coordinates");
        if (c.size() != 2)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "a 2D p-curve point needs 2 coordinates"};
        return Vector2(number(c[0], "u"), number(c[1], "v"));
    };
    auto uv = [&](const Vector2& p) { return Vector2(p.x() * su, p.y() * sv); };
    const K k = kind_of(c2d);
    if (k == K::line) {
        const List p = params(c2d, 3);
        const Vector2 o = raw2(deref(p[1], "pnt"), K::cartesian_point);
        const Entity ve = deref(p[2], "dir");
        expect(ve, K::vector, "dir");
        const List vp = params(ve, 3);
        const Vector2 d = raw2(deref(vp[1], "orientation"), K::direction).normalized() *
                          number(vp[2], "magnitude");
        return topology::PLine{uv(o), uv(d) / ps};
    }
    if (k == K::circle || k == K::ellipse) {
        // A 2D conic's own parameter is an angle in the file's unit: in radians it is
        // t * angle_ / ps, which a PConic can only express when that factor is 1.
        // The factor is exactly 1 (both angles) or the angle unit itself (a line's edge in
        // a degree file, about 0.017): any threshold between the two separates them.
        constexpr double kSameFactor = 1e-9;
        if (std::abs(angle_ / ps - 1.0) > kSameFactor)
            return std::nullopt;
        const List p = params(c2d, k == K::circle ? 3 : 4);
        const Entity pl = deref(p[1], "position");
        expect(pl, K::axis2_placement_2d, "position");
        const List pp = params(pl, 3);
        const Vector2 c = raw2(deref(pp[1], "location"), K::cartesian_point);
        const Vector2 x =
            pp[2].is_omitted()
                ? Vector2::UnitX()
                : Vector2(raw2(deref(pp[2], "ref_direction"), K::direction).normalized());
        const Vector2 y(-x.y(), x.x());
        const double a = number(p[2], "radius");
        const double b = k == K::circle ? a : number(p[3], "semi_axis_2");
        return topology::PConic{uv(c), uv(a * x), uv(b * y)};
    }
    if (k == K::bspline_curve && bspline_form(c2d, "B_SPLINE_CURVE_WITH_KNOTS", "BEZIER_CURVE",
                                              "UNIFORM_CURVE", "QUASI_UNIFORM_CURVE") == "KNOTS") {
        const bool complex = c2d.is_complex();
        const List base = complex ? partial_params(c2d, "B_SPLINE_CURVE", 5) : params(c2d, 9);
        const std::size_t o = complex ? 0 : 1;
        const auto degree = static_cast<int>(integer(base[o], "degree"));
        std::vector<Point2> poles;
        for (const Value v : list(base[o + 1], "control_points_list"))
            poles.push_back(uv(raw2(deref(v, "control point"), K::cartesian_point)));
        const List kp = complex ? partial_params(c2d, "B_SPLINE_CURVE_WITH_KNOTS", 2) : base;
        const std::size_t ko = complex ? 0 : 6;
        const List ml = list(kp[ko], "knot_multiplicities");
        const List kl = list(kp[ko + 1], "knots");
        if (ml.size() != kl.size())
            return std::nullopt;
        std::vector<double> values;
        std::vector<int> mults;
        for (std::size_t i = 0; i < kl.size(); ++i) {
            values.push_back(number(kl[i], "knot") * ps);
            mults.push_back(static_cast<int>(integer(ml[i], "multiplicity")));
        }
        std::vector<double> weights;
        if (complex && c2d.find_partial("RATIONAL_B_SPLINE_CURVE"))
            for (const Value v :
                 list(partial_params(c2d, "RATIONAL_B_SPLINE_CURVE", 1)[0], "weights_data"))
                weights.push_back(number(v, "weight"));
        return topology::make_pbspline(degree, knots::expand(values, mults), poles,
                                       std::move(weights));
    }
    return std::nullopt;
}

void Importer::attach_pcurves(topology::LoopId l, EntityIndex surface_entity) {
    // Samples for the same-parameter check of a file p-curve against its edge.
    constexpr int kCheckSamples = 9;
    topology::Model& m = r_.model;
    const auto hs = topology::loop_half_edges(m, l);
    const Surface& s = m.face_surface(m.loop(l).face);
    const double accept = kPCurveAcceptance * r_.tolerance.linear();
    std::vector<std::vector<topology::PCurve>> cand(hs.size());
    for (std::size_t i = 0; i < hs.size(); ++i) {
        const topology::Edge& e = m.edge(m.half_edge(hs[i]).edge);
        const std::size_t ei = m.half_edge(hs[i]).edge.index();
        if (ei >= edge_geometry_.size() || edge_geometry_[ei] == kNoGeometry)
            continue;
        const Entity ge = t_[edge_geometry_[ei]];
        if (kind_of(ge) != K::surface_curve)
            continue;
        guarded(ge, [&] {
            const List p = params(ge, 3);
            if (!p[2].is_list())
                return;
            for (const Value v : p[2].as_list()) {
                const auto pc = v.is_reference() ? v.referenced_entity() : std::nullopt;
                if (!pc || kind_of(*pc) != K::pcurve)
                    continue;
                const List pp = params(*pc, 3);
                if (pp[1].referenced_index() != std::optional<EntityIndex>(surface_entity))
                    continue;
                bool kept = false;
                guarded(*pc, [&] {
                    const Entity dr = deref(pp[2], "reference_to_curve");
                    const List items = list(params(dr, 3)[1], "items");
                    if (items.empty())
                        return;
                    const Curve& c3 = m.curve(e.curve);
                    auto c = pcurve_2d(deref(items[0], "p-curve"), s, c3);
                    if (c &&
                        topology::pcurve_deviation(s, *c, c3, e.range, kCheckSamples) <= accept) {
                        cand[i].push_back(std::move(*c));
                        kept = true;
                    }
                });
                if (!kept)
                    ++r_.pcurves_rejected;
            }
        });
    }
    // One candidate: it. Two (a seam's two p-curves, a period apart): the face lies on the
    // left of its loops in (u, v) (on the right when the face is reversed), so the use on the
    // lower side of the period runs so that the face is towards higher u (or v).
    const bool same_sense = m.face(m.loop(l).face).same_sense;
    std::vector<std::optional<topology::PCurve>> chosen(hs.size());
    for (std::size_t i = 0; i < hs.size(); ++i) {
        if (cand[i].size() == 1) {
            chosen[i] = cand[i][0];
        } else if (cand[i].size() == 2) {
            const double t0 = m.start_parameter(hs[i]), t1 = m.end_parameter(hs[i]);
            const double tm = 0.5 * (t0 + t1);
            const Point2 p0 = topology::point(cand[i][0], tm), p1 = topology::point(cand[i][1], tm);
            const Vector2 gap = p1 - p0;
            const bool u_seam = std::abs(gap.x()) >= std::abs(gap.y());
            const std::size_t low = (u_seam ? gap.x() : gap.y()) > 0.0 ? 0 : 1;
            // Direction of travel in (u, v) of the lower candidate.
            Vector2 d = topology::derivative(cand[i][low], tm);
            if (t1 < t0)
                d = -d;
            // Left normal (-d.y, d.x): its u (or v) component points into the face when the
            // lower candidate is the right one (for a face along its surface's normal).
            const double into = u_seam ? -d.y() : d.x();
            const bool lower = (into > 0.0) == same_sense;
            chosen[i] = cand[i][lower ? low : 1 - low];
        }
    }
    for (std::size_t i = 0; i < hs.size(); ++i) {
        if (!chosen[i])
            continue;
        m.set_pcurve(hs[i], m.add_pcurve(std::move(*chosen[i])));
        ++r_.pcurves_attached;
    }
}

}  // namespace brepscope::step::import_detail
