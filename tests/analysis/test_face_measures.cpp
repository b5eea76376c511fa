// Every face measured once per model: the analyses `analyze` runs (info's measures and
// boxes, the validator's shell volumes, the small-face rule, the partial sweep's areas and
// boxes, the symmetry's face areas) read one measures::FaceMeasures, and the values it gives
// are those of the per-call measures.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "analyze.hpp"
#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/catalog.hpp"
#include "brepscope/kernel/nurbs_construction.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "measures/boundary_curve.hpp"
#include "measures/knot_lines.hpp"
#include "measures/periods.hpp"
#include "measures/quadrature_rules.hpp"
#include "measures/quadrature_sums.hpp"

using namespace brepscope;
using analysis::measures::FaceMeasures;
using analysis::measures::triangulations_performed;

namespace {

std::size_t face_count(const topology::Model& m) {
    std::size_t n = 0;
    for (const topology::FaceId f : m.faces()) {
        (void)f;
        ++n;
    }
    return n;
}

// What `analyze` runs on a model, all of it reading `part`.
void analyse_all(const topology::Model& m, const Tolerance& tol,
                 const analysis::PartAnalysis& part) {
    const FaceMeasures& faces = part.measures();
    analysis::ComplexityOptions o;
    o.element_size = 1.0;
    o.tolerance = tol;
    o.part = &part;
    const analysis::ComplexityAnalysis ca(m, o);
    std::vector<analysis::PlacedSolid> placed;
    for (const topology::SolidId s : m.solids()) {
        (void)ca.analyze(s);
        (void)faces.solid_table(s);
        (void)faces.solid_box(s);
        placed.push_back({s, Transform::Identity()});
    }
    analysis::SymmetryOptions so;
    so.part = &part;
    const analysis::ModelSymmetry sym = analysis::analyze_symmetry(m, placed, so, tol);
    // One maximal view for the complexity and the symmetry.
    CHECK(sym.view.get() == part.maximal_view().get());
    CHECK(ca.view().maximal() == part.maximal_view().get());
}

Frame level_frame(double z) {
    return Frame(Point3(0, 0, z), Vector3::UnitZ(), Vector3::UnitX());
}

// A band of radius r, z in [0, h], on `surface`, bounded by two whole NURBS circles that
// start at 90 degrees (the surface's own seam, if any, is at angle 0).
topology::FaceId circle_band(topology::Model& m, const Surface& surface, double r, double h,
                             const Tolerance& tol) {
    const double pi = std::numbers::pi;
    const topology::ShellId sh = m.add_shell(topology::SolidId(), false);
    const topology::VertexId vb = m.add_vertex(Point3(0, r, 0)), vt = m.add_vertex(Point3(0, r, h));
    const auto circle = [&](topology::VertexId v, double z) {
        return m.add_edge(v, v,
                          m.add_curve(nurbs_arc(level_frame(z), r, pi / 2, pi / 2 + 2 * pi, tol)),
                          {0.0, 1.0});
    };
    const topology::EdgeId low = circle(vb, 0.0), high = circle(vt, h);
    const std::vector<topology::LoopSpec> loops = {
        topology::LoopSpec{{{low, true, std::nullopt}}, true},
        topology::LoopSpec{{{high, false, std::nullopt}}, false}};
    return topology::add_face_from_loops(m, sh, m.add_surface(surface), true, loops, tol);
}

}  // namespace

TEST_CASE("the whole analysis of a fixture triangulates and images each face once",
          "[measures][session][fixtures]") {
    const Tolerance tol(1e-7, 1e-9, 1e-9);
    std::size_t merged_faces = 0;  // maximal faces that merged file faces, over the catalog
    std::uint64_t edge_loops = 0, self_imaged = 0;                 // over the catalog
    std::uint64_t whole_bands = 0, by_boundary = 0, by_cells = 0;  // over the catalog
    for (const fixtures::Fixture& fx : fixtures::catalog()) {
        const topology::Model m = fx.build_as_imported();
        INFO(fx.name << ": " << face_count(m) << " faces");
        const std::uint64_t before = triangulations_performed();
        const std::uint64_t imaged_before = analysis::measures::domains_imaged();
        const analysis::PartAnalysis part(m, tol);
        // The validator reads the loops from those domains: it images itself only the
        // loops whose domain reads them otherwise than the file writes them.
        const std::uint64_t loops_before = topology::uv_loops_imaged();
        (void)part.diagnostics();
        const std::uint64_t validator_loops = topology::uv_loops_imaged() - loops_before;
        analyse_all(m, tol, part);
        // Each face triangulated once, but for the whole bands round a cylinder's or cone's
        // axis, which the quadrature integrates by a rule of its own, the plane faces,
        // integrated along their boundary, and the B-spline faces integrated by their knot
        // cells: all untriangulated.
        std::uint64_t triangulated = 0;
        for (const topology::FaceId f : m.faces()) {
            const bool with_triangles = part.measures().integrals(f).triangulated;
            triangulated += with_triangles ? 1 : 0;
            const bool plane = std::holds_alternative<Plane>(m.face_surface(f));
            const bool bspline = std::holds_alternative<BSplineSurface>(m.face_surface(f));
            whole_bands += with_triangles || plane || bspline ? 0 : 1;
            by_boundary += !with_triangles && plane ? 1 : 0;
            by_cells += !with_triangles && bspline ? 1 : 0;
        }
        CHECK(triangulations_performed() - before == triangulated);
        if (fx.name == "cylinder") {
            CHECK(triangulated == 0);  // its two discs are planes; its wall is a whole band
        }
        std::uint64_t declined = 0;
        for (const topology::FaceId f : m.faces()) {
            for (const topology::LoopId l : topology::face_loops(m, f)) {
                declined += m.loop(l).first.valid() && !part.measures().loop_image(l) ? 1 : 0;
            }
        }
        CHECK(validator_loops == declined);
        self_imaged += validator_loops;
        for (const topology::FaceId f : m.faces()) {
            for (const topology::LoopId l : topology::face_loops(m, f)) {
                edge_loops += m.loop(l).first.valid() ? 1 : 0;
            }
        }
        // Each face imaged in (u, v) once, by its triangulation: the faces' sides in both
        // views are the quadrature's reading (a merged maximal face keeps its lowest file
        // face's surface and sense, topology::MaximalView).
        const analysis::ViewedModel& maximal = part.viewed(analysis::TopologyView::maximal);
        for (const topology::FaceId f : maximal.model().faces()) {
            merged_faces += maximal.original_faces(f).size() > 1 ? 1 : 0;
        }
        CHECK(analysis::measures::domains_imaged() - imaged_before == face_count(m));
        // Asked again, everything is already there.
        const std::uint64_t after = triangulations_performed();
        const std::uint64_t imaged_after = analysis::measures::domains_imaged();
        analyse_all(m, tol, part);
        CHECK(triangulations_performed() == after);
        CHECK(analysis::measures::domains_imaged() == imaged_after);
        // The sides so read are those each view face's own loops give.
        for (const analysis::TopologyView view :
             {analysis::TopologyView::file, analysis::TopologyView::maximal}) {
            const topology::Model& vm = part.viewed(view).model();
            const analysis::measures::FaceSides own(vm, tol);
            for (const topology::FaceId f : vm.faces()) {
                CHECK(part.sides(view).along_surface_normal(vm, f) ==
                      own.along_surface_normal(vm, f));
            }
        }
    }
    CHECK(merged_faces > 0);  // the catalog has split faces that the maximal view merges
    CHECK(whole_bands > 0);   // and holes' walls
    CHECK(by_boundary > 0);   // and plane faces
    CHECK(by_cells > 0);      // and B-spline patches
    // Most loops are read from the domains (the rest: poles, seamless bands, closed
    // B-splines, which the validator images its own way).
    INFO(self_imaged << " of " << edge_loops << " edge loops imaged by the validator itself");
    CHECK(self_imaged * 4 < edge_loops);
    CHECK(self_imaged > 0);
}

TEST_CASE("analyze on a fixture's STEP file triangulates each face once",
          "[measures][session][cli]") {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    const std::filesystem::path root = src ? src : BREPSCOPE_TEST_SOURCE_DIR;
    for (const char* name : {"rounded_brick", "half_sphere"}) {
        const auto file = (root / "fixtures" / "step" / (std::string(name) + ".step")).string();
        REQUIRE(std::filesystem::exists(file));
        // The faces that need triangles: all but the whole bands, the faces integrated along
        // their boundary (planes, cylinders, cones) and the B-spline faces integrated by
        // their knot cells (blade_hub_5's blades: none of its faces is triangulated).
        const step::ImportResult imported = step::import_file(file);
        const analysis::PartAnalysis part(imported.model, imported.tolerance);
        std::size_t faces = 0, triangulated = 0;
        for (const topology::FaceId f : imported.model.faces()) {
            ++faces;
            triangulated += part.measures().integrals(f).triangulated ? 1 : 0;
        }
        INFO(triangulated << " of " << faces << " faces triangulated");
        CHECK(triangulated > 0);
        for (const std::string_view threads : {"1", "2"}) {
            INFO(name << " on " << threads << " threads");
            std::ostringstream out, err;
            const std::string_view args[] = {file, "--json", "--threads", threads};
            const std::uint64_t before = triangulations_performed();
            CHECK(cli::run_analyze(args, out, err) == 0);
            CHECK(triangulations_performed() - before == triangulated);
        }
    }
}

TEST_CASE("faces measured once give the per-call measures' values",
          "[measures][session][fixtures]") {
    const Tolerance tol(1e-7, 1e-9, 1e-9);
    for (const char* name : {"bossed_hub_9", "tangent_cusp_7b", "sphere_vertex_loop"}) {
        const fixtures::Fixture& fx = fixtures::fixture(name);
        const topology::Model m = fx.build_as_imported();
        INFO(name);
        const FaceMeasures faces(m, tol);
        const FaceMeasures threaded(m, tol);
        threaded.measure_all(2);
        const double size = faces.model_size();
        for (const topology::SolidId s : m.solids()) {
            const analysis::measures::MassProperties once = faces.solid_table(s).total;
            const analysis::measures::MassProperties each =
                analysis::measures::solid_mass_properties(m, s, tol);
            REQUIRE(once.ok());
            // Moments about another point: the same to round-off.
            CHECK(std::abs(once.area - each.area) <= 1e-12 * each.area);
            CHECK(std::abs(once.volume - each.volume) <= 1e-12 * std::abs(each.volume));
            CHECK((once.centroid - each.centroid).norm() <= 1e-12 * size);
            for (const topology::ShellId sh : topology::solid_shells(m, s)) {
                const auto written = faces.shell_volume_as_written(sh);
                const auto direct = analysis::measures::shell_volume(m, sh, tol);
                REQUIRE(written);
                REQUIRE(direct);
                CHECK(std::abs(*written - *direct) <= 1e-12 * std::abs(*direct));
            }
        }
        // A box of the face moved is the moved face's box, whether the motion's extremes are
        // found again (a general rotation) or the box is moved (quarter turns and a mirror of
        // the axes); threads change no bit.
        Eigen::Matrix3d quarter;
        quarter << 0, -1, 0, 0, 0, 1, -1, 0, 0;
        Transform axes = Transform::Identity();
        axes.linear() = quarter;
        axes.translation() = Vector3(3, -2, 7);
        const Transform general = Transform(Eigen::Translation3d(3, -2, 7) *
                                            Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()));
        CHECK_FALSE(analysis::measures::moved_box(analysis::measures::Box3(), general, tol));
        REQUIRE(analysis::measures::moved_box(analysis::measures::Box3(), axes, tol));
        for (const Transform& moved : {general, axes}) {
            topology::Model copy = m;
            for (std::size_t i = 0; i < copy.curve_count(); ++i) {
                const auto id = topology::CurveId::from_index(i);
                copy.replace_curve(id, transformed(copy.curve(id), moved));
            }
            for (std::size_t i = 0; i < copy.surface_count(); ++i) {
                const auto id = topology::SurfaceId::from_index(i);
                copy.replace_surface(id, transformed(copy.surface(id), moved));
            }
            for (const topology::VertexId v : m.vertices())
                copy.move_vertex(v, moved * m.vertex(v).point);
            for (const topology::FaceId f : m.faces()) {
                const analysis::measures::Box3 a = faces.face_box(f, &moved);
                const analysis::measures::Box3 b = analysis::measures::face_box(copy, f, tol);
                CHECK((a.min() - b.min()).norm() <= 1e-9 * size);
                CHECK((a.max() - b.max()).norm() <= 1e-9 * size);
            }
        }
        for (const topology::FaceId f : m.faces()) {
            const analysis::measures::FaceIntegrals x = faces.integrals(f);
            const analysis::measures::FaceIntegrals y = threaded.integrals(f);
            CHECK(x.area == y.area);
            CHECK(x.flux == y.flux);
            CHECK(x.first_moment == y.first_moment);
        }
    }
}

TEST_CASE("an assembly's solids are measured about points of their own",
          "[measures][session][corpus]") {
    // as1-oc-214: eighteen small solids in a 190 x 150 x 80 assembly. About the model's one
    // reference point a solid's volume would take in its faces' small mismatches times a
    // lever arm of the assembly's size (2e-6 of a bolt's volume).
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    const std::filesystem::path root = src ? src : BREPSCOPE_TEST_SOURCE_DIR;
    const auto file = root / ".." / "shared" / "corpus" / "step" / "as1-oc-214.stp";
    if (!std::filesystem::exists(file)) {
        WARN(file.string() << " is absent: assembly reference-point test skipped");
        return;
    }
    const step::ImportResult r = step::import_file(file);
    const FaceMeasures faces(r.model, r.tolerance);
    REQUIRE(r.solids.size() > 10);
    for (const step::ImportedSolid& s : r.solids) {
        const double once = faces.solid_table(s.solid).total.volume;
        const double each =
            analysis::measures::solid_mass_properties(r.model, s.solid, r.tolerance).volume;
        CHECK(std::abs(once - each) <= 1e-9 * std::abs(each));
        for (const topology::ShellId sh : topology::solid_shells(r.model, s.solid)) {
            const auto written = faces.shell_volume_as_written(sh);
            const auto direct = analysis::measures::shell_volume(r.model, sh, r.tolerance);
            REQUIRE(written);
            REQUIRE(direct);
            CHECK(std::abs(*written - *direct) <= 1e-9 * std::abs(*direct));
        }
    }
}

TEST_CASE("an extrusion of a closed B-spline closes across its curve's ends", "[measures]") {
    // A KiCad module's board edge: a closed outline written as one unclamped, non-periodic
    // B-spline, extruded into the board's side wall; here a NURBS circle of radius 10 that
    // closes at angle 0, extruded 2 along z. Along the extrusion the surface is unbounded:
    // its closure across the curve's ends must still be found, or the band's (u, v) image
    // folds back on itself.
    const double r = 10.0, h = 2.0, pi = std::numbers::pi;
    const Tolerance tol;
    topology::Model m;
    const topology::FaceId band = circle_band(
        m, SurfaceOfExtrusion(nurbs_arc(level_frame(0), r, 0.0, 2 * pi, tol), Vector3::UnitZ()), r,
        h, tol);
    const Surface& s = m.face_surface(band);
    CHECK(closes_in_u(s, tol));
    CHECK_FALSE(closes_in_v(s, tol));
    // A segment shorter than the tolerance, extruded (a sliver face of an ESP module): its
    // ends meet, but it does not go round.
    const BSplineCurve stub(1, {0.0, 0.0, 1.0, 1.0},
                            {Point3(0, 0, 0), Point3(0.3 * tol.linear(), 0, 0)});
    CHECK_FALSE(closes_in_u(Surface(SurfaceOfExtrusion(stub, Vector3::UnitZ())), tol));
    const FaceMeasures fm(m, tol);
    REQUIRE(fm.area(band));
    CHECK(*fm.area(band) == Approx(2 * pi * r * h).epsilon(1e-9));
}

TEST_CASE("a closed B-spline band's tight box and area come from inside its domain", "[measures]") {
    // A cylinder side of radius 10, z in [0, 20], on one NURBS patch that closes at angle 0
    // without being periodic, bounded by two whole circles that start at 90 degrees: the
    // triangulation's (u, v) run past the patch's end and must be evaluated wrapped back
    // into it (extrapolated, the box of such a band in a NIST part reached metres out).
    const double r = 10.0, h = 20.0, pi = std::numbers::pi;
    const Tolerance tol;
    topology::Model m;
    const topology::FaceId band =
        circle_band(m,
                    ruled_surface(nurbs_arc(level_frame(0), r, 0.0, 2 * pi, tol),
                                  nurbs_arc(level_frame(h), r, 0.0, 2 * pi, tol), tol),
                    r, h, tol);
    const Surface& s = m.face_surface(band);
    REQUIRE((closes_in_u(s, tol) || closes_in_v(s, tol)));
    const FaceMeasures fm(m, tol);
    REQUIRE(fm.area(band));
    CHECK(*fm.area(band) == Approx(2 * pi * r * h).epsilon(1e-9));
    const auto box = fm.face_box(band);
    CHECK(box.min().x() == Approx(-r).margin(1e-6));
    CHECK(box.max().x() == Approx(r).margin(1e-6));
    CHECK(box.min().y() == Approx(-r).margin(1e-6));
    CHECK(box.max().y() == Approx(r).margin(1e-6));
    CHECK(box.min().z() == Approx(0.0).margin(1e-6));
    CHECK(box.max().z() == Approx(h).margin(1e-6));
}

TEST_CASE("a sliver thinner than kThinSliverFraction of a knot span takes two points across",
          "[measures]") {
    // White-box: a sliver between the straight image (0.2, 0.3) -> (0.9, 0.5) on a sphere
    // (no knots: spans of one unit) and a chord `width` above it.
    using namespace analysis::measures::detail;
    const Tolerance tol(1e-7, 1e-9, 1e-9);
    const Surface sphere = SphericalSurface(Frame(), 2.0);
    const FaceSurface s(sphere, tol);
    const KnotLines lines = knot_lines(sphere, s.periods(), tol);
    const Vector2 reach = thin_sliver_reach(lines);
    CHECK(reach.x() == kThinSliverFraction);
    CHECK(reach.y() == kThinSliverFraction);
    const auto sliver = [&](double width, const GaussLegendre* thin) {
        BoundaryCurve bc;
        bc.s = &s;
        bc.tol = &tol;
        bc.straight = true;
        bc.a = bc.s0 = Point2(0.2, 0.3);
        bc.b = bc.s1 = Point2(0.9, 0.5);
        bc.c0 = bc.s0 + Vector2(0.0, width);
        bc.c1 = bc.s1 + Vector2(0.0, width);
        Sums out;
        sliver_rule(s, bc, 0.0, 1.0, gauss_legendre_rule(8), gauss_legendre_rule(4), Point3::Zero(),
                    1.0, nullptr, out, thin, reach);
        return out;
    };
    // Thin: two points across agree with four to round-off, and the thin rule is the one
    // taken (a one-point rule given for it shows).
    const double thin_width = 1e-6;
    const Sums four = sliver(thin_width, nullptr);
    const Sums two = sliver(thin_width, &gauss_legendre_rule(2));
    const Sums one = sliver(thin_width, &gauss_legendre_rule(1));
    CHECK(std::abs(two.area - four.area) <= 1e-14 * std::abs(four.area));
    CHECK(std::abs(two.flux - four.flux) <= 1e-14 * std::abs(four.flux));
    CHECK(one.area != two.area);
    // Wider than the reach: the rule given across, whatever thin rule is offered.
    const double wide = 10.0 * kThinSliverFraction;
    const Sums wide_four = sliver(wide, nullptr);
    const Sums wide_offered = sliver(wide, &gauss_legendre_rule(1));
    CHECK(wide_offered.area == wide_four.area);
    CHECK(wide_offered.flux == wide_four.flux);
}
