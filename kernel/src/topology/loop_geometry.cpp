#include "brepscope/kernel/topology/loop_geometry.hpp"
#include <atomic>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "brepscope/kernel/bspline_projector.hpp"
#include "brepscope/kernel/gauss_legendre.hpp"
#include "brepscope/kernel/surface_projection.hpp"

namespace brepscope::topology {

namespace {

// Orientation tests treat |cross| below this fraction of the product of the two segment
// lengths as zero: round-off on collinear pieces (a line split in two) must not read as a
// crossing.
constexpr double kCollinearRelative = 1e-12;

// Gauss–Legendre rules of Green's-theorem area: 3 points along each boundary segment and
// 5 points per panel of the inner u-integral, 4 panels; exact for the analytic kinds (their
// Jacobian is independent of u and handled in closed form) and accurate to well below the
// zero-area threshold for smooth B-spline and swept surfaces.
constexpr int kBoundaryGaussPoints = 3;
constexpr int kInnerGaussPoints = 5;
constexpr int kInnerPanels = 4;
// Each boundary segment is integrated in this many pieces: a straight p-curve can span a
// whole period (a seam from pole to pole), over which the integrand is far from a cubic.
constexpr int kBoundarySubsegments = 16;

std::optional<std::vector<HalfEdgeId>> loop_cycle(const Model& m, LoopId l) {
    std::vector<HalfEdgeId> out;
    const HalfEdgeId first = m.loop(l).first;
    if (!m.contains(first)) {
        return std::nullopt;
    }
    HalfEdgeId h = first;
    for (;;) {
        if (!m.contains(h) || out.size() > m.half_edge_capacity()) {
            return std::nullopt;
        }
        out.push_back(h);
        h = m.half_edge(h).next;
        if (h == first) {
            return out;
        }
    }
}

bool is_line(const PCurve& p) {
    return std::holds_alternative<PLine>(p);
}

bool at_singularity(const Point3& p, const Singularities& sing, const Tolerance& tol,
                    Singularity::Iso* iso) {
    for (const Singularity& s : sing) {
        if (tol.same_point(p, s.point)) {
            *iso = s.iso;
            return true;
        }
    }
    return false;
}

// (u, v) samples of a 3D curve projected onto the surface, unwrapped along the piece, with
// the free coordinate at a singular point taken from the neighbouring sample.
std::vector<Point2> projected_piece(const Surface& s, const Curve& c, double t0, double t1, int n,
                                    const Singularities& sing, const Tolerance& tol,
                                    const BSplineProjector* global) {
    std::vector<Point2> pts;
    std::vector<int> singular;  // 0: regular, 1: u free, 2: v free
    for (int i = 0; i < n; ++i) {
        const double t = t0 + (t1 - t0) * i / (n - 1);
        const Point3 p = point(c, t);
        const SurfaceProjection pr = global ? global->project(p, tol) : project(s, p, tol);
        Point2 uv(pr.u, pr.v);
        Singularity::Iso iso{};
        const bool sg = at_singularity(pr.point, sing, tol, &iso);
        singular.push_back(!sg ? 0 : (iso == Singularity::Iso::v_constant ? 1 : 2));
        pts.push_back(uv);
    }
    // Singular samples: copy the free coordinate from a regular neighbour.
    auto fix = [&](std::size_t i, std::size_t from) {
        if (singular[i] == 1) {
            pts[i].x() = pts[from].x();
        } else if (singular[i] == 2) {
            pts[i].y() = pts[from].y();
        }
    };
    std::size_t first_regular = pts.size();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (singular[i] == 0) {
            first_regular = i;
            break;
        }
    }
    if (first_regular < pts.size()) {
        for (std::size_t i = 1; i < pts.size(); ++i) {
            if (singular[i] != 0) {
                pts[i] += period_offset(s, pts[i], pts[i - 1]);
                fix(i, i - 1);
            } else {
                pts[i] += period_offset(s, pts[i], pts[i - 1]);
            }
        }
        for (std::size_t i = first_regular; i-- > 0;) {
            fix(i, i + 1);
        }
    } else {
        for (std::size_t i = 1; i < pts.size(); ++i) {
            pts[i] += period_offset(s, pts[i], pts[i - 1]);
        }
    }
    return pts;
}

double orient(const Point2& a, const Point2& b, const Point2& c) {
    const Vector2 ab = b - a, ac = c - a;
    const double cr = ab.x() * ac.y() - ab.y() * ac.x();
    const double scale = ab.norm() * ac.norm();
    return std::abs(cr) <= kCollinearRelative * scale ? 0.0 : cr;
}

bool opposite(double x, double y) {
    return (x > 0.0 && y < 0.0) || (x < 0.0 && y > 0.0);
}

bool proper_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    return opposite(orient(a, b, c), orient(a, b, d)) && opposite(orient(c, d, a), orient(c, d, b));
}

// Kinds whose area element |Su × Sv| does not depend on u (u is the angle about the axis).
bool jacobian_independent_of_u(const Surface& s) {
    return std::holds_alternative<Plane>(s) || std::holds_alternative<CylindricalSurface>(s) ||
           std::holds_alternative<ConicalSurface>(s) ||
           std::holds_alternative<SphericalSurface>(s) ||
           std::holds_alternative<ToroidalSurface>(s);
}

double jacobian(const Surface& s, double u, double v) {
    const SurfaceDerivatives d = first_derivatives(s, u, v);
    return d.du.cross(d.dv).norm();
}

// The resolution of the area rule: pieces per boundary segment, panels of the inner integral.
struct AreaRule {
    int boundary_subsegments = kBoundarySubsegments;
    int inner_panels = kInnerPanels;
};

// F(u, v) = ∫_{u0}^{u} J(x, v) dx.
double inner_integral(const Surface& s, double u0, double u, double v, int panels) {
    if (jacobian_independent_of_u(s)) {
        return jacobian(s, u0, v) * (u - u0);
    }
    const GaussLegendre& g = gauss_legendre_rule(kInnerGaussPoints);
    const double h = (u - u0) / panels;
    double sum = 0.0;
    for (int p = 0; p < panels; ++p) {
        const double lo = u0 + p * h;
        for (std::size_t i = 0; i < g.x.size(); ++i) {
            sum += g.w[i] * jacobian(s, lo + h * g.x[i], v);
        }
    }
    return h * sum;
}

}  // namespace

namespace {
std::atomic<std::uint64_t> loops_imaged{0};
}  // namespace

std::uint64_t uv_loops_imaged() {
    return loops_imaged.load(std::memory_order_relaxed);
}

std::optional<UvLoop> uv_loop(const Model& m, LoopId l, const Tolerance& tol) {
    loops_imaged.fetch_add(1, std::memory_order_relaxed);
    if (!m.contains(l)) {
        return std::nullopt;
    }
    const auto hs = loop_cycle(m, l);
    if (!hs) {
        return std::nullopt;
    }
    const Loop& lp = m.loop(l);
    if (!m.contains(lp.face) || !m.contains(m.face(lp.face).surface)) {
        return std::nullopt;
    }
    const Surface& s = m.face_surface(lp.face);
    const Singularities sing = singularities(s, tol);
    // A B-spline's global search, prepared on the first projected piece for the others.
    std::optional<BSplineProjector> global;
    UvLoop out;
    for (const HalfEdgeId h : *hs) {
        const HalfEdge& he = m.half_edge(h);
        if (!m.contains(he.edge)) {
            return std::nullopt;
        }
        const Edge& e = m.edge(he.edge);
        const double t0 = m.start_parameter(h), t1 = m.end_parameter(h);
        std::vector<Point2> piece;
        if (m.contains(he.pcurve)) {
            const PCurve& pc = m.pcurve(he.pcurve);
            const int n = is_line(pc) ? 2 : kLoopSamplesPerCurvedEdge + 1;
            for (int i = 0; i < n; ++i) {
                piece.push_back(point(pc, t0 + (t1 - t0) * i / (n - 1)));
            }
        } else if (m.contains(e.curve) && !e.degenerate) {
            out.from_pcurves = false;
            const int n =
                std::holds_alternative<Plane>(s) && std::holds_alternative<Line>(m.curve(e.curve))
                    ? 2
                    : kLoopSamplesPerCurvedEdge + 1;
            if (const auto* b = std::get_if<BSplineSurface>(&s); b && !global)
                global.emplace(*b);
            piece = projected_piece(s, m.curve(e.curve), t0, t1, n, sing, tol,
                                    global ? &*global : nullptr);
        } else {
            out.from_pcurves = false;  // a degenerate edge without p-curve: a pole jump
        }
        if (!piece.empty() && !out.points.empty()) {
            const Vector2 off = period_offset(s, piece.front(), out.points.back());
            for (Point2& p : piece) {
                p += off;
            }
        }
        out.pieces.push_back(h);
        out.piece_start.push_back(out.points.size());
        out.points.insert(out.points.end(), piece.begin(), piece.end());
    }
    // Junctions at a singular point with no degenerate edge on either side.
    for (std::size_t k = 0; k < hs->size(); ++k) {
        const HalfEdgeId h = (*hs)[k];
        const HalfEdgeId n = (*hs)[(k + 1) % hs->size()];
        const bool deg =
            m.edge(m.half_edge(h).edge).degenerate || m.edge(m.half_edge(n).edge).degenerate;
        const VertexId v = m.end_vertex(h);
        Singularity::Iso iso{};
        if (!deg && m.contains(v) && at_singularity(m.vertex(v).point, sing, tol, &iso)) {
            out.through_pole = true;
        }
    }
    if (out.points.size() >= 2) {
        const Point2 first = out.points.front(), last = out.points.back();
        bool closed = true;
        if (is_u_periodic(s) && std::abs(first.x() - last.x()) >= 0.5 * u_period(s)) {
            closed = false;
        }
        if (is_v_periodic(s) && std::abs(first.y() - last.y()) >= 0.5 * v_period(s)) {
            closed = false;
        }
        // A surface that closes on itself without being periodic (a B-spline band) is not
        // unwrapped here: a loop that crosses its closing line jumps there by about the
        // domain's length, and its polygon is no image of the face.
        const SurfaceDomain dom = domain(s);
        for (int dir = 0; dir < 2 && !out.across_closure; ++dir) {
            if (!(dir == 0 ? closes_in_u(s, tol) : closes_in_v(s, tol))) {
                continue;
            }
            const double half = 0.5 * (dir == 0 ? dom.u : dom.v).length();
            for (std::size_t i = 0; i < out.points.size(); ++i) {
                const Point2& a = out.points[i];
                const Point2& b = out.points[(i + 1) % out.points.size()];
                if (std::abs(a[dir] - b[dir]) >= half) {
                    out.across_closure = true;
                    break;
                }
            }
        }
        closed = closed && !out.across_closure;
        if (closed) {
            const Point3 pf = point(s, first.x(), first.y());
            const double slack = (point(s, last.x(), last.y()) - pf).norm() + tol.linear();
            for (const double f : {0.25, 0.5, 0.75}) {
                const Point2 q = last + f * (first - last);
                if ((point(s, q.x(), q.y()) - pf).norm() > slack) {
                    closed = false;
                }
            }
        }
        out.closed = closed;
    }
    return out;
}

double signed_area(std::span<const Point2> poly) {
    double a = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Point2& p = poly[i];
        const Point2& q = poly[(i + 1) % poly.size()];
        a += p.x() * q.y() - q.x() * p.y();
    }
    return 0.5 * a;
}

std::optional<std::pair<std::size_t, std::size_t>> first_self_intersection(
    std::span<const Point2> points, bool closed, const Tolerance& tol,
    const std::function<bool(const Point2&)>& harmless) {
    // Repeated points dropped; kept[k] is the index in `points` of the k-th point kept.
    std::vector<Point2> pts;
    std::vector<std::size_t> kept;
    const auto same = [&](const Point2& a, const Point2& b) {
        return tol.same_parameter(a.x(), b.x()) && tol.same_parameter(a.y(), b.y());
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (pts.empty() || !same(points[i], pts.back())) {
            pts.push_back(points[i]);
            kept.push_back(i);
        }
    }
    if (closed && pts.size() > 1 && same(pts.back(), pts.front())) {
        pts.pop_back();
        kept.pop_back();
    }
    const std::size_t n = pts.size();
    if (n < 4) {
        return std::nullopt;
    }
    const std::size_t segs = closed ? n : n - 1;
    auto a_of = [&](std::size_t i) { return pts[i]; };
    auto b_of = [&](std::size_t i) { return pts[(i + 1) % n]; };
    std::vector<std::size_t> order(segs);
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto lo_x = [&](std::size_t i) { return std::min(a_of(i).x(), b_of(i).x()); };
    auto hi_x = [&](std::size_t i) { return std::max(a_of(i).x(), b_of(i).x()); };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t i, std::size_t j) { return lo_x(i) < lo_x(j); });
    auto adjacent = [&](std::size_t i, std::size_t j) {
        const std::size_t d = i > j ? i - j : j - i;
        return d <= 1 || (closed && d == segs - 1);
    };
    std::optional<std::pair<std::size_t, std::size_t>> best;
    std::vector<std::size_t> active;
    for (const std::size_t i : order) {
        const double x = lo_x(i);
        std::erase_if(active, [&](std::size_t j) { return hi_x(j) < x; });
        for (const std::size_t j : active) {
            if (!adjacent(i, j) && proper_cross(a_of(i), b_of(i), a_of(j), b_of(j))) {
                if (harmless) {
                    const Point2 a = a_of(i), b = b_of(i);
                    const double d1 = orient(a_of(j), b_of(j), a), d2 = orient(a_of(j), b_of(j), b);
                    if (harmless(a + (d1 / (d1 - d2)) * (b - a))) {
                        continue;
                    }
                }
                const std::pair<std::size_t, std::size_t> pair{kept[std::min(i, j)],
                                                               kept[std::max(i, j)]};
                if (!best || pair < *best) {
                    best = pair;
                }
            }
        }
        active.push_back(i);
    }
    return best;
}

namespace {

// The (u, v) images of a face's edge loops, or nullopt when one does not close, passes
// through a pole without a degenerate edge, or cannot be imaged.
std::optional<std::vector<UvLoop>> closed_uv_loops(const Model& m, FaceId f, const Tolerance& tol) {
    if (!m.contains(f)) {
        return std::nullopt;
    }
    const Face& fa = m.face(f);
    std::vector<UvLoop> out;
    for (LoopId l = fa.first_loop; l.valid();) {
        if (!m.contains(l)) {
            return std::nullopt;
        }
        if (m.loop(l).first.valid()) {
            auto uv = uv_loop(m, l, tol);
            if (!uv || !uv->closed || uv->through_pole) {
                return std::nullopt;
            }
            out.push_back(std::move(*uv));
        }
        l = m.loop(l).next;
        if (l == fa.first_loop) {
            break;
        }
    }
    if (out.empty()) {
        return std::nullopt;
    }
    return out;
}

// ∮ F dv over the loops (Green's theorem, F the inner integral of the Jacobian).
double green_area(const Model& m, FaceId f, std::span<const UvLoop> loops, const AreaRule& rule) {
    const Surface& s = m.face_surface(f);
    const GaussLegendre& g = gauss_legendre_rule(kBoundaryGaussPoints);
    const int subsegments = rule.boundary_subsegments;
    double total = 0.0;
    for (const UvLoop& uv : loops) {
        const auto& p = uv.points;
        const double u0 = p.front().x();
        // ∮ F dv: along each p-curve parametrically, along straight pieces (projected
        // samples, junctions between pieces) as segments.
        auto segment = [&](const Point2& a, const Point2& b) {
            double seg = 0.0;
            for (int piece = 0; piece < subsegments; ++piece) {
                for (std::size_t k = 0; k < g.x.size(); ++k) {
                    const double tau = (piece + g.x[k]) / subsegments;
                    const Point2 q = a + tau * (b - a);
                    seg += g.w[k] * inner_integral(s, u0, q.x(), q.y(), rule.inner_panels);
                }
            }
            return seg * (b.y() - a.y()) / subsegments;
        };
        const std::size_t n_pieces = uv.pieces.size();
        for (std::size_t k = 0; k < n_pieces; ++k) {
            const std::size_t first = uv.piece_start[k];
            const std::size_t last =
                k + 1 < n_pieces ? uv.piece_start[k + 1] : p.size();  // exclusive
            if (first == last) {
                continue;
            }
            const HalfEdgeId h = uv.pieces[k];
            const PCurveId pid = m.half_edge(h).pcurve;
            if (m.contains(pid)) {
                const PCurve& pc = m.pcurve(pid);
                const double t0 = m.start_parameter(h), t1 = m.end_parameter(h);
                const Vector2 off = p[first] - point(pc, t0);
                const double dt = (t1 - t0) / subsegments;
                for (int piece = 0; piece < subsegments; ++piece) {
                    for (std::size_t i = 0; i < g.x.size(); ++i) {
                        const double t = t0 + (piece + g.x[i]) * dt;
                        const Point2 q = point(pc, t) + off;
                        total += g.w[i] * dt * derivative(pc, t).y() *
                                 inner_integral(s, u0, q.x(), q.y(), rule.inner_panels);
                    }
                }
            } else {
                for (std::size_t i = first; i + 1 < last; ++i) {
                    total += segment(p[i], p[i + 1]);
                }
            }
            // Junction to the next piece (closes pole jumps and round-off gaps).
            total += segment(p[last - 1], p[last % p.size()]);
        }
    }
    return m.face(f).same_sense ? total : -total;
}

// The screening rules of face_area_estimate: an eighth and a quarter of the boundary pieces,
// one and two inner panels.
constexpr AreaRule kScreenCoarse{2, 1};
constexpr AreaRule kScreenFine{4, 2};

}  // namespace

std::optional<double> face_area(const Model& m, FaceId f, const Tolerance& tol) {
    const auto loops = closed_uv_loops(m, f, tol);
    if (!loops) {
        return std::nullopt;
    }
    return face_area(m, f, *loops);
}

double face_area(const Model& m, FaceId f, std::span<const UvLoop> loops) {
    return green_area(m, f, loops, AreaRule{});
}

std::optional<AreaEstimate> face_area_estimate(const Model& m, FaceId f, const Tolerance& tol) {
    const auto loops = closed_uv_loops(m, f, tol);
    if (!loops) {
        return std::nullopt;
    }
    return face_area_estimate(m, f, *loops);
}

AreaEstimate face_area_estimate(const Model& m, FaceId f, std::span<const UvLoop> loops) {
    const double coarse = green_area(m, f, loops, kScreenCoarse);
    const double fine = green_area(m, f, loops, kScreenFine);
    return AreaEstimate{fine, std::abs(fine - coarse)};
}

std::optional<LoopId> geometric_outer_loop(const Model& m, FaceId f, const Tolerance& tol) {
    std::optional<LoopId> best;
    double best_area = 0.0;
    const LoopId first = m.face(f).first_loop;
    for (LoopId l = first; l.valid();) {
        if (m.loop(l).first.valid()) {
            const auto uv = uv_loop(m, l, tol);
            if (!uv || !uv->closed || uv->through_pole) {
                return std::nullopt;
            }
            const double a = std::abs(signed_area(uv->points));
            if (!best || a > best_area) {
                best = l;
                best_area = a;
            }
        }
        l = m.loop(l).next;
        if (l == first) {
            break;
        }
    }
    return best;
}

std::vector<Point3> loop_points(const Model& m, LoopId l, int samples) {
    std::vector<Point3> out;
    const auto hs = loop_cycle(m, l);
    if (!hs) {
        if (m.contains(l) && m.contains(m.loop(l).vertex)) {
            out.push_back(m.vertex(m.loop(l).vertex).point);
        }
        return out;
    }
    for (const HalfEdgeId h : *hs) {
        const Edge& e = m.edge(m.half_edge(h).edge);
        if (!m.contains(e.curve) || e.degenerate) {
            if (m.contains(m.start_vertex(h))) {
                out.push_back(m.vertex(m.start_vertex(h)).point);
            }
            continue;
        }
        const Curve& c = m.curve(e.curve);
        const int n = std::holds_alternative<Line>(c) ? 1 : std::max(samples, 1);
        const double t0 = m.start_parameter(h), t1 = m.end_parameter(h);
        for (int i = 0; i < n; ++i) {
            out.push_back(point(c, t0 + (t1 - t0) * i / n));
        }
    }
    return out;
}

}  // namespace brepscope::topology
