#include "cyclic_faces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/same_geometry.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/queries.hpp"

#include "axis_frame.hpp"
#include "rotation_match.hpp"

namespace brepscope::analysis {

using topology::CurveId;
using topology::EdgeId;
using topology::FaceId;
using topology::LoopId;
using topology::Model;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Curve kinds are the Curve variant's indices; a degenerate edge (a pole) is one more.
constexpr std::uint32_t kDegenerateKind = std::variant_size_v<Curve>;
constexpr std::uint32_t kKeySeparator = 0xffffffffu;

// The edges of a loop that are not seams, in loop order.
std::vector<EdgeId> loop_edges(const Model& m, LoopId loop) {
    std::vector<EdgeId> out;
    for (const auto h : topology::loop_half_edges(m, loop)) {
        const EdgeId e = m.half_edge(h).edge;
        if (!topology::is_seam(m, e))
            out.push_back(e);
    }
    return out;
}

bool axisymmetric_edge(const Model& m, EdgeId e, const Axis& axis, const Tolerance& tol) {
    const topology::Edge& ed = m.edge(e);
    return ed.degenerate || !ed.curve.valid() || is_axisymmetric(m.curve(ed.curve), axis, tol);
}

// A loop's boundaries as a writer without seams would write them: the runs of non-seam
// edges between seam uses, joined end to start at common vertices into closed cycles. A
// seam joins a band's two rims, or a rim and a feature the seam happens to run into, into
// one loop; read without it they are separate boundaries. A loop of seams only (a whole
// sphere) gives one empty cycle; runs that close into no cycle give nullopt.
std::optional<std::vector<std::vector<EdgeId>>> seamless_cycles(const Model& m, LoopId loop) {
    const std::vector<topology::HalfEdgeId> hs = topology::loop_half_edges(m, loop);
    std::vector<std::vector<topology::HalfEdgeId>> runs;
    std::size_t first_seam = hs.size();
    for (std::size_t i = 0; i < hs.size(); ++i) {
        if (topology::is_seam(m, m.half_edge(hs[i]).edge)) {
            first_seam = i;
            break;
        }
    }
    if (first_seam == hs.size()) {
        return std::vector<std::vector<EdgeId>>{loop_edges(m, loop)};
    }
    // Runs in loop order, starting after a seam so that none wraps round the loop's start.
    for (std::size_t k = 1; k <= hs.size(); ++k) {
        const topology::HalfEdgeId h = hs[(first_seam + k) % hs.size()];
        if (topology::is_seam(m, m.half_edge(h).edge)) {
            if (!runs.empty() && !runs.back().empty())
                runs.emplace_back();
            continue;
        }
        if (runs.empty())
            runs.emplace_back();
        runs.back().push_back(h);
    }
    while (!runs.empty() && runs.back().empty())
        runs.pop_back();
    std::vector<std::vector<EdgeId>> cycles;
    std::vector<bool> used(runs.size(), false);
    for (std::size_t r = 0; r < runs.size(); ++r) {
        if (used[r])
            continue;
        used[r] = true;
        std::vector<EdgeId> cycle;
        const topology::VertexId start = m.start_vertex(runs[r].front());
        std::size_t cur = r;
        for (;;) {
            for (const topology::HalfEdgeId h : runs[cur])
                cycle.push_back(m.half_edge(h).edge);
            const topology::VertexId end = m.end_vertex(runs[cur].back());
            if (end == start)
                break;
            std::size_t next = runs.size();
            for (std::size_t q = 0; q < runs.size(); ++q) {
                if (!used[q] && m.start_vertex(runs[q].front()) == end) {
                    next = q;
                    break;
                }
            }
            if (next == runs.size())
                return std::nullopt;
            used[next] = true;
            cur = next;
        }
        cycles.push_back(std::move(cycle));
    }
    if (cycles.empty())
        cycles.emplace_back();
    return cycles;
}

// Whether a boundary goes round the axis (a rim) rather than enclosing a patch beside it
// (a hole): its points cover more than half a turn about the axis.
bool winds(const Model& m, const std::vector<EdgeId>& edges, const AxisFrame& frame) {
    std::vector<Point3> pts;
    for (const EdgeId e : edges)
        edge_samples(m, e, pts);
    std::vector<double> angles;
    for (const Point3& p : pts)
        angles.push_back(frame.polar_angle(p));
    return covering_arc(std::move(angles)).span > std::numbers::pi;
}

bool has_pole(const Model& m, const std::vector<EdgeId>& edges) {
    return std::any_of(edges.begin(), edges.end(), [&](EdgeId e) { return m.edge(e).degenerate; });
}

// A point of a closed curve that moves with it under rotation whatever its parametrisation:
// a conic's centre, a B-spline's pole centroid (exact for the same poles), else `fallback`.
Point3 curve_anchor(const Curve& c, const Point3& fallback) {
    if (const auto* k = std::get_if<Circle>(&c))
        return k->center();
    if (const auto* k = std::get_if<Ellipse>(&c))
        return k->frame().origin();
    if (const auto* k = std::get_if<BSplineCurve>(&c)) {
        Vector3 sum = Vector3::Zero();
        for (const Point3& p : k->poles())
            sum += p;
        return Point3(sum / static_cast<double>(k->poles().size()));
    }
    return fallback;
}

}  // namespace

std::string_view to_string(FaceClass c) {
    switch (c) {
        case FaceClass::axisymmetric:
            return "axisymmetric";
        case FaceClass::pseudo_axisymmetric:
            return "pseudo_axisymmetric";
        case FaceClass::cyclic:
            return "cyclic";
        case FaceClass::non_axisymmetric:
            break;
    }
    return "non_axisymmetric";
}

FaceClass axisymmetric_class(const Model& m, FaceId face, const Axis& axis, const Tolerance& tol) {
    const Surface& s = m.face_surface(face);
    if (!is_axisymmetric(s, axis, tol))
        return FaceClass::non_axisymmetric;
    const AxisFrame frame = AxisFrame::about(axis);
    std::size_t peripheral = 0;
    double peripheral_radius = 0.0;
    std::vector<std::vector<EdgeId>> features;  // non-axisymmetric boundaries, seams left out
    for (const LoopId l : topology::face_loops(m, face)) {
        const topology::Loop& lp = m.loop(l);
        if (!lp.first.valid()) {
            // A vertex loop: a pole on the axis is peripheral, a point elsewhere a feature.
            if (tol.is_zero(frame.radius(m.vertex(lp.vertex).point)))
                ++peripheral;
            else
                return FaceClass::non_axisymmetric;
            continue;
        }
        const auto cycles = seamless_cycles(m, l);
        if (!cycles)
            return FaceClass::non_axisymmetric;
        for (const std::vector<EdgeId>& edges : *cycles) {
            if (std::all_of(edges.begin(), edges.end(),
                            [&](EdgeId e) { return axisymmetric_edge(m, e, axis, tol); })) {
                ++peripheral;
                for (const EdgeId e : edges) {
                    if (const auto* c = m.edge(e).curve.valid()
                                            ? std::get_if<Circle>(&m.curve(m.edge(e).curve))
                                            : nullptr)
                        peripheral_radius = std::max(peripheral_radius, c->radius());
                }
            } else if (has_pole(m, edges) || (cycles->size() > 1 && winds(m, edges, frame))) {
                // A feature reaching a pole or running round the axis (a rim that a seam
                // joined to the rest of the loop): the outer boundary is not axisymmetric.
                return FaceClass::non_axisymmetric;
            } else {
                features.push_back(edges);
            }
        }
    }
    if (peripheral == 0)
        return FaceClass::non_axisymmetric;
    if (features.empty())
        return FaceClass::axisymmetric;
    if (std::holds_alternative<Plane>(s)) {
        // On a plane a feature loop may be the outer boundary (a square plate with a
        // central hole): it must lie inside a peripheral circle to be a hole.
        for (const std::vector<EdgeId>& edges : features) {
            std::vector<Point3> pts;
            for (const EdgeId e : edges)
                edge_samples(m, e, pts);
            for (const Point3& p : pts) {
                if (frame.radius(p) >= peripheral_radius - tol.linear())
                    return FaceClass::non_axisymmetric;
            }
        }
    }
    return FaceClass::pseudo_axisymmetric;
}

struct CyclicMatcher::Boundary {
    struct BoundaryEdge {
        EdgeId edge;
        CurveId curve;
        Point3 start, end;
        /// A closed edge's vertex is where its curve's parametrisation starts, which a
        /// rotated copy need not share: it is found by a point of the curve itself.
        bool closed = false;
        Point3 anchor;  ///< the lookup point: start, or a closed curve's centre
        std::uint32_t kind = 0;
        bool axisymmetric = false;
    };
    std::vector<BoundaryEdge> edges;
    /// x coordinate of every edge end, with the edge's index, sorted: the rotated ends of
    /// one face are looked up in the other's in O(log n).
    std::vector<std::pair<double, std::uint32_t>> by_x;
    FaceSignature signature;
    FaceId face;
    /// A point of the face's boundary where its surface has a normal, and the surface
    /// normal there; with the face's side (same_orientation) its outward normal: how a face's
    /// orientation is compared whatever its surface's parametrisation.
    std::optional<Point3> probe;
    Vector3 probe_normal = Vector3::Zero();
};

CyclicMatcher::CyclicMatcher(const Model& model, const Axis& axis, const Tolerance& tol)
    : model_(model),
      axis_{axis.origin, axis.direction.normalized()},
      tol_(tol),
      own_sides_(std::make_unique<measures::FaceSides>(model, tol)),
      sides_(own_sides_.get()),
      cache_(model.face_capacity()) {}

CyclicMatcher::CyclicMatcher(const Model& model, const Axis& axis, const Tolerance& tol,
                             const measures::FaceSides& sides)
    : model_(model),
      axis_{axis.origin, axis.direction.normalized()},
      tol_(tol),
      sides_(&sides),
      cache_(model.face_capacity()) {}

CyclicMatcher::~CyclicMatcher() = default;

const CyclicMatcher::Boundary& CyclicMatcher::boundary(FaceId face) {
    auto& slot = cache_.at(face.index());
    if (slot)
        return *slot;
    auto b = std::make_unique<Boundary>();
    b->face = face;
    const AxisFrame frame = AxisFrame::about(axis_);
    const Surface& s = model_.face_surface(face);
    std::vector<std::uint32_t> loop_sizes;
    std::vector<std::uint32_t> kinds(kDegenerateKind + 1, 0);
    bool any_vertex = false;
    auto extend = [&](const Point3& p) {
        const double r = frame.radius(p), h = frame.height(p);
        FaceSignature& sig = b->signature;
        if (!any_vertex) {
            sig.r_min = sig.r_max = r;
            sig.h_min = sig.h_max = h;
            any_vertex = true;
        }
        sig.r_min = std::min(sig.r_min, r);
        sig.r_max = std::max(sig.r_max, r);
        sig.h_min = std::min(sig.h_min, h);
        sig.h_max = std::max(sig.h_max, h);
    };
    for (const LoopId l : topology::face_loops(model_, face)) {
        const std::vector<EdgeId> edges = loop_edges(model_, l);
        loop_sizes.push_back(static_cast<std::uint32_t>(edges.size()));
        if (!model_.loop(l).first.valid())
            extend(model_.vertex(model_.loop(l).vertex).point);
        for (const EdgeId e : edges) {
            const topology::Edge& ed = model_.edge(e);
            Boundary::BoundaryEdge be;
            be.edge = e;
            be.curve = ed.degenerate ? CurveId{} : ed.curve;
            be.start = model_.vertex(ed.start).point;
            be.end = model_.vertex(ed.end).point;
            be.kind = be.curve.valid() ? static_cast<std::uint32_t>(model_.curve(be.curve).index())
                                       : kDegenerateKind;
            be.axisymmetric = axisymmetric_edge(model_, e, axis_, tol_);
            be.closed = be.curve.valid() && ed.start == ed.end;
            be.anchor = be.closed ? curve_anchor(model_.curve(be.curve), be.start) : be.start;
            ++kinds[be.kind];
            extend(be.anchor);
            if (!be.closed)
                extend(be.end);
            const auto index = static_cast<std::uint32_t>(b->edges.size());
            b->by_x.emplace_back(be.anchor.x(), index);
            if (!be.closed && !tol_.same_point(be.start, be.end))
                b->by_x.emplace_back(be.end.x(), index);
            b->edges.push_back(be);
        }
    }
    std::sort(b->by_x.begin(), b->by_x.end());
    std::sort(loop_sizes.begin(), loop_sizes.end());
    // The orientation probe: the middle of the first edge where the surface has a normal.
    for (const auto& be : b->edges) {
        if (!be.curve.valid())
            continue;
        const Interval range = model_.edge(be.edge).range;
        if (!range.is_bounded())
            continue;
        const Point3 mid = point(model_.curve(be.curve), 0.5 * (range.lo + range.hi));
        const SurfaceProjection on = project(s, mid, tol_);
        if (const auto n = unit_normal(s, on.u, on.v, tol_)) {
            b->probe = on.point;
            b->probe_normal = *n;
            break;
        }
    }
    // The key holds no sense flag: a face and its copy may be written on reversed surfaces
    // with opposite senses (same_orientation compares the faces' normals instead).
    auto& key = b->signature.key;
    key.push_back(static_cast<std::uint32_t>(s.index()));
    key.push_back(static_cast<std::uint32_t>(loop_sizes.size()));
    key.insert(key.end(), loop_sizes.begin(), loop_sizes.end());
    key.push_back(kKeySeparator);
    key.insert(key.end(), kinds.begin(), kinds.end());
    slot = std::move(b);
    return *slot;
}

const FaceSignature& CyclicMatcher::signature(FaceId face) {
    return boundary(face).signature;
}

bool CyclicMatcher::same_signature(FaceId a, FaceId b) {
    const FaceSignature& sa = signature(a);
    const FaceSignature& sb = signature(b);
    return sa.key == sb.key && tol_.same_length(sa.r_min, sb.r_min) &&
           tol_.same_length(sa.r_max, sb.r_max) && tol_.same_length(sa.h_min, sb.h_min) &&
           tol_.same_length(sa.h_max, sb.h_max);
}

std::vector<double> CyclicMatcher::candidate_angles(const Boundary& a, const Boundary& b,
                                                    bool self) {
    std::vector<double> out;
    const Surface& sa = model_.face_surface(a.face);
    const Surface& sb = model_.face_surface(b.face);
    bool from_boundary = false;
    if (is_axisymmetric(sa, axis_, tol_)) {
        // Table 1 leaves every angle open (a plane normal to the axis, a cylinder on it);
        // the boundary fixes it.
        from_boundary =
            is_axisymmetric(sb, axis_, tol_) && same_surface(sa, sb, tol_, Orientation::ignore);
        if (!from_boundary)
            return out;
    } else {
        const RotationMatch m = rotations_between(sa, sb, axis_, tol_, Orientation::ignore);
        out = m.angles;
    }
    if (from_boundary) {
        // The first edge that is not a circle about the axis fixes the candidates: each
        // edge of `b` of its kind that it rotates onto gives one (or two) angles.
        const auto e0 = std::find_if(a.edges.begin(), a.edges.end(), [](const auto& e) {
            return e.curve.valid() && !e.axisymmetric;
        });
        if (e0 == a.edges.end())
            return out;
        const Curve& c0 = model_.curve(e0->curve);
        const AxisFrame frame = AxisFrame::about(axis_);
        for (const auto& eb : b.edges) {
            if (eb.kind != e0->kind || !eb.curve.valid())
                continue;
            // Ends at the same radii and heights, cheaply, before the exact curve test; a
            // closed edge by its anchor (its vertex is where its parametrisation starts,
            // which a copy need not share).
            auto same_place = [&](const Point3& p, const Point3& q) {
                return tol_.same_length(frame.radius(p), frame.radius(q)) &&
                       tol_.same_length(frame.height(p), frame.height(q));
            };
            const bool plausible =
                eb.closed == e0->closed &&
                (e0->closed ? same_place(e0->anchor, eb.anchor)
                            : same_place(e0->start, eb.start) || same_place(e0->start, eb.end));
            if (!plausible)
                continue;
            const RotationMatch m = rotations_between(c0, model_.curve(eb.curve), axis_, tol_);
            for (const double ang : m.angles)
                out.push_back(ang);
            if (m.angles.empty() && !e0->closed) {
                // The same edge written another way (a copy's intersection curve approximated
                // on its own, B-spline pieces the maximal view joined) has no pole-by-pole
                // rotation: its ends give the candidates, which boundary_maps then checks.
                for (const Point3& q : {eb.start, eb.end}) {
                    if (same_place(e0->start, q)) {
                        const double turn = frame.polar_angle(q) - frame.polar_angle(e0->start);
                        out.push_back(turn < 0.0 ? turn + 2.0 * std::numbers::pi : turn);
                    }
                }
            }
        }
    }
    std::sort(out.begin(), out.end());
    std::vector<double> unique;
    const Tolerance at = angle_tolerance_at(tol_, a.signature.r_max);
    for (const double ang : out) {
        if (self && at.same_angle_mod_2pi(ang, 0.0))
            continue;
        if (unique.empty() || !at.same_angle_mod_2pi(unique.back(), ang))
            unique.push_back(ang);
    }
    return unique;
}

std::vector<double> CyclicMatcher::rotations(FaceId a, FaceId b) {
    const Boundary& ba = boundary(a);
    const Boundary& bb = boundary(b);
    std::vector<double> out;
    if (ba.signature.key != bb.signature.key)
        return out;
    for (const double ang : candidate_angles(ba, bb, false)) {
        if (boundary_maps(ba, bb, ang) && same_orientation(ba, bb, ang))
            out.push_back(ang);
    }
    return out;
}

bool CyclicMatcher::rotates_onto(FaceId a, FaceId b, double angle) {
    const Boundary& ba = boundary(a);
    const Boundary& bb = boundary(b);
    return ba.signature.key == bb.signature.key &&
           analysis::rotates_onto(model_.face_surface(a), model_.face_surface(b), axis_, angle,
                                  tol_, Orientation::ignore) &&
           boundary_maps(ba, bb, angle) && same_orientation(ba, bb, angle);
}

std::optional<double> CyclicMatcher::self_rotation(FaceId face) {
    const Boundary& b = boundary(face);
    const Tolerance at = angle_tolerance_at(tol_, b.signature.r_max);
    for (const double ang : candidate_angles(b, b, true)) {
        const double order = std::round(kTwoPi / ang);
        if (order < 2.0 || !at.same_angle(order * ang, kTwoPi))
            continue;
        if (boundary_maps(b, b, ang) && same_orientation(b, b, ang))
            return ang;
    }
    return std::nullopt;
}

bool CyclicMatcher::same_orientation(const Boundary& a, const Boundary& b, double angle) const {
    // Faces without a probe (every boundary edge degenerate or unbounded) have nothing to
    // compare; their surfaces and boundaries already matched.
    if (!a.probe || !b.probe)
        return !a.probe && !b.probe;
    const Transform r = rotation_about(axis_, angle);
    const Surface& sb = model_.face_surface(b.face);
    const SurfaceProjection on = project(sb, r * *a.probe, tol_);
    const auto n = unit_normal(sb, on.u, on.v, tol_);
    if (!n)
        return false;
    // The outward normals: each face faces the way its loops say (measures::FaceSides),
    // asked only here, for a pair whose surfaces and boundaries already matched.
    const bool a_along = sides_->along_surface_normal(model_, a.face);
    const bool b_along = sides_->along_surface_normal(model_, b.face);
    const Vector3 na = a_along ? a.probe_normal : Vector3(-a.probe_normal);
    const Vector3 nb = b_along ? *n : Vector3(-*n);
    return (r.linear() * na).dot(nb) > 0.0;
}

bool CyclicMatcher::same_surface_pair(EdgeId ea, EdgeId eb, const Transform& r) const {
    const std::vector<FaceId> fa = topology::edge_faces(model_, ea);
    const std::vector<FaceId> fb = topology::edge_faces(model_, eb);
    if (fa.size() != fb.size())
        return false;
    // Each surface along `ea`, rotated, is one along `eb` (a bijection: at most a handful).
    std::vector<bool> used(fb.size(), false);
    for (const FaceId f : fa) {
        const Surface rotated = transformed(model_.face_surface(f), r);
        bool found = false;
        for (std::size_t j = 0; j < fb.size() && !found; ++j) {
            if (!used[j] &&
                same_surface(rotated, model_.face_surface(fb[j]), tol_, Orientation::ignore)) {
                used[j] = true;
                found = true;
            }
        }
        if (!found)
            return false;
    }
    return true;
}

bool CyclicMatcher::boundary_maps(const Boundary& a, const Boundary& b, double angle) const {
    if (a.edges.size() != b.edges.size())
        return false;
    const Transform r = rotation_about(axis_, angle);
    std::vector<bool> used(b.edges.size(), false);
    for (const auto& ea : a.edges) {
        const Point3 ps = r * ea.anchor, pe = r * ea.end;
        std::optional<Curve> rotated;
        if (ea.curve.valid())
            rotated = transformed(model_.curve(ea.curve), r);
        auto it = std::lower_bound(b.by_x.begin(), b.by_x.end(),
                                   std::make_pair(ps.x() - tol_.linear(), std::uint32_t{0}));
        bool found = false;
        for (; it != b.by_x.end() && it->first <= ps.x() + tol_.linear(); ++it) {
            const std::uint32_t j = it->second;
            const auto& eb = b.edges[j];
            if (used[j] || eb.kind != ea.kind)
                continue;
            const bool ends =
                eb.closed == ea.closed &&
                (ea.closed ? tol_.same_point(eb.anchor, ps)
                           : (tol_.same_point(eb.start, ps) && tol_.same_point(eb.end, pe)) ||
                                 (tol_.same_point(eb.end, ps) && tol_.same_point(eb.start, pe)));
            if (!ends)
                continue;
            if (rotated && !same_curve(*rotated, model_.curve(eb.curve), tol_) &&
                !same_intersection(ea.edge, eb.edge, r))
                continue;
            used[j] = true;
            found = true;
            break;
        }
        if (!found)
            return false;
    }
    return true;
}

bool CyclicMatcher::same_intersection(EdgeId ea, EdgeId eb, const Transform& r) const {
    // The curves are written differently (an intersection curve approximated per copy):
    // the edges are the same when they are the same intersection, i.e. their surface pairs
    // map, and the same branch of it, i.e. a's middle, rotated, lies on b's curve.
    const topology::Edge &a = model_.edge(ea), &b = model_.edge(eb);
    if (!a.curve.valid() || !b.curve.valid() || !same_surface_pair(ea, eb, r))
        return false;
    if (!a.range.is_bounded() || !b.range.is_bounded())
        return false;
    const Point3 mid = r * point(model_.curve(a.curve), 0.5 * (a.range.lo + a.range.hi));
    const CurveProjection on = project(model_.curve(b.curve), mid, tol_, b.range);
    return tol_.same_point(on.point, mid);
}

}  // namespace brepscope::analysis
