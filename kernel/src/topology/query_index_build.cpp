// The query index's records: per face its boundary, (u, v) rectangle, polygons and which
// way round its loops read it, and the box trees over faces and edges that every query
// walks (docs/queries.md). Built once; the queries only read them.

#include <algorithm>
#include <array>
#include <cmath>

#include "analytic_ray_roots.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "query_index_impl.hpp"

namespace brepscope::topology {

// A band's two loops, each running once round the face's closed direction, bound it on
// either side: the point midway between them across the band is inside whichever way
// the loops run. When the side test calls it outside, the loops run clockwise about the
// face normal: the material is on the other side of the face than its sense says (how
// the measures read such a face too, its loops orienting its domain), and the face's
// normal is turned round for the side tests and the crossings' signs.
void QueryIndex::Impl::orient_band(FaceData& f,
                                   const std::vector<std::vector<Point2>>& open) const {
    if (open.size() != 2)
        return;
    double span_u = 0.0, span_v = 0.0;
    for (const auto& pts : open)
        for (const Point2& p : pts) {
            span_u = std::max(span_u, std::abs(p.x() - pts.front().x()));
            span_v = std::max(span_v, std::abs(p.y() - pts.front().y()));
        }
    const int along = span_u >= span_v ? 0 : 1, across = 1 - along;
    const double length = along == 0 ? f.rect.u.length() : f.rect.v.length();
    const double period = along == 0 ? f.period_u : f.period_v;
    // Midway along the first loop; the second may be imaged a whole period away.
    double a0 = kInf, b0 = -kInf;
    for (const Point2& p : open[0]) {
        a0 = std::min(a0, p[along]);
        b0 = std::max(b0, p[along]);
    }
    if (!(a0 < b0))
        return;
    const double c = 0.5 * (a0 + b0);
    std::array<double, 2> at{};
    for (std::size_t k = 0; k < 2; ++k) {
        const auto& pts = open[k];
        bool found = false;
        for (int shift = -2; shift <= 2 && !found; ++shift) {
            if (shift != 0 && !(period > 0.0))
                continue;
            const double ck = c + shift * period;
            for (std::size_t i = 0; i + 1 < pts.size() && !found; ++i) {
                const double a = pts[i][along], b = pts[i + 1][along];
                if (std::abs(b - a) > 0.5 * length || (ck - a) * (ck - b) > 0.0 || a == b)
                    continue;  // a jump across the closing line, or not at ck
                const double w = (ck - a) / (b - a);
                at[k] = pts[i][across] + w * (pts[i + 1][across] - pts[i][across]);
                found = true;
            }
        }
        if (!found)
            return;
    }
    Point2 mid;
    mid[along] = c;
    mid[across] = 0.5 * (at[0] + at[1]);
    const Point3 q = point(surface(f), mid.x(), mid.y());
    if (in_face(f, q, std::pair{mid.x(), mid.y()}).side == Side::outside)
        f.sign = -f.sign;
}

// Where the (u, v) polygons decide, and which way round the side test reads the face:
// the polygons' chords stray from the boundary by at most the largest 3D gap between a
// segment's midpoint and the boundary, so beyond twice that (and ten tolerances) the
// even-odd rule is exact. The side test is checked against it on the face's sample grid;
// when most samples disagree, the loops run clockwise about the face normal and, as for
// a band, the normal is turned round.
void QueryIndex::Impl::orient_by_parity(FaceData& f) const {
    if (f.polygons.empty())
        return;
    const Surface& s = surface(f);
    // A segment's gap: its midpoint's distance to the edge it was sampled from.
    const Model& m = *model;
    double gap = 0.0;
    for (std::size_t k = 0; k < f.polygons.size(); ++k) {
        const auto& poly = f.polygons[k];
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Point2 mid = 0.5 * (poly[i] + poly[(i + 1) % poly.size()]);
            const Point3 q = point(s, mid.x(), mid.y());
            const HalfEdgeId h = f.polygon_edges[k][i];
            const Edge* e = h.valid() ? &m.edge(m.half_edge(h).edge) : nullptr;
            if (e == nullptr || e->degenerate || !e->curve.valid()) {
                gap = std::max(gap, nearest_boundary(f, q).distance);
                continue;
            }
            gap = std::max(gap, project(m.curve(e->curve), q, tol, e->range).distance);
        }
    }
    if (!std::isfinite(gap)) {
        f.polygons.clear();
        return;
    }
    f.parity_clearance = 2.0 * gap + kBoundaryClearance * tol.linear();
    int agree = 0, disagree = 0;
    for (int j = 2; j + 1 < kFaceGrid; j += 4)
        for (int i = 2; i + 1 < kFaceGrid; i += 4) {
            const auto [u, v] = grid_uv(f, static_cast<std::size_t>(j * kFaceGrid + i));
            const Point3 q = point(s, u, v);
            const InFace side = in_face(f, q, std::pair{u, v}, true);
            if (side.side == Side::on || side.boundary.distance <= f.parity_clearance)
                continue;
            const bool parity = inside_polygons(f, u, v);
            ((side.side == Side::inside) == parity ? agree : disagree) += 1;
        }
    if (disagree > agree)
        f.sign = -f.sign;
}

// Loops are imaged each from its own start, so on a periodic surface a hole may come out
// a whole period away from the loop around it (ftc_10's half cylinders). Every polygon is
// moved by periods to start within one period above the widest one's lowest point, where
// a query's (u, v) is moved too.
void QueryIndex::Impl::align_polygons(FaceData& f) const {
    if (f.polygons.empty())
        return;
    const auto extent = [](const std::vector<Point2>& poly, int k) {
        double lo = kInf, hi = -kInf;
        for (const Point2& p : poly) {
            lo = std::min(lo, p[k]);
            hi = std::max(hi, p[k]);
        }
        return std::pair{lo, hi};
    };
    std::size_t widest = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < f.polygons.size(); ++i) {
        const auto [ulo, uhi] = extent(f.polygons[i], 0);
        const auto [vlo, vhi] = extent(f.polygons[i], 1);
        if ((uhi - ulo) + (vhi - vlo) > best) {
            best = (uhi - ulo) + (vhi - vlo);
            widest = i;
        }
    }
    for (int k = 0; k < 2; ++k) {
        const double period = k == 0 ? f.period_u : f.period_v;
        const double origin = extent(f.polygons[widest], k).first;
        f.polygon_origin[k] = origin;
        if (!(period > 0.0))
            continue;
        for (auto& poly : f.polygons) {
            const double lo = extent(poly, k).first;
            const double shift = -period * std::floor((lo - origin) / period + 1e-9);
            if (shift != 0.0)
                for (Point2& p : poly)
                    p[k] += shift;
        }
    }
}

// Adds the edge's ends and kEdgeSamples points of it to `box`; returns the largest gap
// between a sample chord's midpoint and the curve (what the samples can miss).
double QueryIndex::Impl::add_edge_samples(EdgeId edge, Aabb& box) const {
    const Model& m = *model;
    const Edge& e = m.edge(edge);
    box.add(m.vertex(e.start).point);
    box.add(m.vertex(e.end).point);
    if (e.degenerate || !e.curve.valid())
        return 0.0;
    const Curve& c = m.curve(e.curve);
    double sag = 0.0;
    Point3 prev = point(c, e.range.lo);
    for (int k = 1; k < kEdgeSamples; ++k) {
        const double t0 = e.range.lo + e.range.length() * (k - 1) / (kEdgeSamples - 1);
        const double t1 = e.range.lo + e.range.length() * k / (kEdgeSamples - 1);
        const Point3 p = point(c, t1);
        sag = std::max(sag, (point(c, 0.5 * (t0 + t1)) - 0.5 * (prev + p)).norm());
        box.add(p);
        prev = p;
    }
    return sag;
}

void QueryIndex::Impl::build() {
    const Model& m = *model;
    face_slot.assign(m.face_capacity(), 0);
    std::vector<Aabb> face_boxes;
    for (const FaceId fid : m.faces()) {
        FaceData f;
        f.face = fid;
        const Face& face = m.face(fid);
        f.solid = face.shell.valid() ? m.shell(face.shell).solid : SolidId{};
        f.sign = face.same_sense ? 1.0 : -1.0;
        const Surface& s = m.face_surface(fid);
        f.analytic = detail::is_analytic(s);
        const SurfaceDomain natural = domain(s);
        f.period_u = is_u_periodic(s)                                ? u_period(s)
                     : closes_in_u(s, tol) && natural.u.is_bounded() ? natural.u.length()
                                                                     : 0.0;
        f.period_v = is_v_periodic(s)                                ? v_period(s)
                     : closes_in_v(s, tol) && natural.v.is_bounded() ? natural.v.length()
                                                                     : 0.0;
        Aabb box;
        double lo_u = kInf, hi_u = -kInf, lo_v = kInf, hi_v = -kInf;
        bool open_u = false, open_v = false;
        std::vector<std::vector<Point2>> open_images;
        bool all_closed = true;
        for (const LoopId l : face_loops(m, fid)) {
            const Loop& loop = m.loop(l);
            if (!loop.first.valid()) {
                if (loop.vertex.valid()) {
                    f.vertex_loops.push_back(loop.vertex);
                    box.add(m.vertex(loop.vertex).point);
                }
                continue;
            }
            for (const HalfEdgeId h : loop_half_edges(m, l))
                f.half_edges.push_back(h);
            if (const auto uv = uv_loop(m, l, tol)) {
                if (!uv->closed && !uv->through_pole)
                    open_images.push_back(uv->points);
                if (uv->closed && !uv->through_pole && !uv->across_closure &&
                    uv->points.size() > 2) {
                    f.polygons.push_back(uv->points);
                    std::vector<HalfEdgeId> from(uv->points.size());
                    for (std::size_t k = 0; k < uv->pieces.size(); ++k) {
                        const std::size_t end = k + 1 < uv->piece_start.size()
                                                    ? uv->piece_start[k + 1]
                                                    : uv->points.size();
                        for (std::size_t i = uv->piece_start[k]; i < end && i < from.size(); ++i)
                            from[i] = uv->pieces[k];
                    }
                    f.polygon_edges.push_back(std::move(from));
                } else
                    all_closed = false;
                for (const Point2& p : uv->points) {
                    lo_u = std::min(lo_u, p.x());
                    hi_u = std::max(hi_u, p.x());
                    lo_v = std::min(lo_v, p.y());
                    hi_v = std::max(hi_v, p.y());
                }
                if (!uv->closed || uv->through_pole || uv->across_closure) {
                    open_u = open_u || is_u_periodic(s) || closes_in_u(s, tol);
                    open_v = open_v || is_v_periodic(s) || closes_in_v(s, tol) ||
                             !singularities(s, tol).empty();
                }
            } else {
                open_u = open_v = true;
                all_closed = false;
            }
        }
        if (!all_closed || !f.vertex_loops.empty()) {
            f.polygons.clear();
            f.polygon_edges.clear();
        }
        align_polygons(f);
        // The rectangle: the loops' images, widened to the natural domain in a direction
        // where a loop wraps around or runs into a pole (the face may reach past it).
        if (lo_u > hi_u || open_u) {
            lo_u = natural.u.is_bounded() ? natural.u.lo : lo_u;
            hi_u = natural.u.is_bounded() ? natural.u.hi : hi_u;
        }
        if (lo_v > hi_v || open_v) {
            lo_v = natural.v.is_bounded() ? natural.v.lo : lo_v;
            hi_v = natural.v.is_bounded() ? natural.v.hi : hi_v;
        }
        // An unbounded direction reaches as far as the surface's singular lines (a cone
        // face bounded by one circle runs to its apex).
        if (open_u || open_v)
            for (const Singularity& sg : singularities(s, tol)) {
                if (sg.iso == Singularity::Iso::v_constant && open_v) {
                    lo_v = std::min(lo_v, sg.parameter);
                    hi_v = std::max(hi_v, sg.parameter);
                } else if (sg.iso == Singularity::Iso::u_constant && open_u) {
                    lo_u = std::min(lo_u, sg.parameter);
                    hi_u = std::max(hi_u, sg.parameter);
                }
            }
        if (!(lo_u <= hi_u) || !(lo_v <= hi_v) || !std::isfinite(lo_u) || !std::isfinite(lo_v) ||
            !std::isfinite(hi_u) || !std::isfinite(hi_v)) {
            lo_u = hi_u = lo_v = hi_v = 0.0;  // no image at all: the box is the edges'
        }
        f.rect = {{lo_u, hi_u}, {lo_v, hi_v}};
        // Box: the rectangle's samples and the edges', widened by what the samples can miss
        // (twice the largest gap between a cell's centre and its corners' mean).
        f.grid.reserve(kFaceGrid * kFaceGrid);
        for (int j = 0; j < kFaceGrid; ++j)
            for (int i = 0; i < kFaceGrid; ++i) {
                const auto [u, v] = grid_uv(f, static_cast<std::size_t>(j * kFaceGrid + i));
                f.grid.push_back(point(s, u, v));
                box.add(f.grid.back());
            }
        double sag = 0.0;
        for (int j = 0; j + 1 < kFaceGrid; ++j)
            for (int i = 0; i + 1 < kFaceGrid; ++i) {
                const auto k = [&](int a, int b) {
                    return f.grid[static_cast<std::size_t>(b * kFaceGrid + a)];
                };
                const Point3 mean = 0.25 * (k(i, j) + k(i + 1, j) + k(i, j + 1) + k(i + 1, j + 1));
                const auto [u0, v0] = grid_uv(f, static_cast<std::size_t>(j * kFaceGrid + i));
                const Point3 c = point(s, u0 + 0.5 * f.rect.u.length() / (kFaceGrid - 1),
                                       v0 + 0.5 * f.rect.v.length() / (kFaceGrid - 1));
                sag = std::max(sag, (c - mean).norm());
            }
        for (const HalfEdgeId h : f.half_edges)
            sag = std::max(sag, add_edge_samples(m.half_edge(h).edge, box));
        box.inflate(2.0 * sag + kBoundaryClearance * tol.linear());
        if (f.analytic)
            f.grid.clear();  // closed-form crossings need no seeds
        orient_band(f, open_images);
        orient_by_parity(f);
        face_slot[fid.index()] = static_cast<std::uint32_t>(faces.size()) + 1;
        faces.push_back(std::move(f));
        face_boxes.push_back(box);
    }
    std::vector<Aabb> boxes = face_boxes;
    for (const EdgeId eid : m.edges()) {
        EdgeData ed;
        ed.edge = eid;
        for (const FaceId f : edge_faces(m, eid)) {
            if (!ed.face.valid())
                ed.face = f;
            const SolidId so = faces[face_slot[f.index()] - 1].solid;
            if (std::find(ed.solids.begin(), ed.solids.end(), so) == ed.solids.end())
                ed.solids.push_back(so);
        }
        if (!ed.face.valid())
            continue;  // a wire edge: not part of any boundary
        Aabb box;
        const double sag = add_edge_samples(eid, box);
        box.inflate(2.0 * sag + kBoundaryClearance * tol.linear());
        edges.push_back(std::move(ed));
        boxes.push_back(box);
    }
    {
        std::vector<std::vector<std::uint32_t>> items(m.solid_capacity());
        const auto nf = static_cast<std::uint32_t>(faces.size());
        for (std::uint32_t i = 0; i < nf; ++i)
            if (faces[i].solid.valid())
                items[faces[i].solid.index()].push_back(i);
        for (std::uint32_t j = 0; j < edges.size(); ++j)
            for (const SolidId so : edges[j].solids)
                if (so.valid())
                    items[so.index()].push_back(nf + j);
        solid_trees.resize(items.size());
        for (std::size_t k = 0; k < items.size(); ++k) {
            if (items[k].empty())
                continue;
            std::vector<Aabb> own;
            own.reserve(items[k].size());
            for (const std::uint32_t item : items[k])
                own.push_back(boxes[item]);
            solid_trees[k].tree = BoxTree(std::move(own));
            solid_trees[k].items = std::move(items[k]);
        }
    }
    tree = BoxTree(std::move(boxes));
}

}  // namespace brepscope::topology
