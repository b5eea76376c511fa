// Whether a point of a face's surface lies in the face: by the side of the boundary at the
// boundary point nearest to it, or, well clear of the boundary, by the even-odd rule on the
// loops' (u, v) polygons (docs/queries.md). Every query of the index rests on it.

#include <algorithm>
#include <cmath>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "query_index_impl.hpp"

namespace brepscope::topology {

QueryIndex::Impl::BoundaryPoint QueryIndex::Impl::nearest_boundary(const FaceData& f,
                                                                   const Point3& q) const {
    BoundaryPoint best;
    const Model& m = *model;
    for (const HalfEdgeId h : f.half_edges) {
        const Edge& e = m.edge(m.half_edge(h).edge);
        if (e.degenerate || !e.curve.valid()) {
            const Point3& p = m.vertex(e.start).point;
            const double dv = (p - q).norm();
            if (dv < best.distance)
                best = {dv, p, h, e.range.lo, e.start};
            continue;
        }
        const CurveProjection cp = project(m.curve(e.curve), q, tol, e.range);
        if (cp.distance < best.distance) {
            best = {cp.distance, cp.point, h, cp.parameter, {}};
            if (tol.same_parameter(cp.parameter, e.range.lo) ||
                (m.vertex(e.same_sense ? e.start : e.end).point - cp.point).norm() <= tol.linear())
                best.vertex = e.same_sense ? e.start : e.end;
            else if (tol.same_parameter(cp.parameter, e.range.hi) ||
                     (m.vertex(e.same_sense ? e.end : e.start).point - cp.point).norm() <=
                         tol.linear())
                best.vertex = e.same_sense ? e.end : e.start;
        }
    }
    for (const VertexId v : f.vertex_loops) {
        const Point3& p = m.vertex(v).point;
        const double dv = (p - q).norm();
        if (dv < best.distance)
            best = {dv, p, {}, 0.0, v};
    }
    return best;
}

// The loop-direction tangent of half-edge h at curve parameter t.
Vector3 QueryIndex::Impl::loop_tangent(HalfEdgeId h, double t) const {
    const Model& m = *model;
    const HalfEdge& he = m.half_edge(h);
    const Edge& e = m.edge(he.edge);
    if (e.degenerate || !e.curve.valid())
        return Vector3::Zero();
    const Vector3 d1 = derivatives(m.curve(e.curve), t).d1;
    return e.same_sense == he.forward ? d1 : Vector3(-d1);
}

// The face's outward normal at a point of its surface (its (u, v) when known).
std::optional<Vector3> QueryIndex::Impl::face_normal(
    const FaceData& f, const Point3& at, std::optional<std::pair<double, double>> uv) const {
    const Surface& s = surface(f);
    if (!uv)
        uv = surface_uv(f, at);
    const auto n = unit_normal(s, uv->first, uv->second, tol);
    if (!n)
        return std::nullopt;
    return Vector3(f.sign * *n);
}

std::pair<double, double> QueryIndex::Impl::surface_uv(const FaceData& f, const Point3& p) const {
    const Surface& s = surface(f);
    if (f.analytic || f.grid.empty()) {
        const SurfaceProjection sp = project(s, p, tol);
        return {sp.u, sp.v};
    }
    // Free-form: Newton from the nearest grid sample (a global search otherwise).
    std::size_t best = 0;
    double best_d = kInf;
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
        const double dk = (f.grid[k] - p).squaredNorm();
        if (dk < best_d) {
            best_d = dk;
            best = k;
        }
    }
    const auto [u0, v0] = grid_uv(f, best);
    const SurfaceProjection sp = project_near(s, p, u0, v0, tol, kBoundaryClearance * tol.linear());
    return {sp.u, sp.v};
}

std::pair<double, double> QueryIndex::Impl::grid_uv(const FaceData& f, std::size_t k) const {
    const auto i = static_cast<int>(k % kFaceGrid), j = static_cast<int>(k / kFaceGrid);
    return {f.rect.u.lo + f.rect.u.length() * i / (kFaceGrid - 1),
            f.rect.v.lo + f.rect.v.length() * j / (kFaceGrid - 1)};
}

// Whether (u, v), moved by whole periods, lies in the face's (u, v) rectangle.
bool QueryIndex::Impl::in_rect(const FaceData& f, double u, double v) const {
    const Surface& s = surface(f);
    const auto inside = [&](double x, const Interval& r, bool periodic, double period) {
        const double margin = tol.parametric() + 1e-9 * std::max(1.0, r.length());
        if (periodic && period > 0.0)
            x = r.lo + std::fmod(std::fmod(x - r.lo, period) + period, period);
        return (x >= r.lo - margin && x <= r.hi + margin) ||
               (periodic && period > 0.0 && x - period >= r.lo - margin &&
                x - period <= r.hi + margin);
    };
    return inside(u, f.rect.u, is_u_periodic(s), u_period(s)) &&
           inside(v, f.rect.v, is_v_periodic(s), v_period(s));
}

// Even-odd rule on the face's (u, v) polygons, (u, v) moved by whole periods into the
// face's rectangle.
bool QueryIndex::Impl::inside_polygons(const FaceData& f, double u, double v) const {
    const auto into = [](double x, const Interval& r, double period) {
        if (period > 0.0)
            x = r.lo + std::fmod(std::fmod(x - r.lo, period) + period, period);
        return x;
    };
    u = into(u, {f.polygon_origin.x(), 0.0}, f.period_u);
    v = into(v, {f.polygon_origin.y(), 0.0}, f.period_v);
    bool in = false;
    for (const auto& poly : f.polygons)
        for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            const Point2 &a = poly[i], &b = poly[j];
            if ((a.y() > v) != (b.y() > v) &&
                u < a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
                in = !in;
        }
    return in;
}

// Whether q, a point of f's surface, lies in f: the side of the boundary at the
// boundary point nearest to q (docs/queries.md).
QueryIndex::Impl::InFace QueryIndex::Impl::in_face(const FaceData& f, const Point3& q,
                                                   std::optional<std::pair<double, double>> uv,
                                                   bool side_only) const {
    InFace out;
    if (uv && !in_rect(f, uv->first, uv->second))
        return out;  // another sheet of the surface (a cone's other nappe), or beyond
    out.boundary = nearest_boundary(f, q);
    const BoundaryPoint& b = out.boundary;
    if (b.distance == kInf) {
        out.side = Side::inside;  // no boundary: the whole surface (a closed sphere)
        return out;
    }
    if (b.distance <= tol.linear()) {
        out.side = Side::on;
        return out;
    }
    if (!side_only && !f.polygons.empty() && b.distance > f.parity_clearance) {
        if (!uv)
            uv = surface_uv(f, q);
        out.side = inside_polygons(f, uv->first, uv->second) ? Side::inside : Side::outside;
        return out;
    }
    // The normal where the side is judged: at the boundary point, else (a pole or an
    // apex there) at q.
    const Surface& s = surface(f);
    const auto buv = surface_uv(f, b.point);
    std::optional<Vector3> n = face_normal(f, b.point, buv);
    if (!n)
        n = face_normal(f, q, uv);
    if (!n)
        return out;  // outside: no side can be judged (a surface degenerate at both)
    // The direction from b towards q along the surface: the (u, v) step between them
    // (the shorter way round a period) through the surface's derivatives at b. The chord
    // q - b would do on a flat face, but across a fold it can stand normal to the
    // surface (a torus's inner equator seen from the outer seam).
    if (!uv)
        uv = surface_uv(f, q);
    const auto wrap = [](double x, bool periodic, double period) {
        if (periodic && period > 0.0)
            x -= period * std::round(x / period);
        return x;
    };
    const SurfaceDerivatives db = first_derivatives(s, buv.first, buv.second);
    Vector3 d = wrap(uv->first - buv.first, f.period_u > 0.0, f.period_u) * db.du +
                wrap(uv->second - buv.second, f.period_v > 0.0, f.period_v) * db.dv;
    const Vector3 chord = q - b.point;
    if (!(d.squaredNorm() > 1e-12 * chord.squaredNorm()))
        d = chord;
    const Model& m = *model;
    if (!b.vertex.valid()) {
        // Every use of the edge by this face: a seam has the face on both its sides.
        const EdgeId edge = m.half_edge(b.half_edge).edge;
        for (const HalfEdgeId h : f.half_edges)
            if (m.half_edge(h).edge == edge && d.dot(n->cross(loop_tangent(h, b.t))) > 0.0) {
                out.side = Side::inside;
                return out;
            }
        return out;
    }
    if (!b.half_edge.valid()) {  // a vertex loop: the face surrounds it
        out.side = Side::inside;
        return out;
    }
    // A vertex: inside one of the face's corners there.
    bool any_corner = false;
    for (const HalfEdgeId h : f.half_edges) {
        const HalfEdge& he = m.half_edge(h);
        const Edge& e = m.edge(he.edge);
        const VertexId end = he.forward ? e.end : e.start;
        if (end != b.vertex || e.degenerate)
            continue;
        HalfEdgeId next = he.next;
        for (int guard = 0; guard < 4 && m.edge(m.half_edge(next).edge).degenerate; ++guard)
            next = m.half_edge(next).next;
        const Edge& en = m.edge(m.half_edge(next).edge);
        if (en.degenerate)
            continue;
        const double t_end = e.same_sense == he.forward ? e.range.hi : e.range.lo;
        const double t_start =
            en.same_sense == m.half_edge(next).forward ? en.range.lo : en.range.hi;
        const Vector3 tin = loop_tangent(h, t_end), tout = loop_tangent(next, t_start);
        if (tin.squaredNorm() == 0.0 || tout.squaredNorm() == 0.0)
            continue;
        any_corner = true;
        const double a = d.dot(n->cross(tin)), c = d.dot(n->cross(tout));
        const bool convex = tin.cross(tout).dot(*n) > 0.0;
        if (convex ? (a > 0.0 && c > 0.0) : (a > 0.0 || c > 0.0)) {
            out.side = Side::inside;
            return out;
        }
    }
    if (!any_corner) {  // no corner to judge by: the edge's own side
        const Vector3 w = n->cross(loop_tangent(b.half_edge, b.t));
        out.side = d.dot(w) > 0.0 ? Side::inside : Side::outside;
    }
    return out;
}

}  // namespace brepscope::topology
