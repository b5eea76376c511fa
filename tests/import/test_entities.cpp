// Hand-written STEP files, one per entity family: units (mm, inch, degree), seams, cones,
// rational B-splines, faceted B-Reps with POLY_LOOPs, voids, nested assemblies and bad data.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "step_text.hpp"
#include "support/fixture_text.hpp"

using namespace brepscope;
using namespace brepscope::step;
using namespace brepscope::step::test_text;

namespace {

const std::string kInch =
    "#901=(CONVERSION_BASED_UNIT('INCH',#904) LENGTH_UNIT() NAMED_UNIT(#905));\n"
    "#904=LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),#906);\n"
    "#905=DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.);\n"
    "#906=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.));\n";
const std::string kDegree =
    "#902=(CONVERSION_BASED_UNIT('DEGREE',#907) NAMED_UNIT(*) PLANE_ANGLE_UNIT());\n"
    "#907=PLANE_ANGLE_MEASURE_WITH_UNIT(PLANE_ANGLE_MEASURE(0.0174532925199433),#908);\n"
    "#908=(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.));\n";

// A sheet of one face on the plane z = 0 bounded by #37, in millimetres: the caller's
// entities give the face's bound #37, its plane's origin #10 and x direction #21.
std::string planar_sheet(const std::string& entities) {
    return context(kMillimetre, kRadian) +
           "#1=SHELL_BASED_SURFACE_MODEL('',(#2));\n#2=OPEN_SHELL('',(#3));\n" + entities +
           "#40=DIRECTION('',(0.,0.,1.));\n#41=AXIS2_PLACEMENT_3D('',#10,#40,#21);\n"
           "#42=PLANE('',#41);\n#3=ADVANCED_FACE('',(#37),#42,.T.);\n"
           "#50=MANIFOLD_SURFACE_SHAPE_REPRESENTATION('',(#1),#900);\n";
}

// The model's edges whose curve is a B-spline, in edge order.
std::vector<topology::EdgeId> bspline_edges(const topology::Model& m) {
    std::vector<topology::EdgeId> out;
    for (const auto e : m.edges()) {
        if (std::holds_alternative<BSplineCurve>(m.curve(m.edge(e).curve))) {
            out.push_back(e);
        }
    }
    return out;
}

// A cone frustum about z: radius 10 at z = 0, 20 at z = 10 (semi-angle 45 degrees), written
// as exporters write it: two planar caps and one conical face whose loop runs the bottom
// circle, the seam line up, the top circle backwards and the seam down.
std::string frustum(const std::string& semi_angle) {
    return "#1=MANIFOLD_SOLID_BREP('frustum',#2);\n"
           "#2=CLOSED_SHELL('',(#3,#4,#5));\n"
           "#10=CARTESIAN_POINT('',(0.,0.,0.));\n"
           "#11=DIRECTION('',(0.,0.,1.));\n"
           "#12=DIRECTION('',(1.,0.,0.));\n"
           "#13=AXIS2_PLACEMENT_3D('',#10,#11,#12);\n"
           "#14=CARTESIAN_POINT('',(0.,0.,10.));\n"
           "#15=AXIS2_PLACEMENT_3D('',#14,#11,#12);\n"
           "#16=DIRECTION('',(0.,0.,-1.));\n"
           "#17=AXIS2_PLACEMENT_3D('',#10,#16,#12);\n"
           "#20=CARTESIAN_POINT('',(10.,0.,0.));\n"
           "#21=CARTESIAN_POINT('',(20.,0.,10.));\n"
           "#22=VERTEX_POINT('',#20);\n"
           "#23=VERTEX_POINT('',#21);\n"
           "#30=CIRCLE('',#13,10.);\n"
           "#31=CIRCLE('',#15,20.);\n"
           "#32=DIRECTION('',(0.707106781186548,0.,0.707106781186548));\n"
           "#33=VECTOR('',#32,14.142135623731);\n"
           "#34=LINE('',#20,#33);\n"
           "#40=EDGE_CURVE('bottom',#22,#22,#30,.T.);\n"
           "#41=EDGE_CURVE('top',#23,#23,#31,.T.);\n"
           "#42=EDGE_CURVE('seam',#22,#23,#34,.T.);\n"
           "#50=PLANE('',#17);\n"
           "#51=PLANE('',#15);\n"
           "#52=CONICAL_SURFACE('',#13,10.," +
           semi_angle +
           ");\n"
           "#60=ORIENTED_EDGE('',*,*,#40,.F.);\n"
           "#61=EDGE_LOOP('',(#60));\n"
           "#62=FACE_OUTER_BOUND('',#61,.T.);\n"
           "#3=ADVANCED_FACE('',(#62),#50,.T.);\n"
           "#63=ORIENTED_EDGE('',*,*,#41,.T.);\n"
           "#64=EDGE_LOOP('',(#63));\n"
           "#65=FACE_OUTER_BOUND('',#64,.T.);\n"
           "#4=ADVANCED_FACE('',(#65),#51,.T.);\n"
           "#66=ORIENTED_EDGE('',*,*,#40,.T.);\n"
           "#67=ORIENTED_EDGE('',*,*,#42,.T.);\n"
           "#68=ORIENTED_EDGE('',*,*,#41,.F.);\n"
           "#69=ORIENTED_EDGE('',*,*,#42,.F.);\n"
           "#70=EDGE_LOOP('',(#66,#67,#68,#69));\n"
           "#71=FACE_OUTER_BOUND('',#70,.T.);\n"
           "#5=ADVANCED_FACE('',(#71),#52,.T.);\n"
           "#80=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#1,#13),#900);\n";
}

}  // namespace

TEST_CASE("frustum in millimetres and radians: seam, circles, cone, units, tolerance, ids") {
    const ImportResult r = import_part21(
        file(context(kMillimetre, kRadian) + frustum("0.785398163397448")), "frustum.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    CHECK(r.schema == "AUTOMOTIVE_DESIGN");
    CHECK(r.length_unit_m == Approx(1e-3));
    CHECK(r.length_unit_name == "millimetre");
    CHECK(r.tolerance_from_file);
    CHECK(r.tolerance.linear() == Approx(1e-5));
    const ImportedSolid& s = only_solid(r);
    CHECK(s.step_id == 1);
    CHECK(s.name == "frustum");
    const SolidCounts c = count_solid(r.model, s.solid);
    CHECK(c.faces == 3);
    CHECK(c.edges == 2);       // the two circles
    CHECK(c.seam_edges == 1);  // used twice by the conical face
    CHECK(c.vertices == 2);
    // The seam is one kernel edge with two half-edges in one face, running opposite ways.
    const auto& m = r.model;
    topology::EdgeId seam;
    for (const auto e : m.edges())
        if (topology::is_seam(m, e))
            seam = e;
    REQUIRE(seam.valid());
    CHECK(m.source_id(topology::ref(seam)) == 42);
    const auto hs = topology::edge_half_edges(m, seam);
    REQUIRE(hs.size() == 2);
    CHECK(m.half_edge(hs[0]).forward != m.half_edge(hs[1]).forward);
    // Every circle edge is shared by a cap and the cone: two half-edges, two faces.
    for (const auto e : m.edges()) {
        if (e == seam)
            continue;
        CHECK(topology::edge_faces(m, e).size() == 2);
        CHECK(m.edge(e).range.length() == Approx(2.0 * std::numbers::pi));
    }
    // The cone.
    bool found = false;
    for (const auto f : m.faces()) {
        if (const auto* cone = std::get_if<ConicalSurface>(&m.face_surface(f))) {
            found = true;
            CHECK(cone->semi_angle() == Approx(std::numbers::pi / 4));
            CHECK(cone->radius() == Approx(10.0));
            CHECK(m.source_id(topology::ref(f)) == 5);
        }
    }
    CHECK(found);
    CHECK(r.brep_entities > 0);
}

TEST_CASE("degree file: cone semi-angle converted to radians") {
    const ImportResult r =
        import_part21(file(context(kMillimetre, kDegree) + frustum("45.")), "deg.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    CHECK(r.file_angle_unit_rad == Approx(std::numbers::pi / 180));
    const auto& m = r.model;
    int cones = 0;
    for (const auto f : m.faces()) {
        if (const auto* cone = std::get_if<ConicalSurface>(&m.face_surface(f))) {
            ++cones;
            CHECK(cone->semi_angle() == Approx(std::numbers::pi / 4));
        }
    }
    CHECK(cones == 1);
}

TEST_CASE("inch file: unit reported, or converted to millimetres on request") {
    const std::string text = file(context(kInch, kRadian, "0.0001") + frustum("0.785398163397448"));
    const ImportResult native = import_part21(text, "inch.stp");
    INFO(diagnostics_text(native));
    CHECK(native.length_unit_m == Approx(0.0254));
    CHECK(native.length_unit_name == "inch");
    CHECK(native.tolerance.linear() == Approx(1e-4));
    ImportOptions mm;
    mm.target_length_unit_m = 1e-3;
    const ImportResult conv = import_part21(text, "inch.stp", mm);
    CHECK(conv.length_unit_m == Approx(1e-3));
    CHECK(conv.tolerance.linear() == Approx(1e-4 * 25.4));
    for (const auto f : conv.model.faces()) {
        if (const auto* cone = std::get_if<ConicalSurface>(&conv.model.face_surface(f))) {
            CHECK(cone->radius() == Approx(10.0 * 25.4));
            CHECK(cone->semi_angle() == Approx(std::numbers::pi / 4));  // angles do not scale
        }
    }
    for (const auto v : conv.model.vertices()) {
        const Point3 p = conv.model.vertex(v).point;
        CHECK((p.x() == Approx(254.0) || p.x() == Approx(508.0)));
    }
}

TEST_CASE("units that are no length or angle unit, or scale by nothing, are errors") {
    const auto errors_saying = [](const std::string& length, const std::string& angle,
                                  const std::string& what) {
        const ImportResult r =
            import_part21(file(context(length, angle) + frustum("0.785")), "u.stp");
        INFO(diagnostics_text(r));
        const bool found =
            std::any_of(r.diagnostics.begin(), r.diagnostics.end(), [&](const ImportDiagnostic& d) {
                return d.severity == Severity::error && d.kind == ImportDiagnosticKind::units &&
                       d.message.find(what) != std::string::npos;
            });
        CHECK(found);
        CHECK(r.error_count() >= 1);
        // Told once, and the millimetres assumed after it name it as their cause.
        CHECK(std::count_if(r.diagnostics.begin(), r.diagnostics.end(),
                            [&](const ImportDiagnostic& d) {
                                return d.message.find(what) != std::string::npos;
                            }) == 1);
        for (const ImportDiagnostic& d : r.diagnostics)
            CHECK(d.message.find("no LENGTH_UNIT") == std::string::npos);
    };
    // .MILLI. of a name that is no SI unit is no millimetre; .GRADIAN. is no radian.
    errors_saying("#901=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.FURLONG.));\n", kRadian,
                  "unknown SI unit name .FURLONG.");
    errors_saying(kMillimetre, "#902=(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.GRADIAN.));\n",
                  "unknown SI unit name .GRADIAN.");
    // A real SI name of the wrong kind.
    errors_saying("#901=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.SECOND.));\n", kRadian,
                  "a length unit named .SECOND.");
    // Conversion factors of zero or below.
    for (const char* factor : {"0.", "-25.4"}) {
        std::string inch = kInch;
        inch.replace(inch.find("25.4"), 4, factor);
        errors_saying(inch, kRadian, "conversion factor of unit 'INCH' is not a positive number");
    }
    // The good ones stay clean.
    const ImportResult ok = import_part21(file(context(kInch, kDegree) + frustum("45.")), "ok.stp");
    CHECK(ok.error_count() == 0);
}

TEST_CASE("a point too far out to be resolved at the file's tolerance is an error") {
    // At 1e300 (or anywhere past tolerance / (16 eps), 2.8e8 mm at 1e-6) the point cannot
    // be compared with others at the tolerance: it fails, with it what uses it, and the
    // first diagnostic names it.
    std::string data = frustum("0.785398163397448");
    const std::string from = "#20=CARTESIAN_POINT('',(10.,0.,0.));";
    data.replace(data.find(from), from.size(), "#20=CARTESIAN_POINT('',(1.E300,0.,0.));");
    const ImportResult r =
        import_part21(file(context(kMillimetre, kRadian, "1.E-06") + data), "far.stp");
    INFO(diagnostics_text(r));
    const auto root =
        std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                     [](const ImportDiagnostic& d) { return d.step_id == EntityId{20}; });
    REQUIRE(root != r.diagnostics.end());
    CHECK(root->severity == Severity::error);
    CHECK(root->kind == ImportDiagnosticKind::invalid_geometry);
    CHECK(root->message.find("coordinate 1e+300 lies beyond 281474976.710656") !=
          std::string::npos);
    // A file tolerance finer than a nanometre counts as one: the part, 20 mm across, still
    // reads clean at 1e-15 mm.
    CHECK(
        import_part21(file(context(kMillimetre, kRadian, "1.E-15") + frustum("0.785398163397448")),
                      "fine.stp")
            .error_count() == 0);
    // The same part where it belongs reads clean.
    CHECK(
        import_part21(file(context(kMillimetre, kRadian, "1.E-06") + frustum("0.785398163397448")),
                      "near.stp")
            .error_count() == 0);
}

TEST_CASE("rational B-spline curve (complex instance) in a sheet model") {
    const std::string data = planar_sheet(
        "#10=CARTESIAN_POINT('',(0.,0.,0.));\n"
        "#11=CARTESIAN_POINT('',(1.,0.,0.));\n"
        "#12=CARTESIAN_POINT('',(1.,1.,0.));\n"
        "#13=CARTESIAN_POINT('',(0.,1.,0.));\n"
        "#14=VERTEX_POINT('',#10);\n#15=VERTEX_POINT('',#11);\n#16=VERTEX_POINT('',#13);\n"
        "#20=(BOUNDED_CURVE() B_SPLINE_CURVE(2,(#11,#12,#13),.CIRCULAR_ARC.,.F.,.F.) "
        "B_SPLINE_CURVE_WITH_KNOTS((3,3),(0.,1.),.PIECEWISE_BEZIER_KNOTS.) CURVE() "
        "GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_CURVE((1.,0.707106781186548,1.)) "
        "REPRESENTATION_ITEM(''));\n"
        "#21=DIRECTION('',(1.,0.,0.));\n#22=VECTOR('',#21,1.);\n#23=LINE('',#10,#22);\n"
        "#24=DIRECTION('',(0.,-1.,0.));\n#25=VECTOR('',#24,1.);\n#26=LINE('',#13,#25);\n"
        "#30=EDGE_CURVE('',#14,#15,#23,.T.);\n#31=EDGE_CURVE('',#15,#16,#20,.T.);\n"
        "#32=EDGE_CURVE('',#16,#14,#26,.T.);\n"
        "#33=ORIENTED_EDGE('',*,*,#30,.T.);\n#34=ORIENTED_EDGE('',*,*,#31,.T.);\n"
        "#35=ORIENTED_EDGE('',*,*,#32,.T.);\n#36=EDGE_LOOP('',(#33,#34,#35));\n"
        "#37=FACE_OUTER_BOUND('',#36,.T.);\n");
    const ImportResult r = import_part21(file(data), "nurbs.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    CHECK(r.solids.empty());
    REQUIRE(r.free_shells.size() == 1);
    const SolidCounts c = count_shell(r.model, r.free_shells[0].shell);
    CHECK(c.faces == 1);
    CHECK(c.edges == 3);
    CHECK(c.vertices == 3);
    CHECK_FALSE(r.model.shell(r.free_shells[0].shell).closed);
    const auto rational = bspline_edges(r.model);
    for (const auto e : rational) {
        const auto& b = std::get<BSplineCurve>(r.model.curve(r.model.edge(e).curve));
        CHECK(b.is_rational());
        const Point3 mid = b.point(0.5);  // a true quarter circle about (0, 0)
        CHECK(mid.norm() == Approx(1.0));
        CHECK(mid.x() == Approx(std::sqrt(0.5)));
        CHECK(r.model.edge(e).range.lo == Approx(0.0));
        CHECK(r.model.edge(e).range.hi == Approx(1.0));
    }
    CHECK(rational.size() == 1);
}

TEST_CASE("an edge shorter than the tolerance on a spline's last span keeps its range") {
    // A KiCad crystal writes an edge 1.2e-4 long (tolerance 2e-4) on the last sliver of a
    // B-spline: both vertices lie within tolerance of the curve's end, and snapping each to
    // it gave the edge an empty range, so it was dropped with an error.
    const std::string data = planar_sheet(
        "#10=CARTESIAN_POINT('',(0.,0.,0.));\n"
        "#11=CARTESIAN_POINT('',(1.,0.,0.));\n"
        "#12=CARTESIAN_POINT('',(1.000005,0.,0.));\n"
        "#13=CARTESIAN_POINT('',(0.,1.,0.));\n"
        "#14=VERTEX_POINT('',#10);\n#15=VERTEX_POINT('',#11);\n#16=VERTEX_POINT('',#12);\n"
        "#17=VERTEX_POINT('',#13);\n"
        "#20=B_SPLINE_CURVE_WITH_KNOTS('',1,(#10,#11,#12),.UNSPECIFIED.,.F.,.F.,(2,1,2),"
        "(0.,1.,1.000005),.UNSPECIFIED.);\n"
        "#21=DIRECTION('',(1.,0.,0.));\n#22=VECTOR('',#21,1.);\n#23=LINE('',#10,#22);\n"
        "#24=DIRECTION('',(-0.70710678118654746,0.70710678118654746,0.));\n"
        "#25=VECTOR('',#24,1.);\n#26=LINE('',#12,#25);\n"
        "#27=DIRECTION('',(0.,-1.,0.));\n#28=VECTOR('',#27,1.);\n#29=LINE('',#13,#28);\n"
        "#30=EDGE_CURVE('',#14,#15,#23,.T.);\n#31=EDGE_CURVE('',#15,#16,#20,.T.);\n"
        "#32=EDGE_CURVE('',#16,#17,#26,.T.);\n#38=EDGE_CURVE('',#17,#14,#29,.T.);\n"
        "#33=ORIENTED_EDGE('',*,*,#30,.T.);\n#34=ORIENTED_EDGE('',*,*,#31,.T.);\n"
        "#35=ORIENTED_EDGE('',*,*,#32,.T.);\n#39=ORIENTED_EDGE('',*,*,#38,.T.);\n"
        "#36=EDGE_LOOP('',(#33,#34,#35,#39));\n"
        "#37=FACE_OUTER_BOUND('',#36,.T.);\n");
    const ImportResult r = import_part21(file(data), "short_tail.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    REQUIRE(r.free_shells.size() == 1);
    CHECK(count_shell(r.model, r.free_shells[0].shell).edges == 4);
    const auto splines = bspline_edges(r.model);
    for (const auto e : splines) {
        CHECK(r.model.edge(e).range.lo == Approx(1.0).margin(1e-9));
        CHECK(r.model.edge(e).range.hi == Approx(1.000005).margin(1e-9));
    }
    CHECK(splines.size() == 1);
}

TEST_CASE("an edge across the ends of a closed, non-periodic B-spline runs over them") {
    // A KiCad module's board outline is one closed B-spline in the non-periodic form (its
    // ends meet), and an edge of it runs from near its end on over its start. Read as a
    // range reversed, the edge took the rest of the outline instead. Here the outline is
    // the unit square as a degree-1 spline from (0, 0) round to (0, 0); the edge runs from
    // (0, 0.5) (parameter 3.5) over the corner (0, 0) to (0.5, 0) (parameter 0.5).
    const std::string data = planar_sheet(
        "#10=CARTESIAN_POINT('',(0.,0.,0.));\n"
        "#11=CARTESIAN_POINT('',(1.,0.,0.));\n"
        "#12=CARTESIAN_POINT('',(1.,1.,0.));\n"
        "#13=CARTESIAN_POINT('',(0.,1.,0.));\n"
        "#14=CARTESIAN_POINT('',(0.,0.5,0.));\n"
        "#15=CARTESIAN_POINT('',(0.5,0.,0.));\n"
        "#16=VERTEX_POINT('',#14);\n#17=VERTEX_POINT('',#15);\n"
        "#20=B_SPLINE_CURVE_WITH_KNOTS('',1,(#10,#11,#12,#13,#10),.UNSPECIFIED.,.T.,.F.,"
        "(2,1,1,1,2),(0.,1.,2.,3.,4.),.UNSPECIFIED.);\n"
        "#24=DIRECTION('',(-0.70710678118654746,0.70710678118654746,0.));\n"
        "#25=VECTOR('',#24,1.);\n#26=LINE('',#15,#25);\n"
        "#30=EDGE_CURVE('',#16,#17,#20,.T.);\n#31=EDGE_CURVE('',#17,#16,#26,.T.);\n"
        "#33=ORIENTED_EDGE('',*,*,#30,.T.);\n#34=ORIENTED_EDGE('',*,*,#31,.T.);\n"
        "#36=EDGE_LOOP('',(#33,#34));\n"
        "#37=FACE_OUTER_BOUND('',#36,.T.);\n"
        "#21=DIRECTION('',(1.,0.,0.));\n");
    const ImportResult r = import_part21(file(data), "wrap.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    CHECK(r.diagnostics.empty());  // no "range reordered" either
    const auto splines = bspline_edges(r.model);
    for (const auto e : splines) {
        const topology::Edge& ed = r.model.edge(e);
        const Curve& cv = r.model.curve(ed.curve);
        CHECK(length(cv, ed.range) == Approx(1.0));  // not the other 3 of the outline
        CHECK((point(cv, ed.range.lo) - Point3(0, 0.5, 0)).norm() < 1e-12);
        CHECK((point(cv, ed.range.hi) - Point3(0.5, 0, 0)).norm() < 1e-12);
        CHECK((point(cv, 0.5 * (ed.range.lo + ed.range.hi)) - Point3(0, 0, 0)).norm() < 1e-12);
    }
    CHECK(splines.size() == 1);
}

TEST_CASE("faceted B-Rep with POLY_LOOPs shares facet edges") {
    const std::string data = context(kMillimetre, kRadian) + "#1=FACETED_BREP('tet',#100);\n" +
                             tetra(100, 1.0, 0.0) +
                             "#2=FACETED_BREP_SHAPE_REPRESENTATION('',(#1),#900);\n";
    const ImportResult r = import_part21(file(data), "tet.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    const SolidCounts c = count_solid(r.model, only_solid(r).solid);
    CHECK(c.faces == 4);
    CHECK(c.edges == 6);
    CHECK(c.vertices == 4);
    for (const auto e : r.model.edges())
        CHECK(topology::use_count(r.model, e) == 2);
}

TEST_CASE("BREP_WITH_VOIDS: outer shell and a reversed void shell") {
    const std::string data = context(kMillimetre, kRadian) +
                             "#1=BREP_WITH_VOIDS('hollow',#100,(#3));\n"
                             "#3=ORIENTED_CLOSED_SHELL('',*,#200,.F.);\n" +
                             tetra(100, 10.0, 0.0) + tetra(200, 1.0, 1.0) +
                             "#2=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#1),#900);\n";
    const ImportResult r = import_part21(file(data), "void.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    const auto& s = only_solid(r);
    const SolidCounts c = count_solid(r.model, s.solid);
    CHECK(c.shells == 2);
    CHECK(c.faces == 8);
    CHECK(c.edges == 12);
    CHECK(c.vertices == 8);
    const auto shells = topology::solid_shells(r.model, s.solid);
    REQUIRE(shells.size() == 2);
    CHECK_FALSE(r.model.shell(shells[0]).is_void);
    CHECK(r.model.shell(shells[1]).is_void);
    for (const auto f : topology::shell_faces(r.model, shells[1]))
        CHECK_FALSE(r.model.face(f).same_sense);  // the void's faces point into the cavity
    for (const auto f : topology::shell_faces(r.model, shells[0]))
        CHECK(r.model.face(f).same_sense);
}

TEST_CASE("nested assembly: one definition, instances with composed placements") {
    // part (#2) placed twice in sub (#3) by RRWT, at y = 0 and y = 5; sub placed in top (#4)
    // at x = 10 through a MAPPED_ITEM.
    const std::string data =
        context(kMillimetre, kRadian) + "#1=MANIFOLD_SOLID_BREP('tet',#100);\n" +
        tetra(100, 1.0, 0.0) +
        "#2=ADVANCED_BREP_SHAPE_REPRESENTATION('part',(#1,#500),#900);\n"
        "#3=SHAPE_REPRESENTATION('sub',(#500,#501,#502),#900);\n"
        "#4=SHAPE_REPRESENTATION('top',(#500,#20),#900);\n"
        "#510=CARTESIAN_POINT('',(0.,0.,0.));\n#511=CARTESIAN_POINT('',(0.,5.,0.));\n"
        "#512=CARTESIAN_POINT('',(10.,0.,0.));\n"
        "#513=DIRECTION('',(0.,0.,1.));\n#514=DIRECTION('',(1.,0.,0.));\n#515=DIRECTION('',(0.,1.,"
        "0.));\n"
        "#500=AXIS2_PLACEMENT_3D('',#510,#513,#514);\n"
        "#501=AXIS2_PLACEMENT_3D('',#510,#513,#514);\n"
        "#502=AXIS2_PLACEMENT_3D('',#511,#513,#515);\n"  // rotated 90 degrees about z
        "#503=AXIS2_PLACEMENT_3D('',#512,#513,#514);\n"
        "#10=(REPRESENTATION_RELATIONSHIP('','',#2,#3) "
        "REPRESENTATION_RELATIONSHIP_WITH_TRANSFORMATION(#11) "
        "SHAPE_REPRESENTATION_RELATIONSHIP());\n#11=ITEM_DEFINED_TRANSFORMATION('','',#500,#501);\n"
        "#12=(REPRESENTATION_RELATIONSHIP('','',#2,#3) "
        "REPRESENTATION_RELATIONSHIP_WITH_TRANSFORMATION(#13) "
        "SHAPE_REPRESENTATION_RELATIONSHIP());\n#13=ITEM_DEFINED_TRANSFORMATION('','',#500,#502);\n"
        "#20=MAPPED_ITEM('',#21,#503);\n#21=REPRESENTATION_MAP(#500,#3);\n";
    const ImportResult r = import_part21(file(data), "asm.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    REQUIRE(r.solids.size() == 2);
    CHECK(r.solid_definitions == 1);
    CHECK(r.solids[0].solid == r.solids[1].solid);
    CHECK(r.model.instance(r.solids[0].instance).solid == r.solids[0].solid);
    // The corner (1, 0, 0) of the part: at (11, 0, 0) in the first instance, and rotated
    // onto (10, 6, 0) in the second.
    const Point3 corner(1, 0, 0);
    const Point3 a = r.solids[0].placement * corner;
    const Point3 b = r.solids[1].placement * corner;
    CHECK(a.x() == Approx(11.0));
    CHECK(a.y() == Approx(0.0).margin(1e-12));
    CHECK(b.x() == Approx(10.0));
    CHECK(b.y() == Approx(6.0));
    CHECK(b.z() == Approx(0.0).margin(1e-12));
}

TEST_CASE(
    "bad data: wrong kinds, dangling references, invalid NURBS are diagnosed with line and id") {
    const std::string data =
        context(kMillimetre, kRadian) + frustum("0.785398163397448") +
        // a second solid whose cone radius is a string and whose seam curve is dangling
        "#300=MANIFOLD_SOLID_BREP('bad',#301);\n#301=CLOSED_SHELL('',(#302,#303));\n"
        "#302=ADVANCED_FACE('',(#62),#304,.T.);\n#304=CYLINDRICAL_SURFACE('',#13,'ten');\n"
        "#303=ADVANCED_FACE('',(#305),#50,.T.);\n#305=FACE_OUTER_BOUND('',#306,.T.);\n"
        "#306=EDGE_LOOP('',(#307));\n#307=ORIENTED_EDGE('',*,*,#308,.T.);\n"
        "#308=EDGE_CURVE('',#22,#23,#999,.T.);\n"
        // an invalid B-spline: 3 poles, degree 2, but only 5 knots
        "#310=MANIFOLD_SOLID_BREP('nurbs',#311);\n#311=CLOSED_SHELL('',(#312));\n"
        "#312=ADVANCED_FACE('',(#313),#50,.T.);\n#313=FACE_OUTER_BOUND('',#314,.T.);\n"
        "#314=EDGE_LOOP('',(#315));\n#315=ORIENTED_EDGE('',*,*,#316,.T.);\n"
        "#316=EDGE_CURVE('',#22,#23,#317,.T.);\n"
        "#317=B_SPLINE_CURVE_WITH_KNOTS('',2,(#20,#14,#21),.UNSPECIFIED.,.F.,.F.,(3,2),(0.,1.),."
        "UNSPECIFIED.);\n"
        "#320=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#300,#310),#900);\n";
    const ImportResult r = import_part21(file(data), "bad.stp");
    // The good solid is intact, the bad ones are kept with what could be read.
    REQUIRE(r.solids.size() == 3);
    const SolidCounts good = count_solid(r.model, r.solids[0].solid);
    CHECK(good.faces == 3);
    CHECK(good.seam_edges == 1);
    bool wrong_kind = false, dangling = false, nurbs = false;
    for (const auto& d : r.diagnostics) {
        CHECK(d.file == "bad.stp");
        CHECK(d.line > 0);
        if (d.kind == ImportDiagnosticKind::wrong_parameter && d.step_id == 304)
            wrong_kind = true;
        if (d.kind == ImportDiagnosticKind::dangling_reference && d.step_id == 308)
            dangling = true;
        if (d.kind == ImportDiagnosticKind::invalid_nurbs && d.step_id == 317)
            nurbs = true;
    }
    INFO(diagnostics_text(r));
    CHECK(wrong_kind);
    CHECK(dangling);
    CHECK(nurbs);
}

namespace {
std::size_t total(const std::vector<std::pair<std::string, std::size_t>>& by_type) {
    std::size_t n = 0;
    for (const auto& [name, count] : by_type)
        n += count;
    return n;
}
}  // namespace

TEST_CASE("tessellated-only file: a clear no-B-Rep report, nothing dropped silently") {
    const std::string data = context(kMillimetre, kRadian) +
                             "#1=COORDINATES_LIST('',3,((0.,0.,0.),(1.,0.,0.),(0.,1.,0.)));\n"
                             "#2=TRIANGULATED_FACE('',#1,3,((0.,0.,1.)),$,(1,2,3),((1,2,3)));\n"
                             "#3=TESSELLATED_SOLID('',(#2),$);\n"
                             "#4=TESSELLATED_SHAPE_REPRESENTATION('',(#3),#900);\n";
    const ImportResult r = import_part21(file(data), "tess.stp");
    CHECK_FALSE(r.has_brep());
    bool no_brep = false;
    for (const auto& d : r.diagnostics)
        if (d.kind == ImportDiagnosticKind::no_brep) {
            no_brep = true;
            CHECK(d.message.find("TESSELLATED_SOLID") != std::string::npos);
            CHECK(d.message.find("TRIANGULATED_FACE") != std::string::npos);
        }
    CHECK(no_brep);
    CHECK(total(r.skipped) == r.skipped_entities);
    // The unsupported shape item and everything reachable only through it are listed.
    REQUIRE(r.unsupported.size() == 1);
    CHECK(r.unsupported[0] == std::pair<std::string, std::size_t>{"TESSELLATED_SOLID", 1});
    CHECK(r.skipped_entities == 3);
    std::map<std::string, std::size_t> skipped_types(r.skipped.begin(), r.skipped.end());
    CHECK(skipped_types["TRIANGULATED_FACE"] == 1);
    CHECK(skipped_types["COORDINATES_LIST"] == 1);
}

TEST_CASE("skipped shape is told apart from presentation and product data") {
    // A B-Rep solid, a wireframe curve set beside it in the shape representation (not
    // imported: shape lost), and a colour style (not B-Rep at all).
    const std::string data = context(kMillimetre, kRadian) + frustum("0.785398163397448") +
                             "#700=CARTESIAN_POINT('',(0.,0.,0.));\n"
                             "#701=CARTESIAN_POINT('',(1.,0.,0.));\n"
                             "#702=POLYLINE('',(#700,#701));\n"
                             "#703=GEOMETRIC_CURVE_SET('',(#702));\n"
                             "#704=SHAPE_REPRESENTATION('',(#703),#900);\n"
                             "#710=COLOUR_RGB('',1.,0.,0.);\n"
                             "#711=FILL_AREA_STYLE_COLOUR('',#710);\n";
    const ImportResult r = import_part21(file(data), "mixed.stp");
    CHECK(r.has_brep());
    REQUIRE(r.unsupported.size() == 1);
    CHECK(r.unsupported[0].first == "GEOMETRIC_CURVE_SET");
    // The curve set, its polyline and the polyline's two points.
    CHECK(r.skipped_entities == 4);
    std::map<std::string, std::size_t> other(r.not_brep.begin(), r.not_brep.end());
    CHECK(other["COLOUR_RGB"] == 1);
    CHECK(other["FILL_AREA_STYLE_COLOUR"] == 1);
    CHECK(other.count("POLYLINE") == 0);
    CHECK(total(r.not_brep) == r.not_brep_entities);
    CHECK(r.brep_entities + r.skipped_entities + r.not_brep_entities <= r.entity_count);
    bool warned = false;
    for (const auto& d : r.diagnostics)
        warned = warned || (d.kind == ImportDiagnosticKind::unsupported_entity &&
                            d.message.find("GEOMETRIC_CURVE_SET") != std::string::npos);
    CHECK(warned);
}

TEST_CASE("same input gives the same model") {
    const std::string text = file(context(kMillimetre, kRadian) + frustum("0.785398163397448"));
    const ImportResult a = import_part21(text, "a.stp");
    const ImportResult b = import_part21(text, "a.stp");
    const auto ca = topology::counts(a.model), cb = topology::counts(b.model);
    CHECK(ca.half_edges == cb.half_edges);
    CHECK(a.skipped == b.skipped);
    CHECK(a.brep_entities == b.brep_entities);
}

TEST_CASE("a p-curve whose basis surface is a curve is named and ignored") {
    // #66 is a SURFACE_CURVE.
    const std::string text =
        test_support::replaced(test_support::fixture_text("cylinder.step"),
                               "#51=PCURVE('',#29,#50);", "#51=PCURVE('',#66,#50);");
    ImportOptions options;
    options.attach_pcurves = true;
    const ImportResult r = import_part21(text, "pcurve_on_curve.stp", options);
    INFO(diagnostics_text(r));
    CHECK(diagnostics_saying(r, ImportDiagnosticKind::wrong_entity_type,
                             "#66 SURFACE_CURVE is not a surface", 51) == 1);
    CHECK(r.error_count() == 0);  // the edge keeps its 3D curve; nothing else is lost
    CHECK(r.solids.size() == 1);
}

TEST_CASE("a face dropped at import counts as shape skipped, with what only it reaches") {
    // The tetrahedron's first plane has a zero normal: the plane fails, its face is dropped,
    // and the face's bound goes with it.
    std::string t = tetra(100, 1.0, 0.0);
    const std::string normal = "#105=DIRECTION('',(0.,0.,-1.));";
    REQUIRE(t.find(normal) != std::string::npos);
    t.replace(t.find(normal), normal.size(), "#105=DIRECTION('',(0.,0.,0.));");
    const std::string data = context(kMillimetre, kRadian) + "#1=FACETED_BREP('tet',#100);\n" + t +
                             "#2=FACETED_BREP_SHAPE_REPRESENTATION('',(#1),#900);\n";
    const ImportResult r = import_part21(file(data), "dropped.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() >= 1);
    const std::map<std::string, std::size_t> skipped(r.skipped.begin(), r.skipped.end());
    CHECK(skipped.count("FACE_SURFACE") == 1);
    CHECK(skipped.count("PLANE") == 1);
    CHECK(skipped.count("FACE_OUTER_BOUND") == 1);  // reached only through the dropped face
    std::size_t total = 0;
    for (const auto& [type, count] : r.skipped)
        total += count;
    CHECK(total == r.skipped_entities);
}

TEST_CASE("a radius too large to be resolved at the file's tolerance is an error, as a point is") {
    const std::string text = test_support::replaced(test_support::fixture_text("cylinder.step"),
                                                    "#29=CYLINDRICAL_SURFACE('',#28,10.);",
                                                    "#29=CYLINDRICAL_SURFACE('',#28,1.E308);");
    const ImportResult r = import_part21(text, "huge_radius.stp");
    INFO(diagnostics_text(r));
    CHECK(diagnostics_saying(r, ImportDiagnosticKind::invalid_geometry, "radius 1e+308 lies beyond",
                             29) == 1);
}

TEST_CASE("a vertex far off its edge's curve drops the edge, named, rather than a range from it") {
    // The tetrahedron fixture with one vertex's point moved 95 mm: the three edges at it
    // would run to wherever the vertex projects onto their lines (a negative area followed).
    const std::string text = test_support::replaced(
        test_support::fixture_text("tetrahedron.step"),
        "#50=CARTESIAN_POINT('',(3.5355339059327373,3.5355339059327373,3.5355339059327373));",
        "#50=CARTESIAN_POINT('',(3.5355339059327373,99,3.5355339059327373));");
    const ImportResult r = import_part21(text, "moved_vertex.stp");
    INFO(diagnostics_text(r));
    CHECK(diagnostics_saying(r, ImportDiagnosticKind::invalid_geometry,
                             "its vertex #51 VERTEX_POINT lies") == 3);
    CHECK(diagnostics_saying(r, ImportDiagnosticKind::invalid_geometry, "edge dropped") == 3);
}

TEST_CASE("an entity referenced where another kind stands is refused, even once mapped") {
    // The fourth face's plane is placed at a VERTEX_POINT (mapped by the faces before it)
    // instead of its CARTESIAN_POINT: the vertex's kernel id must not be read as a point's.
    const std::string text = test_support::replaced(test_support::fixture_text("cube.step"),
                                                    "#72=AXIS2_PLACEMENT_3D('',#69,#70,#71);",
                                                    "#72=AXIS2_PLACEMENT_3D('',#85,#70,#71);");
    const ImportResult r = import_part21(text, "kind.stp");
    INFO(diagnostics_text(r));
    CHECK(diagnostics_saying(r, ImportDiagnosticKind::wrong_entity_type,
                             "#85 VERTEX_POINT stands where a CARTESIAN_POINT is expected") >= 1);
    CHECK(r.error_count() >= 1);
}
