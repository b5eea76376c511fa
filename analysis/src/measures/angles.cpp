#include "brepscope/analysis/measures/angles.hpp"

#include <bit>
#include <cmath>
#include <numbers>
#include <variant>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Two edges leaving a vertex in the same tangent direction (an angle of 0 or 360: edges
// meeting tangentially) are told apart by their chords over this fraction of each edge's
// parameter range, which bend away from the common tangent to the side they lie on.
constexpr double kCuspChordFraction = 1e-3;
// Tangent angles closer than this to 0 or 360 degrees are decided by the chords (radians):
// far above round-off in the atan2, far below any modelled angle.
constexpr double kCuspAngle = 1e-7;

bool skipped(const Model& m, EdgeId e) {
    return is_seam(m, e) || is_degenerate(m, e) || !m.contains(m.edge(e).curve);
}

// Surface parameters of the point at curve parameter t of half-edge h on its face.
Point2 uv_on_face(const Model& m, HalfEdgeId h, double t, const Tolerance& tol) {
    const HalfEdge& he = m.half_edge(h);
    const Surface& s = m.face_surface(face_of(m, h));
    if (m.contains(he.pcurve)) {
        return point(m.pcurve(he.pcurve), t);
    }
    const Point3 p = point(m.curve(m.edge(he.edge).curve), t);
    const SurfaceProjection pr = project(s, p, tol);
    return {pr.u, pr.v};
}

// On one of the surface's singular iso-lines (within the parametric tolerance).
bool on_singular_line(const Surface& s, double u, double v, const Tolerance& tol) {
    for (const Singularity& sg : singularities(s, tol)) {
        const double at = sg.iso == Singularity::Iso::u_constant ? u : v;
        if (tol.same_parameter(at, sg.parameter)) {
            return true;
        }
    }
    return false;
}

// The surface normal as the header defines it. The analytic kinds' closed forms need no
// derivatives; an offset surface's normal is its basis's.
std::optional<Vector3> surface_normal(const Surface& s, double u, double v, const Tolerance& tol) {
    if (const auto* off = std::get_if<OffsetSurface>(&s)) {
        return surface_normal(basis(*off), u, v, tol);
    }
    const bool general = std::holds_alternative<BSplineSurface>(s) ||
                         std::holds_alternative<SurfaceOfRevolution>(s) ||
                         std::holds_alternative<SurfaceOfExtrusion>(s);
    if (!general) {
        return unit_normal(s, u, v, tol);
    }
    const SurfaceDerivatives d = first_derivatives(s, u, v);
    const Vector3 n = d.du.cross(d.dv);
    if (!(n.squaredNorm() > 0.0) || tol.parallel(d.du, d.dv) || on_singular_line(s, u, v, tol)) {
        return unit_normal(s, u, v, tol);
    }
    return n.normalized();
}

std::optional<Vector3> face_normal(const Model& m, HalfEdgeId h, double t, const Tolerance& tol,
                                   const FaceSides& sides) {
    const FaceId f = face_of(m, h);
    const Point2 uv = sides.uv_on_face(m, h, t, tol);
    auto n = surface_normal(m.face_surface(f), uv.x(), uv.y(), tol);
    if (n && !sides.along_surface_normal(m, f)) {
        *n = -*n;
    }
    return n;
}

// Direction of travel of h at curve parameter t.
Vector3 travel(const Model& m, HalfEdgeId h, double t) {
    const Curve& c = m.curve(m.edge(m.half_edge(h).edge).curve);
    const double sign = m.start_parameter(h) <= m.end_parameter(h) ? 1.0 : -1.0;
    return sign * derivatives(c, t).d1;
}

double ccw_angle(const Vector3& a, const Vector3& b, const Vector3& n) {
    double ang = std::atan2(n.dot(a.cross(b)), a.dot(b));
    if (ang < 0.0) {
        ang += 2.0 * std::numbers::pi;
    }
    return ang;
}

Vector3 in_plane(const Vector3& v, const Vector3& n) {
    return v - v.dot(n) * n;
}

}  // namespace

FaceSides::FaceSides(const Model& m, const Tolerance& tol)
    : model_(&m), tol_(tol), side_(m.face_capacity(), 0) {}

FaceSides::FaceSides(const Model& m, const Tolerance& tol, KnownSide known)
    : model_(&m), tol_(tol), side_(m.face_capacity(), 0), known_(std::move(known)) {}

Point2 FaceSides::uv_on_face(const Model& m, HalfEdgeId h, double t, const Tolerance& tol) const {
    if (model_ != &m || !(tol == tol_)) {
        return measures::uv_on_face(m, h, t, tol);
    }
    const std::pair<std::uint32_t, std::uint64_t> key{static_cast<std::uint32_t>(h.index()),
                                                      std::bit_cast<std::uint64_t>(t)};
    const auto it = feet_.find(key);
    if (it != feet_.end()) {
        return it->second;
    }
    return feet_.emplace(key, measures::uv_on_face(m, h, t, tol)).first->second;
}

bool FaceSides::along_surface_normal(const Model& m, FaceId f) const {
    if (model_ == nullptr || f.index() >= side_.size()) {
        return m.face(f).same_sense;
    }
    std::int8_t& side = side_[f.index()];
    if (side == 0 && known_) {
        if (const std::optional<bool> along = known_(f)) {
            side = *along ? 1 : -1;
        }
    }
    if (side == 0) {
        // The edges sampled as the mass properties sample them for the same decision
        // (MassOptions::orient_by_loops), so both read a face the same way.
        if (!sampling_) {
            const MassOptions mass;
            TessellationOptions topt = mass.tessellation;
            topt.chordal_deviation = mass.relative_chordal_deviation * model_size(*model_);
            sampling_ = std::make_shared<const ModelSampling>(sample_edges(*model_, tol_, topt));
        }
        const FaceDomain dom = face_domain(*model_, f, *sampling_, tol_);
        const bool along = dom.ok() ? dom.normal_along_uv : model_->face(f).same_sense;
        side = along ? 1 : -1;
    }
    return side > 0;
}

std::optional<double> vertex_angle(const Model& m, HalfEdgeId in, const Tolerance& tol,
                                   const FaceSides& sides) {
    return vertex_angle(m, in, m.half_edge(in).next, tol, sides);
}

std::optional<double> vertex_angle(const Model& m, HalfEdgeId in, HalfEdgeId out,
                                   const Tolerance& tol, const FaceSides& sides) {
    if (!m.contains(out) || skipped(m, m.half_edge(in).edge) || skipped(m, m.half_edge(out).edge)) {
        return std::nullopt;
    }
    const double t_in = m.end_parameter(in), t_out = m.start_parameter(out);
    const auto n = face_normal(m, out, t_out, tol, sides);
    if (!n) {
        return std::nullopt;
    }
    const Vector3 a = in_plane(travel(m, out, t_out), *n);
    const Vector3 b = in_plane(-travel(m, in, t_in), *n);
    if (tol.is_zero_vector(a) || tol.is_zero_vector(b)) {
        return std::nullopt;
    }
    double ang = ccw_angle(a, b, *n);
    if (ang < kCuspAngle || ang > 2.0 * std::numbers::pi - kCuspAngle) {
        // Tangential meeting: compare short chords instead of tangents.
        const VertexId v = m.end_vertex(in);
        const Point3 pv = m.vertex(v).point;
        const Curve& ci = m.curve(m.edge(m.half_edge(in).edge).curve);
        const Curve& co = m.curve(m.edge(m.half_edge(out).edge).curve);
        const double di = (m.start_parameter(in) - t_in) * kCuspChordFraction;
        const double dout = (m.end_parameter(out) - t_out) * kCuspChordFraction;
        const Vector3 ca = in_plane(point(co, t_out + dout) - pv, *n);
        const Vector3 cb = in_plane(point(ci, t_in + di) - pv, *n);
        if (!tol.is_zero_vector(ca) && !tol.is_zero_vector(cb)) {
            // 360 itself is outside [0, 360): the largest double below it stands for it.
            return ccw_angle(ca, cb, *n) < std::numbers::pi ? 0.0 : std::nextafter(360.0, 0.0);
        }
    }
    return ang * kRadToDeg;
}

std::vector<VertexAngle> loop_vertex_angles(const Model& m, LoopId l, const Tolerance& tol,
                                            const FaceSides& sides) {
    std::vector<VertexAngle> out;
    for (const HalfEdgeId h : loop_half_edges(m, l)) {
        if (const auto a = vertex_angle(m, h, tol, sides)) {
            out.push_back({h, m.half_edge(h).next, m.end_vertex(h), *a});
        }
    }
    return out;
}

std::optional<double> dihedral_angle(const Model& m, EdgeId e, double t, const Tolerance& tol,
                                     const FaceSides& sides) {
    if (skipped(m, e)) {
        return std::nullopt;
    }
    const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
    if (hs.size() != 2) {
        return std::nullopt;
    }
    const auto n1 = face_normal(m, hs[0], t, tol, sides);
    const auto n2 = face_normal(m, hs[1], t, tol, sides);
    if (!n1 || !n2) {
        return std::nullopt;
    }
    const Vector3 t1 = travel(m, hs[0], t), t2 = travel(m, hs[1], t);
    if (tol.is_zero_vector(t1) || tol.is_zero_vector(t2)) {
        return std::nullopt;
    }
    const Vector3 d1 = n1->cross(t1).normalized();
    const Vector3 d2 = n2->cross(t2).normalized();
    const Vector3 axis = -t1.normalized();
    return ccw_angle(d1, d2, axis) * kRadToDeg;
}

std::optional<double> dihedral_angle(const Model& m, EdgeId e, const Tolerance& tol,
                                     const FaceSides& sides) {
    const Edge& ed = m.edge(e);
    return dihedral_angle(m, e, 0.5 * (ed.range.lo + ed.range.hi), tol, sides);
}

}  // namespace brepscope::analysis::measures
