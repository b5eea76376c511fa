#include "brepscope/kernel/topology/maximal_view.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "brepscope/kernel/curve_join.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/surface_join.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/geometry_match.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::topology {

namespace {

std::optional<Vector3> face_normal_at(const Model& m, FaceId f, const Point3& p,
                                      const Tolerance& tol) {
    const Surface& s = m.face_surface(f);
    const SurfaceProjection pr = project(s, p, tol);
    auto n = unit_normal(s, pr.u, pr.v, tol);
    if (n && !m.face(f).same_sense) {
        *n = -*n;
    }
    return n;
}

// Points along an edge at which its image on a surface is read.
constexpr int kEdgeSamples = 6;

// The (u, v) of points along edge e on surface s.
std::vector<Point2> edge_image(const Model& m, EdgeId e, const Surface& s, const Tolerance& tol) {
    const Edge& ed = m.edge(e);
    std::vector<Point2> out;
    if (!ed.curve.valid()) {
        return out;
    }
    for (int k = 0; k <= kEdgeSamples; ++k) {
        const double t = ed.range.lo + ed.range.length() * k / kEdgeSamples;
        const SurfaceProjection pr = project(s, point(m.curve(ed.curve), t), tol);
        out.emplace_back(pr.u, pr.v);
    }
    return out;
}

// The (u, v) box of the edges' images on s; nullopt when none has a curve.
std::optional<SurfaceDomain> image_box(const Model& m, std::span<const EdgeId> edges,
                                       const Surface& s, const Tolerance& tol) {
    std::optional<SurfaceDomain> box;
    for (const EdgeId e : edges) {
        for (const Point2& q : edge_image(m, e, s, tol)) {
            if (!box) {
                box = SurfaceDomain{{q.x(), q.x()}, {q.y(), q.y()}};
            }
            box->u = {std::min(box->u.lo, q.x()), std::max(box->u.hi, q.x())};
            box->v = {std::min(box->v.lo, q.y()), std::max(box->v.hi, q.y())};
        }
    }
    return box;
}

// Writers often give each piece of a split surface its own patch, extended a little
// beyond the face (a knot span past the cut): the pieces then overlap and their sides do
// not meet pole for pole. The face's own piece is the patch cut where the face ends along
// the direction that crosses the shared edge `e`: at the iso-parameter lines that edges of
// the face run along, on the side all of the face's boundary lies. Only such lines are
// cut at, so no part of the face is cut off.
std::optional<BSplineSurface> face_piece(const Model& m, FaceId f, EdgeId e, const Tolerance& tol) {
    // The face's own surface (a B-spline: callers checked), projected onto, not copied.
    const Surface& surface = m.face_surface(f);
    const BSplineSurface& s = std::get<BSplineSurface>(surface);
    const std::vector<Point2> shared = edge_image(m, e, surface, tol);
    if (shared.empty()) {
        return std::nullopt;
    }
    // An edge runs along an iso-line of direction d when its parameter d moves less than
    // the linear tolerance allows there (tol.linear over the surface's speed along d).
    struct Iso {
        double value, slack;
    };
    const auto iso_line = [&](const std::vector<Point2>& img, int d) -> std::optional<Iso> {
        double lo = img.front()[d], hi = lo;
        for (const Point2& q : img) {
            lo = std::min(lo, q[d]);
            hi = std::max(hi, q[d]);
        }
        const Point2& mid = img[img.size() / 2];
        const SurfaceDerivatives dv = s.derivatives(mid.x(), mid.y());
        const double speed = (d == 0 ? dv.du : dv.dv).norm();
        if (!(speed > 0.0) || !((hi - lo) * speed <= tol.linear())) {
            return std::nullopt;
        }
        return Iso{0.5 * (lo + hi), tol.linear() / speed};
    };
    int d = -1;
    for (int k = 0; k < 2 && d < 0; ++k) {
        if (iso_line(shared, k)) {
            d = k;
        }
    }
    if (d < 0) {
        return std::nullopt;
    }
    const SurfaceDomain dom = s.domain();
    const Interval full = d == 0 ? dom.u : dom.v;
    double lo = full.hi, hi = full.lo;  // the face's boundary range along d
    std::vector<Iso> cuts;
    for (const EdgeId x : face_edges(m, f)) {
        const std::vector<Point2> img = edge_image(m, x, surface, tol);
        for (const Point2& q : img) {
            lo = std::min(lo, q[d]);
            hi = std::max(hi, q[d]);
        }
        if (const auto c = iso_line(img, d)) {
            cuts.push_back(*c);
        }
    }
    // A cut where the face reaches no further than the tolerance beyond the line; on a
    // knot within that tolerance, if there is one (a cut a hair from a knot would leave a
    // span too short to differentiate on).
    const std::vector<double>& knots = d == 0 ? s.u_knots() : s.v_knots();
    for (Iso& c : cuts) {
        const double at = c.value;
        double best = c.slack;
        for (const double k : knots) {
            if (std::abs(k - at) <= best) {
                best = std::abs(k - at);
                c.value = k;
            }
        }
    }
    Interval keep = full;
    for (const Iso& c : cuts) {
        if (c.value <= lo + c.slack && c.value > keep.lo + tol.parametric()) {
            keep.lo = c.value;
        }
        if (c.value >= hi - c.slack && c.value < keep.hi - tol.parametric()) {
            keep.hi = c.value;
        }
    }
    if (!(keep.lo > full.lo) && !(keep.hi < full.hi)) {
        return std::nullopt;  // nothing to cut away
    }
    try {
        return d == 0 ? s.restricted(keep, dom.v, tol) : s.restricted(dom.u, keep, tol);
    } catch (const GeometryError&) {
        return std::nullopt;  // periodic or unclamped: left as it is
    }
}

// Two B-spline faces on pieces of one surface (cut along a knot line, or trimmed apart),
// sharing edge e: the surface holding both, with the parametrisation of the face that
// survives a merge (the smaller id, see Model::merge_faces) kept over its part.
std::optional<BSplineSurface> joined_pieces(const Model& m, FaceId f, FaceId g, EdgeId e,
                                            const Tolerance& tol) {
    const FaceId keep = std::min(f, g), other = std::max(f, g);
    const auto* a = std::get_if<BSplineSurface>(&m.face_surface(keep));
    const auto* b = std::get_if<BSplineSurface>(&m.face_surface(other));
    if (a == nullptr || b == nullptr) {
        return std::nullopt;
    }
    // Smoothness is tested where the faces meet: along the shared edge's image on a.
    const std::optional<SurfaceDomain> near =
        image_box(m, std::span(&e, 1), m.face_surface(keep), tol);
    if (auto joined = join_surfaces(*a, *b, tol, near)) {
        return joined;
    }
    const std::optional<BSplineSurface> pa = face_piece(m, keep, e, tol);
    const std::optional<BSplineSurface> pb = face_piece(m, other, e, tol);
    if (!pa && !pb) {
        return std::nullopt;
    }
    return join_surfaces(pa ? *pa : *a, pb ? *pb : *b, tol, near);
}

bool analytic(const Surface& s) {
    return std::holds_alternative<Plane>(s) || std::holds_alternative<CylindricalSurface>(s) ||
           std::holds_alternative<ConicalSurface>(s) ||
           std::holds_alternative<SphericalSurface>(s) ||
           std::holds_alternative<ToroidalSurface>(s);
}

// Samples per side of the grid over a B-spline face's part of its patch.
constexpr int kHostGrid = 6;

// Of two faces, one a B-spline and the other on a plane, cylinder, cone, sphere or torus:
// the analytic face's surface when the B-spline face lies on it, that is when at its
// boundary samples and on a grid over the part of its patch that its boundary spans in
// (u, v) the B-spline is within the linear tolerance of it and their normals are parallel
// within the angular tolerance. Writers give a piece of an analytic face as a B-spline (a
// face converted on export, a split's piece); the geometry, not the entity kind, says it
// is one surface. The grid covers the span's whole rectangle, so a patch running off the
// analytic surface beside the face refuses the merge rather than allowing a wrong one.
std::optional<SurfaceId> analytic_host(const Model& m, FaceId f, FaceId g, const Tolerance& tol) {
    const bool f_spline = std::holds_alternative<BSplineSurface>(m.face_surface(f));
    const FaceId spline = f_spline ? f : g, host = f_spline ? g : f;
    const Surface& s = m.face_surface(spline);
    const Surface& h = m.face_surface(host);
    if (!std::holds_alternative<BSplineSurface>(s) || !analytic(h)) {
        return std::nullopt;
    }
    const auto on_host = [&](const Point3& p) { return tol.is_zero(project(h, p, tol).distance); };
    // Boundary first, in closed form on the host: most pairs fail here, cheaply.
    const std::vector<EdgeId> edges = face_edges(m, spline);
    for (const EdgeId e : edges) {
        const Edge& ed = m.edge(e);
        if (!ed.curve.valid()) {
            continue;
        }
        for (int k = 0; k <= kEdgeSamples; ++k) {
            const Point3 p =
                point(m.curve(ed.curve), ed.range.lo + ed.range.length() * k / kEdgeSamples);
            if (!on_host(p)) {
                return std::nullopt;
            }
        }
    }
    const std::optional<SurfaceDomain> span = image_box(m, edges, s, tol);
    if (!span) {
        return std::nullopt;
    }
    // Positions alone would not do: near a face a few tolerances wide, any surface tangent
    // to its neighbour is within the linear tolerance (fitted slivers and corner strips on
    // loosely toleranced files are). The normals must agree within the angular tolerance
    // too, as they do where the B-spline is the analytic surface written exactly (rational
    // arcs ruled or revolved), which is what writers that convert faces produce.
    for (int i = 0; i <= kHostGrid; ++i) {
        for (int j = 0; j <= kHostGrid; ++j) {
            const double u = span->u.lo + span->u.length() * i / kHostGrid;
            const double v = span->v.lo + span->v.length() * j / kHostGrid;
            const Point3 p = point(s, u, v);
            const SurfaceProjection pr = project(h, p, tol);
            if (!tol.is_zero(pr.distance)) {
                return std::nullopt;
            }
            const auto ns = unit_normal(s, u, v, tol), nh = unit_normal(h, pr.u, pr.v, tol);
            if (!ns || !nh) {
                return std::nullopt;
            }
            if (!tol.parallel(*ns, *nh)) {
                return std::nullopt;
            }
        }
    }
    return m.face(host).surface;
}

// Whether the two faces of edge e merge; `joined` receives the surface holding both when
// they are B-spline pieces on different surfaces (see joined_pieces), so the merge need not
// join them again; `host` the analytic surface a B-spline face lies on (see analytic_host).
bool mergeable_faces(const Model& m, EdgeId e, const Tolerance& tol,
                     std::optional<BSplineSurface>& joined, std::optional<SurfaceId>& host) {
    joined.reset();
    host.reset();
    const Edge& ed = m.edge(e);
    if (ed.degenerate || !ed.curve.valid()) {
        return false;
    }
    const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
    if (hs.size() != 2 || m.half_edge(hs[0]).forward == m.half_edge(hs[1]).forward) {
        return false;
    }
    const FaceId f = face_of(m, hs[0]), g = face_of(m, hs[1]);
    if (f == g || m.face(f).shell != m.face(g).shell) {
        return false;
    }
    const SurfaceId sf = m.face(f).surface, sg = m.face(g).surface;
    if (sf != sg && !same_underlying_surface(m.surface(sf), m.surface(sg), tol)) {
        joined = joined_pieces(m, f, g, e, tol);
        if (!joined) {
            host = analytic_host(m, f, g, tol);
            if (!host) {
                return false;
            }
        }
    }
    const Point3 p = point(m.curve(ed.curve), 0.5 * (ed.range.lo + ed.range.hi));
    const auto nf = face_normal_at(m, f, p, tol);
    const auto ng = face_normal_at(m, g, p, tol);
    return nf && ng && nf->dot(*ng) > 0.0;
}

// An edge with both half-edges in one loop that the merged face does not need.
bool removable_internal(const Model& m, EdgeId e) {
    const std::vector<HalfEdgeId> hs = edge_half_edges(m, e);
    if (hs.size() != 2 || m.half_edge(hs[0]).loop != m.half_edge(hs[1]).loop) {
        return false;
    }
    if (m.half_edge(hs[0]).next == hs[1] || m.half_edge(hs[1]).next == hs[0]) {
        return true;  // a spur
    }
    const Surface& s = m.face_surface(face_of(m, hs[0]));
    return !is_u_periodic(s) && !is_v_periodic(s);  // a bridge; on a periodic face, a seam
}

// A vertex that a maximal edge runs through: apart from seams, exactly two open edges meet
// there, and they bound the same faces. The seams (a periodic face's seam that the writer
// happened to run through the vertex) are conventions, not model edges; they go first,
// when each is a bridge of its loop (removing it leaves two loops: a band face without
// seam), so the two edges can become one.
struct Junction {
    EdgeId a, b;
    std::vector<EdgeId> seams;
};

std::optional<Junction> junction_at(const Model& m, VertexId v) {
    Junction j;
    std::vector<EdgeId> others;
    for (const EdgeId e : vertex_edges(m, v)) {
        std::vector<EdgeId>& into = is_seam(m, e) ? j.seams : others;
        if (std::find(into.begin(), into.end(), e) == into.end()) {
            into.push_back(e);
        }
    }
    if (others.size() != 2) {
        return std::nullopt;
    }
    j.a = others[0];
    j.b = others[1];
    for (const EdgeId e : others) {
        const Edge& ed = m.edge(e);
        if (ed.degenerate || !ed.curve.valid() || ed.start == ed.end) {
            return std::nullopt;
        }
    }
    std::vector<FaceId> fa = edge_faces(m, j.a), fb = edge_faces(m, j.b);
    std::sort(fa.begin(), fa.end());
    std::sort(fb.begin(), fb.end());
    if (fa != fb) {
        return std::nullopt;
    }
    for (const EdgeId s : j.seams) {
        const std::vector<HalfEdgeId> hs = edge_half_edges(m, s);
        const Edge& ed = m.edge(s);
        if (ed.start == ed.end || hs.size() != 2 ||
            m.half_edge(hs[0]).loop != m.half_edge(hs[1]).loop ||
            m.half_edge(hs[0]).next == hs[1] || m.half_edge(hs[1]).next == hs[0]) {
            return std::nullopt;
        }
    }
    return j;
}

// Puts the smaller-id edge of the junction on one B-spline through both edges, from its
// far end through `v` (see join_curves), so that merge_edges can extend it over the
// other. Their p-curves belonged to the old curves and go. False when the curves cannot
// be joined exactly.
bool join_at(Model& m, VertexId v, EdgeId a, EdgeId b, const Tolerance& tol) {
    const EdgeId e1 = std::min(a, b), e2 = std::max(a, b);
    const Edge E1 = m.edge(e1), E2 = m.edge(e2);
    const CurvePiece pieces[2] = {
        {&m.curve(E1.curve), E1.range, E1.end == v ? !E1.same_sense : E1.same_sense},
        {&m.curve(E2.curve), E2.range, E2.start == v ? !E2.same_sense : E2.same_sense}};
    const std::optional<BSplineCurve> joined = join_curves(pieces, tol);
    if (!joined) {
        return false;
    }
    // Runs from its far end (parameter 0) to v, or back.
    m.set_edge_curve(e1, m.add_curve(*joined), {0.0, E1.range.length()}, E1.end == v);
    for (const EdgeId e : {e1, e2}) {
        for (const HalfEdgeId h : edge_half_edges(m, e)) {
            m.set_pcurve(h, PCurveId());
        }
    }
    return true;
}

}  // namespace

MaximalView maximal_view(const Model& model, const Tolerance& tol) {
    Model w = model;
    const std::size_t nf = w.face_capacity(), ne = w.edge_capacity(), nv = w.vertex_capacity();
    std::vector<FaceId> face_owner(nf);
    std::vector<std::vector<FaceId>> face_group(nf);
    for (const FaceId f : w.faces()) {
        face_owner[f.index()] = f;
        face_group[f.index()] = {f};
    }
    std::vector<EdgeId> edge_owner(ne);
    std::vector<std::vector<EdgeId>> edge_group(ne);
    for (const EdgeId e : w.edges()) {
        edge_owner[e.index()] = e;
        edge_group[e.index()] = {e};
    }
    std::vector<FaceId> vanished(ne);

    // Maximal faces.
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < ne; ++i) {
            const EdgeId e = EdgeId::from_index(i);
            std::optional<BSplineSurface> joined;
            std::optional<SurfaceId> host;
            if (!w.contains(e) || !mergeable_faces(w, e, tol, joined, host)) {
                continue;
            }
            const std::vector<FaceId> two = edge_faces(w, e);
            // B-spline pieces: the survivor first moves onto the surface holding both (its
            // own p-curves still hold there; the other face's are recomputed on it).
            const FaceId keep = std::min(two[0], two[1]);
            const Face kept = w.face(keep);
            std::vector<std::pair<HalfEdgeId, PCurveId>> kept_pcurves;
            if (joined) {
                w.set_face_surface(keep, w.add_surface(std::move(*joined)), kept.same_sense);
            } else if (host && kept.surface != *host) {
                // A B-spline survivor moves onto the analytic surface it lies on, facing the
                // same way; its p-curves were on the B-spline and go.
                const Edge& ed = w.edge(e);
                const Point3 p = point(w.curve(ed.curve), 0.5 * (ed.range.lo + ed.range.hi));
                const auto before = face_normal_at(w, keep, p, tol);
                w.set_face_surface(keep, *host, true);
                const auto after = face_normal_at(w, keep, p, tol);
                w.set_face_sense(keep, before && after && before->dot(*after) > 0.0);
                for (const LoopId l : face_loops(w, keep)) {
                    for (const HalfEdgeId h : loop_half_edges(w, l)) {
                        kept_pcurves.emplace_back(h, w.half_edge(h).pcurve);
                        w.set_pcurve(h, PCurveId());
                    }
                }
            }
            FaceId f;
            try {
                f = w.merge_faces(e, tol);
            } catch (const TopologyError&) {
                w.set_face_surface(keep, kept.surface, kept.same_sense);
                for (const auto& [h, pc] : kept_pcurves) {
                    w.set_pcurve(h, pc);
                }
                continue;
            }
            const FaceId g = two[0] == f ? two[1] : two[0];
            for (const FaceId o : face_group[g.index()]) {
                face_owner[o.index()] = f;
            }
            auto& grp = face_group[f.index()];
            grp.insert(grp.end(), face_group[g.index()].begin(), face_group[g.index()].end());
            std::sort(grp.begin(), grp.end());
            face_group[g.index()].clear();
            vanished[i] = f;
            edge_owner[i] = EdgeId();
            changed = true;
            for (bool again = true; again;) {
                again = false;
                for (const EdgeId x : face_edges(w, f)) {
                    if (removable_internal(w, x)) {
                        w.remove_internal_edge(x, tol);
                        vanished[x.index()] = f;
                        for (const EdgeId o : edge_group[x.index()]) {
                            edge_owner[o.index()] = EdgeId();
                            vanished[o.index()] = f;
                        }
                        again = true;
                        break;
                    }
                }
            }
        }
    }

    // Maximal edges.
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < nv; ++i) {
            const VertexId v = VertexId::from_index(i);
            if (!w.contains(v)) {
                continue;
            }
            const std::optional<Junction> j = junction_at(w, v);
            if (!j) {
                continue;
            }
            const Edge& ea = w.edge(j->a);
            const Edge& eb = w.edge(j->b);
            const bool same_curve =
                ea.curve == eb.curve ||
                same_underlying_curve(w.curve(ea.curve), w.curve(eb.curve), tol);
            // Between two faces the two edges are one intersection whatever their curves; on a
            // sheet's free boundary they may be two sides meeting at a corner.
            if (!same_curve && edge_faces(w, j->a).size() != 2) {
                continue;
            }
            // Removing seams and re-curving an edge are undone when the merge fails.
            const bool edits = !j->seams.empty() || !same_curve;
            Model before = edits ? w : Model();
            std::vector<FaceId> seam_faces;
            const std::vector<EdgeId> two = {j->a, j->b};
            EdgeId e;
            try {
                for (const EdgeId s : j->seams) {
                    seam_faces.push_back(edge_faces(w, s).front());
                    w.remove_internal_edge(s, tol);
                }
                if (!same_curve && !join_at(w, v, j->a, j->b, tol)) {
                    throw TopologyError(TopologyError::Kind::precondition_failed,
                                        "curves not joinable");
                }
                e = w.merge_edges(v, tol);
            } catch (const std::exception&) {  // a topology or geometry refusal
                if (edits) {
                    w = std::move(before);
                }
                continue;
            }
            for (std::size_t k = 0; k < j->seams.size(); ++k) {
                const EdgeId s = j->seams[k];
                for (const EdgeId o : edge_group[s.index()]) {
                    edge_owner[o.index()] = EdgeId();
                    vanished[o.index()] = seam_faces[k];
                }
                edge_group[s.index()].clear();
            }
            const EdgeId gone = two[0] == e ? two[1] : two[0];
            for (const EdgeId o : edge_group[gone.index()]) {
                edge_owner[o.index()] = e;
            }
            auto& grp = edge_group[e.index()];
            grp.insert(grp.end(), edge_group[gone.index()].begin(), edge_group[gone.index()].end());
            std::sort(grp.begin(), grp.end());
            edge_group[gone.index()].clear();
            changed = true;
        }
    }

    MaximalView view;
    Compaction c;
    view.model = w.compacted(&c);
    view.face_map.assign(nf, FaceId());
    view.face_origins.assign(view.model.face_capacity(), {});
    for (std::size_t i = 0; i < nf; ++i) {
        const FaceId owner = face_owner[i];
        if (owner.valid() && c.face[owner.index()].valid()) {
            view.face_map[i] = c.face[owner.index()];
            view.face_origins[view.face_map[i].index()].push_back(FaceId::from_index(i));
        }
    }
    view.edge_map.assign(ne, EdgeId());
    view.vanished_into.assign(ne, FaceId());
    view.edge_origins.assign(view.model.edge_capacity(), {});
    for (std::size_t i = 0; i < ne; ++i) {
        const EdgeId owner = edge_owner[i];
        if (owner.valid() && c.edge[owner.index()].valid()) {
            view.edge_map[i] = c.edge[owner.index()];
            view.edge_origins[view.edge_map[i].index()].push_back(EdgeId::from_index(i));
        } else if (vanished[i].valid()) {
            const FaceId f = face_owner[vanished[i].index()];
            view.vanished_into[i] = f.valid() ? c.face[f.index()] : FaceId();
        }
    }
    view.vertex_map.assign(nv, VertexId());
    for (std::size_t i = 0; i < nv; ++i) {
        view.vertex_map[i] = c.vertex[i];
    }
    return view;
}

}  // namespace brepscope::topology
