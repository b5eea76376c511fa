#include "brepscope/analysis/measures/face_domain.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/pcurve.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "domain_cuts.hpp"
#include "internal.hpp"
#include "loop_closure.hpp"
#include "periods.hpp"
#include "uv_imaging.hpp"

namespace brepscope::analysis::measures {

using namespace topology;
using namespace detail;

namespace {

// Samples per edge checked when deciding whether a p-curve agrees with its 3D edge.
constexpr int kPCurveCheckSamples = 5;

std::atomic<std::uint64_t> imaged{0};

}  // namespace

std::uint64_t domains_imaged() {
    return imaged.load(std::memory_order_relaxed);
}

FaceDomain face_domain(const Model& m, FaceId f, const ModelSampling& sampling,
                       const Tolerance& tol) {
    imaged.fetch_add(1, std::memory_order_relaxed);
    FaceDomain out;
    out.face = f;
    if (!m.contains(f) || !m.contains(m.face(f).surface)) {
        out.problem = "face or surface missing";
        return out;
    }
    const Surface& s = m.face_surface(f);
    const bool from_neighbour = projects_from_neighbour(s);
    std::optional<BSplineProjector> global;
    if (const auto* b = std::get_if<BSplineSurface>(&s); b && !from_neighbour)
        global.emplace(*b);
    const Singularities sing = singularities(s, tol);
    const detail::Periods per = detail::periods(s, tol);
    std::vector<DomainLoop> open;
    for (const LoopId l : face_loops(m, f)) {
        if (!m.loop(l).first.valid()) {
            continue;  // a vertex loop bounds no area
        }
        std::vector<LoopPiece> pieces;
        for (const HalfEdgeId h : loop_half_edges(m, l)) {
            const HalfEdge& he = m.half_edge(h);
            if (!m.contains(he.edge) || sampling.edges.size() <= he.edge.index() ||
                sampling.edges[he.edge.index()].params.empty()) {
                out.problem = "edge not sampled";
                return out;
            }
            const Edge& e = m.edge(he.edge);
            const EdgeSamples& es = sampling.edges[he.edge.index()];
            const bool degenerate = e.degenerate || !m.contains(e.curve);
            const bool ascending = m.start_parameter(h) <= m.end_parameter(h);
            LoopPiece pc;
            pc.h = h;
            const bool has_pc = m.contains(he.pcurve);
            bool trust = has_pc;
            if (has_pc && !degenerate) {
                trust = pcurve_deviation(s, m.pcurve(he.pcurve), m.curve(e.curve), e.range,
                                         kPCurveCheckSamples) <=
                        kPCurveConsistencyFactor * tol.linear();
            }
            if (degenerate && !has_pc) {
                // No image at all: the pole junction is closed along the singular line below.
                continue;
            }
            pc.source =
                degenerate ? UvSource::pole : (trust ? UvSource::pcurve : UvSource::projected);
            if (pc.source == UvSource::projected) {
                out.from_pcurves = false;
            }
            const std::size_t n = es.params.size();
            std::vector<int> free_coord(n, -1);
            std::optional<Point2> seed;
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t i = ascending ? k : n - 1 - k;
                BoundaryPoint bp;
                bp.half_edge = h;
                bp.t = es.params[i];
                bp.node = es.nodes[i];
                if (pc.source == UvSource::projected) {
                    double gap = 0.0;
                    bp.uv = project_uv(s, point(m.curve(e.curve), bp.t), sing, tol, &free_coord[k],
                                       &gap, from_neighbour ? &seed : nullptr,
                                       global ? &*global : nullptr);
                    if (gap > out.boundary_gap) {
                        out.boundary_gap = gap;
                        out.gap_half_edge = h;
                    }
                } else {
                    bp.uv = point(m.pcurve(he.pcurve), bp.t);
                }
                pc.pts.push_back(bp);
            }
            if (pc.source == UvSource::projected) {
                // Unwrap along the piece; singular samples take the free coordinate of a
                // regular neighbour.
                for (std::size_t k = 1; k < n; ++k) {
                    pc.pts[k].uv += detail::period_shift(per, pc.pts[k].uv, pc.pts[k - 1].uv);
                }
                for (std::size_t k = 0; k < n; ++k) {
                    if (free_coord[k] < 0) {
                        continue;
                    }
                    const std::size_t from = k == 0 ? 1 : k - 1;
                    if (from < n && free_coord[from] < 0) {
                        pc.pts[k].uv[free_coord[k]] = pc.pts[from].uv[free_coord[k]];
                    } else if (k + 1 < n) {
                        pc.pts[k].uv[free_coord[k]] = pc.pts[k + 1].uv[free_coord[k]];
                    }
                }
                // A pole crossed inside the edge (a meridian through both poles of a
                // sphere): the jump along the singular line there is chosen like one
                // between pieces, so the piece is split at it, each side taking the free
                // coordinate of its own regular neighbour.
                std::size_t from = 0;
                for (std::size_t k = 1; k + 1 < n; ++k) {
                    const int c = free_coord[k];
                    if (c < 0 || free_coord[k - 1] >= 0 || free_coord[k + 1] >= 0) {
                        continue;
                    }
                    LoopPiece head = pc;
                    head.pts.assign(pc.pts.begin() + static_cast<std::ptrdiff_t>(from),
                                    pc.pts.begin() + static_cast<std::ptrdiff_t>(k + 1));
                    head.pts.back().uv[c] = pc.pts[k - 1].uv[c];
                    pieces.push_back(std::move(head));
                    pc.pts[k].uv[c] = pc.pts[k + 1].uv[c];
                    from = k;
                }
                pc.pts.erase(pc.pts.begin(), pc.pts.begin() + static_cast<std::ptrdiff_t>(from));
            }
            pieces.push_back(std::move(pc));
        }
        if (out.boundary_gap > kMaxBoundaryGapFactor * tol.linear()) {
            // Projection finds some region of the surface, but not one this boundary bounds.
            const auto sid = m.source_id(topology::ref(m.half_edge(out.gap_half_edge).edge));
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "its boundary lies up to %.3g off the face's surface (edge%s%s), more "
                          "than %.0f times the linear tolerance",
                          out.boundary_gap, sid ? " #" : "",
                          sid ? std::to_string(*sid).c_str() : "", kMaxBoundaryGapFactor);
            out.problem = buf;
            return out;
        }
        if (pieces.empty()) {
            continue;
        }
        // Align each piece to the end of the previous one; note the junctions at a singular
        // point whose free coordinate is periodic (the jump there is not fixed by alignment).
        std::vector<std::size_t> pole_junctions;
        std::vector<int> pole_coords;
        for (std::size_t k = 1; k < pieces.size(); ++k) {
            const BoundaryPoint& prev = pieces[k - 1].pts.back();
            const auto pole = singular_at(sampling.nodes[prev.node], sing, tol);
            const Vector2 off = align(per, pieces[k].pts.front().uv, prev.uv, pole);
            pieces[k].offset = off;
            for (BoundaryPoint& p : pieces[k].pts) {
                p.uv += off;
            }
            // Next to a degenerate edge with a p-curve the file says where the pole runs.
            const bool explicit_pole =
                pieces[k - 1].source == UvSource::pole || pieces[k].source == UvSource::pole;
            if (pole && !explicit_pole) {
                const int c = pole->iso == Singularity::Iso::v_constant ? 0 : 1;
                if (per.closed(c)) {
                    pole_junctions.push_back(k);
                    pole_coords.push_back(c);
                }
            }
        }
        const NodeId first_node = pieces.front().pts.front().node;
        const bool returns = pieces.back().pts.back().node == first_node;
        const auto closure_pole = singular_at(sampling.nodes[first_node], sing, tol);
        if (!pole_junctions.empty() && pole_junctions.size() <= kMaxPoleJunctions) {
            choose_pole_jumps(per, pieces, pole_junctions, pole_coords, returns, closure_pole,
                              m.loop(l).outer == m.face(f).same_sense ? 1.0 : -1.0, tol);
        }
        DomainLoop dl;
        dl.loop = l;
        auto push = [&](const BoundaryPoint& p, UvSource src, const Vector2& off,
                        bool piece_start) {
            // Two pieces meeting at one vertex whose images there differ, away from a
            // singular point, differ only by the file's tolerance (curve ends or p-curve
            // ends a little off the vertex): the vertex is one boundary point, imaged where
            // the previous piece ended (the quadrature closes the gap to where the new piece
            // starts, as the file's curves say).
            const bool same_node = !dl.points.empty() && dl.points.back().node == p.node;
            const bool mismatch_at_vertex =
                same_node && piece_start && !singular_at(sampling.nodes[p.node], sing, tol);
            if (same_node && (mismatch_at_vertex || same_uv(dl.points.back().uv, p.uv, tol))) {
                if (piece_start) {
                    // The shared vertex starts the new piece: the boundary from here on is
                    // the new half-edge's, imaged its way.
                    dl.points.back().half_edge = p.half_edge;
                    dl.points.back().t = p.t;
                    dl.source.back() = src;
                    dl.offset.back() = off;
                }
                return;
            }
            // A jump along a singular line between pieces: subdivide it (all at the pole).
            if (piece_start && !dl.points.empty() && dl.points.back().node == p.node) {
                const BoundaryPoint a = dl.points.back();
                dl.source.back() = UvSource::pole;
                for (int i = 1; i < kDegenerateEdgeSegments; ++i) {
                    BoundaryPoint q = a;
                    q.uv =
                        a.uv + (p.uv - a.uv) * (static_cast<double>(i) / kDegenerateEdgeSegments);
                    dl.points.push_back(q);
                    dl.source.push_back(UvSource::pole);
                    dl.offset.push_back(Vector2::Zero());
                }
            }
            dl.points.push_back(p);
            dl.source.push_back(src);
            dl.offset.push_back(off);
        };
        // The curve closing a gap the file leaves, after the last point: its inner points,
        // the pieces between them straight in (u, v).
        auto add_closing = [&](const GapClosure& c, double gap) {
            dl.source.back() = UvSource::gap;
            dl.offset.back() = Vector2::Zero();
            const BoundaryPoint at = dl.points.back();
            for (const Point2& w : c.uv) {
                BoundaryPoint q = at;
                q.uv = w;
                q.node = kInteriorVertex;
                dl.points.push_back(q);
                dl.source.push_back(UvSource::gap);
                dl.offset.push_back(Vector2::Zero());
            }
            out.area_uncertainty += c.area_uncertainty;
            const auto sid = m.source_id(topology::ref(c.along));
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "an edge of a loop is missing across a gap of %.3g; closed along the "
                          "surfaces' intersection with face %zu%s%s",
                          gap, c.along.index(), sid ? " #" : "",
                          sid ? std::to_string(*sid).c_str() : "");
            out.remark += (out.remark.empty() ? "" : "; ") + std::string(buf);
        };
        // The closing found, added; or none, and the face's problem says how far apart the
        // gap's ends are.
        const auto close_or_say = [&](const std::optional<GapClosure>& c, double gap,
                                      const char* before, const char* after) {
            if (c) {
                add_closing(*c, gap);
                return true;
            }
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3g", gap);
            out.problem = before + std::string(buf) + after;
            return false;
        };
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const LoopPiece& pc = pieces[k];
            if (k > 0 && !dl.points.empty()) {
                // Two edges in a row that do not meet: an edge left out between them.
                const VertexId end = m.end_vertex(pieces[k - 1].h), start = m.start_vertex(pc.h);
                if (m.contains(end) && m.contains(start) && end != start &&
                    !tol.same_point(m.vertex(end).point, m.vertex(start).point)) {
                    const double gap = (m.vertex(end).point - m.vertex(start).point).norm();
                    const std::optional<GapClosure> closing = close_gap(
                        m, f, s, per, dl.points.back().uv, pc.pts.front().uv, end, start, tol);
                    if (!close_or_say(closing, gap, "two edges in a row of a loop do not meet (",
                                      " apart)")) {
                        return out;
                    }
                }
            }
            bool piece_start = true;
            for (const BoundaryPoint& p : pc.pts) {
                push(p, pc.source, pc.offset, piece_start);
                piece_start = false;
            }
        }
        // From the last point back to the first: a jump of a period or more (a loop round a
        // periodic direction, open in (u, v)).
        const auto period_jump = [&] {
            const Point2 last = dl.points.back().uv, first = dl.points.front().uv;
            return (per.closed(0) && std::abs(last.x() - first.x()) >= 0.5 * per.u) ||
                   (per.closed(1) && std::abs(last.y() - first.y()) >= 0.5 * per.v);
        };
        // Closure: the last point is the first node again.
        if (dl.points.size() >= 2 && returns) {
            const Point2 last = dl.points.back().uv, first = dl.points.front().uv;
            if (closure_pole && !same_uv(last, first, tol)) {
                // A pole jump back to the start, subdivided like the others.
                const BoundaryPoint start = dl.points.front();  // a copy: push() grows points
                push(start, UvSource::pole, Vector2::Zero(), true);
                dl.points.pop_back();
                dl.source.pop_back();
                dl.offset.pop_back();
            } else if (period_jump()) {
                dl.closed = false;
            } else {
                dl.points.pop_back();
                dl.source.pop_back();
                dl.offset.pop_back();
            }
        } else if (dl.points.size() >= 2) {
            // An edge the file leaves out: closed where a neighbour's surface says where it
            // runs, else say how far the loop stops short.
            const double gap =
                (sampling.nodes[pieces.back().pts.back().node] - sampling.nodes[first_node]).norm();
            const std::optional<GapClosure> closing =
                period_jump() ? std::nullopt
                              : close_gap(m, f, s, per, dl.points.back().uv, dl.points.front().uv,
                                          m.end_vertex(pieces.back().h),
                                          m.start_vertex(pieces.front().h), tol);
            if (!close_or_say(closing, gap, "loop does not return to its first vertex (it ends ",
                              " away)")) {
                return out;
            }
        }
        std::vector<Point2> poly;
        for (const BoundaryPoint& p : dl.points) {
            poly.push_back(p.uv);
        }
        dl.signed_area = topology::signed_area(poly);
        if (dl.closed) {
            out.loops.push_back(std::move(dl));
        } else {
            open.push_back(std::move(dl));
        }
    }
    // The straight cuts that close a periodic band or a cap run along the periodic
    // direction's iso-line through an open loop's first point: start there away from the
    // holes, which must lie wholly on one side of the cut.
    for (DomainLoop& dl : open) {
        if (dl.points.size() > 2) {
            rotate_open(dl, cut_start_order(dl, out.loops).front());
        }
    }
    if (open.size() == 1) {
        // One loop round a periodic direction and nothing else (a cone up to its apex, a
        // spherical cap): the face reaches a pole, where it closes.
        if (!close_at_pole(m, f, sampling, tol, per, out.loops, open.front())) {
            out.problem = "a loop does not close in (u, v) and no pole closes it";
            return out;
        }
        out.loops.push_back(std::move(open.front()));
        open.clear();
    }
    if (!open.empty()) {
        if (open.size() != 2) {
            out.problem = "loops do not close in (u, v) and do not pair into a periodic band";
            return out;
        }
        // A seamless periodic band: join the two open loops by a virtual cut from the start
        // of the first to the nearest (in the periodic coordinate) node of the second.
        DomainLoop& a = open[0];
        DomainLoop& b = open[1];
        const Vector2 pa = a.points.back().uv - a.points.front().uv;
        const Vector2 pb = b.points.back().uv - b.points.front().uv;
        const int dir = std::abs(pa.x()) >= std::abs(pa.y()) ? 0 : 1;
        const double period = per.along(dir);
        if ((pa + pb).norm() >= 0.5 * period) {
            out.problem = "open loops do not run a period in opposite directions";
            return out;
        }
        // The cut joins a point of a to a point of b by a straight (u, v) segment that
        // crosses no boundary (a straight cut between nearby points of a loop that winds,
        // as round a slot, can leave the face): pairs are tried shortest first, the length
        // measured with the surface's mean speeds so that it is short in 3D.
        std::vector<UvSegment> segs;
        append_segments(a, segs);
        append_segments(b, segs);
        for (const DomainLoop& h : out.loops) {
            append_segments(h, segs);
        }
        const detail::FaceSurface fs(s, tol);
        double su = 0.0, sv = 0.0;
        for (const DomainLoop* dl : {&a, &b}) {
            for (const BoundaryPoint& p : dl->points) {
                const SurfaceDerivatives d = fs.derivatives(p.uv);
                su += d.du.norm();
                sv += d.dv.norm();
            }
        }
        const std::size_t na = a.points.size() - 1, nb_all = b.points.size() - 1;
        struct Pair {
            double length;
            std::size_t i, j;
        };
        std::vector<Pair> pairs;
        pairs.reserve(na * nb_all);
        for (std::size_t i = 0; i < na; ++i) {
            const Point2 p = a.points[i].uv;
            for (std::size_t j = 0; j < nb_all; ++j) {
                Point2 q = b.points[j].uv;
                q += detail::period_shift(per, q, p);
                const Vector2 d = q - p;
                pairs.push_back({std::hypot(d.x() * su, d.y() * sv), i, j});
            }
        }
        // Shortest first, ties by index (a total order: every pair is another (i, j)). The
        // first candidate is nearly always clear, so the order is made a batch at a time.
        const auto shorter = [](const Pair& x, const Pair& y) {
            return x.length < y.length ||
                   (!(y.length < x.length) && (x.i < y.i || (x.i == y.i && x.j < y.j)));
        };
        std::size_t cut_a = 0, cut_b = 0;
        bool clear = false;
        const std::size_t candidates = std::min(pairs.size(), kMaxCutCandidates);
        std::size_t ordered = 0;
        for (std::size_t k = 0; k < candidates && !clear; ++k) {
            if (k == ordered) {
                ordered = std::min(candidates, ordered + kCutBatch);
                std::partial_sort(pairs.begin() + static_cast<std::ptrdiff_t>(k),
                                  pairs.begin() + static_cast<std::ptrdiff_t>(ordered), pairs.end(),
                                  shorter);
            }
            const Point2 p = a.points[pairs[k].i].uv;
            Point2 q = b.points[pairs[k].j].uv;
            q += detail::period_shift(per, q, p);
            if (cut_is_clear(p, q, segs, per, tol)) {
                cut_a = pairs[k].i;
                cut_b = pairs[k].j;
                clear = true;
            }
        }
        if (!clear) {
            out.problem = "no straight cut joins the two loops of a periodic band";
            return out;
        }
        rotate_open(a, cut_a);
        // Rotate b (dropping its repeated last point) to start at the cut.
        b.points.pop_back();
        b.source.pop_back();
        b.offset.pop_back();
        const Point2 target = a.points.back().uv;
        const std::size_t best = cut_b;
        DomainLoop joined;
        joined.loop = a.loop;
        joined.points = a.points;
        joined.source = a.source;
        joined.offset = a.offset;
        joined.source.back() = UvSource::pole;  // the cut is straight in (u, v)
        const std::size_t nb = b.points.size();
        const Vector2 shift = detail::period_shift(per, b.points[best].uv, target);
        for (std::size_t k = 0; k <= nb; ++k) {
            const std::size_t i = (best + k) % nb;
            BoundaryPoint p = b.points[i];
            Vector2 wrap = Vector2::Zero();
            if (best + k >= nb) {
                wrap = pb;  // past b's end: continue one period on
            }
            p.uv += shift + wrap;
            joined.points.push_back(p);
            joined.source.push_back(k == nb ? UvSource::pole : b.source[i]);
            joined.offset.push_back(b.offset[i] + shift + wrap);
        }
        std::vector<Point2> poly;
        for (const BoundaryPoint& p : joined.points) {
            poly.push_back(p.uv);
        }
        joined.signed_area = topology::signed_area(poly);
        out.loops.push_back(std::move(joined));
        out.band_cut = true;
    }
    if (out.loops.empty()) {
        out.problem = "face has no edge loop";
        return out;
    }
    shift_into_container(per, out.loops);
    // A loop of seams only runs either way round for the same face (see seam_only_loop):
    // the other loops decide, or same_sense when there are none.
    double total = 0.0;
    for (const DomainLoop& dl : out.loops) {
        if (!topology::seam_only_loop(m, dl.loop)) {
            total += dl.signed_area;
            continue;
        }
        // A seam's two uses run a period apart, so its loop encloses a whole band; one
        // whose uses image onto one path (a seam not along the surface's period, its frame
        // turned under it) encloses nothing, and the face would measure 0.
        Point2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
        Point2 hi = -lo;
        for (const BoundaryPoint& p : dl.points) {
            lo = lo.cwiseMin(p.uv);
            hi = hi.cwiseMax(p.uv);
        }
        const double box = (hi - lo).prod();
        if (!(std::abs(dl.signed_area) > kCollapsedSeamLoop * box)) {
            out.problem =
                "its seam does not run along the surface's period: the loop of seams "
                "encloses no area in (u, v)";
            return out;
        }
    }
    out.normal_along_uv = total > 0.0 || (!(total < 0.0) && m.face(f).same_sense);
    return out;
}

}  // namespace brepscope::analysis::measures
