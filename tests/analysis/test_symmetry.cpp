#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <numbers>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/builders/bspline_parts.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/fixtures/builders/revolved.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "symmetry/axis_proposal.hpp"
#include "symmetry/rotation_match.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;
using fixtures::hole_circle;
using fixtures::make_blade_ring;
using fixtures::make_chamfered_shaft;
using fixtures::make_flange;
using fixtures::make_star_prism;
using fixtures::twisted_blade;
constexpr double kPi = std::numbers::pi;

namespace {

const Tolerance kTol;  // builders' default: 1e-6 linear, 1e-9 angular
const Axis kZ{Point3::Zero(), Vector3::UnitZ()};

ModelSymmetry run(const Model& m, SolidId s, std::optional<Axis> axis = kZ) {
    const std::vector<PlacedSolid> solids{{s, Transform::Identity()}};
    SymmetryOptions o;
    o.axis = axis;
    return analyze_symmetry(m, solids, o, kTol);
}

std::map<FaceClass, int> class_counts(const SolidSymmetry& s) {
    std::map<FaceClass, int> c;
    for (const auto& f : s.faces)
        ++c[f.face_class];
    return c;
}

std::string_view surface_kind(const ModelSymmetry& r, FaceId f) {
    return kind_name(r.view->model.face_surface(f));
}

double deg(double rad) {
    return rad * 180.0 / kPi;
}

void check_fractions(const SolidSymmetry& s) {
    const auto& a = s.area_fraction;
    CHECK(a.axisymmetric + a.pseudo_axisymmetric + a.cyclic + a.non_axisymmetric ==
          Approx(1.0).epsilon(1e-9));
    CHECK(s.unmeasured_faces.empty());
}

// Whether the faces of one instance form one connected set through shared edges.
bool connected(const Model& m, const std::vector<FaceId>& faces) {
    if (faces.empty())
        return false;
    std::vector<FaceId> seen{faces.front()}, todo{faces.front()};
    while (!todo.empty()) {
        const FaceId f = todo.back();
        todo.pop_back();
        for (const FaceId g : topology::adjacent_faces(m, f)) {
            if (std::find(faces.begin(), faces.end(), g) != faces.end() &&
                std::find(seen.begin(), seen.end(), g) == seen.end()) {
                seen.push_back(g);
                todo.push_back(g);
            }
        }
    }
    return seen.size() == faces.size();
}

}  // namespace

TEST_CASE("flanges with 3, 7 and 12 bolt holes: one full-circle group of hole cylinders",
          "[symmetry]") {
    for (const int n : {3, 7, 12}) {
        Model m;
        const SolidId s = make_flange(m, Frame(), hole_circle(n, 6.0, 0.6, 0.3));
        const ModelSymmetry r = run(m, s);
        REQUIRE(r.solids.size() == 1);
        const SolidSymmetry& sym = r.solids[0];
        INFO("n = " << n);
        const auto c = class_counts(sym);
        CHECK(c.at(FaceClass::axisymmetric) == 2);         // outer rim and bore
        CHECK(c.at(FaceClass::pseudo_axisymmetric) == 2);  // both planar faces
        CHECK(c.at(FaceClass::cyclic) == n);
        CHECK(c.count(FaceClass::non_axisymmetric) == 0);
        REQUIRE(sym.groups.size() == 1);
        const CyclicGroup& g = sym.groups[0];
        CHECK(g.n == static_cast<std::size_t>(n));
        CHECK(g.full_circle);
        CHECK(deg(g.step) == Approx(360.0 / n).epsilon(1e-9));
        for (std::size_t k = 0; k < g.faces.size(); ++k) {
            CHECK(surface_kind(r, g.faces[k]) == "cylinder");
            CHECK(g.angles[k] == Approx(k * g.step).margin(1e-9));
        }
        REQUIRE(sym.patterns.size() == 1);
        const Pattern& p = sym.patterns[0];
        CHECK(p.instances.size() == static_cast<std::size_t>(n));
        CHECK(p.shared_edges == 0);
        // One hole of radius 0.6 at 6 spans 2 asin(0.1); the cuts lie midway between holes.
        CHECK(deg(p.extent.span) == Approx(deg(2 * std::asin(0.1))).epsilon(1e-3));
        REQUIRE(p.cut_angles.size() == static_cast<std::size_t>(n));
        for (const double cut : p.cut_angles) {
            const double rel = std::fmod(cut - 0.3 + 2 * kPi, g.step);
            CHECK(rel == Approx(g.step / 2).margin(1e-3));
        }
        CHECK(sym.interactions.empty());
        check_fractions(sym);
    }
}

TEST_CASE("a stepped shaft is fully axisymmetric", "[symmetry]") {
    Model m;
    const SolidId s = make_chamfered_shaft(m, Frame());
    const ModelSymmetry r = run(m, s);
    const SolidSymmetry& sym = r.solids[0];
    REQUIRE(!sym.faces.empty());
    for (const auto& f : sym.faces)
        CHECK(f.face_class == FaceClass::axisymmetric);
    CHECK(sym.groups.empty());
    CHECK(sym.patterns.empty());
    CHECK(sym.area_fraction.axisymmetric == Approx(1.0));
    // Proposed axis: the shaft's own.
    const ModelSymmetry a = run(m, s, std::nullopt);
    REQUIRE(!a.candidates.empty());
    CHECK(kTol.parallel(a.axis.direction, Vector3::UnitZ()));
    CHECK(kTol.is_zero(a.axis.origin.norm()));
    CHECK(a.candidates[0].support_fraction < 1.0);  // the end discs are planes: no vote
    CHECK(a.candidates[0].faces == 3);              // two cylinders and the chamfer cone
}

TEST_CASE("a six-tooth star: two groups in one connected-sector pattern, self-symmetric ends",
          "[symmetry]") {
    Model m;
    const SolidId s = make_star_prism(m, Frame(), 6);
    const ModelSymmetry r = run(m, s);
    const SolidSymmetry& sym = r.solids[0];
    const auto c = class_counts(sym);
    CHECK(c.at(FaceClass::axisymmetric) == 1);  // the bore
    CHECK(c.at(FaceClass::cyclic) == 12 + 2);   // tooth flanks and both star-shaped ends
    CHECK(c.count(FaceClass::non_axisymmetric) == 0);
    std::size_t flank_groups = 0, self_groups = 0;
    for (const CyclicGroup& g : sym.groups) {
        CHECK(g.n == 6);
        CHECK(g.full_circle);
        CHECK(deg(g.step) == Approx(60.0));
        if (g.self_symmetric) {
            ++self_groups;
            CHECK(surface_kind(r, g.faces[0]) == "plane");
        } else {
            ++flank_groups;
        }
    }
    CHECK(flank_groups == 2);
    CHECK(self_groups == 2);
    REQUIRE(sym.patterns.size() == 1);
    const Pattern& p = sym.patterns[0];
    CHECK(p.instances.size() == 6);
    CHECK(p.shared_edges == 1);  // the two flanks of one tooth meet at its tip (or root)
    std::vector<FaceId> all;
    for (const auto& inst : p.instances) {
        CHECK(inst.size() == 2);
        CHECK(connected(r.view->model, inst));
        all.insert(all.end(), inst.begin(), inst.end());
    }
    std::sort(all.begin(), all.end());
    CHECK(std::adjacent_find(all.begin(), all.end()) == all.end());  // a partition
    // A tooth spans one step: the cuts fall on the instance boundaries.
    CHECK(deg(p.extent.span) == Approx(60.0).epsilon(1e-6));
    CHECK(p.cut_angles.size() == 6);
    CHECK(sym.interactions.empty());
    check_fractions(sym);
}

TEST_CASE("4 and 18 holes in one flange: mixed orders where they meet", "[symmetry]") {
    Model m;
    auto holes = hole_circle(4, 5.0, 0.5);
    const auto outer = hole_circle(18, 8.0, 0.4, 0.1);
    holes.insert(holes.end(), outer.begin(), outer.end());
    const SolidId s = make_flange(m, Frame(), holes);
    const ModelSymmetry r = run(m, s);
    const SolidSymmetry& sym = r.solids[0];
    REQUIRE(sym.groups.size() == 2);
    std::vector<std::size_t> ns{sym.groups[0].n, sym.groups[1].n};
    std::sort(ns.begin(), ns.end());
    CHECK(ns == std::vector<std::size_t>{4, 18});
    CHECK(sym.patterns.size() == 2);
    REQUIRE(sym.interactions.size() == 1);
    const Interaction& in = sym.interactions[0];
    CHECK(in.kind == Interaction::Kind::mixed_orders);
    CHECK(in.orders == std::vector<std::size_t>{4, 18});
    // Half a turn repeats both: 4 and 18 are multiples of 2.
    CHECK(in.common_order == 2);
    CHECK(in.common_covers_all);
    // The two planar faces carry holes of both orders.
    REQUIRE(in.faces.size() == 2);
    for (const FaceId f : in.faces)
        CHECK(surface_kind(r, f) == "plane");
}

TEST_CASE("4 and 7 holes: mixed orders with no common sector but the full turn", "[symmetry]") {
    Model m;
    auto holes = hole_circle(4, 5.0, 0.5);
    const auto outer = hole_circle(7, 8.0, 0.4, 0.1);
    holes.insert(holes.end(), outer.begin(), outer.end());
    const SolidId s = make_flange(m, Frame(), holes);
    const ModelSymmetry r = run(m, s);
    const SolidSymmetry& sym = r.solids[0];
    REQUIRE(sym.interactions.size() == 1);
    const Interaction& in = sym.interactions[0];
    CHECK(in.orders == std::vector<std::size_t>{4, 7});
    CHECK(in.common_order == 1);
}

TEST_CASE(
    "8 bolt holes and one slot apart from them: a feature no sector repeats, 7 sectors "
    "outside it",
    "[symmetry]") {
    Model m;
    auto holes = hole_circle(8, 7.0, 0.6);  // the first at 0 degrees
    // A square slot near the bore (radius 3), centred at 0 degrees: touching no hole.
    holes.push_back({line_from({4.0, -0.5}), line_from({5.0, -0.5}), line_from({5.0, 0.5}),
                     line_from({4.0, 0.5})});
    const SolidId s = make_flange(m, Frame(), holes);
    const ModelSymmetry r = run(m, s);
    const SolidSymmetry& sym = r.solids[0];
    REQUIRE(sym.groups.size() == 1);
    CHECK(sym.groups[0].n == 8);
    CHECK(sym.groups[0].full_circle);
    REQUIRE(sym.patterns.size() == 1);
    REQUIRE(sym.interactions.size() == 1);
    const Interaction& in = sym.interactions[0];
    CHECK(in.kind == Interaction::Kind::non_axisymmetric_feature);
    CHECK(in.groups == std::vector<std::size_t>{0});
    REQUIRE(in.faces.size() == 4);  // the slot's walls
    for (const FaceId f : in.faces)
        CHECK(surface_kind(r, f) == "plane");
    // Its span: the slot's corners at (4, ±0.5) and (5, ±0.5) seen from the axis.
    const double half = std::atan2(0.5, 4.0);
    CHECK(in.extent.span == Approx(2.0 * half).epsilon(1e-9));
    CHECK(std::remainder(in.extent.start + half, 2.0 * kPi) == Approx(0.0).margin(1e-9));
    // The cuts fall between the holes (22.5, 67.5, ... degrees); the slot is inside the
    // sector from -22.5 to 22.5, so the other 7 are whole, from 22.5 degrees on.
    REQUIRE(in.outside.size() == 1);
    const auto& fit = in.outside[0];
    CHECK(fit.pattern == 0);
    REQUIRE(fit.starts.size() == 7);
    for (std::size_t k = 0; k < 7; ++k)
        CHECK(deg(fit.starts[k]) == Approx(22.5 + 45.0 * static_cast<double>(k)));
}

TEST_CASE("a bolt circle with one hole replaced by a slot is a broken pattern", "[symmetry]") {
    Model m;
    auto holes = hole_circle(12, 6.0, 0.5, 0.0, 0);
    // A square slot where hole 0 would be.
    holes.push_back({line_from({5.6, -0.4}), line_from({6.4, -0.4}), line_from({6.4, 0.4}),
                     line_from({5.6, 0.4})});
    const SolidId s = make_flange(m, Frame(), holes);
    const ModelSymmetry r = run(m, s);
    const SolidSymmetry& sym = r.solids[0];
    REQUIRE(sym.groups.size() == 1);
    const CyclicGroup& g = sym.groups[0];
    CHECK(g.n == 11);
    CHECK_FALSE(g.full_circle);
    CHECK(g.regular);
    CHECK(deg(g.step) == Approx(30.0));
    const auto c = class_counts(sym);
    CHECK(c.at(FaceClass::non_axisymmetric) == 4);  // the slot's walls
    REQUIRE(sym.interactions.size() == 1);
    const Interaction& in = sym.interactions[0];
    CHECK(in.kind == Interaction::Kind::broken_pattern);
    CHECK(in.groups == std::vector<std::size_t>{0});
    REQUIRE(in.faces.size() == 4);
    for (const FaceId f : in.faces)
        CHECK(surface_kind(r, f) == "plane");
    REQUIRE(sym.patterns.size() == 1);
    CHECK(sym.patterns[0].instances.size() == 11);
    CHECK(sym.patterns[0].cut_angles.size() == 10);  // between consecutive holes of the arc
}

TEST_CASE("a ring of 17 NURBS blades, and one perturbed blade", "[symmetry][nurbs]") {
    const BSplineSurface b = twisted_blade();
    {
        Model m;
        const SolidId s = make_blade_ring(m, Frame(), 17, b, kTol);
        const SolidSymmetry sym = run(m, s).solids[0];
        REQUIRE(sym.groups.size() == 1);
        CHECK(sym.groups[0].n == 17);
        CHECK(sym.groups[0].full_circle);
        CHECK(deg(sym.groups[0].step) == Approx(360.0 / 17));
        CHECK(sym.patterns.size() == 1);
    }
    auto with_pole = [&](double by) {
        auto poles = b.poles();
        poles[2 * 4 + 2] += by * Vector3(1, -2, 2) / 3.0;  // an interior pole
        return BSplineSurface(3, 3, b.u_knots(), b.v_knots(), 5, 4, poles, b.weights());
    };
    auto groups_with = [&](const BSplineSurface& other) {
        Model m;
        const SolidId s = make_blade_ring(m, Frame(), 17, b, kTol, 5, &other);
        return run(m, s).solids[0];
    };
    const SolidSymmetry near = groups_with(with_pole(kTol.linear() / 10));
    REQUIRE(near.groups.size() == 1);
    CHECK(near.groups[0].n == 17);
    auto check_one_left_out = [](const SolidSymmetry& sym) {
        REQUIRE(sym.groups.size() == 1);
        CHECK(sym.groups[0].n == 16);
        CHECK_FALSE(sym.groups[0].full_circle);
        CHECK(sym.groups[0].regular);  // an arc of 16 steps of 360/17 degrees
        std::size_t loose = 0;
        for (const auto& f : sym.faces)
            loose += f.face_class == FaceClass::non_axisymmetric;
        CHECK(loose == 1);
        // The odd blade stands where the arc's 17th repetition would be.
        REQUIRE(sym.interactions.size() == 1);
        CHECK(sym.interactions[0].kind == Interaction::Kind::broken_pattern);
        CHECK(sym.interactions[0].faces.size() == 1);
    };
    check_one_left_out(groups_with(with_pole(10 * kTol.linear())));
    auto w = b.weights();
    w[2 * 4 + 1] *= 1.0 + 1e-6;
    check_one_left_out(
        groups_with(BSplineSurface(3, 3, b.u_knots(), b.v_knots(), 5, 4, b.poles(), w)));
    auto ku = b.u_knots();
    ku[4] += 1e-6;
    check_one_left_out(
        groups_with(BSplineSurface(3, 3, ku, b.v_knots(), 5, 4, b.poles(), b.weights())));
}

TEST_CASE("axis auto under a rigid motion gives the same groups and patterns", "[symmetry]") {
    const Frame moved(Point3(3.5, -7.25, 12.0), Vector3(0.3, -0.5, 0.81), Vector3(1, 0.2, 0));
    for (const int which : {0, 1}) {
        Model a, b;
        const SolidId sa = which == 0 ? make_flange(a, Frame(), hole_circle(7, 6.0, 0.6, 0.3))
                                      : make_star_prism(a, Frame(), 6);
        const SolidId sb = which == 0 ? make_flange(b, moved, hole_circle(7, 6.0, 0.6, 0.3))
                                      : make_star_prism(b, moved, 6);
        const ModelSymmetry ra = run(a, sa);
        const ModelSymmetry rb = run(b, sb, std::nullopt);
        INFO("part " << which);
        REQUIRE(rb.axis_proposed);
        CHECK(kTol.parallel(rb.axis.direction, moved.z()));
        CHECK(kTol.is_zero(Axis{rb.axis.origin, rb.axis.direction}.distance(moved.origin())));
        const SolidSymmetry &xa = ra.solids[0], &xb = rb.solids[0];
        REQUIRE(xa.groups.size() == xb.groups.size());
        for (std::size_t i = 0; i < xa.groups.size(); ++i) {
            CHECK(xa.groups[i].faces == xb.groups[i].faces);
            CHECK(xa.groups[i].n == xb.groups[i].n);
        }
        REQUIRE(xa.patterns.size() == xb.patterns.size());
        for (std::size_t i = 0; i < xa.patterns.size(); ++i)
            CHECK(xa.patterns[i].instances == xb.patterns[i].instances);
        for (std::size_t i = 0; i < xa.faces.size(); ++i)
            CHECK(xa.faces[i].face_class == xb.faces[i].face_class);
    }
}

TEST_CASE("an axis off by more than the tolerance finds no cyclic groups", "[symmetry]") {
    Model m;
    const SolidId s = make_flange(m, Frame(), hole_circle(12, 6.0, 0.6));
    CHECK(run(m, s).solids[0].groups.size() == 1);
    const double tilt = 10 * kTol.angular();
    const Axis tilted{Point3::Zero(), Vector3(std::sin(tilt), 0, std::cos(tilt))};
    CHECK(run(m, s, tilted).solids[0].groups.empty());
    // Shifted along a mirror line of the bolt circle (here the x axis), the axis is
    // equidistant from each mirrored pair of holes, which then really are rotations of each
    // other about it: pairs, never the 12-fold group. Off every mirror line: nothing.
    const Axis on_mirror{Point3(10 * kTol.linear(), 0, 0), Vector3::UnitZ()};
    // Kept in a local: a range-for over a member reached through [] of a temporary would
    // read the result after it is destroyed.
    const ModelSymmetry mirrored = run(m, s, on_mirror);
    for (const CyclicGroup& g : mirrored.solids[0].groups)
        CHECK(g.n == 2);
    // Mirror lines of a 12-hole circle are 15 degrees apart: 7.5 degrees is as far from them
    // as it gets, and 100 tolerances away the pairs no longer match either.
    const double off_mirror = 7.5 * kPi / 180.0, by = 100 * kTol.linear();
    const Axis shifted{Point3(by * std::cos(off_mirror), by * std::sin(off_mirror), 0),
                       Vector3::UnitZ()};
    CHECK(run(m, s, shifted).solids[0].groups.empty());
    // Within the tolerance it still holds.
    const Axis nearly{Point3(kTol.linear() / 10, 0, 0), Vector3::UnitZ()};
    CHECK(run(m, s, nearly).solids[0].groups.size() == 1);
}

TEST_CASE("axis candidates whose supports tie go by their position, not by rounding",
          "[symmetry]") {
    // Four equal holes parallel to z (a plate's): their areas differ in the last bits only,
    // as the quadrature leaves copies of one feature. Given in any order and with any such
    // noise, the candidates come out in one order: by origin, x before y.
    topology::Model m;
    const topology::ShellId shell = m.add_shell(topology::SolidId(), false);
    const Point3 centres[] = {{15, 15, 0}, {5, 15, 0}, {15, 5, 0}, {5, 5, 0}};
    std::vector<topology::FaceId> faces;
    for (const Point3& c : centres) {
        const topology::SurfaceId s =
            m.add_surface(CylindricalSurface(Frame(c, Vector3::UnitZ(), Vector3::UnitX()), 2.0));
        faces.push_back(m.add_face(shell, s));
    }
    const auto proposed = [&](const std::vector<std::size_t>& order, double noise) {
        std::vector<AxisVoter> voters;
        for (std::size_t k = 0; k < order.size(); ++k) {
            const double area = 25.132741228718345 * (1.0 + noise * static_cast<double>(k));
            voters.push_back({&m, faces[order[k]], Transform::Identity(), area});
        }
        std::vector<Point3> origins;
        for (const AxisCandidate& c : propose_axes(voters, Tolerance())) {
            origins.push_back(c.axis.origin);
            CHECK(c.ties == 3);  // each among four equally supported
        }
        return origins;
    };
    const std::vector<Point3> expected = {{5, 5, 0}, {5, 15, 0}, {15, 5, 0}, {15, 15, 0}};
    for (const auto& [order, noise] : {std::pair{std::vector<std::size_t>{0, 1, 2, 3}, 1e-15},
                                       std::pair{std::vector<std::size_t>{3, 2, 1, 0}, 1e-15},
                                       std::pair{std::vector<std::size_t>{1, 3, 0, 2}, -2e-15},
                                       std::pair{std::vector<std::size_t>{2, 0, 3, 1}, 3e-14}}) {
        const std::vector<Point3> got = proposed(order, noise);
        REQUIRE(got.size() == expected.size());
        for (std::size_t k = 0; k < got.size(); ++k) {
            INFO("candidate " << k);
            CHECK((got[k] - expected[k]).norm() < 1e-12);
        }
    }
    // A clearly larger support still comes first.
    std::vector<AxisVoter> voters;
    for (std::size_t k = 0; k < faces.size(); ++k)
        voters.push_back({&m, faces[k], Transform::Identity(), k == 2 ? 30.0 : 25.0});
    const std::vector<AxisCandidate> c = propose_axes(voters, Tolerance());
    REQUIRE(c.size() == 4);
    CHECK((c.front().axis.origin - Point3(15, 5, 0)).norm() < 1e-12);
    CHECK(c.front().ties == 0);
    CHECK(c[1].ties == 2);
}

TEST_CASE("symmetry results are deterministic", "[symmetry]") {
    Model m;
    const SolidId s = make_star_prism(m, Frame(), 5);
    const SolidSymmetry a = run(m, s).solids[0], b = run(m, s).solids[0];
    REQUIRE(a.groups.size() == b.groups.size());
    for (std::size_t i = 0; i < a.groups.size(); ++i)
        CHECK(a.groups[i].faces == b.groups[i].faces);
    REQUIRE(a.patterns.size() == b.patterns.size());
    for (std::size_t i = 0; i < a.patterns.size(); ++i) {
        CHECK(a.patterns[i].instances == b.patterns[i].instances);
        CHECK(a.patterns[i].cut_angles == b.patterns[i].cut_angles);
    }
}

TEST_CASE("face areas: the original faces' sums, or the caller's table when given", "[symmetry]") {
    Model m;
    const SolidId s = make_flange(m, Frame(), hole_circle(7, 6.0, 0.6, 0.3));
    const std::vector<SolidId> defs{s};
    const std::vector<double> areas = original_face_areas(m, defs, kTol);
    const measures::MassProperties mp = measures::solid_mass_properties(m, s, kTol);
    double sum = 0.0;
    for (const FaceId f : m.faces()) {
        REQUIRE(std::isfinite(areas[f.index()]));
        sum += areas[f.index()];
    }
    CHECK(std::abs(sum - mp.area) <= 1e-12 * mp.area);

    const ModelSymmetry own = run(m, s);
    REQUIRE(own.solids.size() == 1);
    CHECK(std::abs(own.solids[0].total_area - mp.area) <= 1e-12 * mp.area);
    // Each maximal face's area is the sum over the original faces it merges.
    for (const FaceSymmetry& fs : own.solids[0].faces) {
        double want = 0.0;
        for (const FaceId o : own.view->face_origins.at(fs.face.index()))
            want += areas[o.index()];
        CHECK(fs.area == Approx(want).epsilon(1e-15));
    }
    // A caller's table is used as given: doubled areas, doubled totals, same fractions.
    std::vector<double> doubled = areas;
    for (double& a : doubled)
        a *= 2.0;
    const std::vector<PlacedSolid> solids{{s, Transform::Identity()}};
    SymmetryOptions o;
    o.face_areas = doubled;
    const ModelSymmetry given = analyze_symmetry(m, solids, o, kTol);
    REQUIRE(given.solids.size() == 1);
    CHECK(given.solids[0].total_area == Approx(2.0 * own.solids[0].total_area).epsilon(1e-15));
    CHECK(given.solids[0].area_fraction.cyclic ==
          Approx(own.solids[0].area_fraction.cyclic).epsilon(1e-14));
}
