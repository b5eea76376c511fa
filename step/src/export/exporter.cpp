// Kernel B-Rep → STEP AP214 / AP203 (export).

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "../replace_file.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/part21_writer.hpp"
#include "brepscope/step/string_codec.hpp"

namespace brepscope::step {

std::string_view schema_name(Schema schema) {
    return schema == Schema::ap203 ? "CONFIG_CONTROL_DESIGN" : "AUTOMOTIVE_DESIGN";
}

namespace {

using namespace brepscope::topology;

// Unit factors are compared relatively: a length unit is a named unit when its factor agrees
// to this fraction (the factors written by exporters are exact decimal constants).
constexpr double kUnitFactorRelative = 1e-12;

bool same_factor(double a, double b) {
    return std::abs(a - b) <= kUnitFactorRelative * std::abs(b);
}

std::string real(double v) {
    if (!std::isfinite(v))
        throw std::invalid_argument("STEP export: non-finite number in the model");
    return format_real(v);
}

std::string boolean(bool b) {
    return b ? ".T." : ".F.";
}

std::string ref(std::uint64_t id) {
    return "#" + std::to_string(id);
}

// A Part 21 aggregate `(a,b,...)` of elements written by `format`.
template <class T, class Format>
std::string list_of(const std::vector<T>& v, Format format) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i)
            s += ',';
        s += format(v[i]);
    }
    return s + ")";
}

std::string ref_list(const std::vector<std::uint64_t>& ids) {
    return list_of(ids, [](std::uint64_t id) { return ref(id); });
}

std::string real_list(const std::vector<double>& v) {
    return list_of(v, [](double x) { return real(x); });
}

std::string int_list(const std::vector<int>& v) {
    return list_of(v, [](int x) { return std::to_string(x); });
}

/// An expanded knot vector as STEP's distinct knots and multiplicities. Knots are grouped
/// when they are the same number (not within a tolerance: merging two nearly-equal knots
/// would change the curve); the vector is non-decreasing, so "not greater" is "equal".
void compress_knots(const std::vector<double>& expanded, std::vector<double>& values,
                    std::vector<int>& mults) {
    values.clear();
    mults.clear();
    for (double k : expanded) {
        if (!values.empty() && !(k > values.back())) {
            ++mults.back();
        } else {
            values.push_back(k);
            mults.push_back(1);
        }
    }
}

class Exporter {
  public:
    Exporter(const Model& m, Schema schema, const WriteOptions& o)
        : m_(m), schema_(schema), o_(o) {}

    std::string run();

  private:
    std::uint64_t emit(const std::string& body) {
        const std::uint64_t id = next_++;
        data_ += '#';
        data_ += std::to_string(id);
        data_ += '=';
        data_ += body;
        data_ += ";\n";
        return id;
    }
    static std::string str(std::string_view s) { return encode_part21_string(s); }

    std::uint64_t point(const Point3& p) {
        return emit("CARTESIAN_POINT('',(" + real(p.x()) + "," + real(p.y()) + "," + real(p.z()) +
                    "))");
    }
    std::uint64_t direction(const Vector3& d) {
        return emit("DIRECTION('',(" + real(d.x()) + "," + real(d.y()) + "," + real(d.z()) + "))");
    }
    std::uint64_t vector(const Vector3& v) {
        const double n = v.norm();
        const std::uint64_t d = direction(v / n);
        return emit("VECTOR('',#" + std::to_string(d) + "," + real(n) + ")");
    }
    std::uint64_t placement(const Frame& f) {
        const std::uint64_t o = point(f.origin());
        const std::uint64_t z = direction(f.z());
        const std::uint64_t x = direction(f.x());
        return emit("AXIS2_PLACEMENT_3D(''," + ref(o) + "," + ref(z) + "," + ref(x) + ")");
    }
    std::uint64_t placement(const Transform& t) {
        const Vector3 z = t.linear() * Vector3::UnitZ();
        const Vector3 x = t.linear() * Vector3::UnitX();
        return placement(Frame(t.translation(), z, x));
    }

    std::uint64_t curve(const Curve& c);
    std::uint64_t surface(const Surface& s);
    std::uint64_t bspline_curve(const BSplineCurve& b);
    std::uint64_t bspline_surface(const BSplineSurface& b);

    void units();
    std::uint64_t pcurve_2d(const PCurve& c);
    std::uint64_t edge_geometry(EdgeId e);
    std::uint64_t point2(const Point2& p) {
        return emit("CARTESIAN_POINT('',(" + real(p.x()) + "," + real(p.y()) + "))");
    }
    std::uint64_t direction2(const Vector2& d) {
        return emit("DIRECTION('',(" + real(d.x()) + "," + real(d.y()) + "))");
    }
    std::uint64_t face(FaceId f, bool flip);
    std::uint64_t shell(ShellId s, bool flip);
    std::uint64_t solid(SolidId s);

    const Model& m_;
    Schema schema_;
    const WriteOptions& o_;
    std::string data_;
    std::uint64_t next_ = 1;
    std::uint64_t length_unit_ = 0, context_ = 0, context_2d_ = 0;
    std::vector<std::uint64_t> curve_ids_, surface_ids_, vertex_ids_, edge_ids_;
};

std::uint64_t Exporter::bspline_curve(const BSplineCurve& b) {
    std::vector<std::uint64_t> poles;
    poles.reserve(b.poles().size());
    for (const Point3& p : b.poles())
        poles.push_back(point(p));
    std::vector<double> kv;
    std::vector<int> km;
    compress_knots(b.knots(), kv, km);
    const std::string deg = std::to_string(b.degree());
    const std::string closed = boolean(b.is_periodic());
    if (!b.is_rational())
        return emit("B_SPLINE_CURVE_WITH_KNOTS(''," + deg + "," + ref_list(poles) +
                    ",.UNSPECIFIED.," + closed + ",.F.," + int_list(km) + "," + real_list(kv) +
                    ",.UNSPECIFIED.)");
    return emit("(BOUNDED_CURVE() B_SPLINE_CURVE(" + deg + "," + ref_list(poles) +
                ",.UNSPECIFIED.," + closed + ",.F.) B_SPLINE_CURVE_WITH_KNOTS(" + int_list(km) +
                "," + real_list(kv) +
                ",.UNSPECIFIED.) CURVE() GEOMETRIC_REPRESENTATION_ITEM() "
                "RATIONAL_B_SPLINE_CURVE(" +
                real_list(b.weights()) + ") REPRESENTATION_ITEM(''))");
}

std::uint64_t Exporter::bspline_surface(const BSplineSurface& b) {
    std::string rows = "(", wrows = "(";
    for (int i = 0; i < b.u_count(); ++i) {
        std::vector<std::uint64_t> row;
        std::vector<double> w;
        for (int j = 0; j < b.v_count(); ++j) {
            row.push_back(point(b.pole(i, j)));
            w.push_back(b.weight(i, j));
        }
        if (i) {
            rows += ',';
            wrows += ',';
        }
        rows += ref_list(row);
        wrows += real_list(w);
    }
    rows += ')';
    wrows += ')';
    std::vector<double> ukv, vkv;
    std::vector<int> ukm, vkm;
    compress_knots(b.u_knots(), ukv, ukm);
    compress_knots(b.v_knots(), vkv, vkm);
    const std::string head = std::to_string(b.u_degree()) + "," + std::to_string(b.v_degree()) +
                             "," + rows + ",.UNSPECIFIED.," + boolean(b.is_u_periodic()) + "," +
                             boolean(b.is_v_periodic()) + ",.F.";
    const std::string knots = int_list(ukm) + "," + int_list(vkm) + "," + real_list(ukv) + "," +
                              real_list(vkv) + ",.UNSPECIFIED.";
    if (!b.is_rational())
        return emit("B_SPLINE_SURFACE_WITH_KNOTS(''," + head + "," + knots + ")");
    return emit("(BOUNDED_SURFACE() B_SPLINE_SURFACE(" + head + ") B_SPLINE_SURFACE_WITH_KNOTS(" +
                knots + ") GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_SURFACE(" + wrows +
                ") REPRESENTATION_ITEM('') SURFACE())");
}

std::uint64_t Exporter::curve(const Curve& c) {
    return std::visit(
        [&](const auto& g) -> std::uint64_t {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, Line>) {
                const std::uint64_t p = point(g.origin());
                const std::uint64_t v = vector(g.direction());
                return emit("LINE(''," + ref(p) + "," + ref(v) + ")");
            } else if constexpr (std::is_same_v<G, Circle>) {
                const std::uint64_t a = placement(g.frame());
                return emit("CIRCLE(''," + ref(a) + "," + real(g.radius()) + ")");
            } else if constexpr (std::is_same_v<G, Ellipse>) {
                const std::uint64_t a = placement(g.frame());
                return emit("ELLIPSE(''," + ref(a) + "," + real(g.semi_axis_1()) + "," +
                            real(g.semi_axis_2()) + ")");
            } else if constexpr (std::is_same_v<G, Parabola>) {
                const std::uint64_t a = placement(g.frame());
                return emit("PARABOLA(''," + ref(a) + "," + real(g.focal_distance()) + ")");
            } else if constexpr (std::is_same_v<G, Hyperbola>) {
                const std::uint64_t a = placement(g.frame());
                return emit("HYPERBOLA(''," + ref(a) + "," + real(g.semi_axis()) + "," +
                            real(g.semi_imag_axis()) + ")");
            } else {
                static_assert(std::is_same_v<G, BSplineCurve>);
                return bspline_curve(g);
            }
        },
        c);
}

std::uint64_t Exporter::surface(const Surface& s) {
    return std::visit(
        [&](const auto& g) -> std::uint64_t {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, Plane>) {
                const std::uint64_t a = placement(g.frame());
                return emit("PLANE(''," + ref(a) + ")");
            } else if constexpr (std::is_same_v<G, CylindricalSurface>) {
                const std::uint64_t a = placement(g.frame());
                return emit("CYLINDRICAL_SURFACE(''," + ref(a) + "," + real(g.radius()) + ")");
            } else if constexpr (std::is_same_v<G, ConicalSurface>) {
                const std::uint64_t a = placement(g.frame());
                // The angle unit of the context is the radian.
                return emit("CONICAL_SURFACE(''," + ref(a) + "," + real(g.radius()) + "," +
                            real(g.semi_angle()) + ")");
            } else if constexpr (std::is_same_v<G, SphericalSurface>) {
                const std::uint64_t a = placement(g.frame());
                return emit("SPHERICAL_SURFACE(''," + ref(a) + "," + real(g.radius()) + ")");
            } else if constexpr (std::is_same_v<G, ToroidalSurface>) {
                const std::uint64_t a = placement(g.frame());
                return emit("TOROIDAL_SURFACE(''," + ref(a) + "," + real(g.major_radius()) + "," +
                            real(g.minor_radius()) + ")");
            } else if constexpr (std::is_same_v<G, BSplineSurface>) {
                return bspline_surface(g);
            } else if constexpr (std::is_same_v<G, SurfaceOfRevolution>) {
                const std::uint64_t c = curve(g.swept_curve());
                const std::uint64_t o = point(g.axis().origin);
                const std::uint64_t d = direction(g.axis().direction);
                const std::uint64_t a = emit("AXIS1_PLACEMENT(''," + ref(o) + "," + ref(d) + ")");
                return emit("SURFACE_OF_REVOLUTION(''," + ref(c) + "," + ref(a) + ")");
            } else if constexpr (std::is_same_v<G, SurfaceOfExtrusion>) {
                const std::uint64_t c = curve(g.swept_curve());
                const std::uint64_t v = vector(g.direction());
                return emit("SURFACE_OF_LINEAR_EXTRUSION(''," + ref(c) + "," + ref(v) + ")");
            } else {
                static_assert(std::is_same_v<G, OffsetSurface>);
                const std::uint64_t b = surface(basis(g));
                return emit("OFFSET_SURFACE(''," + ref(b) + "," + real(g.distance()) + ",.F.)");
            }
        },
        s);
}

void Exporter::units() {
    const double f = o_.length_unit_m;
    if (!(f > 0.0) || !std::isfinite(f))
        throw std::invalid_argument("STEP export: the length unit must be positive");
    struct Si {
        double factor;
        const char* prefix;
    };
    static constexpr Si kSi[] = {{1.0, "$"},       {1e-3, ".MILLI."}, {1e-2, ".CENTI."},
                                 {1e-1, ".DECI."}, {1e-6, ".MICRO."}, {1e-9, ".NANO."},
                                 {1e3, ".KILO."}};
    for (const Si& si : kSi) {
        if (same_factor(f, si.factor)) {
            length_unit_ = emit(std::string("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(") + si.prefix +
                                ",.METRE.))");
            break;
        }
    }
    if (length_unit_ == 0) {
        const char* name = same_factor(f, 0.0254)   ? "INCH"
                           : same_factor(f, 0.3048) ? "FOOT"
                                                    : "UNIT";
        const std::uint64_t metre = emit("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.METRE.))");
        const std::uint64_t m =
            emit("LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + real(f) + ")," + ref(metre) + ")");
        const std::uint64_t dim = emit("DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.)");
        length_unit_ = emit(std::string("(CONVERSION_BASED_UNIT('") + name + "'," + ref(m) +
                            ") LENGTH_UNIT() NAMED_UNIT(" + ref(dim) + "))");
    }
    const std::uint64_t angle = emit("(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.))");
    const std::uint64_t solid = emit("(NAMED_UNIT(*) SI_UNIT($,.STERADIAN.) SOLID_ANGLE_UNIT())");
    const std::uint64_t unc =
        emit("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + real(o_.tolerance.linear()) + ")," +
             ref(length_unit_) + ",'distance_accuracy_value','confusion accuracy')");
    context_ = emit("(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((" +
                    ref(unc) + ")) GLOBAL_UNIT_ASSIGNED_CONTEXT((" + ref(length_unit_) + "," +
                    ref(angle) + "," + ref(solid) + ")) REPRESENTATION_CONTEXT('',''))");
}

std::uint64_t Exporter::pcurve_2d(const PCurve& c) {
    // 0 when the p-curve has no same-parameter STEP form (a conic turning clockwise in (u, v),
    // or not a circle or ellipse of orthogonal axes).
    const Tolerance& tol = o_.tolerance;
    return std::visit(
        [&](const auto& g) -> std::uint64_t {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, PLine>) {
                const double n = g.direction.norm();
                if (!(n > 0.0))
                    return 0;
                const std::uint64_t p = point2(g.origin);
                const std::uint64_t d = direction2(g.direction / n);
                const std::uint64_t v = emit("VECTOR(''," + ref(d) + "," + real(n) + ")");
                return emit("LINE(''," + ref(p) + "," + ref(v) + ")");
            } else if constexpr (std::is_same_v<G, PConic>) {
                const double ra = g.a.norm(), rb = g.b.norm();
                if (!(ra > 0.0) || !(rb > 0.0))
                    return 0;
                const Vector2 x = g.a / ra;
                const Vector2 y(-x.y(), x.x());
                // b must be the counter-clockwise perpendicular of a (STEP's 2D placement).
                if (!tol.same_direction(Vector3(g.b.x(), g.b.y(), 0.0), Vector3(y.x(), y.y(), 0.0)))
                    return 0;
                const std::uint64_t p = point2(g.center);
                const std::uint64_t d = direction2(x);
                const std::uint64_t a =
                    emit("AXIS2_PLACEMENT_2D(''," + ref(p) + "," + ref(d) + ")");
                if (tol.same_length(ra, rb))
                    return emit("CIRCLE(''," + ref(a) + "," + real(ra) + ")");
                return emit("ELLIPSE(''," + ref(a) + "," + real(ra) + "," + real(rb) + ")");
            } else {
                const BSplineCurve& b = g.curve();
                std::vector<std::uint64_t> poles;
                for (const Point3& p : b.poles())
                    poles.push_back(point2(Point2(p.x(), p.y())));
                std::vector<double> kv;
                std::vector<int> km;
                compress_knots(b.knots(), kv, km);
                const std::string deg = std::to_string(b.degree());
                const std::string closed = boolean(b.is_periodic());
                if (!b.is_rational())
                    return emit("B_SPLINE_CURVE_WITH_KNOTS(''," + deg + "," + ref_list(poles) +
                                ",.UNSPECIFIED.," + closed + ",.F.," + int_list(km) + "," +
                                real_list(kv) + ",.UNSPECIFIED.)");
                return emit("(BOUNDED_CURVE() B_SPLINE_CURVE(" + deg + "," + ref_list(poles) +
                            ",.UNSPECIFIED.," + closed + ",.F.) B_SPLINE_CURVE_WITH_KNOTS(" +
                            int_list(km) + "," + real_list(kv) +
                            ",.UNSPECIFIED.) CURVE() GEOMETRIC_REPRESENTATION_ITEM() "
                            "RATIONAL_B_SPLINE_CURVE(" +
                            real_list(b.weights()) + ") REPRESENTATION_ITEM(''))");
            }
        },
        c);
}

std::uint64_t Exporter::edge_geometry(EdgeId e) {
    // The 3D curve, or a SURFACE_CURVE / SEAM_CURVE (a seam) carrying the p-curves of the
    // edge's half-edges, in radial order, when it has any.
    const std::uint64_t c3 = curve_ids_[m_.edge(e).curve.index()];
    std::vector<std::uint64_t> pcs;
    for (HalfEdgeId h : edge_half_edges(m_, e)) {
        const HalfEdge& he = m_.half_edge(h);
        if (!he.pcurve.valid())
            continue;
        const std::uint64_t c2 = pcurve_2d(m_.pcurve(he.pcurve));
        if (c2 == 0)
            continue;
        if (context_2d_ == 0)
            context_2d_ = emit(
                "(GEOMETRIC_REPRESENTATION_CONTEXT(2) "
                "PARAMETRIC_REPRESENTATION_CONTEXT() REPRESENTATION_CONTEXT("
                "'2D SPACE',''))");
        const std::uint64_t dr =
            emit("DEFINITIONAL_REPRESENTATION(''," + ref_list({c2}) + "," + ref(context_2d_) + ")");
        const FaceId f = m_.loop(he.loop).face;
        pcs.push_back(emit("PCURVE(''," + ref(surface_ids_[m_.face(f).surface.index()]) + "," +
                           ref(dr) + ")"));
    }
    if (pcs.empty())
        return c3;
    return emit(std::string(is_seam(m_, e) ? "SEAM_CURVE" : "SURFACE_CURVE") + "(''," + ref(c3) +
                "," + ref_list(pcs) + ",.CURVE_3D.)");
}

std::uint64_t Exporter::face(FaceId f, bool flip) {
    // A flipped face (of a void's underlying shell) has the opposite sense and its bounds
    // are read backwards (orientation .F.), so the oriented shell restores the model's.
    const std::string orientation = boolean(!flip);
    std::vector<std::uint64_t> bounds;
    for (LoopId l : face_loops(m_, f)) {
        const Loop& loop = m_.loop(l);
        std::uint64_t lid = 0;
        if (!loop.first.valid()) {
            lid = emit("VERTEX_LOOP(''," + ref(vertex_ids_[loop.vertex.index()]) + ")");
        } else {
            const std::vector<HalfEdgeId> hs = loop_half_edges(m_, l);
            std::vector<std::uint64_t> oes;
            for (HalfEdgeId h : hs) {
                const HalfEdge& he = m_.half_edge(h);
                if (m_.edge(he.edge).degenerate)
                    continue;
                oes.push_back(emit("ORIENTED_EDGE('',*,*," + ref(edge_ids_[he.edge.index()]) + "," +
                                   boolean(he.forward) + ")"));
            }
            if (oes.empty()) {
                const VertexId v = m_.start_vertex(hs.front());
                lid = emit("VERTEX_LOOP(''," + ref(vertex_ids_[v.index()]) + ")");
            } else {
                lid = emit("EDGE_LOOP(''," + ref_list(oes) + ")");
            }
        }
        bounds.push_back(emit(std::string(loop.outer ? "FACE_OUTER_BOUND" : "FACE_BOUND") + "(''," +
                              ref(lid) + "," + orientation + ")"));
    }
    const Face& fa = m_.face(f);
    return emit("ADVANCED_FACE(''," + ref_list(bounds) + "," +
                ref(surface_ids_[fa.surface.index()]) + "," + boolean(fa.same_sense != flip) + ")");
}

std::uint64_t Exporter::shell(ShellId s, bool flip) {
    std::vector<std::uint64_t> faces;
    for (FaceId f : shell_faces(m_, s))
        faces.push_back(face(f, flip));
    return emit(std::string(m_.shell(s).closed ? "CLOSED_SHELL" : "OPEN_SHELL") + "(''," +
                ref_list(faces) + ")");
}

std::uint64_t Exporter::solid(SolidId s) {
    const std::vector<ShellId> shells = solid_shells(m_, s);
    std::uint64_t outer = 0;
    std::vector<std::uint64_t> voids;
    for (ShellId sh : shells) {
        if (m_.shell(sh).is_void) {
            const std::uint64_t inner = shell(sh, true);
            voids.push_back(emit("ORIENTED_CLOSED_SHELL('',*," + ref(inner) + ",.F.)"));
        } else if (outer == 0) {
            outer = shell(sh, false);
        } else {
            // A second non-void shell: STEP solids have one outer shell; keep it as a void
            // would invert it, so it is written as a further (non-inverted) void.
            voids.push_back(emit("ORIENTED_CLOSED_SHELL('',*," + ref(shell(sh, false)) + ",.T.)"));
        }
    }
    if (outer == 0)
        throw std::invalid_argument("STEP export: solid " + std::to_string(s.value()) +
                                    " has no outer shell");
    if (voids.empty())
        return emit("MANIFOLD_SOLID_BREP(''," + ref(outer) + ")");
    return emit("BREP_WITH_VOIDS(''," + ref(outer) + "," + ref_list(voids) + ")");
}

std::string Exporter::run() {
    units();

    // What is written: the faces of alive shells (of alive solids, or free), and the
    // edges, vertices, curves and surfaces they use.
    std::vector<std::uint8_t> use_curve(m_.curve_count(), 0), use_surface(m_.surface_count(), 0);
    std::vector<std::uint8_t> use_vertex(m_.vertex_capacity(), 0), use_edge(m_.edge_capacity(), 0);
    std::vector<ShellId> free_shells;
    for (ShellId sh : m_.shells()) {
        const Shell& s = m_.shell(sh);
        if (s.solid.valid() && !m_.contains(s.solid))
            continue;
        if (!s.solid.valid())
            free_shells.push_back(sh);
        for (FaceId f : shell_faces(m_, sh)) {
            use_surface[m_.face(f).surface.index()] = 1;
            for (LoopId l : face_loops(m_, f)) {
                const Loop& loop = m_.loop(l);
                if (!loop.first.valid()) {
                    use_vertex[loop.vertex.index()] = 1;
                    continue;
                }
                for (HalfEdgeId h : loop_half_edges(m_, l)) {
                    const Edge& e = m_.edge(m_.half_edge(h).edge);
                    use_vertex[e.start.index()] = 1;
                    use_vertex[e.end.index()] = 1;
                    if (e.degenerate)
                        continue;
                    use_edge[m_.half_edge(h).edge.index()] = 1;
                    use_curve[e.curve.index()] = 1;
                }
            }
        }
    }

    curve_ids_.assign(m_.curve_count(), 0);
    for (std::size_t i = 0; i < m_.curve_count(); ++i)
        if (use_curve[i])
            curve_ids_[i] = curve(m_.curve(CurveId::from_index(i)));
    surface_ids_.assign(m_.surface_count(), 0);
    for (std::size_t i = 0; i < m_.surface_count(); ++i)
        if (use_surface[i])
            surface_ids_[i] = surface(m_.surface(SurfaceId::from_index(i)));
    vertex_ids_.assign(m_.vertex_capacity(), 0);
    for (VertexId v : m_.vertices()) {
        if (!use_vertex[v.index()])
            continue;
        const std::uint64_t p = point(m_.vertex(v).point);
        vertex_ids_[v.index()] = emit("VERTEX_POINT(''," + ref(p) + ")");
    }
    edge_ids_.assign(m_.edge_capacity(), 0);
    for (EdgeId e : m_.edges()) {
        if (!use_edge[e.index()])
            continue;
        const Edge& ed = m_.edge(e);
        const std::uint64_t geometry = edge_geometry(e);
        edge_ids_[e.index()] = emit("EDGE_CURVE(''," + ref(vertex_ids_[ed.start.index()]) + "," +
                                    ref(vertex_ids_[ed.end.index()]) + "," + ref(geometry) + "," +
                                    boolean(ed.same_sense) + ")");
    }

    // Solids and their placements: a solid with no instance, or with exactly one at the
    // identity, goes straight into the main representation; when any solid is placed
    // otherwise, every solid is written in its own representation and placed by
    // MAPPED_ITEMs in instance order (solids without an instance at the identity).
    std::vector<std::vector<Transform>> placements(m_.solid_capacity());
    for (InstanceId i : m_.instances()) {
        const Instance& in = m_.instance(i);
        if (m_.contains(in.solid))
            placements[in.solid.index()].push_back(in.placement);
    }
    bool mapped = false;
    const Tolerance exact = o_.tolerance;
    for (SolidId s : m_.solids()) {
        const auto& p = placements[s.index()];
        if (p.size() > 1)
            mapped = true;
        if (p.size() == 1 &&
            !(exact.same_point(Point3(p[0].translation()), Point3(Point3::Zero())) &&
              (p[0].linear() - Eigen::Matrix3d::Identity()).norm() <= exact.angular()))
            mapped = true;
    }
    std::vector<std::uint64_t> solid_ids(m_.solid_capacity(), 0);
    for (SolidId s : m_.solids())
        solid_ids[s.index()] = solid(s);

    const std::string name = str(o_.product_name);
    const std::uint64_t origin = placement(Frame());
    std::vector<std::uint64_t> items;
    if (!mapped) {
        for (SolidId s : m_.solids())
            items.push_back(solid_ids[s.index()]);
    } else {
        std::vector<std::uint64_t> maps(m_.solid_capacity(), 0);
        for (SolidId s : m_.solids()) {
            const std::uint64_t o = placement(Frame());
            const std::uint64_t rep =
                emit("ADVANCED_BREP_SHAPE_REPRESENTATION(''," +
                     ref_list({solid_ids[s.index()], o}) + "," + ref(context_) + ")");
            maps[s.index()] = emit("REPRESENTATION_MAP(" + ref(o) + "," + ref(rep) + ")");
        }
        auto map_item = [&](SolidId s, const Transform& t) {
            const std::uint64_t target = placement(t);
            items.push_back(
                emit("MAPPED_ITEM(''," + ref(maps[s.index()]) + "," + ref(target) + ")"));
        };
        for (InstanceId i : m_.instances()) {
            const Instance& in = m_.instance(i);
            if (m_.contains(in.solid))
                map_item(in.solid, in.placement);
        }
        for (SolidId s : m_.solids())
            if (placements[s.index()].empty())
                map_item(s, Transform::Identity());
    }
    items.push_back(origin);
    const std::uint64_t main_rep = emit("ADVANCED_BREP_SHAPE_REPRESENTATION(" + name + "," +
                                        ref_list(items) + "," + ref(context_) + ")");
    if (!free_shells.empty()) {
        std::vector<std::uint64_t> shells;
        for (ShellId sh : free_shells)
            shells.push_back(shell(sh, false));
        const std::uint64_t sbsm = emit("SHELL_BASED_SURFACE_MODEL(''," + ref_list(shells) + ")");
        const std::uint64_t o = placement(Frame());
        const std::uint64_t rep = emit("MANIFOLD_SURFACE_SHAPE_REPRESENTATION(" + name + "," +
                                       ref_list({sbsm, o}) + "," + ref(context_) + ")");
        emit("SHAPE_REPRESENTATION_RELATIONSHIP('',''," + ref(rep) + "," + ref(main_rep) + ")");
    }

    // Product structure.
    const bool ap203 = schema_ == Schema::ap203;
    const std::string app = ap203 ? "'config_control_design'" : "'automotive_design'";
    const std::uint64_t actx = emit("APPLICATION_CONTEXT(" + app + ")");
    emit("APPLICATION_PROTOCOL_DEFINITION('international standard'," + app + "," +
         (ap203 ? "1994" : "2000") + "," + ref(actx) + ")");
    const std::uint64_t pctx = emit("PRODUCT_CONTEXT(''," + ref(actx) + ",'mechanical')");
    const std::uint64_t product =
        emit("PRODUCT(" + name + "," + name + ",''," + ref_list({pctx}) + ")");
    if (!ap203)
        emit("PRODUCT_RELATED_PRODUCT_CATEGORY('part',$," + ref_list({product}) + ")");
    const std::uint64_t pdf =
        ap203 ? emit("PRODUCT_DEFINITION_FORMATION_WITH_SPECIFIED_SOURCE('',''," + ref(product) +
                     ",.NOT_KNOWN.)")
              : emit("PRODUCT_DEFINITION_FORMATION('',''," + ref(product) + ")");
    const std::uint64_t pdctx =
        emit("PRODUCT_DEFINITION_CONTEXT('part definition'," + ref(actx) + ",'design')");
    const std::uint64_t pd =
        emit("PRODUCT_DEFINITION('design',''," + ref(pdf) + "," + ref(pdctx) + ")");
    const std::uint64_t pds = emit("PRODUCT_DEFINITION_SHAPE('',''," + ref(pd) + ")");
    emit("SHAPE_DEFINITION_REPRESENTATION(" + ref(pds) + "," + ref(main_rep) + ")");

    std::string out =
        "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('brepscope STEP export'),'2;1');\n";
    out += "FILE_NAME(" + str(o_.file_name) + "," + str(o_.time_stamp) +
           ",(''),(''),'brepscope','brepscope','');\n";
    out += ap203 ? "FILE_SCHEMA(('CONFIG_CONTROL_DESIGN'));\n"
                 : "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\n";
    out += "ENDSEC;\nDATA;\n";
    out += data_;
    out += "ENDSEC;\nEND-ISO-10303-21;\n";
    return out;
}

}  // namespace

std::string write_string(const topology::Model& model, Schema schema, const WriteOptions& options) {
    return Exporter(model, schema, options).run();
}

void write(const topology::Model& model, const std::filesystem::path& path, Schema schema,
           const WriteOptions& options) {
    detail::replace_file(path, write_string(model, schema, options));
}

}  // namespace brepscope::step
