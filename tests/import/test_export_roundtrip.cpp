// STEP export: kernel model → write → import gives the same topology and geometry, for the
// builders' primitives, for a model holding every curve and surface kind, for assemblies,
// and for every corpus file (read → write → read); output is byte-deterministic.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "brepscope/kernel/same_geometry.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "support/corpus.hpp"

using namespace brepscope;
using namespace brepscope::step;
using namespace brepscope::topology;

namespace {

const Tolerance kTol;  // the default 1e-6 linear: what the exporter writes as uncertainty

ImportResult reimport(const Model& m, Schema schema = Schema::ap214, const WriteOptions& o = {}) {
    const std::string bytes = write_string(m, schema, o);
    ImportResult r = import_part21(bytes, "roundtrip.stp");
    for (const auto& d : r.diagnostics)
        UNSCOPED_INFO(to_string(d));
    return r;
}

// Every non-degenerate edge of face `fa` in `a` has an edge in face `fb` of `b` on the same
// curve, between the same points, through the same midpoint (same range and sense).
void check_face_edges(const Model& a, FaceId fa, const Model& b, FaceId fb) {
    const auto eb = face_edges(b, fb);
    for (EdgeId e : face_edges(a, fa)) {
        const Edge& x = a.edge(e);
        if (x.degenerate)
            continue;
        const Curve& cx = a.curve(x.curve);
        const Point3 mid = point(cx, 0.5 * (x.range.lo + x.range.hi));
        bool found = false;
        for (EdgeId f : eb) {
            const Edge& y = b.edge(f);
            if (y.degenerate || !same_curve(cx, b.curve(y.curve), kTol))
                continue;
            const Curve& cy = b.curve(y.curve);
            const bool ends = kTol.same_point(a.vertex(x.start).point, b.vertex(y.start).point) &&
                              kTol.same_point(a.vertex(x.end).point, b.vertex(y.end).point);
            const bool sense = x.same_sense == y.same_sense;
            const bool through = kTol.same_point(mid, point(cy, 0.5 * (y.range.lo + y.range.hi)));
            const bool length = kTol.same_parameter(x.range.length(), y.range.length());
            if (ends && sense && through && length && is_seam(a, e) == is_seam(b, f))
                found = true;
        }
        INFO("edge " << e.value() << " (" << kind_name(cx) << ") of face " << fa.value());
        CHECK(found);
    }
}

// Faces in shell order correspond one to one.
void check_shell(const Model& a, ShellId sa, const Model& b, ShellId sb) {
    const auto fa = shell_faces(a, sa);
    const auto fb = shell_faces(b, sb);
    REQUIRE(fa.size() == fb.size());
    CHECK(a.shell(sa).closed == b.shell(sb).closed);
    for (std::size_t i = 0; i < fa.size(); ++i) {
        INFO("face " << i << " (" << kind_name(a.face_surface(fa[i])) << ")");
        CHECK(same_surface(a.face_surface(fa[i]), b.face_surface(fb[i]), kTol));
        CHECK(a.face(fa[i]).same_sense == b.face(fb[i]).same_sense);
        CHECK(face_loops(a, fa[i]).size() == face_loops(b, fb[i]).size());
        check_face_edges(a, fa[i], b, fb[i]);
    }
}

// The half-edges' p-curves come back (read with attach_pcurves) on the same half-edges,
// loop by loop (degenerate half-edges are not written), through the same (u, v) points.
void check_pcurves_roundtrip(const Model& m, SolidId s) {
    const std::string bytes = write_string(m, Schema::ap214);
    ImportOptions io;
    io.attach_pcurves = true;
    const ImportResult r = import_part21(bytes, "pcurves.stp", io);
    REQUIRE(r.error_count() == 0);
    REQUIRE(r.solids.size() == 1);
    std::size_t written = 0;
    for (std::size_t at = bytes.find("=PCURVE("); at != std::string::npos;
         at = bytes.find("=PCURVE(", at + 1))
        ++written;
    CHECK(r.pcurves_rejected == 0);
    CHECK(r.pcurves_attached == written);
    std::size_t original = 0, matched = 0, conics = 0;
    const auto sa = solid_shells(m, s);
    const auto sb = solid_shells(r.model, r.solids[0].solid);
    for (std::size_t i = 0; i < sa.size(); ++i) {
        const auto fa = shell_faces(m, sa[i]);
        const auto fb = shell_faces(r.model, sb[i]);
        for (std::size_t f = 0; f < fa.size(); ++f) {
            const auto la = face_loops(m, fa[f]);
            const auto lb = face_loops(r.model, fb[f]);
            REQUIRE(la.size() == lb.size());
            for (std::size_t l = 0; l < la.size(); ++l) {
                std::vector<HalfEdgeId> ha;
                for (HalfEdgeId h : loop_half_edges(m, la[l]))
                    if (!m.edge(m.half_edge(h).edge).degenerate)
                        ha.push_back(h);
                const auto hb = loop_half_edges(r.model, lb[l]);
                REQUIRE(ha.size() == hb.size());
                for (std::size_t k = 0; k < ha.size(); ++k) {
                    const PCurveId pa = m.half_edge(ha[k]).pcurve;
                    if (!pa.valid())
                        continue;
                    ++original;
                    conics += std::holds_alternative<PConic>(m.pcurve(pa)) ? 1 : 0;
                    const PCurveId pb = r.model.half_edge(hb[k]).pcurve;
                    if (!pb.valid())
                        continue;
                    const Edge& e = m.edge(m.half_edge(ha[k]).edge);
                    for (double w : {0.0, 0.3, 1.0}) {
                        const double t = e.range.lo + w * e.range.length();
                        INFO("k " << k << " t " << t << " orig "
                                  << point(m.pcurve(pa), t).transpose() << " back "
                                  << point(r.model.pcurve(pb), t).transpose() << " seam "
                                  << is_seam(m, m.half_edge(ha[k]).edge));
                        CHECK(
                            kTol.same_point(point(m.pcurve(pa), t), point(r.model.pcurve(pb), t)));
                    }
                    ++matched;
                }
            }
        }
    }
    INFO(original << " p-curves, " << conics << " conics, " << written << " written");
    CHECK(matched == written);
    // Lines and B-splines are always written; only clockwise (u, v) conics may be left out.
    CHECK(written + conics >= original);
    CHECK(written > 0);
}

// One solid built by `build` survives the round trip: counts and geometry.
void check_primitive_roundtrip(Model& m, SolidId s, bool degenerate_edges_expected) {
    const ImportResult r = reimport(m);
    REQUIRE(r.error_count() == 0);
    REQUIRE(r.solids.size() == 1);
    CHECK(r.schema == "AUTOMOTIVE_DESIGN");
    const SolidCounts a = count_solid(m, s);
    const SolidCounts b = count_solid(r.model, r.solids[0].solid);
    CHECK(a.shells == b.shells);
    CHECK(a.faces == b.faces);
    CHECK(a.edges == b.edges);
    CHECK(a.seam_edges == b.seam_edges);
    CHECK(a.vertices == b.vertices);
    // STEP has no degenerate edge: the loops pass through the pole vertex instead.
    CHECK(b.degenerate_edges == 0);
    CHECK((a.degenerate_edges > 0) == degenerate_edges_expected);
    const auto sa = solid_shells(m, s);
    const auto sb = solid_shells(r.model, r.solids[0].solid);
    REQUIRE(sa.size() == sb.size());
    for (std::size_t i = 0; i < sa.size(); ++i)
        check_shell(m, sa[i], r.model, sb[i]);
    // Writing the same model again gives the same bytes.
    CHECK(write_string(m, Schema::ap214) == write_string(m, Schema::ap214));
    check_pcurves_roundtrip(m, s);
}

}  // namespace

TEST_CASE("export round trip: builders' primitives") {
    const Frame tilted(Point3(1.0, -2.0, 3.0), Vector3(0.3, 0.2, 1.0), Vector3(1.0, 0.5, 0.0));
    for (bool poles : {true, false}) {
        BuildOptions o;
        o.degenerate_pole_edges = poles;
        INFO("degenerate pole edges " << poles);
        SECTION("box") {
            Model m;
            const SolidId s = make_box(m, tilted, 10.0, 20.0, 5.0, o);
            check_primitive_roundtrip(m, s, false);
        }
        SECTION("cylinder") {
            Model m;
            const SolidId s = make_cylinder(m, tilted, 4.0, 9.0, o);
            check_primitive_roundtrip(m, s, false);
        }
        SECTION("cone") {
            Model m;
            const SolidId s = make_cone(m, tilted, 5.0, 0.0, 7.0, o);
            check_primitive_roundtrip(m, s, poles);
        }
        SECTION("frustum") {
            Model m;
            const SolidId s = make_cone(m, tilted, 5.0, 2.0, 7.0, o);
            check_primitive_roundtrip(m, s, false);
        }
        SECTION("sphere") {
            Model m;
            const SolidId s = make_sphere(m, tilted, 6.0, o);
            check_primitive_roundtrip(m, s, poles);
        }
        SECTION("torus") {
            Model m;
            const SolidId s = make_torus(m, tilted, 8.0, 2.0, o);
            check_primitive_roundtrip(m, s, false);
        }
        SECTION("extrusion with arcs and a hole") {
            Model m;
            const std::vector<ProfileLoop> loops = {
                {line_from({0.0, 0.0}), line_from({20.0, 0.0}),
                 arc_from({20.0, 10.0}, {15.0, 10.0}), line_from({10.0, 10.0}),
                 line_from({0.0, 10.0})},
                {arc_from({6.0, 5.0}, {4.0, 5.0})}};
            const SolidId s = make_extrusion(m, tilted, loops, 3.0, o);
            check_primitive_roundtrip(m, s, false);
        }
    }
}

TEST_CASE("export: units, uncertainty and schemas") {
    Model m;
    make_box(m, Frame(), 1.0, 2.0, 3.0);
    SECTION("inch, AP203") {
        WriteOptions o;
        o.length_unit_m = 0.0254;
        o.tolerance = Tolerance().with_linear(2.5e-5);
        const std::string bytes = write_string(m, Schema::ap203, o);
        CHECK(bytes.find("FILE_SCHEMA(('CONFIG_CONTROL_DESIGN'))") != std::string::npos);
        CHECK(bytes.find("CONVERSION_BASED_UNIT('INCH'") != std::string::npos);
        const ImportResult r = import_part21(bytes, "inch.stp");
        REQUIRE(r.error_count() == 0);
        CHECK(r.schema == "CONFIG_CONTROL_DESIGN");
        CHECK(r.length_unit_m == Approx(0.0254).epsilon(1e-12));
        CHECK(r.tolerance_from_file);
        CHECK(r.tolerance.linear() == Approx(2.5e-5).epsilon(1e-9));
        CHECK(r.file_angle_unit_rad == Approx(1.0).epsilon(1e-15));
        REQUIRE(r.solids.size() == 1);
        CHECK(r.solids[0].name == "brepscope");
        // Coordinates stay in the model's unit (no conversion on either side).
        bool far_corner = false;
        for (VertexId v : r.model.vertices())
            far_corner = far_corner || kTol.same_point(r.model.vertex(v).point, Point3(1, 2, 3));
        CHECK(far_corner);
        // Converted to millimetres on import, the box is 25.4 times larger.
        ImportOptions io;
        io.target_length_unit_m = 1e-3;
        const ImportResult mm = import_part21(bytes, "inch.stp", io);
        bool far_mm = false;
        for (VertexId v : mm.model.vertices())
            far_mm = far_mm || kTol.same_point(mm.model.vertex(v).point, Point3(25.4, 50.8, 76.2));
        CHECK(far_mm);
    }
    SECTION("metre, AP214") {
        WriteOptions o;
        o.length_unit_m = 1.0;
        o.product_name = "Bracket \xC3\xA9";  // non-ASCII survives the string encoding
        const ImportResult r = import_part21(write_string(m, Schema::ap214, o), "m.stp");
        REQUIRE(r.error_count() == 0);
        CHECK(r.schema == "AUTOMOTIVE_DESIGN");
        CHECK(r.length_unit_m == Approx(1.0).epsilon(1e-15));
        CHECK(r.length_unit_name == "metre");
        REQUIRE(r.solids.size() == 1);
        CHECK(r.solids[0].name == o.product_name);
    }
}

TEST_CASE("export round trip: every curve and surface kind") {
    // A free open shell with one face per surface kind, each bounded by one edge per curve
    // kind (the loops need not close: the importer reads what the file says).
    Model m;
    const Frame f(Point3(1.0, 2.0, 3.0), Vector3(0.0, 0.3, 1.0), Vector3(1.0, 0.0, 0.2));
    const BSplineCurve spline(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1},
                              {{0, 0, 0}, {1, 2, 0}, {2, 2, 1}, {3, 0, 1}, {4, 1, 2}});
    const BSplineCurve rational(2, {0, 0, 0, 1, 1, 1}, {{5, 0, 0}, {5, 5, 0}, {0, 5, 0}},
                                {1.0, std::numbers::sqrt2 / 2, 1.0});
    const BSplineCurve periodic =
        BSplineCurve::periodic_uniform(3, {{0, 0, 0}, {4, 0, 0}, {4, 4, 1}, {0, 4, 1}});
    const BSplineSurface patch(2, 3, {0, 0, 0, 1, 1, 1}, {0, 0, 0, 0, 0.4, 1, 1, 1, 1}, 3, 5, [] {
        std::vector<Point3> p;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 5; ++j)
                p.emplace_back(i, j, 0.1 * i * j - 0.2 * j);
        return p;
    }());
    const BSplineSurface rational_patch(
        2, 1, {0, 0, 0, 1, 1, 1}, {0, 0, 1, 1}, 3, 2,
        {{1, 0, 0}, {1, 0, 2}, {1, 1, 0}, {1, 1, 2}, {0, 1, 0}, {0, 1, 2}},
        {1.0, 1.0, std::numbers::sqrt2 / 2, std::numbers::sqrt2 / 2, 1.0, 1.0});
    const std::vector<Surface> surfaces = {
        Plane(f),
        CylindricalSurface(f, 3.0),
        ConicalSurface(f, 2.0, 0.3),
        SphericalSurface(f, 4.0),
        ToroidalSurface(f, 6.0, 1.5),
        patch,
        rational_patch,
        SurfaceOfRevolution(
            Curve(Circle(Frame(Point3(5, 0, 0), Vector3::UnitY(), Vector3::UnitX()), 1.0)),
            Axis::make(Point3::Zero(), Vector3::UnitZ())),
        SurfaceOfExtrusion(Curve(spline), Vector3(0.0, 0.0, 2.5)),
        offset(Surface(CylindricalSurface(f, 3.0)), 0.5),
        offset(Surface(patch), -0.25),
    };
    const std::vector<Curve> curves = {
        Line(Point3(1, 1, 1), Vector3(2.0, 0.0, 0.5)),
        Circle(f, 2.5),
        Ellipse(f, 4.0, 1.5),
        Parabola(f, 0.7),
        Hyperbola(f, 2.0, 1.0),
        spline,
        rational,
        periodic,
    };
    const ShellId sh = m.add_shell(SolidId(), false);
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        const FaceId fa = m.add_face(sh, m.add_surface(surfaces[i]), i % 2 == 0);
        const Curve& c = curves[i % curves.size()];
        const CurveId cid = m.add_curve(c);
        const Interval rng = range(c).is_bounded() ? range(c) : Interval{-1.0, 1.5};
        EdgeId e;
        if (is_periodic(c)) {
            const VertexId v = m.add_vertex(point(c, rng.lo));
            e = m.add_edge(v, v, cid, rng, true);
        } else {
            const VertexId a = m.add_vertex(point(c, rng.lo));
            const VertexId b = m.add_vertex(point(c, rng.hi));
            // Odd faces run their edge against the curve.
            e = i % 2 ? m.add_edge(b, a, cid, rng, false) : m.add_edge(a, b, cid, rng, true);
        }
        const Coedge ce{e, true, {}};
        m.add_loop(fa, std::span<const Coedge>(&ce, 1), true);
    }
    const ImportResult r = reimport(m);
    REQUIRE(r.error_count() == 0);
    REQUIRE(r.free_shells.size() == 1);
    CHECK(r.solids.empty());
    check_shell(m, sh, r.model, r.free_shells[0].shell);
    // Rational curves and surfaces are written as complex instances.
    const std::string bytes = write_string(m, Schema::ap214);
    CHECK(bytes.find("RATIONAL_B_SPLINE_CURVE((") != std::string::npos);
    CHECK(bytes.find("RATIONAL_B_SPLINE_SURFACE(((") != std::string::npos);
    CHECK(bytes.find("OFFSET_SURFACE(") != std::string::npos);
    CHECK(bytes.find("SURFACE_OF_REVOLUTION(") != std::string::npos);
    CHECK(bytes.find("SURFACE_OF_LINEAR_EXTRUSION(") != std::string::npos);
}

namespace {

// A tetrahedron with corners o, o + s x, o + s y, o + s z in `sh`: its faces on outward
// planes; a cavity's faces point inwards (into the cavity), as planes of the opposite sense.
void add_tetra(Model& m, ShellId sh, double s, double o, bool cavity) {
    const Point3 p[4] = {{o, o, o}, {o + s, o, o}, {o, o + s, o}, {o, o, o + s}};
    VertexId v[4];
    for (int i = 0; i < 4; ++i)
        v[i] = m.add_vertex(p[i]);
    std::map<std::pair<int, int>, EdgeId> edges;
    auto coedge = [&](int a, int b) {
        const std::pair<int, int> key = std::minmax(a, b);
        if (!edges.count(key))
            edges[key] = add_line_edge(m, v[key.first], v[key.second]);
        return CoedgeSpec{edges[key], a == key.first, std::nullopt};
    };
    const int tris[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // outward
    for (const auto& t : tris) {
        const int a = t[0], b = cavity ? t[2] : t[1], c = cavity ? t[1] : t[2];
        const Vector3 n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
        const SurfaceId pl = m.add_surface(Plane(Frame(p[a], n, p[t[1]] - p[t[0]])));
        const LoopSpec loop{{coedge(a, b), coedge(b, c), coedge(c, a)}, true};
        add_face_from_loops(m, sh, pl, !cavity, std::span<const LoopSpec>(&loop, 1), kTol);
    }
}

}  // namespace

TEST_CASE("export round trip: a solid with a void (BREP_WITH_VOIDS)") {
    Model m;
    const SolidId s = m.add_solid();
    add_tetra(m, m.add_shell(s, true, false), 10.0, 0.0, false);
    add_tetra(m, m.add_shell(s, true, true), 1.0, 1.0, true);
    const std::string bytes = write_string(m, Schema::ap214);
    CHECK(bytes.find("BREP_WITH_VOIDS(") != std::string::npos);
    CHECK(bytes.find("ORIENTED_CLOSED_SHELL('',*,") != std::string::npos);
    const ImportResult r = import_part21(bytes, "void.stp");
    REQUIRE(r.error_count() == 0);
    REQUIRE(r.solids.size() == 1);
    const auto sa = solid_shells(m, s);
    const auto sb = solid_shells(r.model, r.solids[0].solid);
    REQUIRE(sb.size() == 2);
    CHECK_FALSE(r.model.shell(sb[0]).is_void);
    CHECK(r.model.shell(sb[1]).is_void);
    for (std::size_t i = 0; i < 2; ++i)
        check_shell(m, sa[i], r.model, sb[i]);
    // The void's faces keep pointing into the cavity, and its loops keep their direction.
    for (FaceId f : shell_faces(r.model, sb[1]))
        CHECK_FALSE(r.model.face(f).same_sense);
    const auto fa = shell_faces(m, sa[1]);
    const auto fb = shell_faces(r.model, sb[1]);
    for (std::size_t i = 0; i < fa.size(); ++i) {
        const auto ha = loop_half_edges(m, *outer_loop(m, fa[i]));
        const auto hb = loop_half_edges(r.model, *outer_loop(r.model, fb[i]));
        REQUIRE(ha.size() == hb.size());
        for (std::size_t k = 0; k < ha.size(); ++k)
            CHECK(kTol.same_point(m.vertex(m.start_vertex(ha[k])).point,
                                  r.model.vertex(r.model.start_vertex(hb[k])).point));
    }
}

TEST_CASE("export: write() to a file gives write_string()'s bytes") {
    Model m;
    make_torus(m, Frame(), 5.0, 1.0);
    const auto path = std::filesystem::temp_directory_path() / "brepscope_export_test.stp";
    write(m, path, Schema::ap203);
    std::ifstream f(path, std::ios::binary);
    const std::string read((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    CHECK(read == write_string(m, Schema::ap203));
    const ImportResult r = import_file(path);
    CHECK(r.error_count() == 0);
    CHECK(r.solids.size() == 1);
    std::filesystem::remove(path);
    CHECK_THROWS(write(m, std::filesystem::path("/nonexistent-dir/x.stp"), Schema::ap214));
}

TEST_CASE("export round trip: a solid placed twice is one definition and two instances") {
    Model m;
    const SolidId s = make_cylinder(m, Frame(), 2.0, 5.0);
    Transform t = Transform::Identity();
    t.translate(Vector3(10.0, 0.0, 0.0));
    t.rotate(Eigen::AngleAxisd(0.5, Vector3::UnitZ()));
    m.add_instance(s, Transform::Identity(), "a");
    m.add_instance(s, t, "b");
    const ImportResult r = reimport(m);
    REQUIRE(r.error_count() == 0);
    REQUIRE(r.solids.size() == 2);
    CHECK(r.solid_definitions == 1);
    CHECK(r.solids[0].solid == r.solids[1].solid);
    CHECK(kTol.same_point(Point3(r.solids[0].placement.translation()), Point3(Point3::Zero())));
    CHECK(kTol.same_point(Point3(r.solids[1].placement.translation()), Point3(t.translation())));
    CHECK((r.solids[1].placement.linear() - t.linear()).norm() < 1e-12);
}

namespace {

using Counts = std::tuple<std::size_t, std::size_t, std::size_t, std::size_t, std::size_t,
                          std::size_t, std::vector<std::pair<std::string, std::size_t>>>;

Counts solid_key(const Model& m, SolidId s) {
    const SolidCounts c = count_solid(m, s);
    return {c.shells,
            c.faces,
            c.edges,
            c.seam_edges,
            c.degenerate_edges,
            c.vertices,
            surface_type_counts(m, s)};
}

std::map<std::string, std::size_t> curve_kinds(const Model& m) {
    std::map<std::string, std::size_t> k;
    for (EdgeId e : m.edges())
        if (m.edge(e).curve.valid())
            ++k[std::string(kind_name(m.curve(m.edge(e).curve)))];
    return k;
}

// Relative difference allowed between two numbers of two writes: a few units in the last
// place of a double (a re-read frame is orthonormalised again, which moves the last bits of
// its directions); any structural or real geometric change is far larger.
constexpr double kRounding = 1e-12;

bool starts_number(std::string_view s, std::size_t i) {
    if (i == 0 || (s[i - 1] != '(' && s[i - 1] != ','))
        return false;
    return (s[i] >= '0' && s[i] <= '9') || s[i] == '-' || s[i] == '.';
}

std::size_t number_length(std::string_view s, std::size_t i) {
    std::size_t n = 0;
    while (i + n < s.size() &&
           std::string_view("0123456789.E+-").find(s[i + n]) != std::string_view::npos)
        ++n;
    return n;
}

// The same text, except that numbers in parameter lists may differ by kRounding relative.
bool same_up_to_rounding(std::string_view a, std::string_view b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (starts_number(a, i) && starts_number(b, j)) {
            const std::size_t na = number_length(a, i), nb = number_length(b, j);
            const double x = std::strtod(std::string(a.substr(i, na)).c_str(), nullptr);
            const double y = std::strtod(std::string(b.substr(j, nb)).c_str(), nullptr);
            if (std::abs(x - y) > kRounding * std::max({1.0, std::abs(x), std::abs(y)}))
                return false;
            i += na;
            j += nb;
            continue;
        }
        if (a[i] != b[j])
            return false;
        ++i;
        ++j;
    }
    return i == a.size() && j == b.size();
}

WriteOptions options_of(const ImportResult& r) {
    WriteOptions o;
    o.length_unit_m = r.length_unit_m;
    o.tolerance = r.tolerance;
    return o;
}

}  // namespace

TEST_CASE("export round trip: every corpus file (read, write, read)") {
    const std::vector<std::filesystem::path> files = test_support::corpus_step_files();
    if (files.empty()) {
        WARN("../shared/corpus/step not found: skipping the corpus round trip");
        return;
    }
    REQUIRE(files.size() >= 30);
    std::ostringstream table;
    std::size_t passed = 0, tried = 0, exact_fixed_points = 0, renumbered = 0;
    for (const auto& path : files) {
        const std::string name = path.filename().string();
        INFO(name);
        const ImportResult r1 = import_file(path);
        if (!r1.has_brep()) {
            table << name << ": no B-Rep, not written\n";
            continue;
        }
        ++tried;
        const WriteOptions o = options_of(r1);
        const std::string w1 = write_string(r1.model, Schema::ap214, o);
        const ImportResult r2 = import_part21(w1, name);
        for (const auto& d : r2.diagnostics)
            if (d.severity == Severity::error)
                UNSCOPED_INFO(to_string(d));
        const bool no_errors = r2.error_count() == 0;
        CHECK(no_errors);
        CHECK(r2.solids.size() == r1.solids.size());
        CHECK(r2.free_shells.size() == r1.free_shells.size());
        CHECK(r2.length_unit_m == Approx(r1.length_unit_m).epsilon(1e-12));
        CHECK(r2.tolerance.linear() == Approx(r1.tolerance.linear()).epsilon(1e-12));
        // Per-solid counts and surface kinds, as multisets (the expansion order of an
        // assembly may differ from the file's).
        std::vector<Counts> k1, k2;
        for (const auto& s : r1.solids)
            k1.push_back(solid_key(r1.model, s.solid));
        for (const auto& s : r2.solids)
            k2.push_back(solid_key(r2.model, s.solid));
        std::sort(k1.begin(), k1.end());
        std::sort(k2.begin(), k2.end());
        const bool same_solids = k1 == k2;
        CHECK(same_solids);
        // Geometry: where both expansions list the solids alike, face by face and edge by
        // edge (same_surface, same_curve, same ends, range and sense).
        if (same_solids && r1.solids.size() == r2.solids.size()) {
            for (std::size_t i = 0; i < r1.solids.size(); ++i) {
                if (solid_key(r1.model, r1.solids[i].solid) !=
                    solid_key(r2.model, r2.solids[i].solid))
                    continue;
                const auto s1 = solid_shells(r1.model, r1.solids[i].solid);
                const auto s2 = solid_shells(r2.model, r2.solids[i].solid);
                for (std::size_t k = 0; k < s1.size() && k < s2.size(); ++k)
                    check_shell(r1.model, s1[k], r2.model, s2[k]);
            }
        }
        const bool same_curves = curve_kinds(r1.model) == curve_kinds(r2.model);
        CHECK(same_curves);
        // Deterministic: the same model gives the same bytes.
        const bool deterministic = write_string(r1.model, Schema::ap214, o) == w1;
        CHECK(deterministic);
        // A fixed point: writing what was read back gives the same entities with the same ids,
        // numbers equal up to the last-bit rounding of the kernel's frame orthonormalisation
        // (directions). Ids follow arena order, and the importer fills its arenas in the
        // order it meets entities, which for a file with reversed bounds (FACE_BOUND .F.) is
        // not the order of our loops: then the first re-read renumbers, and the fixed point
        // is reached from the second write on (w3 == w2).
        const std::string w2 = write_string(r2.model, Schema::ap214, options_of(r2));
        const bool second_same = same_up_to_rounding(w1, w2);
        const ImportResult r3 = import_part21(w2, name);
        const std::string w3 = write_string(r3.model, Schema::ap214, options_of(r3));
        const bool fixed_point =
            same_up_to_rounding(w2, w3) &&
            std::count(w1.begin(), w1.end(), '\n') == std::count(w2.begin(), w2.end(), '\n');
        CHECK(fixed_point);
        renumbered += second_same ? 0 : 1;
        exact_fixed_points += w2 == w1 ? 1 : 0;
        const bool ok = no_errors && same_solids && same_curves && deterministic && fixed_point &&
                        r2.solids.size() == r1.solids.size();
        passed += ok ? 1 : 0;
        table << name << ": " << (ok ? "pass" : "FAIL") << " (" << r1.solids.size() << " solids, "
              << w1.size() << " bytes"
              << (w1 == w2      ? ", second write byte-identical"
                  : second_same ? ", second write equal up to rounding"
                                : ", renumbered once")
              << ")\n";
    }
    WARN("corpus export round trip: " << passed << "/" << tried << " pass (" << exact_fixed_points
                                      << " byte-identical on the second write, " << renumbered
                                      << " renumbered by the first re-read)\n"
                                      << table.str());
    CHECK(passed == tried);
}
