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
#include "internal.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

// Segments of a degenerate edge, or of a jump along a singular line (the (u, v) image of a
// pole): enough that the triangles fanning into the pole are not slivers in (u, v).
constexpr int kDegenerateEdgeSegments = 16;
// Samples per edge checked when deciding whether a p-curve agrees with its 3D edge.
constexpr int kPCurveCheckSamples = 5;
// Curves other than lines and circles are bisected adaptively from this many segments (per
// knot span of a B-spline): a smooth curve's deviation is then well estimated at midpoints.
constexpr int kInitialCurveSegments = 4;
// Segments of an arc at least: a shallow arc drawn as one chord would lie on a line edge
// between the same two vertices (a face cut off by a chord), leaving the face no (u, v) area.
constexpr int kMinArcSegments = 2;
// Bisection depth limit: 2^20 segments per initial segment is far beyond any useful density.
constexpr int kMaxBisectionDepth = 20;
// Samples per edge for the model-size box.
constexpr int kSizeSamplesPerEdge = 16;

double turn_angle(const Vector3& a, const Vector3& b) {
    return angle_between(a, b);
}

void bisect(const Curve& c, double a, double b, const Point3& pa, const Point3& pb, double dev,
            double angle, int depth, std::vector<double>& out) {
    const double m = 0.5 * (a + b);
    const Point3 pm = point(c, m);
    const Point3 mid_chord = 0.5 * (pa + pb);
    const CurveDerivatives da = derivatives(c, a), db = derivatives(c, b);
    const bool too_far = (pm - mid_chord).norm() > dev;
    const bool too_turned = turn_angle(da.d1, db.d1) > angle;
    if (depth < kMaxBisectionDepth && (too_far || too_turned)) {
        bisect(c, a, m, pa, pm, dev, angle, depth + 1, out);
        bisect(c, m, b, pm, pb, dev, angle, depth + 1, out);
        return;
    }
    out.push_back(b);
}

std::vector<double> curve_params(const Curve& c, const Interval& r, double dev, double angle) {
    std::vector<double> out{r.lo};
    if (std::holds_alternative<Line>(c)) {
        out.push_back(r.hi);
        return out;
    }
    if (const auto* ci = std::get_if<Circle>(&c)) {
        const double rad = ci->radius();
        const double sag_step = dev < rad ? 2.0 * std::acos(1.0 - dev / rad) : std::numbers::pi;
        const double step = std::min({sag_step, angle, std::numbers::pi / 2});
        const int n = std::max(kMinArcSegments, static_cast<int>(std::ceil(r.length() / step)));
        for (int i = 1; i <= n; ++i) {
            out.push_back(i == n ? r.hi : r.lo + r.length() * i / n);
        }
        return out;
    }
    std::vector<double> breaks{r.lo};
    if (const auto* bs = std::get_if<BSplineCurve>(&c)) {
        for (const double k : bs->knots()) {
            if (k > breaks.back() && k < r.hi) {
                breaks.push_back(k);
            }
        }
    }
    breaks.push_back(r.hi);
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
        for (int i = 0; i < kInitialCurveSegments; ++i) {
            const double a = breaks[s] + (breaks[s + 1] - breaks[s]) * i / kInitialCurveSegments;
            const double b =
                i + 1 == kInitialCurveSegments
                    ? breaks[s + 1]
                    : breaks[s] + (breaks[s + 1] - breaks[s]) * (i + 1) / kInitialCurveSegments;
            bisect(c, a, b, point(c, a), point(c, b), dev, angle, 0, out);
        }
    }
    return out;
}

bool same_uv(const Point2& a, const Point2& b, const Tolerance& tol) {
    return tol.same_parameter(a.x(), b.x()) && tol.same_parameter(a.y(), b.y());
}

std::optional<Singularity> singular_at(const Point3& p, const Singularities& sing,
                                       const Tolerance& tol) {
    for (const Singularity& s : sing) {
        if (tol.same_point(p, s.point)) {
            return s;
        }
    }
    return std::nullopt;
}

// Offset that moves `from` nearest `to` by whole periods, except along the free coordinate
// of a singular point (there the loop's jump is what the p-curves say).
Vector2 align(const detail::Periods& per, const Point2& from, const Point2& to,
              const std::optional<Singularity>& pole) {
    Vector2 off = detail::period_shift(per, from, to);
    if (pole) {
        if (pole->iso == Singularity::Iso::v_constant) {
            off.x() = 0.0;
        } else {
            off.y() = 0.0;
        }
    }
    return off;
}

}  // namespace

double model_size(const Model& m) {
    Eigen::AlignedBox3d box;
    for (const VertexId v : m.vertices()) {
        box.extend(m.vertex(v).point);
    }
    for (const EdgeId e : m.edges()) {
        const Edge& ed = m.edge(e);
        if (ed.degenerate || !m.contains(ed.curve) || !ed.range.is_bounded()) {
            continue;
        }
        const Curve& c = m.curve(ed.curve);
        for (int i = 0; i <= kSizeSamplesPerEdge; ++i) {
            box.extend(point(c, ed.range.lo + ed.range.length() * i / kSizeSamplesPerEdge));
        }
    }
    return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

ModelSampling sample_edges(const Model& m, const Tolerance& tol, const TessellationOptions& opt,
                           std::optional<std::span<const EdgeId>> which) {
    ModelSampling out;
    out.chordal_deviation = opt.chordal_deviation;
    if (!(out.chordal_deviation > 0.0)) {
        out.chordal_deviation = kDefaultRelativeChordalDeviation * model_size(m);
    }
    if (!(out.chordal_deviation > 0.0)) {
        out.chordal_deviation = std::max(tol.linear(), kDefaultRelativeChordalDeviation);
    }
    out.angle_tolerance = opt.angle_tolerance;
    out.refinement_passes = opt.max_refinement_passes;
    out.pole_run_ends_only = opt.pole_run_ends_only;
    out.vertex_nodes.assign(m.vertex_capacity(), kNoNode);
    out.edges.resize(m.edge_capacity());
    for (const VertexId v : m.vertices()) {
        out.vertex_nodes[v.index()] = static_cast<NodeId>(out.nodes.size());
        out.nodes.push_back(m.vertex(v).point);
    }
    std::vector<EdgeId> all;
    if (!which) {
        for (const EdgeId e : m.edges()) {
            all.push_back(e);
        }
    } else {
        all.assign(which->begin(), which->end());
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
    }
    const int sub = std::max(1, opt.edge_subdivision);
    for (const EdgeId e : all) {
        if (!m.contains(e)) {
            continue;
        }
        const Edge& ed = m.edge(e);
        EdgeSamples& es = out.edges[e.index()];
        const VertexId at_lo = ed.same_sense ? ed.start : ed.end;
        const VertexId at_hi = ed.same_sense ? ed.end : ed.start;
        std::vector<double> base;
        const bool degenerate = ed.degenerate || !m.contains(ed.curve);
        if (degenerate) {
            for (int i = 0; i <= kDegenerateEdgeSegments; ++i) {
                base.push_back(ed.range.lo + ed.range.length() * i / kDegenerateEdgeSegments);
            }
        } else {
            base = curve_params(m.curve(ed.curve), ed.range, out.chordal_deviation,
                                out.angle_tolerance);
        }
        es.params.push_back(base.front());
        for (std::size_t i = 0; i + 1 < base.size(); ++i) {
            for (int k = 1; k <= sub; ++k) {
                es.params.push_back(k == sub ? base[i + 1]
                                             : base[i] + (base[i + 1] - base[i]) * k / sub);
            }
        }
        const std::size_t n = es.params.size();
        es.nodes.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (i == 0 && m.contains(at_lo)) {
                es.nodes[i] = out.vertex_nodes[at_lo.index()];
            } else if (i + 1 == n && m.contains(at_hi)) {
                es.nodes[i] = out.vertex_nodes[at_hi.index()];
            } else if (degenerate && m.contains(at_lo)) {
                es.nodes[i] = out.vertex_nodes[at_lo.index()];
            } else {
                es.nodes[i] = static_cast<NodeId>(out.nodes.size());
                out.nodes.push_back(degenerate ? Point3::Zero()
                                               : point(m.curve(ed.curve), es.params[i]));
            }
        }
    }
    std::vector<FaceId> faces;
    for (const EdgeId e : all) {
        if (m.contains(e)) {
            const std::vector<FaceId> ef = edge_faces(m, e);
            faces.insert(faces.end(), ef.begin(), ef.end());
        }
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    for (const FaceId f : faces) {
        if (!m.contains(m.face(f).surface)) {
            continue;
        }
        for (const Singularity& sg : singularities(m.face_surface(f), tol)) {
            out.pole_nodes.push_back({f, sg.point, static_cast<NodeId>(out.nodes.size())});
            out.nodes.push_back(sg.point);
        }
    }
    return out;
}

namespace {

struct Piece {
    HalfEdgeId h;
    std::vector<BoundaryPoint> pts;
    UvSource source = UvSource::pcurve;
    Vector2 offset = Vector2::Zero();
};

constexpr double kNearFootTightening = 1e-3;
// A loop of seams enclosing less than this share of its (u, v) box encloses nothing.
constexpr double kCollapsedSeamLoop = 1e-9;
// Knot spans from which a boundary sample is projected from its neighbour's foot.
constexpr double kNearFootSpans = 256;

// Along an edge each sample's foot is next to the last one's: on a B-spline surface of many
// knot spans, Newton from there (accepted on the surface within the p-curve trust distance)
// costs a few evaluations where the global search visits every span. Surfaces of few spans
// keep the global search, which costs little there and whose feet are the surer (1e-9 apart
// on NIST ctc_02).
bool projects_from_neighbour(const Surface& s) {
    const auto* b = std::get_if<BSplineSurface>(&s);
    return b &&
           static_cast<double>(b->u_count() - b->u_degree()) * (b->v_count() - b->v_degree()) >=
               kNearFootSpans;
}

// Projection of one 3D sample, with the free coordinate at a singular point left NaN (filled
// from a neighbour by the caller). `seed`, when not null (projects_from_neighbour), holds
// the last sample's foot.
Point2 project_uv(const Surface& s, const Point3& p, const Singularities& sing,
                  const Tolerance& tol, int* free_coord, double* distance,
                  std::optional<Point2>* seed) {
    // Newton there is run to a thousandth of the tolerance: from a start that close it stops
    // sooner than the global search's refinement does, and a foot a tolerance off moves a
    // loose-tolerance file's areas by ~1e-8.
    const SurfaceProjection pr =
        seed && seed->has_value()
            ? project_near(s, p, (**seed).x(), (**seed).y(),
                           tol.with_linear(kNearFootTightening * tol.linear()),
                           kPCurveConsistencyFactor * tol.linear())
            : project(s, p, tol);
    if (seed)
        *seed = Point2(pr.u, pr.v);
    *distance = pr.distance;
    if (pr.distance > kMaxBoundaryGapFactor * tol.linear()) {
        // Off the surface along its normal: a boundary beside its patch (an edge past a
        // B-spline's border, whose foot is on that border) is not a boundary off it.
        const SurfaceDerivatives d = first_derivatives(s, pr.u, pr.v);
        const Vector3 n = d.du.cross(d.dv);
        if (n.norm() > 0.0)
            *distance = std::abs((p - pr.point).dot(n.normalized()));
    }
    Point2 uv(pr.u, pr.v);
    *free_coord = -1;
    if (const auto sg = singular_at(pr.point, sing, tol)) {
        *free_coord = sg->iso == Singularity::Iso::v_constant ? 0 : 1;
    }
    return uv;
}

// Loops through a pole without a degenerate edge there (or with one lacking a p-curve)
// leave the jump along the singular line open: a whole number of periods. At most this
// many such junctions are resolved (3^k candidates); more is no real face.
constexpr std::size_t kMaxPoleJunctions = 4;

double polygon_area(const std::vector<Piece>& pieces) {
    std::vector<Point2> poly;
    for (const Piece& pc : pieces) {
        for (const BoundaryPoint& p : pc.pts) {
            poly.push_back(p.uv);
        }
    }
    return topology::signed_area(poly);
}

// Chooses the jump (−1, 0 or +1 period) at each pole junction: the loop must close and run
// the way its face says (outer loops counter-clockwise about the face normal), enclosing
// the most area (round-off makes a collapsed polygon's area a tiny number of either sign, so
// the file's own jumps are not taken just because their area is positive).
void choose_pole_jumps(const detail::Periods& per, std::vector<Piece>& pieces,
                       const std::vector<std::size_t>& junctions, const std::vector<int>& coords,
                       bool returns, const std::optional<Singularity>& closure_pole,
                       double expected_sign, const Tolerance& tol) {
    const std::size_t k = junctions.size();
    std::size_t combos = 1;
    for (std::size_t i = 0; i < k; ++i) {
        combos *= 3;
    }
    const std::vector<Piece> base = pieces;
    auto apply = [&](std::size_t combo) {
        pieces = base;
        Vector2 shift = Vector2::Zero();
        std::size_t j = 0;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            if (j < k && junctions[j] == p) {
                const int digit = static_cast<int>(combo % 3);
                combo /= 3;
                const double step = digit == 0 ? 0.0 : (digit == 1 ? 1.0 : -1.0);
                const int c = coords[j];
                shift[c] += step * per.along(c);
                ++j;
            }
            pieces[p].offset += shift;
            for (BoundaryPoint& q : pieces[p].pts) {
                q.uv += shift;
            }
        }
    };
    auto closes = [&]() {
        if (!returns) {
            return true;
        }
        const Point2 a = pieces.back().pts.back().uv, b = pieces.front().pts.front().uv;
        if (closure_pole) {
            const int free = closure_pole->iso == Singularity::Iso::v_constant ? 0 : 1;
            return tol.same_parameter(a[1 - free], b[1 - free]);
        }
        return same_uv(a, b, tol);
    };
    // A polygon whose area is below this fraction of its (u, v) box diagonal squared has
    // collapsed (round-off gives it a tiny area of either sign).
    constexpr double kCollapsedAreaFraction = 1e-9;
    auto box_scale = [&]() {
        Eigen::AlignedBox2d b;
        for (const Piece& pc : pieces) {
            for (const BoundaryPoint& q : pc.pts) {
                b.extend(q.uv);
            }
        }
        return b.isEmpty() ? 0.0 : b.diagonal().squaredNorm();
    };
    std::optional<std::size_t> best;
    int best_jumps = 0;
    double best_area = 0.0;
    for (std::size_t combo = 0; combo < combos; ++combo) {
        apply(combo);
        if (!closes()) {
            continue;
        }
        const double area = polygon_area(pieces) * expected_sign;
        if (!(area > kCollapsedAreaFraction * box_scale())) {
            continue;
        }
        int jumps = 0;
        for (std::size_t c = combo; c > 0; c /= 3) {
            jumps += c % 3 != 0 ? 1 : 0;
        }
        // The file's own jumps (combination 0) win when valid; otherwise the fewest jumps,
        // then the larger area.
        if (!best || jumps < best_jumps || (jumps == best_jumps && area > best_area)) {
            best = combo;
            best_jumps = jumps;
            best_area = area;
        }
    }
    apply(best.value_or(0));
}

// The direction an open loop runs a period in.
int open_direction(const DomainLoop& dl) {
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    return std::abs(run.x()) >= std::abs(run.y()) ? 0 : 1;
}

// Range of a loop's points along one coordinate.
std::pair<double, double> extent(const DomainLoop& dl, int dir) {
    double lo = dl.points.front().uv[dir], hi = lo;
    for (const BoundaryPoint& p : dl.points) {
        lo = std::min(lo, p.uv[dir]);
        hi = std::max(hi, p.uv[dir]);
    }
    return {lo, hi};
}

// Rotates an open loop (its last point is its first a period on) to start at its point j.
void rotate_open(DomainLoop& dl, std::size_t j) {
    const std::size_t n = dl.points.size() - 1;  // distinct points
    if (j == 0 || j >= n) {
        return;
    }
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    DomainLoop r = dl;
    r.points.clear();
    r.source.clear();
    r.offset.clear();
    for (std::size_t k = 0; k <= n; ++k) {
        const std::size_t i = (j + k) % n;
        const Vector2 shift = j + k >= n ? run : Vector2::Zero();
        BoundaryPoint p = dl.points[i];
        p.uv += shift;
        r.points.push_back(p);
        r.source.push_back(dl.source[i]);
        r.offset.push_back(dl.offset[i] + shift);
    }
    dl = std::move(r);
}

// The points of an open loop (its repeated last point excluded) in the order its cuts are
// tried: farthest first, in the periodic coordinate, from every closed loop's range (a cut
// through a point inside a hole's range would have to pass the hole), ties by index.
std::vector<std::size_t> cut_start_order(const DomainLoop& dl,
                                         const std::vector<DomainLoop>& holes) {
    const std::size_t n = dl.points.size() - 1;
    const int dir = open_direction(dl);
    const Vector2 run = dl.points.back().uv - dl.points.front().uv;
    const double period = std::abs(run[dir]);
    std::vector<std::pair<double, double>> ranges;
    for (const DomainLoop& h : holes) {
        ranges.push_back(extent(h, dir));
    }
    // Periodic distance from t to the range [lo, hi] (0 inside it).
    auto clearance = [&](double t) {
        double best = period;
        for (const auto& [lo, hi] : ranges) {
            const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
            double d = std::fmod(t - mid, period);
            d = std::abs(d - period * std::round(d / period));
            best = std::min(best, std::max(0.0, d - half));
        }
        return best;
    };
    std::vector<std::pair<double, std::size_t>> keyed;
    for (std::size_t i = 0; i < n; ++i) {
        keyed.emplace_back(clearance(dl.points[i].uv[dir]), i);
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) {
        return x.first > y.first || (!(x.first < y.first) && x.second < y.second);
    });
    std::vector<std::size_t> out;
    for (const auto& k : keyed) {
        out.push_back(k.second);
    }
    return out;
}

// A straight piece of a loop's (u, v) polygon, for the cut checks.
struct UvSegment {
    Point2 a, b;
};

// Every segment of the loops' polygons: closed loops round, open loops from first to last.
void append_segments(const DomainLoop& dl, std::vector<UvSegment>& out) {
    const std::size_t n = dl.points.size();
    const std::size_t count = dl.closed ? n : (n == 0 ? 0 : n - 1);
    for (std::size_t i = 0; i < count; ++i) {
        out.push_back({dl.points[i].uv, dl.points[(i + 1) % n].uv});
    }
}

// Orientation (twice the signed triangle area) below this fraction of the product of the
// two edge lengths counts as collinear: a cut grazing a boundary point is rejected, not
// accepted by round-off.
constexpr double kCollinearFraction = 1e-12;
// Point pairs tried for the cut of a periodic band, shortest first; a real face has a clear
// one among the first few, so this only bounds the work on a broken one.
constexpr std::size_t kMaxCutCandidates = 20000;
// Cut candidates put in order at a time.
constexpr std::size_t kCutBatch = 64;

// Whether segment pq meets segment cd anywhere but at a common end point.
bool segments_meet(const Point2& p, const Point2& q, const Point2& c, const Point2& d,
                   const Tolerance& tol) {
    const bool shared =
        same_uv(p, c, tol) || same_uv(p, d, tol) || same_uv(q, c, tol) || same_uv(q, d, tol);
    auto orient = [](const Point2& o, const Point2& x, const Point2& y) {
        const Vector2 u = x - o, w = y - o;
        const double cr = u.x() * w.y() - u.y() * w.x();
        const double scale = u.norm() * w.norm();
        return std::abs(cr) <= kCollinearFraction * scale ? 0 : (cr > 0.0 ? 1 : -1);
    };
    const int o1 = orient(p, q, c), o2 = orient(p, q, d);
    const int o3 = orient(c, d, p), o4 = orient(c, d, q);
    if (o1 * o2 < 0 && o3 * o4 < 0) {
        return true;  // proper crossing
    }
    if (shared) {
        return false;
    }
    auto within = [](const Point2& x, const Point2& y, const Point2& z) {
        return z.x() >= std::min(x.x(), y.x()) && z.x() <= std::max(x.x(), y.x()) &&
               z.y() >= std::min(x.y(), y.y()) && z.y() <= std::max(x.y(), y.y());
    };
    return (o1 == 0 && within(p, q, c)) || (o2 == 0 && within(p, q, d)) ||
           (o3 == 0 && within(c, d, p)) || (o4 == 0 && within(c, d, q));
}

// Whether the straight cut pq stays clear of every boundary segment and of its copies a
// whole period either side (the loops are unwrapped one by one, so a neighbour copy may be
// the one in the way).
bool cut_is_clear(const Point2& p, const Point2& q, const std::vector<UvSegment>& segs,
                  const detail::Periods& per, const Tolerance& tol) {
    const Point2 mid = 0.5 * (p + q);
    for (const UvSegment& sg : segs) {
        const Vector2 base = detail::period_shift(per, 0.5 * (sg.a + sg.b), mid);
        for (int ku = -1; ku <= 1; ++ku) {
            if (ku != 0 && !per.closed(0)) {
                continue;
            }
            for (int kv = -1; kv <= 1; ++kv) {
                if (kv != 0 && !per.closed(1)) {
                    continue;
                }
                const Vector2 off = base + Vector2(ku * per.u, kv * per.v);
                if (segments_meet(p, q, sg.a + off, sg.b + off, tol)) {
                    return false;
                }
            }
        }
    }
    return true;
}

// Moves every loop but the largest (the face's outer region: the outer loop, a band or a
// cap) by whole periods so that it lies in that region's copy of the periodic domain:
// loops are unwrapped one by one and a hole may come out a period away from its face.
void shift_into_container(const detail::Periods& per, std::vector<DomainLoop>& loops) {
    if (loops.size() < 2) {
        return;
    }
    std::size_t outer = 0;
    for (std::size_t i = 1; i < loops.size(); ++i) {
        if (std::abs(loops[i].signed_area) > std::abs(loops[outer].signed_area)) {
            outer = i;
        }
    }
    for (int dir = 0; dir < 2; ++dir) {
        if (!per.closed(dir)) {
            continue;
        }
        const double period = per.along(dir);
        const auto [olo, ohi] = extent(loops[outer], dir);
        for (std::size_t i = 0; i < loops.size(); ++i) {
            if (i == outer) {
                continue;
            }
            const auto [lo, hi] = extent(loops[i], dir);
            const long k = std::lround((0.5 * (olo + ohi) - 0.5 * (lo + hi)) / period);
            if (k != 0) {
                const double shift = static_cast<double>(k) * period;
                for (std::size_t q = 0; q < loops[i].points.size(); ++q) {
                    loops[i].points[q].uv[dir] += shift;
                    loops[i].offset[q][dir] += shift;
                }
            }
        }
    }
}

// Closes a loop that runs once round the periodic coordinate `dir` through the pole of the
// face: a straight cut from the loop's end to the singular line, along it (all at the
// pole's node) back above the loop's start, and a cut down to the start. The pole is the
// one at a vertex loop of the face, else the one that orients the loop as the face's
// single boundary must be (counter-clockwise in (u, v) about the face normal).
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

std::atomic<std::uint64_t> imaged{0};

}  // namespace

std::uint64_t domains_imaged() {
    return imaged.load(std::memory_order_relaxed);
}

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

struct GapClosure {
    std::vector<Point2> uv;  ///< the closing curve's inner points, from the gap's start
    double area_uncertainty = 0.0;
    FaceId along;  ///< the face whose surface it lies on
};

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
    const Singularities sing = singularities(s, tol);
    const detail::Periods per = detail::periods(s, tol);
    std::vector<DomainLoop> open;
    for (const LoopId l : face_loops(m, f)) {
        if (!m.loop(l).first.valid()) {
            continue;  // a vertex loop bounds no area
        }
        std::vector<Piece> pieces;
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
            Piece pc;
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
                                       &gap, from_neighbour ? &seed : nullptr);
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
                    Piece head = pc;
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
            const Piece& pc = pieces[k];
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
                                  pairs.begin() + static_cast<std::ptrdiff_t>(ordered),
                                  pairs.end(), shorter);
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
