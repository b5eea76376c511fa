#include "brepscope/kernel/topology/natural_boundary.hpp"

#include <algorithm>
#include <numbers>
#include <vector>

#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::topology {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHalfPi = 0.5 * std::numbers::pi;

// A seam use: the edge, its direction in the loop, and the side of the period it lies on.
struct SeamUse {
    EdgeId edge;
    bool forward;
    PLine pcurve;
};

// The vertex at `p`: a vertex loop's vertex there (its loop then goes), else a new one.
VertexId vertex_at(Model& m, std::vector<LoopId>& vertex_loops, const Point3& p,
                   const Tolerance& tol) {
    for (auto it = vertex_loops.begin(); it != vertex_loops.end(); ++it) {
        const VertexId v = m.loop(*it).vertex;
        if (tol.same_point(m.vertex(v).point, p)) {
            m.remove_vertex_loop(*it);
            vertex_loops.erase(it);
            return v;
        }
    }
    return m.add_vertex(p);
}

// Adds the loop; `uses` run counter-clockwise in (u, v). A face whose normal is against
// Su x Sv runs them the other way round: reversed order, each use reversed, same p-curves.
void add_seam_loop(Model& m, FaceId f, std::vector<SeamUse> uses) {
    if (!m.face(f).same_sense) {
        std::reverse(uses.begin(), uses.end());
        for (SeamUse& u : uses) {
            u.forward = !u.forward;
        }
    }
    std::vector<Coedge> coedges;
    for (const SeamUse& u : uses) {
        coedges.push_back({u.edge, u.forward, m.add_pcurve(u.pcurve)});
    }
    m.add_loop(f, coedges, true);
}

}  // namespace

bool bound_closed_surface_face(Model& m, FaceId f, const Tolerance& tol) {
    std::vector<LoopId> vertex_loops;
    for (const LoopId l : face_loops(m, f)) {
        if (m.loop(l).first.valid()) {
            return false;
        }
        vertex_loops.push_back(l);
    }
    const Surface& s = m.face_surface(f);
    if (const auto* sp = std::get_if<SphericalSurface>(&s)) {
        const Frame& fr = sp->frame();
        const double r = sp->radius();
        const Circle meridian(Frame(fr.origin(), -fr.y(), fr.x()), r);  // point(t) = S(0, t)
        const VertexId south = vertex_at(m, vertex_loops, sp->point(0.0, -kHalfPi), tol);
        const VertexId north = vertex_at(m, vertex_loops, sp->point(0.0, kHalfPi), tol);
        const EdgeId seam = m.add_edge(south, north, m.add_curve(meridian), {-kHalfPi, kHalfPi});
        // Up the right side of [0, 2pi] x [-pi/2, pi/2], then down the left; the poles join.
        add_seam_loop(m, f,
                      {{seam, true, PLine{Point2(kTwoPi, 0.0), Vector2(0.0, 1.0)}},
                       {seam, false, PLine{Point2(0.0, 0.0), Vector2(0.0, 1.0)}}});
        return true;
    }
    if (const auto* to = std::get_if<ToroidalSurface>(&s)) {
        const double big = to->major_radius(), small = to->minor_radius();
        if (!(big > small + tol.linear())) {
            return false;  // a spindle or horn torus meets its axis: no such seams
        }
        const Frame& fr = to->frame();
        const Circle equator(fr, big + small);  // point(t) = S(t, 0)
        const Circle meridian(Frame(fr.origin() + big * fr.x(), -fr.y(), fr.x()), small);
        const VertexId v = vertex_at(m, vertex_loops, to->point(0.0, 0.0), tol);
        const EdgeId a = m.add_edge(v, v, m.add_curve(equator), {0.0, kTwoPi});
        const EdgeId b = m.add_edge(v, v, m.add_curve(meridian), {0.0, kTwoPi});
        add_seam_loop(m, f,
                      {{a, true, PLine{Point2(0.0, 0.0), Vector2(1.0, 0.0)}},
                       {b, true, PLine{Point2(kTwoPi, 0.0), Vector2(0.0, 1.0)}},
                       {a, false, PLine{Point2(0.0, kTwoPi), Vector2(1.0, 0.0)}},
                       {b, false, PLine{Point2(0.0, 0.0), Vector2(0.0, 1.0)}}});
        return true;
    }
    return false;
}

}  // namespace brepscope::topology
