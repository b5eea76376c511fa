#include "brepscope/analysis/measures/bounding_box.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Eigenvalues>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "knot_lines.hpp"
#include "measure_face.hpp"
#include "periods.hpp"
#include "rectangle_domains.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

// Samples per curved edge before the golden-section refinement of each local extreme: many
// more than the extremes of x, y or z an edge piece can have between samples.
constexpr int kBoxSamplesPerEdge = 64;
// Golden-section steps: the bracket shrinks to 0.618^60 ≈ 3e-13 of a sample spacing; the
// extreme value, quadratic in the parameter error, is then exact to round-off.
constexpr int kGoldenSteps = 60;
// Newton steps for an interior critical point of x, y or z on the surface.
constexpr int kNewtonSteps = 30;
// Interior starts per axis direction: the best samples, in case of several local extremes.
constexpr std::size_t kInteriorStarts = 4;
// Samples of a knot cell (fractions of its sides) where a face integrated by its cells is
// sampled for those starts: its centre and its quarters' centres.
constexpr std::pair<double, double> kCellStarts[] = {
    {0.5, 0.5}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};

double golden_max(const Curve& c, int axis, double sign, double lo, double hi) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = lo, b = hi;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = sign * point(c, x1)[axis], f2 = sign * point(c, x2)[axis];
    for (int i = 0; i < kGoldenSteps; ++i) {
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = sign * point(c, x2)[axis];
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = sign * point(c, x1)[axis];
        }
    }
    return 0.5 * (a + b);
}

bool inside(const FaceDomain& d, const Point2& p) {
    bool in = false;
    for (const DomainLoop& l : d.loops) {
        const std::size_t n = l.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point2& a = l.points[i].uv;
            const Point2& b = l.points[(i + 1) % n].uv;
            if ((a.y() > p.y()) != (b.y() > p.y())) {
                const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
                if (p.x() < x) {
                    in = !in;
                }
            }
        }
    }
    return in;
}

// Whether p lies on one of the domain's boundary chords, to the parametric tolerance: a
// point of the face too (a band's extreme on its cut, the seam line its domain is opened
// along, lies on both copies of the cut and inside neither).
bool on_boundary(const FaceDomain& d, const Point2& p, const Tolerance& tol) {
    for (const DomainLoop& l : d.loops) {
        const std::size_t n = l.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point2& a = l.points[i].uv;
            const Vector2 ab = l.points[(i + 1) % n].uv - a;
            const double len2 = ab.squaredNorm();
            const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
            if (tol.same_parameter((a + t * ab - p).norm(), 0.0)) {
                return true;
            }
        }
    }
    return false;
}

// The box of a conic arc o + a cos t x + b sin t y, t in [lo, hi], in closed form: along
// each axis k the coordinate is o_k + A_k cos(t − φ_k), A_k = |(a x_k, b y_k)|, extreme at
// φ_k and φ_k + π; the box holds the ends and the extremes the arc passes.
Box3 conic_arc_box(const Frame& f, double a, double b, double lo, double hi) {
    const auto at = [&](double t) {
        return Point3(f.origin() + a * std::cos(t) * f.x() + b * std::sin(t) * f.y());
    };
    Box3 box;
    box.extend(at(lo));
    box.extend(at(hi));
    constexpr double kPi = std::numbers::pi;
    for (int k = 0; k < 3; ++k) {
        const double phi = std::atan2(b * f.y()[k], a * f.x()[k]);
        for (const double extreme : {phi, phi + kPi}) {
            // The first copy of the extreme at or after lo.
            const double t = extreme + 2.0 * kPi * std::ceil((lo - extreme) / (2.0 * kPi));
            if (t <= hi)
                box.extend(at(t));
        }
    }
    return box;
}

// Box of the piece `range` of curve c.
Box3 curve_piece_box(const Curve& c, const Interval& range) {
    Box3 box;
    if (std::holds_alternative<Line>(c)) {
        box.extend(point(c, range.lo));
        box.extend(point(c, range.hi));
        return box;
    }
    if (const auto* ci = std::get_if<Circle>(&c)) {
        return conic_arc_box(ci->frame(), ci->radius(), ci->radius(), range.lo, range.hi);
    }
    if (const auto* el = std::get_if<Ellipse>(&c)) {
        return conic_arc_box(el->frame(), el->semi_axis_1(), el->semi_axis_2(), range.lo, range.hi);
    }
    std::vector<double> t(kBoxSamplesPerEdge + 1);
    std::vector<Point3> p(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        t[i] = range.lo + range.length() * static_cast<double>(i) / kBoxSamplesPerEdge;
        p[i] = point(c, t[i]);
        box.extend(p[i]);
    }
    // A sample no lower than its neighbours brackets a local maximum, unless all three are
    // alike (a coordinate constant along the piece, as z along a curve in a plane z = c):
    // a plateau's inner samples bracket nothing its ends do not.
    for (int axis = 0; axis < 3; ++axis) {
        for (const double sign : {1.0, -1.0}) {
            for (std::size_t i = 1; i + 1 < t.size(); ++i) {
                const double f = sign * p[i][axis];
                const double before = sign * p[i - 1][axis], after = sign * p[i + 1][axis];
                if (f >= before && f >= after && (f > before || f > after)) {
                    box.extend(point(c, golden_max(c, axis, sign, t[i - 1], t[i + 1])));
                }
            }
        }
    }
    return box;
}

// Box of edge e, moved by `moved` when given.
Box3 moved_edge_box(const Model& m, EdgeId e, const Transform* moved) {
    const Edge& ed = m.edge(e);
    if (ed.degenerate || !m.contains(ed.curve)) {
        Box3 box;
        if (m.contains(ed.start)) {
            box.extend(moved ? Point3(*moved * m.vertex(ed.start).point)
                             : m.vertex(ed.start).point);
        }
        return box;
    }
    if (moved) {
        return curve_piece_box(transformed(m.curve(ed.curve), *moved), ed.range);
    }
    return curve_piece_box(m.curve(ed.curve), ed.range);
}

// Newton's step towards a ridge's crest, where the coordinate (a torus's height along its
// top circle) has a maximum across one direction and is flat along the other, and its Hessian
// is singular: the step across alone, when along the flat direction the coordinate changes by
// less than the linear tolerance over the face's reach in (u, v); nullopt otherwise.
std::optional<Vector2> ridge_step(const Vector2& g, const Eigen::Matrix2d& h, double reach,
                                  const Tolerance& tol) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(h);
    const Vector2 lambda = eig.eigenvalues();  // ascending
    if (!(lambda[0] < 0.0)) {
        return std::nullopt;
    }
    const Vector2 across = eig.eigenvectors().col(0), along = eig.eigenvectors().col(1);
    const double change =
        std::abs(g.dot(along)) * reach + 0.5 * std::abs(lambda[1]) * reach * reach;
    if (!tol.is_zero(change)) {
        return std::nullopt;
    }
    return Vector2(-(g.dot(across) / lambda[0]) * across);
}

}  // namespace

Box3 edge_box(const Model& m, EdgeId e, const Tolerance&) {
    return moved_edge_box(m, e, nullptr);
}

std::optional<Box3> moved_box(const Box3& box, const Transform& motion, const Tolerance& tol) {
    const Eigen::Matrix3d r = motion.linear();
    Box3 out;
    const Vector3 t = motion.translation();
    for (int i = 0; i < 3; ++i) {
        // Row i of the rotation is the world direction whose coordinate becomes moved axis i.
        const Vector3 row = r.row(i).transpose();
        int from = -1;
        for (int j = 0; j < 3 && from < 0; ++j) {
            if (tol.parallel(row, Vector3::Unit(j))) {
                from = j;
            }
        }
        if (from < 0) {
            return std::nullopt;
        }
        if (box.isEmpty()) {
            continue;
        }
        const double sign = row[from] > 0.0 ? 1.0 : -1.0;
        const double lo = sign > 0.0 ? box.min()[from] : -box.max()[from];
        const double hi = sign > 0.0 ? box.max()[from] : -box.min()[from];
        out.min()[i] = lo + t[i];
        out.max()[i] = hi + t[i];
    }
    return out;
}

Box3 detail::face_box_from(const Model& m, FaceId f, const FaceTriangulation& tri,
                           const Tolerance& tol, const Transform* moved) {
    Box3 box;
    for (const EdgeId e : face_edges(m, f)) {
        box.extend(moved_edge_box(m, e, moved));
    }
    for (const LoopId l : face_loops(m, f)) {
        if (!m.loop(l).first.valid() && m.contains(m.loop(l).vertex)) {
            // an apex or pole bound by a point
            const Point3& p = m.vertex(m.loop(l).vertex).point;
            box.extend(moved ? Point3(*moved * p) : p);
        }
    }
    // On a ruled surface (plane, cylinder, cone) a coordinate is linear along each ruling,
    // whose stretch inside the face ends on the boundary: the face's extremes lie on its
    // edges and apexes, and no interior point or critical point can add to their box.
    const Surface& surface = m.face_surface(f);
    if (!tri.ok() || std::holds_alternative<Plane>(surface) ||
        std::holds_alternative<CylindricalSurface>(surface) ||
        std::holds_alternative<ConicalSurface>(surface)) {
        return box;
    }
    // The surface moved: points and derivatives turn with the motion (a rigid one).
    // The triangulation's (u, v) are unwrapped across a closing B-spline's seam: evaluated
    // wrapped back into the domain, not extrapolated past it.
    const detail::FaceSurface s(m.face_surface(f), tol);
    const auto place = [&](const Point3& p) { return moved ? Point3(*moved * p) : p; };
    const auto turn = [&](const Vector3& v) { return moved ? Vector3(moved->linear() * v) : v; };
    std::vector<Point2> starts;
    for (const auto& tr : tri.triangles) {
        starts.push_back((tri.uv[tr[0]] + tri.uv[tr[1]] + tri.uv[tr[2]]) / 3.0);
    }
    for (std::size_t i = 0; i < tri.uv.size(); ++i) {
        if (tri.nodes[i] == kInteriorVertex) {
            starts.push_back(tri.uv[i]);
        }
    }
    if (tri.cells) {
        // Untriangulated, integrated by its knot cells: each cell's centre and its quarters'
        // centres, those inside the face (a domain beside its rectangle can leave a thin
        // cell's centre just outside).
        const KnotLines lines = knot_lines(surface, s.periods(), tol);
        for (const auto& [lo, hi] : knot_cells(lines, tri.cells->lo, tri.cells->hi, tol)) {
            const Vector2 size = hi - lo;
            for (const auto& [fu, fv] : kCellStarts) {
                const Point2 uv(lo.x() + fu * size.x(), lo.y() + fv * size.y());
                if (inside(tri.domain, uv)) {
                    starts.push_back(uv);
                }
            }
        }
    }
    // How far apart in (u, v) the face's points can lie: its loops bound them all.
    Eigen::AlignedBox2d extent;
    for (const DomainLoop& l : tri.domain.loops) {
        for (const BoundaryPoint& p : l.points) {
            extent.extend(p.uv);
        }
    }
    const double reach = extent.isEmpty() ? 0.0 : extent.diagonal().norm();
    std::vector<Point3> at(starts.size());
    for (std::size_t i = 0; i < starts.size(); ++i) {
        at[i] = place(s.point(starts[i]));
        box.extend(at[i]);
    }
    std::vector<std::size_t> order(starts.size());
    for (int axis = 0; axis < 3; ++axis) {
        for (const double sign : {1.0, -1.0}) {
            for (std::size_t i = 0; i < order.size(); ++i) {
                order[i] = i;
            }
            const std::size_t k = std::min(kInteriorStarts, order.size());
            std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k),
                              order.end(), [&](std::size_t a, std::size_t b) {
                                  const double fa = sign * at[a][axis], fb = sign * at[b][axis];
                                  return fa > fb || (!(fb > fa) && a < b);
                              });
            for (std::size_t j = 0; j < k; ++j) {
                Point2 uv = starts[order[j]];
                bool converged = false;
                for (int it = 0; it < kNewtonSteps; ++it) {
                    SurfaceDerivatives d = s.derivatives(uv);
                    d.du = turn(d.du);
                    d.dv = turn(d.dv);
                    d.duu = turn(d.duu);
                    d.duv = turn(d.duv);
                    d.dvv = turn(d.dvv);
                    const Vector2 g(sign * d.du[axis], sign * d.dv[axis]);
                    Eigen::Matrix2d h;
                    h << sign * d.duu[axis], sign * d.duv[axis], sign * d.duv[axis],
                        sign * d.dvv[axis];
                    Vector2 step;
                    if (h.determinant() > 0.0 && h(0, 0) < 0.0) {
                        step = -h.inverse() * g;
                    } else if (const std::optional<Vector2> across = ridge_step(g, h, reach, tol)) {
                        step = *across;
                    } else {
                        break;  // not near a maximum: the samples already bound it
                    }
                    uv += step;
                    if (tol.same_parameter(step.norm(), 0.0)) {
                        converged = true;
                        break;
                    }
                }
                if (converged && (inside(tri.domain, uv) || on_boundary(tri.domain, uv, tol))) {
                    box.extend(place(s.point(uv)));
                }
            }
        }
    }
    return box;
}

namespace {

// Box of one face given edge samples covering its edges.
Box3 face_box_sampled(const Model& m, FaceId f, const ModelSampling& sampling,
                      const Tolerance& tol) {
    return detail::face_box_from(m, f, triangulate_face(m, f, sampling, tol), tol, nullptr);
}

ModelSampling box_sampling(const Model& m, std::span<const FaceId> faces, const Tolerance& tol) {
    MassOptions mo;
    TessellationOptions topt = mo.tessellation;
    topt.chordal_deviation = mo.relative_chordal_deviation * model_size(m);
    std::vector<EdgeId> edges;
    for (const FaceId f : faces) {
        for (const EdgeId e : face_edges(m, f)) {
            edges.push_back(e);
        }
    }
    return sample_edges(m, tol, topt, edges);
}

}  // namespace

Box3 face_box(const Model& m, FaceId f, const Tolerance& tol) {
    const FaceId one[] = {f};
    return face_box_sampled(m, f, box_sampling(m, one, tol), tol);
}

Box3 faces_box(const Model& m, std::span<const FaceId> faces, const Tolerance& tol) {
    const ModelSampling sampling = box_sampling(m, faces, tol);
    Box3 box;
    for (const FaceId f : faces) {
        box.extend(face_box_sampled(m, f, sampling, tol));
    }
    return box;
}

std::vector<Box3> face_boxes(const Model& m, std::span<const FaceId> faces, const Tolerance& tol) {
    const ModelSampling sampling = box_sampling(m, faces, tol);
    std::vector<Box3> out;
    out.reserve(faces.size());
    for (const FaceId f : faces) {
        out.push_back(face_box_sampled(m, f, sampling, tol));
    }
    return out;
}

Box3 shell_box(const Model& m, ShellId shell, const Tolerance& tol) {
    const std::vector<FaceId> faces = shell_faces(m, shell);
    return faces_box(m, faces, tol);
}

Box3 solid_box(const Model& m, SolidId solid, const Tolerance& tol) {
    Box3 box;
    for (const ShellId sh : solid_shells(m, solid)) {
        box.extend(shell_box(m, sh, tol));
    }
    return box;
}

}  // namespace brepscope::analysis::measures
