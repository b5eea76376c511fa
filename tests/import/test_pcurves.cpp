// Importing the file's PCURVEs onto half-edges (ImportOptions::attach_pcurves): 2D lines in
// degree files converted to radians, the two p-curves of a seam given to its two uses by
// continuity, and every attached p-curve same-parameter with its edge on the corpus.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "support/corpus.hpp"

using namespace brepscope;
using namespace brepscope::step;
using namespace brepscope::topology;

namespace {

// A cone frustum about z (radius 10 at z = 0, 20 at z = 10, semi-angle 45 degrees) whose
// cone face's edges carry PCURVEs on the cone: circles u = t at v = 0 and v = 10, the seam
// line at u = 0 and u = a full turn. `turn` and `semi_angle` are in the file's angle unit.
std::string frustum(bool degrees) {
    const std::string turn = degrees ? "360." : "6.283185307179586";
    const std::string semi = degrees ? "45." : "0.7853981633974483";
    const std::string angle_unit =
        degrees
            ? "#902=(CONVERSION_BASED_UNIT('DEGREE',#907) NAMED_UNIT(*) PLANE_ANGLE_UNIT());\n"
              "#907=PLANE_ANGLE_MEASURE_WITH_UNIT(PLANE_ANGLE_MEASURE(0.0174532925199433),#908);\n"
              "#908=(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.));\n"
            : "#902=(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.));\n";
    return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n"
           "FILE_NAME('t.stp','2024-01-01T00:00:00',(''),(''),'','','');\n"
           "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n"
           "#900=(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#903)) "
           "GLOBAL_UNIT_ASSIGNED_CONTEXT((#901,#902)) REPRESENTATION_CONTEXT('',''));\n"
           "#901=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.));\n" +
           angle_unit +
           "#903=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-06),#901,'distance_accuracy_"
           "value','');\n"
           "#904=(GEOMETRIC_REPRESENTATION_CONTEXT(2) PARAMETRIC_REPRESENTATION_CONTEXT() "
           "REPRESENTATION_CONTEXT('2D',''));\n"
           "#1=MANIFOLD_SOLID_BREP('frustum',#2);\n"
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
           // p-curves on the cone #52
           "#100=CARTESIAN_POINT('',(0.,0.));\n"
           "#101=DIRECTION('',(1.,0.));\n"
           "#102=VECTOR('',#101,1.);\n"
           "#103=LINE('',#100,#102);\n"
           "#104=DEFINITIONAL_REPRESENTATION('',(#103),#904);\n"
           "#105=PCURVE('',#52,#104);\n"
           "#110=CARTESIAN_POINT('',(0.,10.));\n"
           "#113=LINE('',#110,#102);\n"
           "#114=DEFINITIONAL_REPRESENTATION('',(#113),#904);\n"
           "#115=PCURVE('',#52,#114);\n"
           "#121=DIRECTION('',(0.,1.));\n"
           "#122=VECTOR('',#121,10.);\n"
           "#123=LINE('',#100,#122);\n"
           "#124=DEFINITIONAL_REPRESENTATION('',(#123),#904);\n"
           "#125=PCURVE('',#52,#124);\n"
           "#130=CARTESIAN_POINT('',(" +
           turn +
           ",0.));\n"
           "#133=LINE('',#130,#122);\n"
           "#134=DEFINITIONAL_REPRESENTATION('',(#133),#904);\n"
           "#135=PCURVE('',#52,#134);\n"
           "#140=SURFACE_CURVE('',#30,(#105),.CURVE_3D.);\n"
           "#141=SURFACE_CURVE('',#31,(#115),.CURVE_3D.);\n"
           "#142=SEAM_CURVE('',#34,(#125,#135),.CURVE_3D.);\n"
           "#40=EDGE_CURVE('bottom',#22,#22,#140,.T.);\n"
           "#41=EDGE_CURVE('top',#23,#23,#141,.T.);\n"
           "#42=EDGE_CURVE('seam',#22,#23,#142,.T.);\n"
           "#50=PLANE('',#17);\n"
           "#51=PLANE('',#15);\n"
           "#52=CONICAL_SURFACE('',#13,10.," +
           semi +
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
           "#80=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#1,#13),#900);\n"
           "ENDSEC;\nEND-ISO-10303-21;\n";
}

}  // namespace

TEST_CASE("p-curves: attached in radians, seam uses on both sides of the period") {
    for (bool degrees : {false, true}) {
        INFO("degree file " << degrees);
        ImportOptions o;
        o.attach_pcurves = true;
        const ImportResult r = import_part21(frustum(degrees), "frustum.stp", o);
        for (const auto& d : r.diagnostics)
            UNSCOPED_INFO(to_string(d));
        REQUIRE(r.error_count() == 0);
        CHECK(r.pcurves_attached == 4);
        CHECK(r.pcurves_rejected == 0);
        const Model& m = r.model;
        REQUIRE(r.solids.size() == 1);
        const auto faces = shell_faces(m, solid_shells(m, r.solids[0].solid)[0]);
        REQUIRE(faces.size() == 3);
        const auto hs = loop_half_edges(m, *outer_loop(m, faces[2]));
        REQUIRE(hs.size() == 4);
        const Tolerance tol = r.tolerance;
        for (HalfEdgeId h : hs) {
            REQUIRE(m.half_edge(h).pcurve.valid());
            const Edge& e = m.edge(m.half_edge(h).edge);
            CHECK(pcurve_deviation(m.face_surface(faces[2]), m.pcurve(m.half_edge(h).pcurve),
                                   m.curve(e.curve), e.range, 17) <= tol.linear());
        }
        // Bottom circle forward: u from 0 to 2π at v = 0; then the seam up at u = 2π, the top
        // circle back to u = 0, the seam down at u = 0.
        const auto uv = [&](HalfEdgeId h, bool end) {
            return point(m.pcurve(m.half_edge(h).pcurve),
                         end ? m.end_parameter(h) : m.start_parameter(h));
        };
        CHECK(uv(hs[0], false).x() == Approx(0.0).margin(1e-9));
        CHECK(uv(hs[0], true).x() == Approx(2 * std::numbers::pi));
        CHECK(uv(hs[1], false).x() == Approx(2 * std::numbers::pi));
        CHECK(uv(hs[1], true).y() == Approx(10.0));
        CHECK(uv(hs[3], false).x() == Approx(0.0).margin(1e-9));
        for (std::size_t i = 0; i < 4; ++i)
            CHECK(tol.same_point(uv(hs[i], true), uv(hs[(i + 1) % 4], false)));
        // The plane faces' file has no p-curves for them.
        for (std::size_t f = 0; f < 2; ++f)
            for (HalfEdgeId h : loop_half_edges(m, *outer_loop(m, faces[f])))
                CHECK_FALSE(m.half_edge(h).pcurve.valid());
        // Off by default.
        const ImportResult plain = import_part21(frustum(degrees), "frustum.stp");
        CHECK(plain.pcurves_attached == 0);
        CHECK(plain.model.pcurve_count() == 0);
    }
}

TEST_CASE("p-curves: every attached corpus p-curve lies on its edge") {
    const std::vector<std::filesystem::path> files = test_support::corpus_step_files();
    if (files.empty()) {
        WARN("../shared/corpus/step not found: skipping the corpus p-curves");
        return;
    }
    std::string table;
    std::size_t attached = 0;
    for (const auto& path : files) {
        INFO(path.filename().string());
        ImportOptions o;
        o.attach_pcurves = true;
        const ImportResult r = import_file(path, o);
        const ImportResult plain = import_file(path);
        CHECK(r.error_count() == plain.error_count());
        const Model& m = r.model;
        std::size_t with = 0, bad = 0;
        for (HalfEdgeId h : m.half_edges()) {
            const HalfEdge& he = m.half_edge(h);
            if (!he.pcurve.valid())
                continue;
            ++with;
            const Edge& e = m.edge(he.edge);
            const double dev = pcurve_deviation(m.face_surface(face_of(m, h)), m.pcurve(he.pcurve),
                                                m.curve(e.curve), e.range, 17);
            if (dev > kPCurveAcceptance * r.tolerance.linear())
                ++bad;
        }
        CHECK(bad == 0);
        CHECK(with == r.pcurves_attached);
        table += path.filename().string() + ": " + std::to_string(r.pcurves_attached) +
                 " attached, " + std::to_string(r.pcurves_rejected) + " rejected, angle unit " +
                 std::to_string(r.file_angle_unit_rad) + " rad\n";
        // Written back and read again, the p-curves return (all but clockwise (u, v) conics,
        // which STEP's 2D placements cannot express with the edge's parameter).
        if (r.has_brep()) {
            std::size_t conics = 0;
            for (HalfEdgeId h : m.half_edges())
                if (m.half_edge(h).pcurve.valid() &&
                    std::holds_alternative<PConic>(m.pcurve(m.half_edge(h).pcurve)))
                    ++conics;
            WriteOptions wo;
            wo.length_unit_m = r.length_unit_m;
            wo.tolerance = r.tolerance;
            const ImportResult back =
                import_part21(write_string(m, Schema::ap214, wo), path.filename().string(), o);
            CHECK(back.error_count() == 0);
            CHECK(back.pcurves_rejected == 0);
            CHECK(back.pcurves_attached <= r.pcurves_attached);
            CHECK(back.pcurves_attached + conics >= r.pcurves_attached);
            table += "  written back: " + std::to_string(back.pcurves_attached) + " attached (" +
                     std::to_string(conics) + " conics)\n";
        }
        attached += with;
    }
    WARN("corpus p-curves:\n" << table);
    CHECK(attached > 0);
}
