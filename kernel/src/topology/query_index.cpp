#include "brepscope/kernel/topology/query_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <thread>
#include <variant>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "box_tree.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::topology {

std::string_view to_string(Containment c) {
    switch (c) {
        case Containment::outside:
            return "outside";
        case Containment::inside:
            return "inside";
        case Containment::on:
            return "on";
        case Containment::unknown:
            return "unknown";
    }
    return "unknown";
}

namespace {

using detail::Aabb;
using detail::BoxTree;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Samples per direction of a face's (u, v) rectangle for its box and, on free-form
// surfaces, for the seeds of ray intersections.
constexpr int kFaceGrid = 17;
constexpr int kEdgeSamples = 33;
// A ray passing this many tolerances from an edge or vertex decides no containment.
constexpr double kBoundaryClearance = 10.0;
// Directions tried in turn for containment rays: points of a Fibonacci sphere, fixed.
constexpr int kRayDirections = 24;

bool is_analytic(const Surface& s) {
    return std::holds_alternative<Plane>(s) || std::holds_alternative<CylindricalSurface>(s) ||
           std::holds_alternative<ConicalSurface>(s) ||
           std::holds_alternative<SphericalSurface>(s) ||
           std::holds_alternative<ToroidalSurface>(s);
}

std::array<Vector3, kRayDirections> ray_directions() {
    std::array<Vector3, kRayDirections> out;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < kRayDirections; ++k) {
        // Offset from the poles and the axes, so that no direction is axis-aligned (the
        // axis directions meet the edges of boxes and of axis-aligned parts head on).
        const double z = 1.0 - (2.0 * k + 1.0) / kRayDirections;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double a = golden * k + 0.3;
        out[static_cast<std::size_t>(k)] =
            Vector3(r * std::cos(a), r * std::sin(a), z).normalized();
    }
    return out;
}

// The real roots of a polynomial (coefficients by ascending power), polished by Newton.
std::vector<double> real_roots(std::vector<double> c) {
    while (!c.empty() && c.back() == 0.0)  // exact zeros: the degree as written
        c.pop_back();
    std::vector<double> out;
    const int n = static_cast<int>(c.size()) - 1;
    if (n <= 0)
        return out;
    if (n == 1) {
        out.push_back(-c[0] / c[1]);
        return out;
    }
    if (n == 2) {
        const double a = c[2], b = c[1], cc = c[0];
        const double disc = b * b - 4 * a * cc;
        if (disc < 0.0) {
            // A tangency rounds either way: keep the double root when it nearly touches.
            if (disc > -1e-12 * b * b)
                out.push_back(-b / (2 * a));
            return out;
        }
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        if (q != 0.0) {
            out.push_back(q / a);
            out.push_back(cc / q);
        } else {
            out.push_back(0.0);
        }
        std::sort(out.begin(), out.end());
        return out;
    }
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i)
        companion(i, i - 1) = 1.0;
    for (int i = 0; i < n; ++i)
        companion(i, n - 1) = -c[static_cast<std::size_t>(i)] / c[static_cast<std::size_t>(n)];
    const Eigen::EigenSolver<Eigen::MatrixXd> es(companion, false);
    const auto eval = [&](double t, double& df) {
        double f = 0.0;
        df = 0.0;
        for (int i = n; i >= 0; --i) {
            df = df * t + f;
            f = f * t + c[static_cast<std::size_t>(i)];
        }
        return f;
    };
    for (int i = 0; i < n; ++i) {
        const std::complex<double> z = es.eigenvalues()[i];
        if (std::abs(z.imag()) > 1e-6 * std::max(1.0, std::abs(z)))
            continue;
        double t = z.real();
        for (int it = 0; it < 8; ++it) {
            double df = 0.0;
            const double f = eval(t, df);
            if (df == 0.0)
                break;
            const double step = f / df;
            t -= step;
            if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(t)))
                break;
        }
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The ray o + t d against an analytic surface's implicit equation in its frame.
std::vector<double> analytic_ray_roots(const Surface& s, const Point3& o, const Vector3& d) {
    return std::visit(
        [&](const auto& surf) -> std::vector<double> {
            using S = std::decay_t<decltype(surf)>;
            if constexpr (std::is_same_v<S, Plane> || std::is_same_v<S, CylindricalSurface> ||
                          std::is_same_v<S, ConicalSurface> ||
                          std::is_same_v<S, SphericalSurface> ||
                          std::is_same_v<S, ToroidalSurface>) {
                const Frame& f = surf.frame();
                const Vector3 lo = f.to_local(o);
                const Vector3 ld(d.dot(f.x()), d.dot(f.y()), d.dot(f.z()));
                if constexpr (std::is_same_v<S, Plane>) {
                    return real_roots({lo.z(), ld.z()});
                } else if constexpr (std::is_same_v<S, CylindricalSurface>) {
                    const double r = surf.radius();
                    return real_roots({lo.x() * lo.x() + lo.y() * lo.y() - r * r,
                                       2 * (lo.x() * ld.x() + lo.y() * ld.y()),
                                       ld.x() * ld.x() + ld.y() * ld.y()});
                } else if constexpr (std::is_same_v<S, ConicalSurface>) {
                    // x² + y² = (r + z tan α)²; roots on the other nappe are kept (their
                    // points are still on the surface as parametrised with v unbounded).
                    const double r = surf.radius(), k = std::tan(surf.semi_angle());
                    const double a0 = r + lo.z() * k, a1 = ld.z() * k;
                    return real_roots({lo.x() * lo.x() + lo.y() * lo.y() - a0 * a0,
                                       2 * (lo.x() * ld.x() + lo.y() * ld.y()) - 2 * a0 * a1,
                                       ld.x() * ld.x() + ld.y() * ld.y() - a1 * a1});
                } else if constexpr (std::is_same_v<S, SphericalSurface>) {
                    const double r = surf.radius();
                    return real_roots({lo.squaredNorm() - r * r, 2 * lo.dot(ld), ld.squaredNorm()});
                } else {
                    // (|x|² + R² − r²)² = 4 R² (x² + y²)
                    const double big = surf.major_radius(), small = surf.minor_radius();
                    const double A = ld.squaredNorm(), B = 2 * lo.dot(ld),
                                 C = lo.squaredNorm() + big * big - small * small;
                    const double D = ld.x() * ld.x() + ld.y() * ld.y(),
                                 E = 2 * (lo.x() * ld.x() + lo.y() * ld.y()),
                                 F = lo.x() * lo.x() + lo.y() * lo.y();
                    const double k = 4 * big * big;
                    return real_roots({C * C - k * F, 2 * B * C - k * E, B * B + 2 * A * C - k * D,
                                       2 * A * B, A * A});
                }
            } else {
                return {};
            }
        },
        s);
}

}  // namespace

// ---------------------------------------------------------------------------------------

struct QueryIndex::Impl {
    const Model* model = nullptr;
    Tolerance tol;

    struct FaceData {
        FaceId face;
        SolidId solid;
        std::vector<HalfEdgeId> half_edges;  // every loop's, in loop order
        std::vector<VertexId> vertex_loops;  // point boundaries
        SurfaceDomain rect;                  // (u, v) rectangle holding the face
        // kFaceGrid² samples of `rect` (u fastest): box, and seeds on free-form surfaces.
        std::vector<Point3> grid;
        bool analytic = true;
        double sign = 1.0;  // face normal = sign · surface normal
        // The surface's period in u and v, or its domain's length where it closes on itself
        // without being periodic (a B-spline band); 0 otherwise.
        double period_u = 0.0, period_v = 0.0;
        // The loops' (u, v) polygons when every loop closes in (u, v) (no pole, no closing
        // line crossed): then a point farther than `parity_clearance` from the boundary in
        // 3D lies in the face when it lies inside an odd number of them (which needs no
        // orientation), and only nearer the boundary is the side test used.
        std::vector<std::vector<Point2>> polygons;
        Point2 polygon_origin = Point2::Zero();  // a query's (u, v) is moved by periods above it
        // Per polygon, the half-edge each point was sampled from (for the gap measurement).
        std::vector<std::vector<HalfEdgeId>> polygon_edges;
        double parity_clearance = kInf;
    };
    struct EdgeData {
        EdgeId edge;
        std::vector<SolidId> solids;
        FaceId face;  // the first face using it
    };
    std::vector<FaceData> faces;
    std::vector<EdgeData> edges;
    std::vector<std::uint32_t> face_slot;  // FaceId index -> faces index + 1 (0: none)
    BoxTree tree;                          // items: faces [0, F), edges [F, F + E)
    // Per solid, a hierarchy over its own faces and edges (`items`: their ids in `tree`'s
    // numbering), so that a query on one solid of an assembly walks that solid only.
    struct SolidTree {
        BoxTree tree;
        std::vector<std::uint32_t> items;
    };
    std::vector<SolidTree> solid_trees;  // by solid index
    const SolidTree* solid_tree(SolidId s) const {
        if (!s.valid() || s.index() >= solid_trees.size() || solid_trees[s.index()].items.empty())
            return nullptr;
        return &solid_trees[s.index()];
    }
    std::array<Vector3, kRayDirections> directions = ray_directions();

    const Surface& surface(const FaceData& f) const { return model->face_surface(f.face); }

    // ---- boundary ---------------------------------------------------------------------

    struct BoundaryPoint {
        double distance = kInf;
        Point3 point = Point3::Zero();
        HalfEdgeId half_edge;  // the edge's use in this face (invalid for a vertex loop)
        double t = 0.0;
        VertexId vertex;  // set when the point is an end of the edge (or a vertex loop)
    };

    BoundaryPoint nearest_boundary(const FaceData& f, const Point3& q) const {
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
                    (m.vertex(e.same_sense ? e.start : e.end).point - cp.point).norm() <=
                        tol.linear())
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
    Vector3 loop_tangent(HalfEdgeId h, double t) const {
        const Model& m = *model;
        const HalfEdge& he = m.half_edge(h);
        const Edge& e = m.edge(he.edge);
        if (e.degenerate || !e.curve.valid())
            return Vector3::Zero();
        const Vector3 d1 = derivatives(m.curve(e.curve), t).d1;
        return e.same_sense == he.forward ? d1 : Vector3(-d1);
    }

    // The face's outward normal at a point of its surface (its (u, v) when known).
    std::optional<Vector3> face_normal(const FaceData& f, const Point3& at,
                                       std::optional<std::pair<double, double>> uv) const {
        const Surface& s = surface(f);
        if (!uv)
            uv = surface_uv(f, at);
        const auto n = unit_normal(s, uv->first, uv->second, tol);
        if (!n)
            return std::nullopt;
        return Vector3(f.sign * *n);
    }

    std::pair<double, double> surface_uv(const FaceData& f, const Point3& p) const {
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
        const SurfaceProjection sp =
            project_near(s, p, u0, v0, tol, kBoundaryClearance * tol.linear());
        return {sp.u, sp.v};
    }

    std::pair<double, double> grid_uv(const FaceData& f, std::size_t k) const {
        const auto i = static_cast<int>(k % kFaceGrid), j = static_cast<int>(k / kFaceGrid);
        return {f.rect.u.lo + f.rect.u.length() * i / (kFaceGrid - 1),
                f.rect.v.lo + f.rect.v.length() * j / (kFaceGrid - 1)};
    }

    // Whether (u, v), moved by whole periods, lies in the face's (u, v) rectangle.
    bool in_rect(const FaceData& f, double u, double v) const {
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

    enum class Side { inside, outside, on };
    struct InFace {
        Side side = Side::outside;
        BoundaryPoint boundary;
    };

    // Whether q, a point of f's surface, lies in f: the side of the boundary at the
    // boundary point nearest to q (docs/queries.md).
    // Even-odd rule on the face's (u, v) polygons, (u, v) moved by whole periods into the
    // face's rectangle.
    bool inside_polygons(const FaceData& f, double u, double v) const {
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

    InFace in_face(const FaceData& f, const Point3& q, std::optional<std::pair<double, double>> uv,
                   bool side_only = false) const {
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

    // A band's two loops, each running once round the face's closed direction, bound it on
    // either side: the point midway between them across the band is inside whichever way
    // the loops run. When the side test calls it outside, the loops run clockwise about the
    // face normal: the material is on the other side of the face than its sense says (how
    // the measures read such a face too, its loops orienting its domain), and the face's
    // normal is turned round for the side tests and the crossings' signs.
    void orient_band(FaceData& f, const std::vector<std::vector<Point2>>& open) const {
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

    // ---- closest point ------------------------------------------------------------------

    ClosestPoint boundary_closest(const FaceData& f, const BoundaryPoint& b) const {
        ClosestPoint cp;
        cp.distance = b.distance;
        cp.point = b.point;
        cp.face = f.face;
        if (b.vertex.valid()) {
            cp.entity = ref(b.vertex);
        } else {
            cp.entity = ref(model->half_edge(b.half_edge).edge);
            cp.u = b.t;
        }
        cp.step_id = model->source_id(cp.entity);
        return cp;
    }

    // The closest point of the face's interior (not of its boundary), when it has one that
    // is a local minimum of the distance.
    std::optional<ClosestPoint> interior_closest(const FaceData& f, const Point3& p,
                                                 const BoundaryPoint* from) const {
        const Surface& s = surface(f);
        std::optional<ClosestPoint> best;
        const auto consider = [&](const SurfaceProjection& sp) {
            if (best && sp.distance >= best->distance)
                return;
            // A foot within the tolerance of the boundary is a point of the face too (the
            // file's edges stray from their surfaces by up to that much).
            const InFace in = in_face(f, sp.point, std::pair{sp.u, sp.v});
            if (in.side == Side::outside)
                return;
            ClosestPoint cp;
            cp.distance = sp.distance;
            cp.point = sp.point;
            cp.entity = ref(f.face);
            cp.step_id = model->source_id(cp.entity);
            cp.face = f.face;
            cp.u = sp.u;
            cp.v = sp.v;
            best = cp;
        };
        consider(project(s, p, tol));
        if (!f.analytic && from != nullptr && from->distance < kInf) {
            // Another local minimum inside the face, downhill from the boundary's closest.
            const auto [u0, v0] = surface_uv(f, from->point);
            consider(project_near(s, p, u0, v0, tol, kInf));
        }
        return best;
    }

    std::optional<ClosestPoint> face_closest(const FaceData& f, const Point3& p) const {
        const BoundaryPoint b = nearest_boundary(f, p);
        std::optional<ClosestPoint> best;
        if (b.distance < kInf)
            best = boundary_closest(f, b);
        if (auto in = interior_closest(f, p, &b); in && (!best || in->distance < best->distance))
            best = in;
        return best;
    }

    std::optional<ClosestPoint> edge_closest(const EdgeData& ed, const Point3& p) const {
        const Model& m = *model;
        const Edge& e = m.edge(ed.edge);
        ClosestPoint cp;
        cp.face = ed.face;
        if (e.degenerate || !e.curve.valid()) {
            cp.point = m.vertex(e.start).point;
            cp.distance = (cp.point - p).norm();
            cp.entity = ref(e.start);
        } else {
            const CurveProjection pr = project(m.curve(e.curve), p, tol, e.range);
            cp.point = pr.point;
            cp.distance = pr.distance;
            const VertexId lo = e.same_sense ? e.start : e.end, hi = e.same_sense ? e.end : e.start;
            if (tol.same_parameter(pr.parameter, e.range.lo) ||
                (m.vertex(lo).point - pr.point).norm() <= tol.linear()) {
                cp.entity = ref(lo);
            } else if (tol.same_parameter(pr.parameter, e.range.hi) ||
                       (m.vertex(hi).point - pr.point).norm() <= tol.linear()) {
                cp.entity = ref(hi);
            } else {
                cp.entity = ref(ed.edge);
                cp.u = pr.parameter;
            }
        }
        cp.step_id = m.source_id(cp.entity);
        return cp;
    }

    template <class Keep>
    std::optional<ClosestPoint> closest(const Point3& p, Keep&& keep, SolidId only = {}) const {
        std::optional<ClosestPoint> best;
        const auto better = [&](const ClosestPoint& c) {
            // Ties (a point equidistant from two entities) go to the lower-dimensional
            // entity and then to the lower id, so that answers are reproducible.
            if (!best || c.distance < best->distance - tol.linear() * 1e-3)
                return true;
            if (c.distance > best->distance + tol.linear() * 1e-3)
                return false;
            const auto rank = [](EntityKind k) {
                return k == EntityKind::vertex ? 0 : k == EntityKind::edge ? 1 : 2;
            };
            return std::pair(rank(c.entity.kind), c.entity.index) <
                   std::pair(rank(best->entity.kind), best->entity.index);
        };
        const auto nf = static_cast<std::uint32_t>(faces.size());
        const SolidTree* st = solid_tree(only);
        (st ? st->tree : tree).nearest(p, [&](std::uint32_t local, double) {
            const std::uint32_t item = st ? st->items[local] : local;
            std::optional<ClosestPoint> c;
            if (item < nf) {
                const FaceData& f = faces[item];
                if (!keep(f.solid))
                    return kInf;
                if (f.analytic) {
                    c = interior_closest(f, p, nullptr);  // one local minimum: project's
                } else {
                    const BoundaryPoint b = nearest_boundary(f, p);
                    c = interior_closest(f, p, &b);
                }
            } else {
                const EdgeData& ed = edges[item - nf];
                if (std::none_of(ed.solids.begin(), ed.solids.end(), keep))
                    return kInf;
                c = edge_closest(ed, p);
            }
            if (!c)
                return kInf;
            if (better(*c))
                best = c;
            return c->distance * c->distance;
        });
        return best;
    }

    // ---- rays ---------------------------------------------------------------------------

    struct FaceHit {
        double t;
        Point3 point;
        double u, v;
        Vector3 normal;  // zero when undefined (a pole)
        InFace in;
        std::uint32_t face;  // faces index
    };

    // Every crossing of the ray with face f's surface that lies in f (or on its boundary).
    void face_hits(std::uint32_t fi, const Point3& o, const Vector3& d,
                   std::vector<FaceHit>& out) const {
        const FaceData& f = faces[fi];
        const Surface& s = surface(f);
        std::vector<std::array<double, 3>> found;  // (t, u, v)
        if (f.analytic) {
            for (const double t : analytic_ray_roots(s, o, d)) {
                if (!(t > 0.0))
                    continue;
                const SurfaceProjection sp = project(s, o + t * d, tol);
                found.push_back({t, sp.u, sp.v});
            }
        } else {
            free_form_hits(f, o, d, found);
        }
        for (const auto& [t, u, v] : found) {
            const Point3 q = o + t * d;
            FaceHit h{t, q, u, v, Vector3::Zero(), in_face(f, q, std::pair{u, v}), fi};
            if (h.in.side == Side::outside)
                continue;
            if (const auto n = unit_normal(s, u, v, tol))
                h.normal = f.sign * *n;
            out.push_back(h);
        }
    }

    // Newton on S(u, v) = o + t d from the crossings of the ray with the face's sample
    // grid's triangles (widened by a quarter, so that crossings between samples are seeded).
    void free_form_hits(const FaceData& f, const Point3& o, const Vector3& d,
                        std::vector<std::array<double, 3>>& found) const {
        const Surface& s = surface(f);
        const SurfaceDomain natural = domain(s);
        const auto at = [&](int i, int j) -> const Point3& {
            return f.grid[static_cast<std::size_t>(j * kFaceGrid + i)];
        };
        const double du = f.rect.u.length() / (kFaceGrid - 1),
                     dv = f.rect.v.length() / (kFaceGrid - 1);
        const double dn = d.norm();
        for (int j = 0; j + 1 < kFaceGrid; ++j) {
            for (int i = 0; i + 1 < kFaceGrid; ++i) {
                const Point3 &p00 = at(i, j), &p10 = at(i + 1, j), &p01 = at(i, j + 1),
                             &p11 = at(i + 1, j + 1);
                for (int tri = 0; tri < 2; ++tri) {
                    const Point3& a = tri == 0 ? p00 : p11;
                    const Point3& b = tri == 0 ? p10 : p01;
                    const Point3& c = tri == 0 ? p01 : p10;
                    const Vector3 e1 = b - a, e2 = c - a;
                    const Vector3 pv = d.cross(e2);
                    const double det = e1.dot(pv);
                    if (std::abs(det) < 1e-300)
                        continue;
                    const Vector3 tv = o - a;
                    const double bu = tv.dot(pv) / det;
                    const Vector3 qv = tv.cross(e1);
                    const double bv = d.dot(qv) / det;
                    if (bu < -0.25 || bv < -0.25 || bu + bv > 1.25)
                        continue;
                    double t = e2.dot(qv) / det;
                    double u = f.rect.u.lo + du * (tri == 0 ? i + bu : i + 1 - bu);
                    double v = f.rect.v.lo + dv * (tri == 0 ? j + bv : j + 1 - bv);
                    bool ok = false;
                    for (int it = 0; it < 30; ++it) {
                        const SurfaceDerivatives sd = first_derivatives(s, u, v);
                        const Vector3 r = sd.point - (o + t * d);
                        if (r.norm() <= 1e-3 * tol.linear()) {
                            ok = true;
                            break;
                        }
                        Eigen::Matrix3d jm;
                        jm.col(0) = sd.du;
                        jm.col(1) = sd.dv;
                        jm.col(2) = -d;
                        const Eigen::FullPivLU<Eigen::Matrix3d> lu(jm);
                        if (!lu.isInvertible())
                            break;
                        const Vector3 step = lu.solve(-r);
                        u += step.x();
                        v += step.y();
                        t += step.z();
                        if (natural.u.is_bounded() && !is_u_periodic(s))
                            u = std::clamp(u, natural.u.lo, natural.u.hi);
                        if (natural.v.is_bounded() && !is_v_periodic(s))
                            v = std::clamp(v, natural.v.lo, natural.v.hi);
                    }
                    if (!ok || !(t > 0.0))
                        continue;
                    const bool seen = std::any_of(found.begin(), found.end(), [&](const auto& x) {
                        return std::abs(x[0] - t) * dn <= tol.linear();
                    });
                    if (!seen)
                        found.push_back({t, u, v});
                }
            }
        }
    }

    template <class Keep>
    std::vector<FaceHit> all_hits(const Point3& o, const Vector3& d, Keep&& keep,
                                  SolidId only = {}) const {
        std::vector<FaceHit> hits;
        const auto nf = static_cast<std::uint32_t>(faces.size());
        const SolidTree* st = solid_tree(only);
        (st ? st->tree : tree).along_ray(o, d, kInf, [&](std::uint32_t local) {
            const std::uint32_t item = st ? st->items[local] : local;
            if (item < nf && keep(faces[item].solid))
                face_hits(item, o, d, hits);
        });
        std::sort(hits.begin(), hits.end(), [](const FaceHit& a, const FaceHit& b) {
            return a.t < b.t || (a.t == b.t && a.face < b.face);
        });
        return hits;
    }

    // Where the (u, v) polygons decide, and which way round the side test reads the face:
    // the polygons' chords stray from the boundary by at most the largest 3D gap between a
    // segment's midpoint and the boundary, so beyond twice that (and ten tolerances) the
    // even-odd rule is exact. The side test is checked against it on the face's sample grid;
    // when most samples disagree, the loops run clockwise about the face normal and, as for
    // a band, the normal is turned round.
    void orient_by_parity(FaceData& f) const {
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
    void align_polygons(FaceData& f) const {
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
    double add_edge_samples(EdgeId edge, Aabb& box) const {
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

    void build();
    template <class Keep>
    std::vector<RayHit> ray_cast(const Point3& origin, const Vector3& direction, bool all,
                                 Keep&& keep, SolidId only = {}) const;
};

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
        f.analytic = is_analytic(s);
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

QueryIndex::QueryIndex(const Model& model, const Tolerance& tol) : impl_(std::make_unique<Impl>()) {
    impl_->model = &model;
    impl_->tol = tol;
    impl_->build();
}
QueryIndex::~QueryIndex() = default;
QueryIndex::QueryIndex(QueryIndex&&) noexcept = default;
QueryIndex& QueryIndex::operator=(QueryIndex&&) noexcept = default;

const Model& QueryIndex::model() const {
    return *impl_->model;
}
const Tolerance& QueryIndex::tolerance() const {
    return impl_->tol;
}

QueryIndex::Stats QueryIndex::stats() const {
    return {impl_->faces.size(), impl_->edges.size(), impl_->tree.nodes(), impl_->tree.depth()};
}

std::optional<ClosestPoint> QueryIndex::closest(const Point3& p) const {
    return impl_->closest(p, [](SolidId) { return true; });
}

std::optional<ClosestPoint> QueryIndex::closest(SolidId solid, const Point3& p) const {
    return impl_->closest(
        p, [&](SolidId s) { return s == solid; }, solid);
}

std::optional<ClosestPoint> QueryIndex::closest(FaceId face, const Point3& p) const {
    if (face.index() >= impl_->face_slot.size() || impl_->face_slot[face.index()] == 0)
        return std::nullopt;
    return impl_->face_closest(impl_->faces[impl_->face_slot[face.index()] - 1], p);
}

Classification QueryIndex::classify(SolidId solid, const Point3& p) const {
    const Impl& im = *impl_;
    Classification out;
    const auto keep = [&](SolidId s) { return s == solid; };
    const auto cp = im.closest(p, keep, solid);
    if (!cp) {
        out.reason = "the solid has no faces";
        return out;
    }
    if (cp->distance <= im.tol.linear()) {
        out.containment = Containment::on;
        out.on = cp;
        return out;
    }
    const double clearance = kBoundaryClearance * im.tol.linear();
    int grazing = 0, near_edges = 0, odd = 0, votes_in = 0, votes_out = 0;
    for (const Vector3& d : im.directions) {
        ++out.rays;
        const auto hits = im.all_hits(p, d, keep, solid);
        int sum = 0;
        bool decided = true;
        for (const auto& h : hits) {
            if (h.in.boundary.distance <= clearance) {
                ++near_edges;
                decided = false;
                break;
            }
            const double c = h.normal.dot(d);
            if (std::abs(c) < kGrazingCosine) {
                ++grazing;
                decided = false;
                break;
            }
            sum += c > 0.0 ? 1 : -1;
        }
        if (!decided)
            continue;
        if (sum == 0 || sum == 1) {
            // Three rays that decide, by majority: a crossing missed or made up on one face
            // (a free-form face's seed, a face written against its loops) sways one ray.
            (sum == 1 ? votes_in : votes_out) += 1;
            if (votes_in == 2 || votes_out == 2) {
                out.containment = votes_in == 2 ? Containment::inside : Containment::outside;
                return out;
            }
            continue;
        }
        ++odd;
    }
    if (votes_in + votes_out > 0) {  // one decided and no second agreed with it or not
        out.containment = votes_in > votes_out ? Containment::inside : Containment::outside;
        return out;
    }
    out.reason = std::to_string(out.rays) + " rays decided nothing: " + std::to_string(near_edges) +
                 " passed an edge or vertex, " + std::to_string(grazing) + " grazed a face, " +
                 std::to_string(odd) +
                 " crossed the boundary an inconsistent number of times (a shell that is not "
                 "closed or not oriented)";
    return out;
}

std::vector<RayHit> QueryIndex::ray_cast(const Point3& origin, const Vector3& direction,
                                         bool all) const {
    return impl_->ray_cast(origin, direction, all, [](SolidId) { return true; });
}

std::vector<RayHit> QueryIndex::ray_cast(SolidId solid, const Point3& origin,
                                         const Vector3& direction, bool all) const {
    return impl_->ray_cast(
        origin, direction, all, [&](SolidId s) { return s == solid; }, solid);
}

template <class Keep>
std::vector<RayHit> QueryIndex::Impl::ray_cast(const Point3& origin, const Vector3& direction,
                                               bool all, Keep&& keep, SolidId only) const {
    const Impl& im = *this;
    std::vector<RayHit> out;
    if (!(direction.squaredNorm() > 0.0) || !direction.allFinite() || !origin.allFinite())
        return out;
    const auto hits = im.all_hits(origin, direction, keep, only);
    const double dn = direction.norm();
    for (std::size_t i = 0; i < hits.size();) {
        // Crossings one tolerance apart are one hit (an edge two faces share, a tangency).
        std::size_t j = i + 1;
        while (j < hits.size() && (hits[j].t - hits[i].t) * dn <= im.tol.linear())
            ++j;
        const FaceHit* boundary = nullptr;
        for (std::size_t k = i; k < j; ++k)
            if (hits[k].in.side == Side::on && (!boundary || hits[k].face < boundary->face))
                boundary = &hits[k];
        const FaceHit& first = *std::min_element(
            hits.begin() + static_cast<std::ptrdiff_t>(i),
            hits.begin() + static_cast<std::ptrdiff_t>(j), [&](const auto& a, const auto& b) {
                return im.faces[a.face].face.index() < im.faces[b.face].face.index();
            });
        RayHit h;
        h.t = first.t;
        h.point = first.point;
        h.normal = first.normal;
        h.face = im.faces[first.face].face;
        h.u = first.u;
        h.v = first.v;
        h.entity = ref(h.face);
        if (boundary != nullptr) {
            const ClosestPoint b =
                im.boundary_closest(im.faces[boundary->face], boundary->in.boundary);
            h.entity = b.entity;
        }
        h.step_id = im.model->source_id(h.entity);
        out.push_back(h);
        if (!all)
            break;
        i = j;
    }
    return out;
}

namespace {

template <class Out, class F>
std::vector<Out> in_parallel(std::size_t n, unsigned threads, F&& one) {
    std::vector<Out> out(n);
    unsigned t = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    t = static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(n, 1)));
    if (t <= 1) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = one(i);
        return out;
    }
    std::vector<std::thread> pool;
    for (unsigned k = 0; k < t; ++k)
        pool.emplace_back([&, k] {
            for (std::size_t i = k; i < n; i += t)  // interleaved: costs vary along a scan
                out[i] = one(i);
        });
    for (std::thread& th : pool)
        th.join();
    return out;
}

}  // namespace

std::vector<Classification> QueryIndex::classify(SolidId solid, std::span<const Point3> points,
                                                 unsigned threads) const {
    return in_parallel<Classification>(points.size(), threads,
                                       [&](std::size_t i) { return classify(solid, points[i]); });
}

std::vector<std::optional<ClosestPoint>> QueryIndex::closest(std::span<const Point3> points,
                                                             unsigned threads) const {
    return in_parallel<std::optional<ClosestPoint>>(
        points.size(), threads, [&](std::size_t i) { return closest(points[i]); });
}

std::vector<std::vector<RayHit>> QueryIndex::ray_cast(std::span<const Ray> rays, bool all,
                                                      unsigned threads) const {
    return in_parallel<std::vector<RayHit>>(rays.size(), threads, [&](std::size_t i) {
        return ray_cast(rays[i].origin, rays[i].direction, all);
    });
}

}  // namespace brepscope::topology
