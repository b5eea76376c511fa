#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <span>
#include <string>

#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/step/import.hpp"
#include "measures_support.hpp"
#include "support/corpus.hpp"
#include "support/fixture_text.hpp"

using namespace brepscope;
using namespace brepscope::topology;
using namespace brepscope::analysis::measures;
using namespace measures_test;

namespace {

struct Expected {
    double area, volume;
    Point3 centroid;  // in the part's own frame
};

void check_solid(const Model& m, SolidId s, const Frame& f, const Expected& e, const char* what) {
    const Tolerance tol;
    const MassProperties mp = solid_mass_properties(m, s, tol);
    INFO(what << ": area " << mp.area << " (" << rel(mp.area, e.area) << "), volume " << mp.volume
              << " (" << rel(mp.volume, e.volume) << ")");
    for (const auto& [face, why] : mp.failed_faces) {
        INFO("face " << face.value() << ": " << why);
        CHECK(false);
    }
    REQUIRE(mp.ok());
    CHECK(rel(mp.area, e.area) < kRel);
    CHECK(rel(mp.volume, e.volume) < kRel);
    const Point3 c = f.to_world(e.centroid);
    const double size = std::cbrt(e.volume);
    CHECK((mp.centroid - c).norm() < kRel * size);
    // The error estimate bounds the actual error.
    CHECK(std::abs(mp.area - e.area) <= mp.area_error + kRel * e.area);
    CHECK(std::abs(mp.volume - e.volume) <= mp.volume_error + kRel * e.volume);
}

}  // namespace

TEST_CASE("box: area, volume, centroid") {
    for (const unsigned seed : {0U, 1U, 2U}) {
        const Frame f = seed == 0 ? Frame() : random_frame(seed);
        Model m;
        const SolidId s = make_box(m, f, 1, 2, 3);
        check_solid(m, s, f, {2 * (2 + 3 + 6), 6, {0.5, 1, 1.5}}, "box");
        const Model bare = without_pcurves(m);
        check_solid(bare, s, f, {2 * (2 + 3 + 6), 6, {0.5, 1, 1.5}}, "box without p-curves");
    }
}

TEST_CASE("a plane face with straight edges: no error to estimate, values to round-off") {
    // Every integrand on a plane is a polynomial of degree 2 at most in (u, v), integrated
    // exactly along each straight edge: a box far from the origin, whose faces have no curved
    // boundary, has nothing to estimate.
    const Frame f = random_frame(3);
    Model m;
    const SolidId s = make_box(m, f, 3, 5, 7);
    const MassTable t = solid_mass_table(m, s, Tolerance());
    REQUIRE(t.total.ok());
    for (const FaceIntegrals& fi : t.faces) {
        CHECK(fi.area_error == 0.0);
        CHECK(fi.flux_error == 0.0);
    }
    CHECK(rel(t.total.area, 2 * (15 + 21 + 35)) < 1e-14);
    CHECK(rel(t.total.volume, 105) < 1e-13);
    CHECK((t.total.centroid - f.to_world(Point3(1.5, 2.5, 3.5))).norm() < 1e-12);
}

TEST_CASE("cylinder: seam, curved boundary") {
    const double r = 2.0, h = 3.0;
    for (const unsigned seed : {0U, 7U}) {
        const Frame f = seed == 0 ? Frame() : random_frame(seed);
        Model m;
        const SolidId s = make_cylinder(m, f, r, h);
        const Expected e{2 * kPi * r * h + 2 * kPi * r * r, kPi * r * r * h, {0, 0, h / 2}};
        check_solid(m, s, f, e, "cylinder");
        check_solid(without_pcurves(m), s, f, e, "cylinder without p-curves");
    }
}

TEST_CASE("edges along a surface's parallels and rulings need no slivers when projected") {
    // A cylinder, a cone frustum and a torus, their p-curves dropped: every edge of their
    // curved faces is a circle about the axis, a seam line (a ruling) or, on the torus, a
    // meridian circle, so its projection runs along an iso-parametric line and the chords
    // are the exact boundary. A circle on a plane is no such line: its slivers stay.
    const double r = 2.0, r2 = 1.2, h = 3.0;
    const Frame f = random_frame(11);
    const auto check = [](Model m, SolidId s, double curved_area, std::size_t planes) {
        const Model projected = without_pcurves(m);
        const MassTable t = solid_mass_table(projected, s, Tolerance());
        std::size_t curved = 0, flat = 0;
        for (const FaceIntegrals& fi : t.faces) {
            REQUIRE(fi.ok());
            INFO("face " << fi.face.value() << " area " << fi.area);
            if (std::holds_alternative<Plane>(projected.face_surface(fi.face))) {
                ++flat;
                CHECK(fi.slivers > 0);
            } else {
                ++curved;
                CHECK(fi.slivers == 0);
                CHECK(rel(fi.area, curved_area) < 1e-12);
            }
        }
        CHECK(curved == 1);
        CHECK(flat == planes);
    };
    {
        Model m;
        const SolidId s = make_cylinder(m, f, r, h);
        check(m, s, 2 * kPi * r * h, 2);
    }
    {
        Model m;
        const SolidId s = make_cone(m, f, r, r2, h);
        check(m, s, kPi * (r + r2) * std::hypot(h, r - r2), 2);
    }
    {
        Model m;
        const SolidId s = make_torus(m, f, r, 0.5);
        check(m, s, 4 * kPi * kPi * r * 0.5, 0);
    }
}

TEST_CASE("a ruling a gap off its vertices keeps the strip between chord and image") {
    // A half cylinder (radius 2, height 3, a D-shaped extrusion), p-curves dropped, one of
    // its rulings moved along the circle by 0.8e-9 rad, its vertices left: less than the
    // parametric tolerance, so the chords from the vertices and the ruling's image agree
    // within it, yet the strip between them is 0.8e-9 x 3 x 2 = 4.8e-9, some 2.5e-10 of the
    // face. The image runs along an iso-line, so that strip is a straight-sided sliver: the
    // face keeps the area its edges bound (the moved ruling's), to the quadrature's accuracy.
    const double r = 2.0, h = 3.0, shift = 0.8e-9;
    const ProfileLoop d = {arc_from({r, 0}, {0, 0}), line_from({-r, 0})};
    Model m;
    const SolidId s = make_extrusion(m, Frame(), std::span(&d, 1), h);
    Model projected = without_pcurves(m);
    std::size_t moved = 0;
    for (const EdgeId e : projected.edges()) {
        const auto id = projected.edge(e).curve;
        const Curve& c = projected.curve(id);
        if (const auto* line = std::get_if<Line>(&c); line &&
                                                      std::abs(line->direction().z()) > 0.5 &&
                                                      std::abs(line->origin().x() - r) < 1e-12) {
            projected.replace_curve(
                id, Line(Point3(r * std::cos(shift), r * std::sin(shift), line->origin().z()),
                         line->direction()));
            ++moved;
        }
    }
    REQUIRE(moved == 1);
    const double area = (kPi - shift) * r * h;  // from the moved ruling round to the other
    const MassTable t = solid_mass_table(projected, s, Tolerance());
    std::size_t cylinders = 0;
    for (const FaceIntegrals& fi : t.faces) {
        if (!std::holds_alternative<CylindricalSurface>(projected.face_surface(fi.face)))
            continue;
        ++cylinders;
        REQUIRE(fi.ok());
        INFO("area off by " << fi.area - area);
        CHECK(rel(fi.area, area) < 1e-12);
    }
    CHECK(cylinders == 1);
}

TEST_CASE("a shallow circular segment: its arc is no chord of the face's other edge") {
    // A prism 100 long over the segment of a radius-23 circle cut off by a chord with a
    // sagitta of 0.05: the default chordal deviation (1e-3 of the model's size, about 0.1)
    // would draw the arc as the chord itself and leave the end faces without area.
    const double R = 23.0, sag = 0.05, h = 100.0;
    const double a = std::sqrt(2 * R * sag - sag * sag), theta = 2 * std::asin(a / R);
    const double segment = 0.5 * R * R * (theta - std::sin(theta));
    Model m;
    const ProfileLoop profile = {line_from({-a, R - sag}), arc_from({a, R - sag}, {0, 0}, true)};
    const SolidId s = make_extrusion(m, Frame(), std::span<const ProfileLoop>(&profile, 1), h);
    const MassProperties mp = solid_mass_properties(m, s, Tolerance());
    REQUIRE(mp.ok());
    CHECK(mp.volume == Approx(segment * h).epsilon(1e-9));
    CHECK(mp.area == Approx(2 * segment + h * (2 * a + R * theta)).epsilon(1e-9));
}

namespace {

// The one solid of a STEP text measured, and the face triangulations that took.
std::pair<MassProperties, std::uint64_t> measured_counting(const std::string& text) {
    const step::ImportResult r = step::import_part21(text, "mutant.step");
    REQUIRE(r.solids.size() == 1);
    const std::uint64_t before = triangulations_performed();
    MassProperties mp = solid_mass_properties(r.model, r.solids[0].solid, r.tolerance);
    return {std::move(mp), triangulations_performed() - before};
}

}  // namespace

TEST_CASE("a closed edge turned round in its loop: the crossing is the file's, found at once") {
    // flange_3 with one circle's use flipped (a closed edge, so the loop still closes): its
    // face's (u, v) image crosses itself and leaves part of itself uncovered, the same at
    // every finer sampling. Two levels tell that; all eight cost 4x each (0.47 s, 40x the
    // whole part's import and measures).
    const std::string text = test_support::replaced(test_support::fixture_text("flange_3.step"),
                                                    "#370=ORIENTED_EDGE('',*,*,#341,.T.);",
                                                    "#370=ORIENTED_EDGE('',*,*,#341,.F.);");
    const auto [mp, used] = measured_counting(text);
    const auto [plain, unused] = measured_counting(test_support::fixture_text("flange_3.step"));
    REQUIRE(mp.ok());
    REQUIRE(mp.remarks.size() == 1);
    INFO(mp.remarks[0].second);
    CHECK(mp.remarks[0].second.find("its loops as the file writes them cross (as much "
                                    "after 2 finer samplings)") != std::string::npos);
    CHECK(used <= 7 + 2);  // one per face, two more for the crossed one
    // The values stand with the doubt as their uncertainty, and the part as it should be
    // lies within it.
    INFO("area " << mp.area << " +- " << mp.area_uncertainty << ", unflipped " << plain.area);
    CHECK(mp.area_uncertainty > 0.0);
    CHECK(std::abs(mp.area - plain.area) <= mp.area_uncertainty);
    CHECK(std::abs(mp.volume - plain.volume) <= mp.volume_uncertainty);
}

TEST_CASE("an edge left out of both its faces' loops: closed along their intersection") {
    // brick_two_blends with one blend's end arc (#168, a quarter circle between the end
    // plane and the blend's cylinder) left out of both loops, as a KiCad model writes a
    // fillet: the plane's loop has a gap in the middle, the cylinder's at its end. Each closes
    // along the two surfaces' intersection, the arc, to the polygon's accuracy.
    const std::string plain = test_support::fixture_text("brick_two_blends.step");
    std::string text =
        test_support::replaced(plain, "#393=EDGE_LOOP('',(#387,#388,#389,#390,#391,#392));",
                               "#393=EDGE_LOOP('',(#387,#388,#389,#391,#392));");
    text = test_support::replaced(text, "#444=EDGE_LOOP('',(#440,#441,#442,#443));",
                                  "#444=EDGE_LOOP('',(#440,#441,#442));");
    const std::uint64_t imaged_before = analysis::measures::domains_imaged();
    const auto [mp, used] = measured_counting(text);
    const std::uint64_t imaged_between = analysis::measures::domains_imaged();
    const auto [whole, whole_used] = measured_counting(plain);
    const std::uint64_t imaged_after = analysis::measures::domains_imaged();
    REQUIRE(whole.ok());
    REQUIRE(mp.ok());
    REQUIRE(mp.remarks.size() == 2);
    for (const auto& [face, remark] : mp.remarks) {
        INFO(remark);
        CHECK_THAT(remark, Catch::Contains("an edge of a loop is missing across a gap of 1.41; "
                                           "closed along the surfaces' intersection with face"));
    }
    INFO("area " << mp.area << " +- " << mp.area_uncertainty << " against " << whole.area);
    CHECK(mp.area_uncertainty > 0.0);
    CHECK(mp.area_uncertainty < 1e-7 * whole.area);
    CHECK(std::abs(mp.area - whole.area) <= mp.area_uncertainty);
    INFO("volume " << mp.volume << " +- " << mp.volume_uncertainty << " against " << whole.volume);
    CHECK(std::abs(mp.volume - whole.volume) <= mp.volume_uncertainty);
    // No triangulation at all (the six planes and the two blends are integrated along their
    // boundary, the two with the gap too), and each face imaged once: closing costs no
    // resampling.
    CHECK(whole_used == 0);
    CHECK(used == whole_used);
    CHECK(imaged_between - imaged_before == imaged_after - imaged_between);

    // Two edges in a row left out of the plane's loop: no other face has both ends of that
    // gap, so nothing says where the boundary runs; the face is named, not guessed.
    const auto [open, n] = measured_counting(
        test_support::replaced(plain, "#393=EDGE_LOOP('',(#387,#388,#389,#390,#391,#392));",
                               "#393=EDGE_LOOP('',(#387,#388,#389,#392));"));
    REQUIRE(open.failed_faces.size() == 1);
    CHECK_THAT(open.failed_faces[0].second,
               Catch::Contains("two edges in a row of a loop do not meet"));
    CHECK(open.remarks.empty());
}

TEST_CASE("a cone apex moved off its edges: a bounded cost, and no area called complete") {
    // flange_3 with a placement's origin moved: a vertex now lies 11 mm off its edge's curve
    // (the import drops that edge), and before that check a face's (u, v) image crossed
    // itself at a tangency, what the crossing could misplace halving per finer sampling
    // (each four times the cost of the last): eight levels, 21 s.
    const std::string text = test_support::replaced(test_support::fixture_text("flange_3.step"),
                                                    "#29=CARTESIAN_POINT('',(0.,0.,10.));",
                                                    "#29=CARTESIAN_POINT('',(0.,0.,-1.));");
    const auto [mp, used] = measured_counting(text);
    CHECK_FALSE(mp.ok());
    CHECK(used <= 7 + 2 * mp.failed_faces.size());
}

TEST_CASE("a sphere whose frame is turned under its seam is not measured, rather than as 0") {
    // The seam (a great semicircle used both ways) still lies on the sphere, but no longer
    // along its period: both uses image onto one path, enclosing nothing.
    const std::string text =
        test_support::replaced(test_support::fixture_text("sphere.step"),
                               "#12=DIRECTION('',(0.,0.,1.));", "#12=DIRECTION('',(0.,-7.,1.));");
    const auto [mp, used] = measured_counting(text);
    CHECK_FALSE(mp.ok());
    REQUIRE(mp.failed_faces.size() == 1);
    CHECK(mp.failed_faces[0].second.find("its seam does not run along the surface's period") !=
          std::string::npos);
    CHECK(used <= 1);
}

TEST_CASE("a loop with an edge used against its direction is mended on import") {
    // The cube fixture with one ORIENTED_EDGE's flag flipped: the loop no longer runs end
    // to start; the importer reverses that use back, says so, and the cube measures whole.
    const std::string text = test_support::replaced(test_support::fixture_text("cube.step"),
                                                    "#269=ORIENTED_EDGE('',*,*,#114,.T.);",
                                                    "#269=ORIENTED_EDGE('',*,*,#114,.F.);");
    const step::ImportResult r = step::import_part21(text, "flipped.step");
    bool said = false;
    for (const step::ImportDiagnostic& d : r.diagnostics) {
        said = said || (d.severity == step::Severity::warning &&
                        d.message.find("#114 reversed") != std::string::npos);
    }
    CHECK(said);
    REQUIRE(r.solids.size() == 1);
    const MassProperties mp = solid_mass_properties(r.model, r.solids[0].solid, r.tolerance);
    REQUIRE(mp.ok());
    CHECK(mp.volume == Approx(1000.0).epsilon(1e-12));
    CHECK(mp.area == Approx(600.0).epsilon(1e-12));
}

TEST_CASE("cylinder without seam: a periodic band face") {
    const double r = 1.5, h = 2.0;
    const Frame f = random_frame(3);
    Model m;
    const SolidId s = make_seamless_cylinder(m, f, r, h);
    const Expected e{2 * kPi * r * h + 2 * kPi * r * r, kPi * r * r * h, {0, 0, h / 2}};
    check_solid(m, s, f, e, "seamless cylinder");
    check_solid(without_pcurves(m), s, f, e, "seamless cylinder without p-curves");
}

TEST_CASE("cone with apex, and frustum") {
    const double r = 1.5, h = 2.0;
    const double slant = std::sqrt(r * r + h * h);
    for (const bool degenerate : {true, false}) {
        const Frame f = random_frame(11);
        Model m;
        BuildOptions opt;
        opt.degenerate_pole_edges = degenerate;
        const SolidId s = make_cone(m, f, r, 0.0, h, opt);
        check_solid(m, s, f, {kPi * r * slant + kPi * r * r, kPi * r * r * h / 3, {0, 0, h / 4}},
                    degenerate ? "cone" : "cone, apex without degenerate edge");
    }
    {
        const double r1 = 2.0, r2 = 0.5;
        const double sl = std::sqrt((r1 - r2) * (r1 - r2) + h * h);
        const double vol = kPi * h * (r1 * r1 + r1 * r2 + r2 * r2) / 3;
        const double zc =
            h * (r1 * r1 + 2 * r1 * r2 + 3 * r2 * r2) / (4 * (r1 * r1 + r1 * r2 + r2 * r2));
        Model m;
        const Frame f = random_frame(12);
        const SolidId s = make_cone(m, f, r1, r2, h);
        check_solid(m, s, f, {kPi * (r1 + r2) * sl + kPi * (r1 * r1 + r2 * r2), vol, {0, 0, zc}},
                    "frustum");
    }
}

TEST_CASE("a cylinder or cone band round its axis takes one exact rule") {
    // A whole turn between two circles: its integrands are trigonometric in u and cubic at
    // most in v, which the band rule integrates exactly, in one piece. Elsewhere (the slot's
    // half-cylinder) the face is integrated along its boundary, exactly too.
    const auto band_faces = [](const Model& m, SolidId s, const Tolerance& tol) {
        const MassTable t = solid_mass_table(m, s, tol);
        std::vector<FaceIntegrals> out;
        for (const FaceIntegrals& fi : t.faces) {
            const Surface& surface = m.face_surface(fi.face);
            if (std::holds_alternative<CylindricalSurface>(surface) ||
                std::holds_alternative<ConicalSurface>(surface)) {
                out.push_back(fi);
            }
        }
        return out;
    };
    const Tolerance tol;
    const double r = 1.5, h = 2.0;
    for (const unsigned seed : {0U, 5U}) {
        const Frame f = seed == 0 ? Frame() : random_frame(seed);
        Model cyl, seamless, frustum, cone;
        const SolidId sc = make_cylinder(cyl, f, r, h);
        const SolidId ss = make_seamless_cylinder(seamless, f, r, h);
        const SolidId sf = make_cone(frustum, f, 2.0, 0.5, h);
        const SolidId sa = make_cone(cone, f, r, 0.0, h);
        const double sl = std::sqrt(1.5 * 1.5 + h * h);
        const std::pair<const Model*, SolidId> bands[] = {
            {&cyl, sc}, {&seamless, ss}, {&frustum, sf}, {&cone, sa}};
        const double areas[] = {2 * kPi * r * h, 2 * kPi * r * h, kPi * 2.5 * sl,
                                kPi * r * std::sqrt(r * r + h * h)};
        for (std::size_t k = 0; k < 4; ++k) {
            INFO("band " << k << ", seed " << seed);
            const std::vector<FaceIntegrals> faces =
                band_faces(*bands[k].first, bands[k].second, tol);
            REQUIRE(faces.size() == 1);
            CHECK(faces[0].triangles == 1);
            CHECK(faces[0].slivers == 0);
            CHECK(rel(faces[0].area, areas[k]) < 1e-13);
            CHECK(faces[0].area_error < 1e-11 * areas[k]);
        }
        // The frustum's volume and centroid to round-off: its band's flux and second
        // flux are exact too.
        const double r1 = 2.0, r2 = 0.5;
        const double vol = kPi * h * (r1 * r1 + r1 * r2 + r2 * r2) / 3;
        const double zc =
            h * (r1 * r1 + 2 * r1 * r2 + 3 * r2 * r2) / (4 * (r1 * r1 + r1 * r2 + r2 * r2));
        const MassProperties mp = solid_mass_properties(frustum, sf, tol);
        REQUIRE(mp.ok());
        CHECK(rel(mp.volume, vol) < 1e-13);
        CHECK((mp.centroid - f.to_world(Point3(0, 0, zc))).norm() < 1e-13 * h);
    }
    Model m;
    const SolidId s = make_slot(m, Frame());
    const std::vector<FaceIntegrals> half = band_faces(m, s, tol);
    REQUIRE(half.size() == 1);
    CHECK_FALSE(half[0].triangulated);  // along its boundary (see below)
    CHECK(rel(half[0].area, kPi) < 1e-13);
}

TEST_CASE("a cylinder or cone face that is no band is integrated along its boundary") {
    // Half a frustum (radius 1 at the bottom, 2 at height 2), bounded by two half circles
    // and two rulings: on a cone every integrand is a polynomial of degree 3 at most in v (the
    // radius affine in v and of one sign), so Green's theorem with the inner integral along v
    // takes 2 points there, and only the outer one, along the loop, needs refining. No
    // triangle nor sliver: its area is exact to round-off.
    const double r1 = 1.0, r2 = 2.0, h = 2.0;
    const Tolerance tol;
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const VertexId a = m.add_vertex(Point3(r1, 0, 0)), b = m.add_vertex(Point3(-r1, 0, 0));
    const VertexId c = m.add_vertex(Point3(-r2, 0, h)), d = m.add_vertex(Point3(r2, 0, h));
    const Circle bottom(Frame(), r1);
    const Circle top(Frame(Point3(0, 0, h), Vector3::UnitZ(), Vector3::UnitX()), r2);
    const EdgeId low = add_arc_edge(m, a, b, bottom, 0.0, kPi);
    const EdgeId left = add_line_edge(m, b, c);
    const EdgeId high = add_arc_edge(m, d, c, top, 0.0, kPi);
    const EdgeId right = add_line_edge(m, d, a);
    const std::vector<LoopSpec> loops = {LoopSpec{{{low, true, std::nullopt},
                                                   {left, true, std::nullopt},
                                                   {high, false, std::nullopt},
                                                   {right, true, std::nullopt}},
                                                  true}};
    const double semi_angle = std::atan((r2 - r1) / h);
    const FaceId f = add_face_from_loops(
        m, sh, m.add_surface(ConicalSurface(Frame(), r1, semi_angle)), true, loops, tol);
    const FaceId faces[] = {f};
    const MassTable t = face_mass_table(m, faces, tol, MassOptions{});
    REQUIRE(t.faces.size() == 1);
    const FaceIntegrals& fi = t.faces.front();
    REQUIRE(fi.ok());
    CHECK_FALSE(fi.triangulated);
    CHECK(fi.slivers > 0);  // the loop's pieces
    const double area = 0.5 * kPi * (r1 + r2) * std::sqrt(h * h + (r1 - r2) * (r1 - r2));
    INFO("area " << fi.area << ", want " << area << ", bound " << fi.area_error);
    CHECK(rel(fi.area, area) < 1e-13);
    CHECK(std::abs(fi.area - area) <= fi.area_error);
}

TEST_CASE("sphere: poles") {
    const double r = 1.3;
    for (const bool degenerate : {true, false}) {
        Model m;
        const Frame f = random_frame(5);
        BuildOptions opt;
        opt.degenerate_pole_edges = degenerate;
        const SolidId s = make_sphere(m, f, r, opt);
        check_solid(m, s, f, {4 * kPi * r * r, 4 * kPi * r * r * r / 3, {0, 0, 0}},
                    degenerate ? "sphere" : "sphere, poles without degenerate edges");
    }
}

TEST_CASE("torus") {
    const double R = 3.0, r = 1.0;
    Model m;
    const Frame f = random_frame(9);
    const SolidId s = make_torus(m, f, R, r);
    const Expected e{4 * kPi * kPi * R * r, 2 * kPi * kPi * R * r * r, {0, 0, 0}};
    check_solid(m, s, f, e, "torus");
    check_solid(without_pcurves(m), s, f, e, "torus without p-curves");
}

TEST_CASE("plate with holes") {
    const Frame f = random_frame(21);
    Model m;
    const SolidId s = make_two_hole_plate(m, f);
    const double holes = kPi * (1.0 + 0.25);
    const double area = 2 * (60 - holes) + 32 + 2 * kPi * 1.5;
    // Centroid: plate minus holes.
    const Vector3 cx =
        (60 * Vector3(5, 3, 0.5) - kPi * Vector3(3, 3, 0.5) - 0.25 * kPi * Vector3(7, 3, 0.5)) /
        (60 - holes);
    check_solid(m, s, f, {area, 60 - holes, cx}, "plate with holes");
    check_solid(without_pcurves(m), s, f, {area, 60 - holes, cx},
                "plate with holes without p-curves");
}

TEST_CASE("plane faces are integrated along their boundary, untriangulated, to round-off") {
    // The plate's faces are planes (its caps with two round holes, its sides) and the holes'
    // walls, whole bands: none needs a triangle. Green's theorem round a cap's loops gives
    // its area and centroid as exactly as the arcs' rules converge.
    const Frame f = random_frame(22);
    Model m;
    const SolidId s = make_two_hole_plate(m, f);
    const std::uint64_t before = triangulations_performed();
    const MassTable t = solid_mass_table(m, s, Tolerance());
    CHECK(triangulations_performed() == before);
    REQUIRE(t.total.ok());
    const double cap = 60 - kPi * (1.0 + 0.25);
    std::size_t caps = 0;
    for (const FaceIntegrals& fi : t.faces) {
        CHECK_FALSE(fi.triangulated);
        if (!std::holds_alternative<Plane>(m.face_surface(fi.face))) {
            continue;  // a hole's wall
        }
        CHECK(fi.triangles == 0);
        if (fi.slivers == 0) {
            continue;  // a side: straight edges only
        }
        ++caps;
        INFO("cap " << fi.face.value() << ": area " << fi.area << " +- " << fi.area_error);
        CHECK(rel(fi.area, cap) < 1e-14);
        CHECK(std::abs(fi.area - cap) <= fi.area_error);
        CHECK(fi.area_error < 1e-11 * cap);
        // Its centroid: the plate's (5, 3) less the holes' shares.
        const Vector3 c =
            (60 * Vector3(5, 3, 0) - kPi * Vector3(3, 3, 0) - 0.25 * kPi * Vector3(7, 3, 0)) / cap;
        const MassProperties one = face_mass_properties(m, std::span(&fi.face, 1), Tolerance());
        const Point3 local = f.to_local(one.area_centroid);
        CHECK(std::abs(local.x() - c.x()) < 1e-13);
        CHECK(std::abs(local.y() - c.y()) < 1e-13);
    }
    CHECK(caps == 2);
}

TEST_CASE("holes a sagitta away from the rim: the boundary polygon is re-sampled until simple") {
    // A disk of radius 10 whose quadrature chords (30 degrees of arc each, from the rim's
    // start at angle 0) pass 0.34 inside the rim: a slot whose top corners stand beyond the
    // chords at 60-90 and 90-120 degrees (the chords cross the slot's), and a small round
    // hole wholly between the chord at 60-90 degrees and the arc (outside the outer polygon).
    const Frame f = random_frame(47);
    const double R = 10.0, r = 0.1, d = 9.83;
    const double a = 75.0 * kPi / 180.0;
    const Point2 hole(d * std::cos(a), d * std::sin(a));
    Model m;
    const ProfileLoop outer = {arc_from({R, 0}, {0, 0})};
    const ProfileLoop slot = {line_from({-1, 9.5}), line_from({1, 9.5}), line_from({1, 9.9}),
                              line_from({-1, 9.9})};
    const ProfileLoop round = {arc_from({hole.x() + r, hole.y()}, hole)};
    const ProfileLoop loops[] = {outer, slot, round};
    const SolidId s = make_extrusion(m, f, loops, 1.0);
    const double disk = kPi * R * R, slot_area = 0.8, round_area = kPi * r * r;
    const double face = disk - slot_area - round_area;
    const double area = 2 * face + 2 * kPi * R + 4.8 + 2 * kPi * r;
    const Vector3 c = (-slot_area * Vector3(0, 9.7, 0.5) -
                       round_area * Vector3(hole.x(), hole.y(), 0.5) + disk * Vector3(0, 0, 0.5)) /
                      face;
    check_solid(m, s, f, {area, face, c}, "disk with a slot and a hole by the rim");
    check_solid(without_pcurves(m), s, f, {area, face, c},
                "disk with a slot and a hole by the rim, without p-curves");
    // The planar faces alone, with no adaptive levels and no local splits: the crossing is
    // found and mended all the same.
    MassOptions coarse;
    coarse.max_adaptive_levels = 0;
    coarse.max_quadrature_splits = 0;
    std::vector<FaceId> planes;
    for (const FaceId fc : m.faces()) {
        if (std::holds_alternative<Plane>(m.face_surface(fc)) && face_edges(m, fc).size() > 4) {
            planes.push_back(fc);
        }
    }
    REQUIRE(planes.size() == 2);
    const MassTable t = face_mass_table(m, planes, Tolerance(), coarse);
    for (const FaceIntegrals& fi : t.faces) {
        REQUIRE(fi.ok());
        CHECK(fi.crossed_chords == 0);
        CHECK(rel(fi.area, face) < kRel);
    }
}

TEST_CASE("a hole tangent to the outer boundary at its vertex keeps its slivers") {
    // The outer boundary's bottom line has a vertex where a round hole touches it (an LED
    // lens face in the KiCad library is drawn so): the hole's start lies on the outer chord
    // a round-off from that vertex, so the triangulation splits chords there, and each
    // split chord's sliver must still be counted (on the side its loop puts the face).
    const Frame f = random_frame(53);
    const double r = 2.5, gap = 1e-15;
    Model m;
    const ProfileLoop outer = {line_from({-3, -5.4}), line_from({0, -5.4}), line_from({3, -5.4}),
                               line_from({3, 0}), line_from({-3, 0})};
    const ProfileLoop hole = {arc_from({gap, -5.4}, {gap, -5.4 + r})};
    const ProfileLoop loops[] = {outer, hole};
    const SolidId s = make_extrusion(m, f, loops, 1.0);
    const double face = 6 * 5.4 - kPi * r * r;
    const double area = 2 * face + 2 * (6 + 5.4) + 2 * kPi * r;
    const Vector3 c =
        (6 * 5.4 * Vector3(0, -2.7, 0.5) - kPi * r * r * Vector3(gap, -5.4 + r, 0.5)) / face;
    check_solid(m, s, f, {area, face, c}, "plate with a hole tangent to its edge");
}

TEST_CASE("holes tangent inside the rim at its vertices: what the polygons misplace is a sliver") {
    // A KiCad inductor's base: a disk whose rim is two arcs, with two small round holes each
    // touching the rim from inside at one of its vertices. Near such a vertex the rim's
    // chords run inside the hole, so the polygons cross at every sampling; what they
    // misplace is the thin sliver between chord and hole, not the hole.
    const Frame f = random_frame(59);
    const double R = 11.7, r = 0.25;
    Model m;
    const ProfileLoop outer = {arc_from({R, 0}, {0, 0}), arc_from({-R, 0}, {0, 0})};
    const ProfileLoop right = {arc_from({R, 0}, {R - r, 0})};
    const ProfileLoop left = {arc_from({-R, 0}, {-R + r, 0})};
    const ProfileLoop loops[] = {outer, right, left};
    const SolidId s = make_extrusion(m, f, loops, 1.0);
    const double face = kPi * (R * R - 2 * r * r);
    const double area = 2 * face + 2 * kPi * R + 2 * 2 * kPi * r;
    check_solid(m, s, f, {area, face, Point3(0, 0, 0.5)}, "disk with two holes touching its rim");
}

TEST_CASE("a loop the file writes across itself: measured within its tolerance, else named") {
    // An SO package's top face as a KiCad model writes it: a rectangle whose four corners are
    // chamfers of length e folded back across the corner, so each side overruns its
    // neighbour by e and the loop crosses itself there (four ears of area e^2/2 each).
    const auto plate = [](double e) {
        const double w = 3, h = 2;
        Model m;
        make_folded_plate(m, random_frame(61), w, h, e, 1.0);
        return m;
    };
    const auto caps = [](const Model& m, const Tolerance& tol) {
        std::vector<FaceId> planes;
        for (const FaceId fc : m.faces()) {
            if (face_edges(m, fc).size() == 8) {
                planes.push_back(fc);
            }
        }
        REQUIRE(planes.size() == 2);
        return face_mass_table(m, planes, tol, MassOptions{});
    };
    const Tolerance tol = Tolerance().with_linear(1e-6);
    {
        // Ears inside the tolerance band (their area 2e^2 against 1e-6 x the perimeter) but
        // not negligible at the quadrature's accuracy: the face is measured, the ears' doubt
        // in its error bound.
        const double e = 3e-4;
        const MassTable t = caps(plate(e), tol);
        for (const FaceIntegrals& fi : t.faces) {
            INFO(fi.problem);
            REQUIRE(fi.ok());
            // Green's theorem counts the ears against the face, a triangulation for it.
            CHECK(std::abs(fi.area - 24.0) <= 2 * e * e + 1e-12);
            CHECK(fi.area_error >= 2 * e * e);
        }
    }
    {
        // Ears of 0.05: 5e-3 of area either side, far beyond what the tolerance leaves open:
        // measured with that doubt as the area's uncertainty, both readings of the ears
        // (against the face, for it) within it, and said why.
        const double e = 0.05;
        const MassTable t = caps(plate(e), tol);
        for (const FaceIntegrals& fi : t.faces) {
            INFO(fi.problem << "; area " << fi.area << " +- " << fi.area_uncertainty);
            REQUIRE(fi.ok());
            CHECK_THAT(fi.remark, Catch::Contains("as the file writes them cross"));
            CHECK(std::abs(fi.area - (24.0 - 2 * e * e)) <= fi.area_uncertainty);
            CHECK(std::abs(fi.area - (24.0 + 2 * e * e)) <= fi.area_uncertainty);
            // Conservative (each ear counted for both chords that cross there), not absurd.
            CHECK(fi.area_uncertainty < 10 * e * e);
        }
        CHECK(t.total.remarks.size() == 2);
        CHECK(t.total.area_uncertainty ==
              Approx(t.faces[0].area_uncertainty + t.faces[1].area_uncertainty));
    }
}

TEST_CASE("spherical cap trimmed by a circle") {
    const double R = 2.0, h0 = 0.8, H = R - h0;
    const Frame f = random_frame(31);
    Model m;
    const SolidId s = make_spherical_cap(m, f, R, h0);
    const double a2 = R * R - h0 * h0;
    const double vol = kPi * H * H * (3 * R - H) / 3;
    const double zc = 3 * (2 * R - H) * (2 * R - H) / (4 * (3 * R - H));  // from the centre
    check_solid(m, s, f, {2 * kPi * R * H + kPi * a2, vol, {0, 0, zc}}, "spherical cap");
}

TEST_CASE("measures are invariant under rigid motions") {
    Model a;
    const SolidId sa = make_two_hole_plate(a, Frame());
    const MassProperties ma = solid_mass_properties(a, sa, Tolerance());
    for (const unsigned seed : {101U, 102U, 103U}) {
        const Frame f = random_frame(seed);
        Model b;
        const SolidId sb = make_two_hole_plate(b, f);
        const MassProperties mb = solid_mass_properties(b, sb, Tolerance());
        CHECK(rel(mb.area, ma.area) < kRel);
        CHECK(rel(mb.volume, ma.volume) < kRel);
        CHECK((mb.centroid - f.to_world(ma.centroid)).norm() < kRel * 10);
    }
}

TEST_CASE("validator hook: shell volume sign") {
    Model m;
    const SolidId s = make_box(m, Frame(), 1, 1, 1);
    const ShellId sh = m.solid(s).first_shell;
    const auto v = shell_volume(m, sh, Tolerance());
    REQUIRE(v);
    CHECK(*v == Approx(1.0).epsilon(1e-12));
    CheckOptions opt;
    opt.shell_volume = [](const Model& mm, ShellId id) {
        return shell_volume(mm, id, Tolerance());
    };
    CHECK(check(m, Tolerance(), opt).empty());
    // Inverting every face makes the volume negative.
    for (const FaceId fc : m.faces()) {
        m.set_face_sense(fc, !m.face(fc).same_sense);
    }
    const auto vi = shell_volume(m, sh, Tolerance());
    REQUIRE(vi);
    CHECK(*vi == Approx(-1.0).epsilon(1e-12));
}

TEST_CASE("mass table: per-face integrals of one pass, as face_area gives them") {
    Model m;
    const SolidId s = make_torus(m, random_frame(46), 3.0, 1.0);
    Model p;
    const SolidId plate = make_box(p, random_frame(47), 2, 3, 1);
    for (const auto& [model, solid] : {std::pair<const Model*, SolidId>{&m, s}, {&p, plate}}) {
        std::vector<FaceId> faces;
        for (const ShellId sh : solid_shells(*model, solid)) {
            for (const FaceId f : shell_faces(*model, sh))
                faces.push_back(f);
        }
        const MassTable t = face_mass_table(*model, faces, Tolerance());
        const MassProperties mp = solid_mass_properties(*model, solid, Tolerance());
        REQUIRE(t.faces.size() == faces.size());
        CHECK(t.total.area == mp.area);
        CHECK(t.total.volume == mp.volume);
        double sum = 0.0;
        for (std::size_t i = 0; i < faces.size(); ++i) {
            REQUIRE(t.faces[i].ok());
            sum += t.faces[i].area;
            const auto alone = analysis::measures::face_area(*model, faces[i], Tolerance());
            REQUIRE(alone);
            CHECK(std::abs(t.faces[i].area - *alone) <= 1e-14 * *alone);
        }
        CHECK(std::abs(sum - t.total.area) <= 1e-14 * t.total.area);
    }
}
