#include "loop_closure.hpp"

#include <algorithm>
#include <cmath>

#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "domain_cuts.hpp"
#include "internal.hpp"
#include "uv_imaging.hpp"

namespace brepscope::analysis::measures::detail {

using namespace topology;

namespace {

// A loop the file writes with an edge left out (two of its edges that do not meet, or a
// last edge that does not return to the first) is closed only where the file's own geometry
// says where the missing edge runs: along the intersection of the face's surface with the
// surface of another face that has both of the gap's vertices (a planar face and the fillet
// beside it, their shared edge not written). The intersection is found by alternating
// projections between the two surfaces from points of the (u, v) chord across the gap, at
// kGapSegments segments; what that polygon leaves out of the curve (2/3 of each segment's
// length times its midpoint's offset from the curve) is the area it leaves in doubt.
constexpr int kGapSegments = 256;
constexpr int kGapProjections = 200;
// A point of the curve is found once a projection pair moves it less than this share of
// the linear tolerance.
constexpr double kGapSettled = 1e-3;
// The closing curve is no detour: at most this multiple of the gap long.
constexpr double kGapDetour = 2.0;

}  // namespace

bool close_at_pole(const Model& m, FaceId f, const ModelSampling& sampling, const Tolerance& tol,
                   const detail::Periods& per, const std::vector<DomainLoop>& holes,
                   DomainLoop& dl) {
    const Surface& s = m.face_surface(f);
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    const int dir = std::abs(run.x()) >= std::abs(run.y()) ? 0 : 1;
    const Singularity::Iso iso =
        dir == 0 ? Singularity::Iso::v_constant : Singularity::Iso::u_constant;
    const double expected = m.face(f).same_sense ? 1.0 : -1.0;
    std::vector<VertexId> loop_vertices;
    for (const LoopId l : face_loops(m, f)) {
        if (!m.loop(l).first.valid() && m.contains(m.loop(l).vertex)) {
            loop_vertices.push_back(m.loop(l).vertex);
        }
    }
    std::optional<DomainLoop> best;
    bool best_at_vertex = false;
    for (const Singularity& sg : singularities(s, tol)) {
        if (sg.iso != iso) {
            continue;
        }
        NodeId node = kNoNode;
        bool at_vertex = false;
        for (const VertexId v : loop_vertices) {
            if (tol.same_point(m.vertex(v).point, sg.point)) {
                node = sampling.vertex_nodes[v.index()];
                at_vertex = true;
            }
        }
        for (const ModelSampling::PoleNode& pn : sampling.pole_nodes) {
            if (node == kNoNode && pn.face == f && tol.same_point(pn.point, sg.point)) {
                node = pn.node;
            }
        }
        if (node == kNoNode) {
            continue;
        }
        // The cut runs straight from a loop point to the singular line: start the loop at
        // the first point (in clearance order) whose cut crosses no boundary.
        std::vector<UvSegment> segs;
        append_segments(dl, segs);
        for (const DomainLoop& h : holes) {
            append_segments(h, segs);
        }
        DomainLoop c = dl;
        for (const std::size_t i : cut_start_order(dl, holes)) {
            Point2 foot = dl.points[i].uv;
            foot[1 - dir] = sg.parameter;
            if (cut_is_clear(dl.points[i].uv, foot, segs, per, tol)) {
                rotate_open(c, i);
                break;
            }
        }
        const BoundaryPoint end = c.points.back();
        const Point2 start_uv = c.points.front().uv;
        c.source.back() = UvSource::pole;  // the cut to the pole is straight in (u, v)
        for (int i = 0; i <= kDegenerateEdgeSegments; ++i) {
            BoundaryPoint q = end;
            q.node = node;
            const double a = static_cast<double>(i) / kDegenerateEdgeSegments;
            q.uv[dir] = end.uv[dir] + a * (start_uv[dir] - end.uv[dir]);
            q.uv[1 - dir] = sg.parameter;
            c.points.push_back(q);
            c.source.push_back(UvSource::pole);
            c.offset.push_back(Vector2::Zero());
        }
        std::vector<Point2> poly;
        for (const BoundaryPoint& p : c.points) {
            poly.push_back(p.uv);
        }
        c.signed_area = topology::signed_area(poly);
        c.closed = true;
        const bool oriented = c.signed_area * expected > 0.0;
        if (at_vertex || (oriented && !best_at_vertex && !best)) {
            best = std::move(c);
            best_at_vertex = at_vertex;
        }
    }
    if (!best) {
        return false;
    }
    dl = std::move(*best);
    return true;
}

std::optional<GapClosure> close_gap(const Model& m, FaceId f, const Surface& s,
                                    const detail::Periods& per, const Point2& from,
                                    const Point2& to, VertexId a, VertexId b,
                                    const Tolerance& tol) {
    if (!m.contains(a) || !m.contains(b) || a == b) {
        return std::nullopt;
    }
    const double gap = (m.vertex(a).point - m.vertex(b).point).norm();
    // The faces of the edges at a vertex (a fan would miss the face whose loop the gap
    // interrupts there), sorted.
    const auto faces_at = [&](VertexId v) {
        std::vector<FaceId> out;
        for (const EdgeId e : vertex_edges(m, v)) {
            for (const FaceId g : edge_faces(m, e)) {
                out.push_back(g);
            }
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    };
    const std::vector<FaceId> at_a = faces_at(a), at_b = faces_at(b);
    for (const FaceId g : at_a) {
        if (g == f || std::find(at_b.begin(), at_b.end(), g) == at_b.end() ||
            !m.contains(m.face(g).surface)) {
            continue;
        }
        const Surface& other = m.face_surface(g);
        // 2 kGapSegments + 1 points on both surfaces: the even ones the polygon's, the odd
        // ones its segments' midpoints on the curve.
        std::vector<Point3> xyz;
        std::vector<Point2> uv;
        bool on = true;
        for (int k = 0; k <= 2 * kGapSegments && on; ++k) {
            const Point2 c = from + (to - from) * (static_cast<double>(k) / (2 * kGapSegments));
            SurfaceProjection here{c.x(), c.y(), point(s, c.x(), c.y()), 0.0};
            on = false;
            for (int it = 0; it < kGapProjections; ++it) {
                const Point3 q = project(other, here.point, tol).point;
                const SurfaceProjection next = project_near(s, q, here.u, here.v, tol, gap);
                const bool settled = (next.point - here.point).norm() <= kGapSettled * tol.linear();
                here = next;
                if (settled) {
                    on = tol.is_zero(project(other, here.point, tol).distance);
                    break;
                }
            }
            Point2 w(here.u, here.v);
            w += detail::period_shift(per, w, c);
            xyz.push_back(here.point);
            uv.push_back(w);
        }
        if (!on) {
            continue;
        }
        GapClosure out;
        out.along = g;
        double length = 0.0;
        for (int j = 0; j < kGapSegments; ++j) {
            const Point3& p0 = xyz[static_cast<std::size_t>(2 * j)];
            const Point3& mid = xyz[static_cast<std::size_t>(2 * j + 1)];
            const Point3& p1 = xyz[static_cast<std::size_t>(2 * j + 2)];
            const Vector3 d = p1 - p0;
            const double len = d.norm();
            length += len;
            const double off = len > 0.0 ? (mid - p0).cross(d).norm() / len : (mid - p0).norm();
            out.area_uncertainty += 2.0 / 3.0 * len * off;
            if (j > 0) {
                out.uv.push_back(uv[static_cast<std::size_t>(2 * j)]);
            }
        }
        if (length <= kGapDetour * gap) {
            return out;
        }
    }
    return std::nullopt;
}

}  // namespace brepscope::analysis::measures::detail
