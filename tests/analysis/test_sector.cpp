#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <set>
#include <string_view>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/analysis/sector.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/fixtures/builders/turned_part.hpp"
#include "brepscope/fixtures/catalog.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "symmetry/rotation_match.hpp"
#include "symmetry/sector_internal.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;
using fixtures::hole_circle;
using fixtures::make_flange;
using fixtures::make_star_prism;
using fixtures::make_turned_part;
constexpr double kPi = std::numbers::pi;

namespace {

const Axis kZ{Point3::Zero(), Vector3::UnitZ()};

SolidSymmetry symmetry_of(const Model& m, SolidId s, const Tolerance& tol) {
    SymmetryOptions o;
    o.axis = kZ;
    const std::vector<PlacedSolid> solids{{s, Transform::Identity()}};
    return analyze_symmetry(m, solids, o, tol).solids.at(0);
}

double volume(const Model& m, SolidId s, const Tolerance& tol) {
    return measures::solid_mass_properties(m, s, tol).volume;
}

struct Checked {
    Sector sector;
    double part_volume = 0.0, sector_volume = 0.0;
    std::size_t n = 0;
};

// Cuts the sector of the first pattern's first instance and checks what every sector must
// satisfy: the validator finds nothing, n copies make up the part's volume, one cut face
// on each half-plane maps onto the other by the step rotation.
Checked check_sector(const Model& m, SolidId s, const Tolerance& tol, std::size_t pattern = 0) {
    const SolidSymmetry sym = symmetry_of(m, s, tol);
    REQUIRE(sym.patterns.size() > pattern);
    const Pattern& p = sym.patterns[pattern];
    REQUIRE(p.full_circle);
    SectorResult r = pattern_sector(m, s, kZ, p, 0, tol);
    INFO(r.problem.reason);
    REQUIRE(r.sector);
    Checked c{std::move(*r.sector), volume(m, s, tol), 0.0, p.n};
    const Sector& sec = c.sector;
    const auto diags = validate_for_complexity(sec.model, tol);
    for (const auto& d : diags)
        UNSCOPED_INFO(d.message);
    CHECK(diags.empty());
    c.sector_volume = volume(sec.model, sec.solid, tol);
    CHECK(c.sector_volume * p.n == Approx(c.part_volume).epsilon(1e-9));
    CHECK(sec.wedge.span == Approx(p.step));
    REQUIRE(!sec.cut_faces[0].empty());
    REQUIRE(sec.cut_faces[0].size() == sec.cut_faces[1].size());
    // The cut faces at the start, rotated by the step, are those at the end: the same area
    // and the rotated centroid of their boundary samples.
    const Transform turn = rotation_about(kZ, sec.wedge.span);
    auto centre = [&](topology::FaceId f) {
        const auto pts = topology::loop_points(sec.model, *topology::outer_loop(sec.model, f));
        Vector3 sum = Vector3::Zero();
        for (const Point3& q : pts)
            sum += q;
        return Point3(sum / static_cast<double>(pts.size()));
    };
    double a0 = 0.0, a1 = 0.0;
    for (std::size_t i = 0; i < sec.cut_faces[0].size(); ++i) {
        a0 += *topology::face_area(sec.model, sec.cut_faces[0][i], tol);
        a1 += *topology::face_area(sec.model, sec.cut_faces[1][i], tol);
        bool matched = false;
        for (const topology::FaceId g : sec.cut_faces[1])
            matched = matched || tol.same_point(turn * centre(sec.cut_faces[0][i]), centre(g));
        CHECK(matched);
    }
    CHECK(a0 == Approx(a1).epsilon(1e-9));
    return c;
}

// Cuts `wedge` out of a solid of revolution and checks it: the validator finds nothing and
// the volume is the wedge's share of the part's.
Sector check_wedge(const Model& m, SolidId s, const Wedge& wedge, const Tolerance& tol) {
    SectorResult r = cut_sector(m, s, kZ, wedge, tol);
    INFO(r.problem.reason);
    REQUIRE(r.sector);
    const auto diags = validate_for_complexity(r.sector->model, tol);
    for (const auto& d : diags)
        UNSCOPED_INFO(d.message);
    CHECK(diags.empty());
    CHECK(volume(r.sector->model, r.sector->solid, tol) ==
          Approx(volume(m, s, tol) * wedge.span / (2.0 * std::numbers::pi)).epsilon(1e-9));
    return std::move(*r.sector);
}

// The first face on a surface of kind T (invalid when none).
template <class T>
topology::FaceId first_face_on(const Model& m) {
    for (const topology::FaceId f : m.faces())
        if (std::holds_alternative<T>(m.face_surface(f)))
            return f;
    return {};
}

// Face `f` written on `rev` instead (the same surface as the revolution of its generator, as
// some writers do), facing the same side: the normals compared at the face's (fu, fv) and
// the revolution's (ru, rv), one point; its half-edges lose their p-curves, which were on
// the old surface.
void rewrite_as_revolution(Model& m, topology::FaceId f, const SurfaceOfRevolution& rev, double fu,
                           double fv, double ru, double rv) {
    const auto n_face = unit_normal(m.face_surface(f), fu, fv);
    const auto n_rev = unit_normal(Surface(rev), ru, rv);
    REQUIRE(n_face);
    REQUIRE(n_rev);
    REQUIRE(point(Surface(rev), ru, rv).isApprox(point(m.face_surface(f), fu, fv)));
    const bool flip = n_face->dot(*n_rev) < 0.0;
    m.set_face_surface(f, m.add_surface(rev), m.face(f).same_sense != flip);
    for (const topology::LoopId l : topology::face_loops(m, f))
        for (const topology::HalfEdgeId h : topology::loop_half_edges(m, l))
            m.set_pcurve(h, topology::PCurveId());
}

}  // namespace

TEST_CASE("sectors of the fully cyclic fixtures: valid, n copies make the part", "[sector]") {
    const Tolerance tol;
    // Planes and cylinders cut through; the blade hubs have no bore (the two cut faces meet
    // on the axis) and NURBS blades; the casings need two cut faces per half-plane.
    const std::vector<std::pair<const char*, std::size_t>> cases = {
        {"flange_7", 7},         {"flange_12", 12},       {"blade_hub_17", 17},
        {"blade_hub_5", 5},      {"strut_casing_14", 14}, {"casing_14_struts", 14},
        {"six_sector_wheel", 6}, {"bossed_hub_9", 9},     {"bossed_hub_9_seam_split", 9}};
    for (const auto& [name, n] : cases) {
        INFO(name);
        const Model m = fixtures::fixture(name).build_as_imported();
        const SolidId s = *m.solids().begin();
        const SolidSymmetry sym = symmetry_of(m, s, tol);
        for (std::size_t k = 0; k < sym.patterns.size(); ++k) {
            INFO("pattern " << k);
            const Checked c = check_sector(m, s, tol, k);
            CHECK(c.n == n);
            CHECK(c.sector.faces_crossed > 0);
        }
    }
}

TEST_CASE("the blade hub's sector meets the axis: its cut faces share an axis edge", "[sector]") {
    const Tolerance tol;
    const Model m = fixtures::fixture("blade_hub_17").build_as_imported();
    const Checked c = check_sector(m, *m.solids().begin(), tol);
    const Model& sm = c.sector.model;
    const auto e0 = topology::face_edges(sm, c.sector.cut_faces[0].at(0));
    const auto e1 = topology::face_edges(sm, c.sector.cut_faces[1].at(0));
    std::size_t shared = 0;
    for (const topology::EdgeId e : e0) {
        if (std::find(e1.begin(), e1.end(), e) == e1.end())
            continue;
        ++shared;
        const Line& l = std::get<Line>(sm.curve(sm.edge(e).curve));
        CHECK(tol.parallel(l.direction(), kZ.direction));
        CHECK(kZ.distance(l.origin()) < tol.linear());
    }
    CHECK(shared == 1);
}

TEST_CASE("sector of a gear: cut through the root lands between its teeth", "[sector]") {
    const Tolerance tol;
    // 13 teeth with flat tips and root lands on a circle of radius 3, bore radius 1.
    const int n = 13;
    const double pitch = 2 * kPi / n;
    auto polar = [](double r, double a) { return Point2(r * std::cos(a), r * std::sin(a)); };
    ProfileLoop outer;
    for (int k = 0; k < n; ++k) {
        const double b = k * pitch;
        outer.push_back(arc_from(polar(3, b - 0.15 * pitch), {0, 0}, true));
        outer.push_back(line_from(polar(3, b + 0.15 * pitch)));
        outer.push_back(line_from(polar(5, b + 0.3 * pitch)));
        outer.push_back(line_from(polar(5, b + 0.7 * pitch)));
    }
    Model m;
    const std::vector<ProfileLoop> loops{outer, {arc_from({1, 0}, {0, 0})}};
    const SolidId s = make_extrusion(m, Frame(), loops, 1.5);
    const Checked c = check_sector(m, s, tol);
    CHECK(c.n == 13);
}

TEST_CASE("a star's tooth flanks cover every angle: no sector, and why", "[sector]") {
    const Tolerance tol;
    Model m;
    const SolidId s = make_star_prism(m, Frame(), 11);
    const SolidSymmetry sym = symmetry_of(m, s, tol);
    const auto plan = plan_sector(sym, std::nullopt);
    REQUIRE(plan);
    CHECK(plan->order == 11);
    const SectorResult r = cut_planned_sector(m, s, kZ, *plan, tol);
    CHECK_FALSE(r.sector);
    CHECK(r.problem.reason.find("cannot follow") != std::string::npos);
    CHECK(r.problem.faces.size() >= 2);  // the flanks on either side of the cut
}

TEST_CASE("mixed orders 4 and 18: the default plan is the 180 degree common sector", "[sector]") {
    const Tolerance tol;
    const Model m = fixtures::fixture("two_orders_4_18").build_as_imported();
    const SolidId s = *m.solids().begin();
    const SolidSymmetry sym = symmetry_of(m, s, tol);
    SectorProblem why;
    const auto plan = plan_sector(sym, std::nullopt, &why);
    INFO(why.reason);
    REQUIRE(plan);
    CHECK(plan->order == 2);
    CHECK(plan->preferred.span == Approx(std::numbers::pi));
    CHECK_FALSE(plan->not_repeating);
    const SectorResult r = cut_planned_sector(m, s, kZ, *plan, tol);
    INFO(r.problem.reason);
    REQUIRE(r.sector);
    CHECK(validate_for_complexity(r.sector->model, tol).empty());
    CHECK(2.0 * volume(r.sector->model, r.sector->solid, tol) ==
          Approx(volume(m, s, tol)).epsilon(1e-9));
    // The 4-fold pattern's own 90 degree sector does not repeat the 18 holes, and says so.
    const auto four = plan_sector(sym, 0);
    REQUIRE(four);
    CHECK(four->order == 4);
    REQUIRE(four->not_repeating);
    CHECK(four->not_repeating->find("not a multiple of 4") != std::string::npos);
}

TEST_CASE("a notched wheel: the sector is a whole sector outside the notch, said to be",
          "[sector]") {
    const Tolerance tol;
    const Model m = fixtures::fixture("six_sector_notched").build_as_imported();
    const SolidId s = *m.solids().begin();
    const SolidSymmetry sym = symmetry_of(m, s, tol);
    const auto plan = plan_sector(sym, std::nullopt);
    REQUIRE(plan);
    CHECK(plan->order == 6);
    REQUIRE(plan->not_repeating);
    CHECK(plan->outside_feature);
    const SectorResult r = cut_planned_sector(m, s, kZ, *plan, tol);
    REQUIRE(r.sector);
    CHECK(validate_for_complexity(r.sector->model, tol).empty());
    // Six copies of a notch-free sector hold more material than the notched part.
    CHECK(6.0 * volume(r.sector->model, r.sector->solid, tol) > volume(m, s, tol));
    // The same sector as a notch-free wheel's: the notch lies outside it.
    const Model whole = fixtures::fixture("six_sector_wheel").build_as_imported();
    CHECK(6.0 * volume(r.sector->model, r.sector->solid, tol) ==
          Approx(volume(whole, *whole.solids().begin(), tol)).epsilon(1e-9));
}

TEST_CASE("no sector where the half-planes would cross a face they cannot follow", "[sector]") {
    const Tolerance tol;
    // Half-planes through the middle of a blade, allowed to move by a milliradian only.
    const Model m = fixtures::fixture("blade_hub_17").build_as_imported();
    const SolidId s = *m.solids().begin();
    const SolidSymmetry sym = symmetry_of(m, s, tol);
    const Pattern& p = sym.patterns.at(0);
    const double mid = p.extent.start + 0.5 * p.extent.span;  // through blade 0
    SectorProblem why;
    CHECK_FALSE(clear_cut_start(m, s, kZ, mid, p.step, 1e-3, tol, &why));
    CHECK(why.reason.find("cannot follow") != std::string::npos);
    CHECK_FALSE(why.faces.empty());
    // A plan on a part with no full-circle group says why.
    Model plain;
    const SolidId box = make_box(plain, Frame(), 1, 2, 3);
    SectorProblem none;
    CHECK_FALSE(plan_sector(symmetry_of(plain, box, tol), std::nullopt, &none));
    CHECK(none.reason.find("full circle") != std::string::npos);
    // A wedge of the full turn is refused, not cut.
    CHECK_FALSE(cut_sector(m, s, kZ, {0.0, 2.0 * std::numbers::pi}, tol).sector);
}

TEST_CASE("a sector written as STEP reads back valid, with one instance of the pattern",
          "[sector]") {
    const Tolerance tol;
    const Model m = fixtures::fixture("flange_7").build_as_imported();
    const SolidId s = *m.solids().begin();
    const Checked c = check_sector(m, s, tol);
    const std::string text = step::write_string(c.sector.model, step::Schema::ap214);
    const step::ImportResult back = step::import_part21(text, "sector.step");
    REQUIRE(back.solids.size() == 1);
    CHECK(std::none_of(
        back.diagnostics.begin(), back.diagnostics.end(),
        [](const step::ImportDiagnostic& d) { return d.severity == step::Severity::error; }));
    CHECK(validate_for_complexity(back.model, back.tolerance).empty());
    CHECK(volume(back.model, back.solids[0].solid, tol) == Approx(c.sector_volume).epsilon(1e-9));
    // One bolt hole, whole: the sector's only faces on surfaces that are not axisymmetric
    // are one hole's (and the two cut faces), and its area is a seventh of the holes'.
    const SolidSymmetry part = symmetry_of(m, s, tol);
    const SolidSymmetry piece = symmetry_of(back.model, back.solids[0].solid, tol);
    double hole_area = 0.0, piece_hole_area = 0.0;
    for (const FaceSymmetry& f : part.faces)
        if (f.group)
            hole_area += f.area;
    std::size_t other = 0;
    for (const FaceSymmetry& f : piece.faces) {
        const Surface& surf = back.model.face_surface(f.face);
        if (is_axisymmetric(surf, kZ, tol))
            continue;  // a trimmed piece of the flange's discs and cylinders
        if (std::holds_alternative<Plane>(surf) &&
            tol.perpendicular(std::get<Plane>(surf).normal(), kZ.direction))
            continue;  // a cut face
        ++other;
        piece_hole_area += f.area;
    }
    CHECK(other == part.patterns.at(0).instances.at(0).size());
    CHECK(7.0 * piece_hole_area == Approx(hole_area).epsilon(1e-9));
}

TEST_CASE("wedges of a turned part: cones, tori and sphere zones cut along their meridians",
          "[sector]") {
    const Tolerance tol;
    Model m;
    const SolidId s = make_turned_part(m, Frame());
    std::set<std::string_view> kinds;
    for (const topology::FaceId f : m.faces())
        kinds.insert(kind_name(m.face_surface(f)));
    REQUIRE(kinds == std::set<std::string_view>{"plane", "cylinder", "torus", "cone", "sphere"});
    for (const double span :
         {std::numbers::pi / 3, 0.5 * std::numbers::pi, std::numbers::pi, 1.4 * std::numbers::pi}) {
        INFO("span " << span);
        const Sector sec = check_wedge(m, s, {0.3, span}, tol);
        CHECK(sec.faces_crossed == 6);
        CHECK(sec.cut_faces[0].size() == 1);
        CHECK(sec.cut_faces[1].size() == 1);
    }
}

TEST_CASE("a flange with a keyway in its bore: one of the 7 whole sectors outside the keyway",
          "[sector]") {
    const Tolerance tol;
    // 8 holes at 0, 45, ... degrees; a keyway 1 wide and 0.8 deep in the bore at 0 degrees.
    const double x = std::sqrt(9.0 - 0.25);
    const ProfileLoop keyed{arc_from({x, 0.5}, {0, 0}, true), line_from({x, -0.5}),
                            line_from({3.8, -0.5}), line_from({3.8, 0.5})};
    std::vector<ProfileLoop> loops{{arc_from({10, 0}, {0, 0})}, keyed};
    for (const ProfileLoop& h : hole_circle(8, 7.0, 0.6))
        loops.push_back(h);
    Model m;
    const SolidId s = make_extrusion(m, Frame(), loops, 2.0);
    SymmetryOptions o;
    o.axis = kZ;
    const std::vector<PlacedSolid> placed{{s, Transform::Identity()}};
    const ModelSymmetry ms = analyze_symmetry(m, placed, o, tol);
    const SolidSymmetry& sym = ms.solids.at(0);
    REQUIRE(sym.patterns.size() == 1);
    const auto feature =
        std::find_if(sym.interactions.begin(), sym.interactions.end(), [](const Interaction& in) {
            return in.kind == Interaction::Kind::non_axisymmetric_feature;
        });
    REQUIRE(feature != sym.interactions.end());
    // The keyway's three walls and the bore they cut into, its span the keyway's alone (the
    // bore goes all round but can be cut anywhere).
    std::size_t planes = 0, cylinders = 0;
    for (const topology::FaceId f : feature->faces) {
        const auto kind = kind_name(ms.view->model.face_surface(f));
        planes += kind == "plane";
        cylinders += kind == "cylinder";
    }
    CHECK(planes == 3);
    CHECK(cylinders == 1);
    CHECK(feature->extent.span == Approx(2.0 * std::atan2(0.5, x)).epsilon(1e-9));
    REQUIRE(feature->outside.size() == 1);
    CHECK(feature->outside[0].starts.size() == 7);
    const auto plan = plan_sector(sym, std::nullopt);
    REQUIRE(plan);
    CHECK(plan->order == 8);
    CHECK(plan->outside_feature);
    REQUIRE(plan->not_repeating);
    CHECK(plan->features.size() >= 3);  // the keyway's walls and floor
    const SectorResult r = cut_planned_sector(m, s, kZ, *plan, tol);
    INFO(r.problem.reason);
    REQUIRE(r.sector);
    CHECK(validate_for_complexity(r.sector->model, tol).empty());
    // The sector holds no keyway: 8 of it make the flange without one.
    Model plain;
    const SolidId p = make_flange(plain, Frame(), hole_circle(8, 7.0, 0.6));
    CHECK(8.0 * volume(r.sector->model, r.sector->solid, tol) ==
          Approx(volume(plain, p, tol)).epsilon(1e-9));
    // Its wedge is clear of the keyway's span.
    const double c = r.sector->wedge.start, e = c + r.sector->wedge.span;
    const double key = std::atan2(0.5, 3.8);
    for (const double a : {-key, key}) {
        const bool within =
            std::remainder(a - c, 2 * kPi) > 0.0 && std::remainder(e - a, 2 * kPi) > 0.0;
        CHECK_FALSE(within);
    }
}

TEST_CASE("wedges of a full torus: the meridian circle closes on the seam it crosses", "[sector]") {
    const Tolerance tol;
    // Written with both seams (the builders' way) and as Open CASCADE writes a torus: the
    // half-plane crosses the seam circle about the axis at one vertex, met twice by the
    // face's loop, and the cut curve is the whole meridian circle from it round to it.
    for (const char* name : {"torus", "torus_occt_loop"}) {
        INFO(name);
        const Model m = fixtures::fixture(name).build_as_imported();
        const SolidId s = *m.solids().begin();
        for (const double span : {0.7, std::numbers::pi}) {
            const Sector sec = check_wedge(m, s, {0.4, span}, tol);
            for (const auto& cut : sec.cut_faces) {
                REQUIRE(cut.size() == 1);  // a disc bounded by one closed circle edge
                const auto edges = topology::face_edges(sec.model, cut[0]);
                REQUIRE(edges.size() == 1);
                const auto& e = sec.model.edge(edges[0]);
                CHECK(e.start == e.end);
            }
        }
    }
}

TEST_CASE("faces written with FACE_BOUNDs only are cut along their geometric outer loop",
          "[sector]") {
    const Tolerance tol;
    Model m = fixtures::fixture("flange_7").build_as_imported();
    // As a file with no FACE_OUTER_BOUND writes it: every loop of a face with several
    // loops (the discs with the bore and the holes) a plain bound.
    const std::vector<topology::LoopId> loops(m.loops().begin(), m.loops().end());
    for (const topology::LoopId l : loops)
        if (topology::face_loops(m, m.loop(l).face).size() > 1)
            m.set_loop_outer(l, false);
    const SolidId s = *m.solids().begin();
    const Checked c = check_sector(m, s, tol);
    CHECK(c.n == 7);
}

TEST_CASE("wedges through poles and apices: a dome and a cone tip on the axis", "[sector]") {
    const Tolerance tol;
    // (r, z): a disc on the axis, a cylinder, a cone up to its apex on the axis; and a disc,
    // a cylinder and a spherical dome up to its pole.
    const ProfileLoop spike{line_from({0, 0}), line_from({3, 0}), line_from({3, 2}),
                            line_from({0, 6})};
    const ProfileLoop dome{line_from({0, 0}), line_from({4, 0}), arc_from({4, 3}, {0, 3}),
                           line_from({0, 7})};
    for (const bool degenerate_edges : {true, false}) {
        for (const ProfileLoop* profile : {&spike, &dome}) {
            INFO("degenerate pole edges " << degenerate_edges << ", "
                                          << (profile == &spike ? "cone" : "dome"));
            Model m;
            BuildOptions o;
            o.degenerate_pole_edges = degenerate_edges;
            const SolidId s = make_revolution(m, Frame(), *profile, o);
            for (const double span : {0.9, 2.0 * std::numbers::pi / 3.0, 4.0}) {
                INFO("span " << span);
                check_wedge(m, s, {0.25, span}, tol);
            }
        }
    }
    // The conventions of other writers: a vertex loop at the pole or apex.
    for (const char* name : {"half_sphere", "cone", "cone_apex_vertex_loop"}) {
        INFO(name);
        const Model m = fixtures::fixture(name).build_as_imported();
        const SolidId s = *m.solids().begin();
        const SectorResult r = cut_sector(m, s, kZ, {0.25, 1.0}, tol);
        INFO(r.problem.reason);
        REQUIRE(r.sector);
        CHECK(validate_for_complexity(r.sector->model, tol).empty());
        CHECK(volume(r.sector->model, r.sector->solid, tol) ==
              Approx(volume(m, s, tol) / (2.0 * std::numbers::pi)).epsilon(1e-9));
    }
    // A whole sphere: the half-plane runs from pole to pole without meeting its boundary,
    // which the cut does not handle; it says so.
    const Model ball = fixtures::fixture("sphere_vertex_loop").build_as_imported();
    const SectorResult r = cut_sector(ball, *ball.solids().begin(), kZ, {0.25, 1.0}, tol);
    CHECK_FALSE(r.sector);
    CHECK(r.problem.reason.find("without meeting its boundary") != std::string::npos);
}

TEST_CASE("a surface of revolution is cut along its profile turned into the half-plane",
          "[sector]") {
    const Tolerance tol;
    Model m;
    const SolidId s = make_turned_part(m, Frame());
    const double whole = volume(m, s, tol);
    // The cone from (4, 5) to (3, 7) written as the revolution of its generator, as some
    // writers do (SURFACE_OF_REVOLUTION of a LINE): the same face on another surface kind,
    // without the cone's p-curves.
    const topology::FaceId cone = first_face_on<ConicalSurface>(m);
    REQUIRE(cone.valid());
    const SurfaceOfRevolution rev(Line(Point3(4, 0, 5), Vector3(-1, 0, 2)), kZ);
    REQUIRE(point(Surface(rev), 0.5, 0.0).isApprox(Point3(3.5, 0, 6)));
    rewrite_as_revolution(m, cone, rev, 0.0, 1.0, 0.5, 0.0);  // u = 0, v = 1: z = 6
    // The torus fillet likewise, as the revolution of its circle (a periodic profile).
    const topology::FaceId torus = first_face_on<ToroidalSurface>(m);
    REQUIRE(torus.valid());
    const SurfaceOfRevolution ring(
        Circle(Frame(Point3(4, 0, 3), Vector3(0, -1, 0), Vector3(1, 0, 0)), 2.0), kZ);
    rewrite_as_revolution(m, torus, ring, 0.0, 0.25 * std::numbers::pi, 0.25 * std::numbers::pi,
                          0.0);
    REQUIRE(validate_for_complexity(m, tol).empty());
    REQUIRE(volume(m, s, tol) == Approx(whole).epsilon(1e-9));
    CHECK(cuttable_surface(m.face_surface(cone), kZ, tol));
    CHECK(cuttable_surface(m.face_surface(torus), kZ, tol));
    for (const double start : {0.3, 2.0})
        for (const double span : {0.8, std::numbers::pi})
            check_wedge(m, s, {start, span}, tol);
    // A profile that winds round the axis has no meridian in a half-plane: not cut.
    const SurfaceOfRevolution twisted(Line(Point3(4, 0, 5), Vector3(-1, 1, 2)), kZ);
    CHECK_FALSE(cuttable_surface(Surface(twisted), kZ, tol));
}

TEST_CASE("a face written with same_sense against its loops is cut on the side its loops say",
          "[sector]") {
    const Tolerance tol;
    // The turned part with its torus fillet's same_sense flipped, as an exporter may write
    // it (the loops, shared with the neighbours, still say which side is out).
    Model m;
    const SolidId s = make_turned_part(m, Frame());
    const double whole = volume(m, s, tol);
    for (const topology::FaceId f : m.faces())
        if (std::holds_alternative<ToroidalSurface>(m.face_surface(f)))
            m.set_face_sense(f, !m.face(f).same_sense);
    REQUIRE(volume(m, s, tol) == Approx(whole).epsilon(1e-9));  // the measures read loops too
    for (const double span : {0.8, std::numbers::pi}) {
        const SectorResult r = cut_sector(m, s, kZ, {0.3, span}, tol);
        INFO(r.problem.reason);
        REQUIRE(r.sector);
        CHECK(volume(r.sector->model, r.sector->solid, tol) ==
              Approx(whole * span / (2.0 * std::numbers::pi)).epsilon(1e-9));
    }
}
