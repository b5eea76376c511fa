// The quadrature where it is hardest: B-spline faces (whole patches, near rectangles, trimmed
// inside their patch, kinked at knot lines, edges beside the patch) and the refinement and
// error estimate that decide when a face is done.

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

TEST_CASE("B-spline patch reproducing a plane region") {
    const double r = 0.3;
    const Frame f = random_frame(41);
    Model m;
    const FaceId face = make_bspline_disk(m, f, r);
    const Tolerance tol;
    const auto a = analysis::measures::face_area(m, face, tol);
    REQUIRE(a);
    CHECK(rel(*a, kPi * r * r) < kRel);
}

TEST_CASE("quadrature converges monotonically under refinement") {
    // Torus: the integrand is trigonometric in both angles; with few Gauss points per
    // triangle the error must fall at every step until round-off.
    const double R = 3.0, r = 1.0;
    Model m;
    const SolidId s = make_torus(m, Frame(), R, r);
    const double want = 2 * kPi * kPi * R * r * r;
    double prev = std::numeric_limits<double>::infinity();
    for (int n = 1; n <= 6; ++n) {
        MassOptions opt;
        opt.gauss_points = n;
        opt.max_adaptive_levels = 0;  // the fixed rule's convergence, not the adaptive result
        opt.max_quadrature_splits = 0;
        const double err = rel(solid_mass_properties(m, s, Tolerance(), opt).volume, want);
        INFO("gauss points " << n << ": relative error " << err);
        if (prev > 1e-13) {
            CHECK(err < prev);
        }
        prev = err;
    }
    // Under mesh refinement at a fixed low order: the refinement inserts centroids, so the
    // triangulations are not nested and only the overall decrease is asserted.
    double coarse = 0.0, fine = 0.0;
    for (const double dev : {0.05, 0.00075}) {
        MassOptions opt;
        opt.gauss_points = 2;
        opt.max_adaptive_levels = 0;
        opt.max_quadrature_splits = 0;
        opt.tessellation.chordal_deviation = dev;
        const double err = rel(solid_mass_properties(m, s, Tolerance(), opt).volume, want);
        (dev > 0.01 ? coarse : fine) = err;
    }
    CHECK(fine < 1e-2 * coarse);
}

TEST_CASE("quadrature order refinement on a trimmed B-spline face and a sphere") {
    const double r = 0.3;
    Model m;
    const FaceId face = make_bspline_disk(m, random_frame(43), r);
    Model ms;
    const SolidId sphere = make_sphere(ms, random_frame(44), 1.0);
    double prev_a = std::numeric_limits<double>::infinity();
    double prev_s = prev_a;
    for (int n = 1; n <= 7; ++n) {
        MassOptions opt;
        opt.gauss_points = n;
        const double ea =
            rel(*analysis::measures::face_area(m, face, Tolerance(), opt), kPi * r * r);
        const double es = rel(solid_mass_properties(ms, sphere, Tolerance(), opt).area, 4 * kPi);
        INFO("gauss points " << n << ": B-spline disk " << ea << ", sphere " << es);
        // The B-spline disk levels off near 1e-10 (its boundary is found by point
        // inversion, not written as a p-curve): monotone down to 1e-9.
        if (prev_a > 1e-9) {
            CHECK(ea < prev_a);
        }
        if (prev_s > 1e-13) {
            CHECK(es < prev_s);
        }
        prev_a = ea;
        prev_s = es;
    }
}

TEST_CASE("the error bound follows the rules' convergence, not the lower rule's error") {
    // Where three rules (8, 6 and 4 points) converge geometrically, the 8-point value's
    // error is about the rate times the last difference: far below the plain difference of
    // the two upper rules, which is the 6-point rule's error. The bound covers the actual
    // error (round-off included) and lies far inside the accuracy target, so no piece is
    // split for nothing: the quadrature keeps the triangulation's triangles.
    const auto check = [](const Model& m, SolidId solid, double area, const char* what) {
        MassOptions fixed;
        fixed.max_quadrature_splits = 0;
        const MassProperties mp = solid_mass_properties(m, solid, Tolerance());
        const MassProperties unsplit = solid_mass_properties(m, solid, Tolerance(), fixed);
        INFO(what << ": area off by " << std::abs(mp.area - area) << ", bound " << mp.area_error
                  << "; " << mp.triangles << " triangles, " << unsplit.triangles
                  << " before refinement");
        REQUIRE(mp.ok());
        CHECK(std::abs(mp.area - area) <= mp.area_error);
        CHECK(mp.area_error <= 0.1 * kDefaultRelativeAccuracy * area);
        CHECK(mp.triangles == unsplit.triangles);
    };
    Model sphere;
    const SolidId s = make_sphere(sphere, random_frame(48), 1.0);
    check(sphere, s, 4 * kPi, "sphere");
    Model torus;
    const SolidId t = make_torus(torus, random_frame(49), 3.0, 1.0);
    check(torus, t, 4 * kPi * kPi * 3.0, "torus");
}

TEST_CASE("box whose top face lies on a B-spline surface (projected boundary)") {
    // A bicubic patch on the plane z = 1 over [-0.2, 1.3]^2, non-affinely parametrised,
    // normal +z.
    const Frame fr(Point3(-0.2, -0.2, 1.0), Vector3::UnitZ(), Vector3::UnitX());
    const BSplineSurface bs = planar_bspline(fr);
    std::vector<Point3> poles = bs.poles();
    for (Point3& p : poles) {
        p.x() = -0.2 + 1.5 * (p.x() + 0.2);
        p.y() = -0.2 + 1.5 * (p.y() + 0.2);
    }
    Model m;
    const SolidId s =
        make_box_with_bspline_top(m, BSplineSurface(3, 3, bs.u_knots(), bs.v_knots(), 4, 4, poles));
    const MassProperties mp = solid_mass_properties(m, s, Tolerance());
    REQUIRE(mp.ok());
    CHECK(rel(mp.area, 6.0) < kRel);
    CHECK(rel(mp.volume, 1.0) < kRel);
    CHECK((mp.centroid - Point3(0.5, 0.5, 0.5)).norm() < kRel);
    CHECK(mesh_edge_use(tessellate(m, Tolerance())).watertight());
}

TEST_CASE("an untrimmed B-spline face is integrated cell by cell of its knot grid") {
    // The unit box's top face on a patch that covers exactly the unit square, (u, v) ->
    // (x(u), y(v), 1) with x of degree 3 over two spans and y of degree 2 over two, neither
    // affine: the face's domain is the patch's whole rectangle, so its four knot cells take
    // a tensor-product rule each, with no triangles and no slivers. x' y' is of degree 3,
    // which the fixed rule integrates exactly: area, volume and centroid to round-off.
    const double xs[] = {0.0, 0.1, 0.5, 0.7, 1.0};
    const double ys[] = {0.0, 0.3, 0.8, 1.0};
    const std::vector<Point3> poles = grid_poles(xs, ys, 1.0);
    Model m;
    const SolidId s = make_box_with_bspline_top(
        m,
        BSplineSurface(3, 2, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {0, 0, 0, 0.4, 1, 1, 1}, 5, 4, poles));
    MassOptions fixed;
    fixed.max_quadrature_splits = 0;
    const MassProperties mp = solid_mass_properties(m, s, Tolerance(), fixed);
    check_unit_box_exactly(mp);
    const MassTable t = solid_mass_table(m, s, Tolerance(), fixed);
    bool seen = false;
    for (const FaceIntegrals& fi : t.faces) {
        if (std::holds_alternative<BSplineSurface>(m.face_surface(fi.face))) {
            seen = true;
            CHECK(fi.triangles == 4);  // the cells: the patch's 2 x 2 spans
            CHECK(rel(fi.area, 1.0) < 1e-13);
        }
    }
    CHECK(seen);
    // Degrees 5 x 4 (beyond the power-form patches: the cells' grids are evaluated with the
    // sums over the poles factored), two spans by one, x' y' of degree 4 x 3.
    const double xs5[] = {0.0, 0.05, 0.2, 0.45, 0.6, 0.8, 1.0};
    const double ys4[] = {0.0, 0.1, 0.5, 0.9, 1.0};
    Model m5;
    const SolidId s5 = make_box_with_bspline_top(
        m5, BSplineSurface(5, 4, {0, 0, 0, 0, 0, 0, 0.5, 1, 1, 1, 1, 1, 1},
                           {0, 0, 0, 0, 0, 1, 1, 1, 1, 1}, 7, 5, grid_poles(xs5, ys4, 1.0)));
    const MassTable t5 = solid_mass_table(m5, s5, Tolerance(), fixed);
    REQUIRE(t5.total.faces == 6);
    CHECK(rel(t5.total.area, 6.0) < 1e-13);
    CHECK(rel(t5.total.volume, 1.0) < 1e-13);
    for (const FaceIntegrals& fi : t5.faces) {
        if (std::holds_alternative<BSplineSurface>(m5.face_surface(fi.face))) {
            CHECK(fi.triangles == 2);
            CHECK(rel(fi.area, 1.0) < 1e-13);
        }
    }
}

TEST_CASE("a B-spline face whose loop runs just inside its patch's sides: knot cells and slivers") {
    // The unit box's top face on a patch of the plane z = 1 that reaches 0.002 beyond the
    // unit square, its inner poles moved about in the plane: the square's edges, found by
    // projection, run as curves a little inside the patch's sides (nearer than 1 % of its
    // extent, farther than any tolerance). The face is the patch's 2 x 2 knot cells, each
    // with a tensor-product rule, and between the cells' outer sides and the boundary a
    // sliver per boundary piece; the square's triangles (cut along the knot lines) are not
    // needed. Area, volume and centroid are the unit box's to the accuracy target.
    const double xs[] = {-0.002, 0.1, 0.5, 0.7, 1.002};
    const double ys[] = {-0.002, 0.3, 0.8, 1.002};
    std::vector<Point3> poles = grid_poles(xs, ys, 1.0);
    for (int i = 1; i < 4; ++i) {
        for (int j = 1; j < 3; ++j) {
            Point3& p = poles[static_cast<std::size_t>(i * 4 + j)];
            p.x() += 0.02 * std::sin(3.0 * i + j);
            p.y() += 0.02 * std::cos(2.0 * i - j);
        }
    }
    Model m;
    const SolidId s = make_box_with_bspline_top(
        m,
        BSplineSurface(3, 2, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {0, 0, 0, 0.4, 1, 1, 1}, 5, 4, poles));
    const MassTable t = solid_mass_table(m, s, Tolerance());
    REQUIRE(t.total.ok());
    CHECK(rel(t.total.area, 6.0) < 1e-10);
    CHECK(rel(t.total.volume, 1.0) < 1e-10);
    CHECK((t.total.centroid - Point3(0.5, 0.5, 0.5)).norm() < 1e-10);
    bool seen = false;
    for (const FaceIntegrals& fi : t.faces) {
        if (std::holds_alternative<BSplineSurface>(m.face_surface(fi.face))) {
            seen = true;
            CHECK(fi.triangles == 4);  // the cells, none split
            CHECK(fi.slivers >= 4);    // at least one per side
            CHECK(std::abs(fi.area - 1.0) <= fi.area_error + 1e-13);
        }
    }
    CHECK(seen);
    // Each edge sampled in 6 chords: a side's chords are one sliver, cut only where the
    // boundary crosses the knot line across that side (two pieces a side), not 6 or more.
    MassOptions finer;
    finer.tessellation.edge_subdivision = 6;
    const MassTable tf = solid_mass_table(m, s, Tolerance(), finer);
    REQUIRE(tf.total.ok());
    CHECK(rel(tf.total.area, 6.0) < 1e-10);
    CHECK(rel(tf.total.volume, 1.0) < 1e-10);
    CHECK((tf.total.centroid - Point3(0.5, 0.5, 0.5)).norm() < 1e-10);
    for (const FaceIntegrals& fi : tf.faces) {
        if (std::holds_alternative<BSplineSurface>(m.face_surface(fi.face))) {
            CHECK(fi.slivers >= 8);
            CHECK(fi.slivers < 4 * 6);
            CHECK(std::abs(fi.area - 1.0) <= fi.area_error + 1e-13);
        }
    }
}

TEST_CASE("a B-spline face trimmed inside its patch keeps its triangles and slivers") {
    // The same patch stretched beyond the square: the top face's loop runs inside the patch,
    // not along its sides, so it is no whole rectangle.
    const double xs[] = {-0.2, 0.1, 0.5, 0.7, 1.3};
    const double ys[] = {-0.2, 0.3, 0.8, 1.3};
    const std::vector<Point3> poles = grid_poles(xs, ys, 1.0);
    Model m;
    const SolidId s = make_box_with_bspline_top(
        m,
        BSplineSurface(3, 2, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {0, 0, 0, 0.4, 1, 1, 1}, 5, 4, poles));
    const MassProperties mp = solid_mass_properties(m, s, Tolerance());
    REQUIRE(mp.ok());
    CHECK(rel(mp.area, 6.0) < kRel);
    CHECK(rel(mp.volume, 1.0) < kRel);
}

TEST_CASE("a B-spline face whose parametrisation kinks at a knot line: triangles cut there") {
    // The unit box's top face on a degree-1 patch of the plane z = 1 whose x(u) bends at the
    // interior knot u = 1/2 (x' = 1.6 before, 1.4 after): the area element jumps across the
    // knot line, which crosses both triangles of the square. Cut along it, the fixed rule
    // (no refinement at all) is exact to round-off; across it, a Gauss rule errs by ~1e-3.
    const double xs[] = {-0.2, 0.6, 1.3}, ys[] = {-0.2, 1.3};
    const std::vector<Point3> poles = grid_poles(xs, ys, 1.0);
    Model m;
    const SolidId s = make_box_with_bspline_top(
        m, BSplineSurface(1, 1, {0, 0, 0.5, 1, 1}, {0, 0, 1, 1}, 3, 2, poles));
    MassOptions fixed;
    fixed.max_quadrature_splits = 0;
    fixed.max_adaptive_levels = 0;
    const MassProperties mp = solid_mass_properties(m, s, Tolerance(), fixed);
    check_unit_box_exactly(mp);
}

TEST_CASE(
    "a curved boundary across a knot line where the parametrisation kinks: its slivers cut there") {
    // A disk of radius 0.3 about (0.5, 0.5) on the degree-1 patch of the plane z = 0 whose
    // x(u) bends at u = 1/2 (x = 0.6), its circle found by projection: the circle crosses the
    // knot line twice, and the slivers between the chords and the circle there have an
    // integrand that kinks along the line, which two Gauss rules can agree on while both are
    // wrong. Cut along the line, the area meets the accuracy target and its bound covers it.
    const double xs[] = {-0.2, 0.6, 1.3}, ys[] = {-0.2, 1.3};
    const std::vector<Point3> poles = grid_poles(xs, ys, 0.0);
    Model m;
    const ShellId shell = m.add_shell(SolidId(), false);
    const SurfaceId surface =
        m.add_surface(BSplineSurface(1, 1, {0, 0, 0.5, 1, 1}, {0, 0, 1, 1}, 3, 2, poles));
    const double r = 0.3;
    const Circle c(Frame(Point3(0.5, 0.5, 0.0), Vector3::UnitZ(), Vector3::UnitX()), r);
    const VertexId v = m.add_vertex(c.point(0.0));
    const EdgeId e = add_arc_edge(m, v, v, c, 0.0, 2 * kPi);
    const LoopSpec loop[] = {{{{e, true, std::nullopt}}, true}};
    const FaceId faces[] = {add_face_from_loops(m, shell, surface, true, loop, Tolerance())};
    const MassTable t = face_mass_table(m, faces, Tolerance());
    REQUIRE(t.faces.size() == 1);
    const FaceIntegrals& fi = t.faces[0];
    REQUIRE(fi.ok());
    const double area = kPi * r * r;
    INFO("area off by " << std::abs(fi.area - area) << ", bound " << fi.area_error);
    CHECK(std::abs(fi.area - area) <= fi.area_error);
    CHECK(rel(fi.area, area) < kDefaultRelativeAccuracy);
}

TEST_CASE("local refinement: splitting the pieces whose two rules disagree most") {
    // A sphere at 3 Gauss points per direction: the rule on the quadrature triangulation is
    // off by more than 1e-9. Splitting the pieces whose two rules disagree most, without
    // re-triangulating, brings the error down by orders of magnitude, and the reported
    // error (a conservative bound) still covers the true one.
    Model m;
    const SolidId s = make_sphere(m, random_frame(45), 1.0);
    MassOptions opt;
    opt.gauss_points = 3;
    opt.max_adaptive_levels = 0;
    MassOptions fixed = opt;
    fixed.max_quadrature_splits = 0;
    const MassProperties coarse = solid_mass_properties(m, s, Tolerance(), fixed);
    const MassProperties refined = solid_mass_properties(m, s, Tolerance(), opt);
    REQUIRE(coarse.ok());
    REQUIRE(refined.ok());
    const double area0 = rel(coarse.area, 4 * kPi), area1 = rel(refined.area, 4 * kPi);
    const double vol0 = rel(coarse.volume, 4 * kPi / 3), vol1 = rel(refined.volume, 4 * kPi / 3);
    INFO("fixed rule: area " << area0 << ", volume " << vol0 << "; refined: area " << area1
                             << ", volume " << vol1);
    CHECK(area0 > 1e-9);
    CHECK(area1 < 1e-2 * area0);
    CHECK(vol1 < 0.5 * vol0);
    CHECK(refined.triangles > coarse.triangles);
    CHECK(std::abs(refined.area - 4 * kPi) <= refined.area_error);
    CHECK(std::abs(refined.volume - 4 * kPi / 3) <= refined.volume_error);
}

TEST_CASE("a face whose edges leave its patch: the image runs along the patch border") {
    // The box's top face on a bilinear patch of z = 1 whose upper border is the slanted line
    // y = 0.82 + 0.1 x: the top edge (y = 1) lies off the patch and projects onto the border,
    // the side edges cross it (a kink in their images). The face is the square's part below
    // the border, of area 0.87; along the border the image's parameter there stays fixed, and
    // the pieces are split where the images meet it.
    const std::vector<Point3> poles = {
        {-0.2, -0.2, 1.0}, {-0.2, 0.8, 1.0}, {1.3, -0.2, 1.0}, {1.3, 0.95, 1.0}};
    Model m;
    make_box_with_bspline_top(m, BSplineSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, poles));
    FaceId top;
    for (const FaceId f : m.faces()) {
        if (std::holds_alternative<BSplineSurface>(m.face_surface(f)))
            top = f;
    }
    REQUIRE(top.valid());
    const auto a = analysis::measures::face_area(m, top, Tolerance());
    REQUIRE(a);
    INFO("relative error " << rel(*a, 0.87));
    CHECK(rel(*a, 0.87) < 1e-12);
}

TEST_CASE("a knot cell short of the accuracy is raised past the full order before any split") {
    // The cylinder's side as two NURBS halves, each on a patch running 10 degrees past the cut:
    // near rectangles, integrated over their knot cells with slivers along the sides. A cell
    // is one rational piece, smooth throughout: two points more per direction converge it
    // where the four quarters of a split (each as costly as the cell) were needed before.
    const double r = 10.0, h = 20.0;
    const std::filesystem::path file =
        test_support::source_dir() / "fixtures" / "step" / "cylinder_nurbs_halves.step";
    const step::ImportResult imported = step::import_file(file);
    REQUIRE(imported.model.solids().begin() != imported.model.solids().end());
    const Model& m = imported.model;
    const SolidId solid = *m.solids().begin();
    MassOptions unrefined;
    unrefined.max_quadrature_splits = 0;
    const MassTable refined = solid_mass_table(m, solid, imported.tolerance);
    const MassTable fixed = solid_mass_table(m, solid, imported.tolerance, unrefined);
    REQUIRE(refined.faces.size() == fixed.faces.size());
    double area = 0.0, error = 0.0;
    std::size_t bspline_faces = 0;
    for (std::size_t i = 0; i < refined.faces.size(); ++i) {
        const FaceIntegrals& fi = refined.faces[i];
        if (!std::holds_alternative<BSplineSurface>(m.face_surface(fi.face))) {
            continue;
        }
        ++bspline_faces;
        REQUIRE(fi.ok());
        INFO("face " << fi.face.index() << ": " << fi.triangles << " cells, "
                     << fixed.faces[i].triangles << " before refinement");
        CHECK(fi.triangles == fixed.faces[i].triangles);
        area += fi.area;
        error += fi.area_error;
    }
    CHECK(bspline_faces == 2);
    const double want = 2.0 * kPi * r * h;
    INFO("side " << area << " +- " << error << ", want " << want);
    CHECK(std::abs(area - want) <= error);
    CHECK(error <= 0.1 * kDefaultRelativeAccuracy * want);
}

TEST_CASE(
    "a B-spline face integrated by its knot cells is not triangulated, and its box still "
    "reaches inside it") {
    // The same halves: each half's side is a near rectangle of knot cells, so it needs no
    // triangles for its integrals.
    const double r = 10.0, h = 20.0;
    const std::filesystem::path file =
        test_support::source_dir() / "fixtures" / "step" / "cylinder_nurbs_halves.step";
    const step::ImportResult imported = step::import_file(file);
    const Model& m = imported.model;
    const FaceMeasures faces(m, imported.tolerance);
    const std::uint64_t before = triangulations_performed();
    faces.measure_all();
    std::size_t bspline_faces = 0, triangulated = 0;
    for (const FaceId f : m.faces()) {
        const FaceIntegrals fi = faces.integrals(f);
        REQUIRE(fi.ok());
        triangulated += fi.triangulated ? 1 : 0;
        if (std::holds_alternative<BSplineSurface>(m.face_surface(f))) {
            ++bspline_faces;
            CHECK_FALSE(fi.triangulated);
            CHECK(std::abs(fi.area - kPi * r * h) <= fi.area_error + 1e-12 * kPi * r * h);
        }
    }
    CHECK(bspline_faces == 2);
    CHECK(triangulations_performed() - before == triangulated);

    // A unit box whose top is a bicubic patch over the square, its inner poles raised: a
    // whole rectangle of one cell, whose top (z = 1 + 0.5 (3/4)^2 at the middle) lies inside
    // the face, away from every edge (all at z = 1). Its box finds it from the cell's starts.
    const Tolerance tol(1e-7, 1e-9, 1e-9);
    const std::vector<double> k = {0, 0, 0, 0, 1, 1, 1, 1};
    std::vector<Point3> poles;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            const bool inner = i > 0 && i < 3 && j > 0 && j < 3;
            poles.emplace_back(i / 3.0, j / 3.0, inner ? 1.5 : 1.0);
        }
    }
    Model bump;
    make_box(bump, Frame(), 1, 1, 1);
    FaceId top;
    for (const FaceId f : bump.faces()) {
        const auto& pl = std::get<Plane>(bump.face_surface(f));
        const Vector3 outward = bump.face(f).same_sense ? pl.normal() : Vector3(-pl.normal());
        top = outward.z() > 0.5 ? f : top;
    }
    REQUIRE(top.valid());
    bump.replace_surface(bump.face(top).surface, BSplineSurface(3, 3, k, k, 4, 4, poles));
    bump.set_face_sense(top, true);  // Su x Sv is +z, outward
    for (const LoopId l : face_loops(bump, top)) {
        for (const HalfEdgeId he : loop_half_edges(bump, l)) {
            bump.set_pcurve(he, PCurveId());
        }
    }
    const FaceMeasures bumped(bump, tol);
    CHECK_FALSE(bumped.integrals(top).triangulated);
    const Box3 box = bumped.face_box(top);
    CHECK(std::abs(box.max().z() - (1.0 + 0.5 * 0.5625)) <= 1e-9);
    CHECK(std::abs(box.min().z() - 1.0) <= 1e-9);
}
