// Points, directions and the axis placements built from them, in model units.

#include "importer.hpp"

namespace brepscope::step::import_detail {

Point3 Importer::point(const Entity& e) {
    require_kind(e, kind_of(e) == K::cartesian_point, "a CARTESIAN_POINT");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return points_[s];
    if (s == kFailed)
        throw follow_on(e, "uses failed point #" + std::to_string(e.id()));
    Point3 p = Point3::Zero();
    const bool ok = guarded(e, [&] {
        expect(e, K::cartesian_point, "point");
        const List c = list(params(e, 2)[1], "coordinates");
        if (c.empty() || c.size() > 3)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "a point needs 1 to 3 coordinates"};
        for (std::size_t i = 0; i < c.size(); ++i)
            p[static_cast<Eigen::Index>(i)] = number(c[i], "coordinate") * scale_;
        if (!(p.cwiseAbs().maxCoeff() <= resolved_limit()))
            throw MapError{ImportDiagnosticKind::invalid_geometry,
                           beyond_limit("coordinate", p.cwiseAbs().maxCoeff())};
    });
    if (!ok) {
        s = kFailed;
        throw follow_on(e, "uses failed point #" + std::to_string(e.id()));
    }
    s = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    ++r_.brep_entities;
    return p;
}

Vector3 Importer::direction(const Entity& e) {
    used_[e.index()] = 1;
    expect(e, K::direction, "direction");
    const List c = list(params(e, 2)[1], "direction_ratios");
    if (c.empty() || c.size() > 3)
        throw MapError{ImportDiagnosticKind::wrong_parameter, "a direction needs 1 to 3 ratios"};
    Vector3 d = Vector3::Zero();
    for (std::size_t i = 0; i < c.size(); ++i)
        d[static_cast<Eigen::Index>(i)] = number(c[i], "direction ratio");
    const double n = d.norm();
    if (!(n > 0.0))
        throw MapError{ImportDiagnosticKind::invalid_geometry, "zero direction " + ref_name(e)};
    return d / n;
}

Frame Importer::frame(const Entity& e) {
    used_[e.index()] = 1;
    const K k = kind_of(e);
    if (k == K::axis2_placement_3d) {
        const List p = params(e, 4);
        const Point3 o = point(deref(p[1], "location"));
        const Vector3 z = p[2].is_omitted() ? Vector3::UnitZ() : direction(deref(p[2], "axis"));
        Vector3 x;
        if (p[3].is_omitted()) {
            // ISO 10303-42 first_proj_axis: (1, 0, 0) unless the axis is along it.
            const Tolerance tol;
            x = tol.parallel(z, Vector3::UnitX()) ? Vector3::UnitZ() : Vector3::UnitX();
        } else {
            x = direction(deref(p[3], "ref_direction"));
        }
        return Frame(o, z, x);
    }
    if (k == K::axis2_placement_2d) {
        const List p = params(e, 3);
        const Point3 o = point(deref(p[1], "location"));
        const Vector3 x =
            p[2].is_omitted() ? Vector3::UnitX() : direction(deref(p[2], "ref_direction"));
        return Frame(o, Vector3::UnitZ(), x);
    }
    throw MapError{ImportDiagnosticKind::wrong_entity_type,
                   "placement: " + ref_name(e) + " is not an AXIS2_PLACEMENT"};
}

Axis Importer::axis1(const Entity& e) {
    used_[e.index()] = 1;
    expect(e, K::axis1_placement, "axis");
    const List p = params(e, 3);
    const Point3 o = point(deref(p[1], "location"));
    const Vector3 d = p[2].is_omitted() ? Vector3::UnitZ() : direction(deref(p[2], "axis"));
    return Axis::make(o, d);
}

}  // namespace brepscope::step::import_detail
