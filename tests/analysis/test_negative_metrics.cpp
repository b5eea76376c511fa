#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/fixtures/builders/folded_plate.hpp"
#include "brepscope/fixtures/builders/rounded_box.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/maximal_view.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "complexity/blend_groups.hpp"
#include "complexity/complexity_combination.hpp"
#include "complexity/small_features.hpp"
#include "complexity/tangential_intersections.hpp"
#include "support/flipped_faces.hpp"
#include "support/unchecked_access.hpp"

using namespace brepscope;
using namespace brepscope::topology;
using namespace brepscope::analysis;

namespace {

Tolerance tolerance() {
    return Tolerance(1e-7, 1e-9, 1e-9);
}

Frame tilted() {
    return Frame(Point3(3.0, -2.0, 7.5), Vector3(0.3, -0.4, 0.866), Vector3(1.0, 0.2, 0.1));
}

struct Analysed {
    Model model;
    NegativeMetricsResult file, maximal;
};

// The negative metrics of the model's first solid on both views.
NegativeMetricsResult negative_of(const Model& m, double size, bool maximal) {
    const Tolerance tol = tolerance();
    const auto diags = validate_for_complexity(m, tol);
    NegativeOptions o;
    o.element_size = size;
    o.tolerance = tol;
    const SolidId solid = *m.solids().begin();
    if (!maximal) {
        const Provenance prov(m);
        return compute_negative_metrics(m, solid, prov, solid, diags, o);
    }
    const MaximalView v = maximal_view(m, tol);
    const Provenance prov(m, v);
    return compute_negative_metrics(v.model, *v.model.solids().begin(), prov, solid, diags, o);
}

std::size_t count_kind(const std::vector<NegativeItem>& items, const std::string& kind) {
    return static_cast<std::size_t>(std::count_if(
        items.begin(), items.end(), [&](const NegativeItem& i) { return i.kind == kind; }));
}

// A rectangle w × h with the corners listed (0: (w,0), 1: (w,h), 2: (0,h), 3: (0,0))
// rounded with radius r, counter-clockwise.
ProfileLoop rounded_rectangle(double w, double h, double r, std::vector<int> rounded) {
    auto is = [&](int c) { return std::find(rounded.begin(), rounded.end(), c) != rounded.end(); };
    ProfileLoop p;
    const Point2 corner[4] = {{w, 0}, {w, h}, {0, h}, {0, 0}};
    const Point2 in_dir[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};  // direction arriving
    // Walk the corners from the origin: each corner contributes its entry point (a line
    // starts there) and, when rounded, an arc to its exit point.
    for (int i = 0; i < 4; ++i) {
        const int k = (3 + i) % 4;
        const Point2 at = corner[k];
        const Point2 din = in_dir[k], dout = in_dir[(k + 1) % 4];
        if (is(k)) {
            p.push_back(arc_from(at - r * din, at - r * din + r * dout, true));
            p.push_back(line_from(at + r * dout));
        } else {
            p.push_back(line_from(at));
        }
    }
    return p;
}

}  // namespace

TEST_CASE("negative metrics: a cube has nothing to count at a fine size", "[negative]") {
    Model m;
    make_box(m, tilted(), 10.0, 10.0, 10.0);
    for (const bool maximal : {false, true}) {
        const auto r = negative_of(m, 2.0, maximal);
        CHECK(r.counts().sum() == 0);
        CHECK(r.unmeasured.empty());
    }
    // At size 50 the limit is 10: every edge (length 10) and every face (4A/P = 10) is small,
    // "less than or equal"; the faces' loops are single.
    const auto big = negative_of(m, 50.0, true);
    CHECK(big.small_edges.size() == 12);
    CHECK(big.small_faces.size() == 6);
    CHECK(big.close_loops.empty());
    REQUIRE_FALSE(big.small_faces.empty());
    CHECK(*big.small_faces.front().value == Approx(10.0).epsilon(1e-6));
    const auto bigger_than = negative_of(m, 49.9, true);
    CHECK(bigger_than.small_edges.empty());
    CHECK(bigger_than.small_faces.empty());
}

TEST_CASE("a small band round an axis is located on its boundary, not where rounding says",
          "[negative]") {
    // A thin disc: its cylindrical band (4A/P = 2h = 0.4) is small at size 5 (limit 1), its
    // area centroid lies on the cylinder's axis, from which every point of the band is as near.
    // Its location is a point of its boundary (a circle edge, at z = 0 or z = h) rather than
    // whichever point round the axis the projection's rounding picks at mid-height.
    const double r = 5.0, h = 0.2;
    Model m;
    make_cylinder(m, Frame(), r, h);
    const auto n = negative_of(m, 5.0, false);
    REQUIRE(n.small_faces.size() == 1);
    const NegativeItem& band = n.small_faces.front();
    CHECK(*band.value == Approx(2 * h).epsilon(1e-9));
    REQUIRE(band.at);
    const Point3& at = *band.at;
    CHECK(std::hypot(at.x(), at.y()) == Approx(r).epsilon(1e-9));
    CHECK(std::min(std::abs(at.z()), std::abs(at.z() - h)) < 1e-9);
}

TEST_CASE("negative metrics: a tiny edge and sliver faces at the stated size and just above",
          "[negative]") {
    Model m;
    make_box(m, tilted(), 10.0, 8.0, 0.3);
    // Edges of 0.3 count when size/5 >= 0.3.
    const auto at = negative_of(m, 1.5, true);
    CHECK(at.small_edges.size() == 4);
    for (const auto& it : at.small_edges)
        CHECK(*it.value == Approx(0.3).epsilon(1e-9));
    const auto fine = negative_of(m, 1.49, true);
    CHECK(fine.small_edges.empty());
    // Side faces 10 × 0.3 and 8 × 0.3: 4A/P = 12/20.6 and 9.6/16.6.
    const double rh_long = 4.0 * 3.0 / 20.6, rh_short = 4.0 * 2.4 / 16.6;
    const auto slivers = negative_of(m, 5.0 * rh_long, true);
    CHECK(slivers.small_faces.size() == 4);  // rh_short < rh_long
    const auto only_short = negative_of(m, 5.0 * (0.5 * (rh_long + rh_short)), true);
    CHECK(only_short.small_faces.size() == 2);
    for (const auto& it : only_short.small_faces)
        CHECK(*it.value == Approx(rh_short).epsilon(1e-6));
}

TEST_CASE("negative metrics: a wedge with a 15 degree edge has three bad angles", "[negative]") {
    Model m;
    const double a = 15.0 * std::numbers::pi / 180.0;
    const ProfileLoop tri = {line_from({0, 0}), line_from({10, 0}),
                             line_from({0, 10 * std::tan(a)})};
    // Angles 90 at the origin, 15 at (10, 0), 75 at the top.
    const ProfileLoop loops[] = {tri};
    make_extrusion(m, tilted(), loops, 4.0);
    for (const bool maximal : {false, true}) {
        const auto r = negative_of(m, 2.0, maximal);
        INFO("maximal " << maximal);
        CHECK(r.bad_angles.size() == 3);
        CHECK(count_kind(r.bad_angles, "vertex_angle") == 2);
        CHECK(count_kind(r.bad_angles, "dihedral_angle") == 1);
        for (const auto& it : r.bad_angles)
            CHECK(*it.value == Approx(15.0).epsilon(1e-6));
        CHECK(r.blend_groups.empty());
        CHECK(r.tangential_intersections.empty());
    }
}

TEST_CASE("negative metrics: a face whose same_sense is written against its loops", "[negative]") {
    // A rounded corner: the cylinder meets both flat sides tangentially (180 degrees). An
    // exporter writes the cylinder's same_sense flag the wrong way round; its loops, which the
    // neighbouring faces share, still say which way it faces. Read by the flag, both tangent edges
    // would be knife edges of 0 or 360 degrees.
    Model m;
    const ProfileLoop loops[] = {rounded_rectangle(10, 6, 2, {1})};
    make_extrusion(m, tilted(), loops, 3.0);
    REQUIRE(test_support::flip_sense_of<CylindricalSurface>(m) == 1);
    const auto r = negative_of(m, 2.0, false);
    CHECK(r.bad_angles.empty());
    CHECK(r.tangential_intersections.empty());
}

TEST_CASE("negative metrics: a pointed cone's side has 4A/P of twice its slant height",
          "[negative]") {
    // Radius 1, height 1: the side's area is pi r s and its boundary the base circle, 2 pi r
    // (the seam and the apex are not boundary), so 4A/P = 2s = 2 sqrt(2); the base disk's is
    // 2. Counting the seam's two uses in P (as a count on a model with seams might) would
    // give 4 pi r s / (2 pi r + 2 s) = 1.95 and make the side small at a limit of 2.4.
    Model m;
    make_cone(m, tilted(), 1.0, 0.0, 1.0);
    const double slant = std::sqrt(2.0);
    for (const bool maximal : {false, true}) {
        INFO("maximal " << maximal);
        const auto at_2_4 = negative_of(m, 5.0 * 2.4, maximal);
        REQUIRE(at_2_4.small_faces.size() == 1);
        CHECK(*at_2_4.small_faces[0].value == Approx(2.0).epsilon(1e-6));
        const auto at_side = negative_of(m, 5.0 * 2.0 * slant, maximal);
        REQUIRE(at_side.small_faces.size() == 2);
        std::vector<double> rh;
        for (const auto& it : at_side.small_faces)
            rh.push_back(*it.value);
        std::sort(rh.begin(), rh.end());
        CHECK(rh[0] == Approx(2.0).epsilon(1e-6));
        CHECK(rh[1] == Approx(2.0 * slant).epsilon(1e-6));
    }
}

TEST_CASE("negative metrics: two holes closer than size/5 make one close loop per face",
          "[negative]") {
    Model m;
    const ProfileLoop outer = {line_from({0, 0}), line_from({20, 0}), line_from({20, 10}),
                               line_from({0, 10})};
    // Circles of radius 2 about (6, 5) and (10.5, 5): 0.5 apart.
    const ProfileLoop h1 = {arc_from({8, 5}, {6, 5})};
    const ProfileLoop h2 = {arc_from({12.5, 5}, {10.5, 5})};
    const ProfileLoop loops[] = {outer, h1, h2};
    make_extrusion(m, tilted(), loops, 1.0);
    for (const bool maximal : {false, true}) {
        INFO("maximal " << maximal);
        // Limit 0.6: the holes on the top and bottom faces; the holes' rims are 1 apart.
        const auto r = negative_of(m, 3.0, maximal);
        REQUIRE(r.close_loops.size() == 2);
        for (const auto& it : r.close_loops) {
            CHECK(*it.value == Approx(0.5).epsilon(1e-6));
            CHECK(it.kind == "loops");
        }
        CHECK(negative_of(m, 2.45, maximal).close_loops.empty());
        // Limit 1.2: each hole's cylinder band (one loop over its seam) has rims 1 apart.
        const auto wide = negative_of(m, 6.0, maximal);
        CHECK(wide.close_loops.size() == 4);
        CHECK(count_kind(wide.close_loops, "band_rims") == 2);
    }
}

TEST_CASE("negative metrics: a hole inside the outer loop's box is close only near an edge",
          "[negative]") {
    // The hole's box lies inside the outer loop's, so the loops' boxes never tell them apart;
    // the edges' boxes do where every outer edge is farther than the limit from the hole.
    const ProfileLoop outer = {line_from({0, 0}), line_from({20, 0}), line_from({20, 10}),
                               line_from({0, 10})};
    for (const double y : {5.0, 2.5}) {
        INFO("hole at y = " << y);
        Model m;
        const ProfileLoop hole = {arc_from({12, y}, {10, y})};  // radius 2 about (10, y)
        const ProfileLoop loops[] = {outer, hole};
        make_extrusion(m, Frame(), loops, 1.0);  // axis-aligned: the edges' boxes are tight
        // Limit 0.6: the hole is 3 from the outer edges at y = 5, 0.5 from the bottom at 2.5
        // (on the top and bottom faces).
        const auto r = negative_of(m, 3.0, false);
        std::size_t loops_kind = 0;
        for (const auto& it : r.close_loops) {
            if (it.kind == "loops") {
                ++loops_kind;
                CHECK(*it.value == Approx(0.5).epsilon(1e-6));
            }
        }
        CHECK(loops_kind == (y < 3.0 ? 2U : 0U));
    }
}

TEST_CASE("negative metrics: rounded corners are blend groups", "[negative][blend]") {
    const Tolerance tol = tolerance();
    SECTION("one rounded corner: one group") {
        Model m;
        const ProfileLoop loops[] = {rounded_rectangle(10, 6, 2, {1})};
        make_extrusion(m, tilted(), loops, 3.0);
        for (const bool maximal : {false, true}) {
            const auto r = negative_of(m, 2.0, maximal);
            REQUIRE(r.blend_groups.size() == 1);
            CHECK(*r.blend_groups[0].value == 1.0);
        }
        // The blend face is the cylinder; its opposite edge is the other tangent line, with
        // the normals a quarter turn apart.
        std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
        const auto blends = detect_blend_faces(m, faces, tol);
        REQUIRE(blends.size() == 1);
        CHECK(std::holds_alternative<CylindricalSurface>(m.face_surface(blends[0].face)));
        CHECK(blends[0].normal_angle == Approx(90.0).epsilon(1e-6));
        CHECK(blends[0].opposite_dihedral == Approx(180.0).epsilon(1e-6));
        CHECK(std::holds_alternative<Line>(m.curve(m.edge(blends[0].opposite).curve)));
    }
    SECTION("two separate rounded corners: two groups") {
        Model m;
        const ProfileLoop loops[] = {rounded_rectangle(10, 6, 2, {0, 2})};
        make_extrusion(m, tilted(), loops, 3.0);
        for (const bool maximal : {false, true})
            CHECK(negative_of(m, 2.0, maximal).blend_groups.size() == 2);
    }
    SECTION("two tangent quarter rounds in a row: one group of two faces") {
        Model m;
        // (0,0) -> (10,0), a quarter of radius 2 about (10,2), a quarter of radius 3 about
        // (9,2), then back along y = 5 and x = 0. The rounds meet tangentially at (12, 2).
        const ProfileLoop p = {line_from({0, 0}), arc_from({10, 0}, {10, 2}),
                               arc_from({12, 2}, {9, 2}), line_from({9, 5}), line_from({0, 5})};
        const ProfileLoop loops[] = {p};
        make_extrusion(m, tilted(), loops, 3.0);
        for (const bool maximal : {false, true}) {
            const auto r = negative_of(m, 2.0, maximal);
            REQUIRE(r.blend_groups.size() == 1);
            CHECK(*r.blend_groups[0].value == 2.0);
        }
    }
    SECTION("a stadium's half rounds (normals half a turn apart)") {
        Model m;
        const ProfileLoop p = {line_from({0, 0}), arc_from({10, 0}, {10, 2}), line_from({10, 4}),
                               arc_from({0, 4}, {0, 2})};
        const ProfileLoop loops[] = {p};
        make_extrusion(m, tilted(), loops, 3.0);
        std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
        const auto blends = detect_blend_faces(m, faces, tol);
        REQUIRE(blends.size() == 2);
        for (const auto& b : blends)
            CHECK(b.normal_angle == Approx(180.0).epsilon(1e-6));
        CHECK(negative_of(m, 2.0, true).blend_groups.size() == 2);
    }
    SECTION("a round spanning the rule's limit, 87 degrees, is a blend wherever it lies") {
        // Its normals at the two tangent lines are 87 degrees apart: exactly 3 off 90, the
        // rule's limit, so only round-off would decide it if angles were not read at the
        // tolerance's resolution (exports of one part disagreed on such corner faces).
        const double pi = std::numbers::pi, a = 87.0 * pi / 180.0, r = 2.0;
        const Point2 c(10, r);
        const Point2 arc_end = c + r * Point2(std::sin(a), -std::cos(a));
        const Point2 top = arc_end + 5.0 * Point2(std::cos(a), std::sin(a));
        const ProfileLoop p = {line_from({0, 0}), arc_from({10, 0}, c), line_from(arc_end),
                               line_from(top), line_from({0, top.y()})};
        const ProfileLoop loops[] = {p};
        std::size_t placements = 0;
        for (int k = 0; k < 24; ++k) {
            const double t = 0.26 * k;
            const Frame f(Point3(0.1 * k, -0.3 * k, 1.7 * k),
                          Vector3(std::cos(t), std::sin(t) * 0.6, std::sin(t) * 0.8),
                          Vector3(-std::sin(t), std::cos(t) * 0.6, std::cos(t) * 0.8));
            Model m;
            make_extrusion(m, f, loops, 3.0);
            std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
            const auto blends = detect_blend_faces(m, faces, tol);
            INFO("placement " << k);
            REQUIRE(blends.size() == 1);
            CHECK(std::holds_alternative<CylindricalSurface>(m.face_surface(blends[0].face)));
            CHECK(blends[0].normal_angle == Approx(87.0).epsilon(1e-9));
            ++placements;
        }
        CHECK(placements == 24);
    }
    SECTION("a plain cylinder and a box have no blends") {
        Model m;
        make_cylinder(m, tilted(), 3.0, 5.0);
        make_box(m, Frame(), 1, 2, 3);
        std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
        CHECK(detect_blend_faces(m, faces, tol).empty());
    }
}

TEST_CASE("negative metrics: the validator's flagged entities are the bad definitions",
          "[negative]") {
    Model m;
    make_box(m, Frame(), 10.0, 10.0, 10.0);
    CHECK(negative_of(m, 2.0, false).bad_definitions.empty());
    // Inject two problems: one vertex moved off its edges' ends, one face's surface moved.
    const VertexId v = *m.vertices().begin();
    m.move_vertex(v, m.vertex(v).point + Vector3(0.5, 0.0, 0.0));
    FaceId top;
    for (const FaceId f : m.faces()) {
        const auto& s = m.face_surface(f);
        if (const auto* pl = std::get_if<Plane>(&s); pl && pl->frame().origin().z() > 5.0)
            top = f;
    }
    REQUIRE(top.valid());
    m.replace_surface(m.face(top).surface,
                      Plane(Frame(Point3(0, 0, 10.7), Vector3::UnitZ(), Vector3::UnitX())));
    const auto r = negative_of(m, 2.0, false);
    std::vector<std::string> kinds;
    for (const auto& it : r.bad_definitions) {
        kinds.push_back(it.kind);
        CHECK(it.at.has_value());
    }
    INFO([&] {
        std::string s;
        for (const auto& it : r.bad_definitions)
            s += it.kind + " " + it.message + "\n";
        return s;
    }());
    CHECK(std::count(kinds.begin(), kinds.end(), "vertex_off_curve") == 1);
    // The moved surface puts its 4 edges off it (one finding per edge: edge_off_surface).
    CHECK(std::count(kinds.begin(), kinds.end(), "edge_off_surface") == 4);
    CHECK(r.bad_definitions.size() == 5);
}

TEST_CASE("negative metrics: small counts never decrease as the element size grows", "[negative]") {
    Model m;
    const ProfileLoop outer = rounded_rectangle(20, 10, 1.5, {0, 1, 2, 3});
    const ProfileLoop h1 = {arc_from({8, 5}, {6, 5})};
    const ProfileLoop h2 = {arc_from({12.5, 5}, {10.5, 5})};
    const ProfileLoop loops[] = {outer, h1, h2};
    make_extrusion(m, tilted(), loops, 0.8);
    std::size_t e = 0, f = 0, l = 0;
    for (const double size : {0.5, 1.0, 2.0, 2.5, 3.0, 4.0, 6.0, 10.0, 20.0, 60.0, 200.0}) {
        const auto r = negative_of(m, size, true);
        INFO("size " << size);
        CHECK(r.small_edges.size() >= e);
        CHECK(r.small_faces.size() >= f);
        CHECK(r.close_loops.size() >= l);
        e = r.small_edges.size();
        f = r.small_faces.size();
        l = r.close_loops.size();
    }
    CHECK(e > 0);
    CHECK(f > 0);
    CHECK(l > 0);
}

TEST_CASE("negative metrics: invariant under rigid motion and uniform scaling", "[negative]") {
    auto build = [](const Frame& frame, double s) {
        Model m;
        const ProfileLoop outer = rounded_rectangle(20 * s, 10 * s, 1.5 * s, {0, 2});
        const ProfileLoop h1 = {arc_from(Point2(8, 5) * s, Point2(6, 5) * s)};
        const ProfileLoop h2 = {arc_from(Point2(12.5, 5) * s, Point2(10.5, 5) * s)};
        const ProfileLoop wedge = {line_from(Point2(15, 2) * s), line_from(Point2(18, 2) * s),
                                   line_from(Point2(15, 2.6) * s)};
        const ProfileLoop loops[] = {outer, h1, h2, wedge};
        make_extrusion(m, frame, loops, 0.8 * s);
        return m;
    };
    auto signature = [](const NegativeMetricsResult& r) {
        const auto c = r.counts();
        return std::vector<std::size_t>{
            r.small_edges.size(), r.small_faces.size(), r.close_loops.size(),      c.bad_angles,
            c.bad_definitions,    c.blend_groups,       c.tangential_intersections};
    };
    const Model base = build(Frame(), 1.0);
    const Model moved = build(tilted(), 1.0);
    const Model scaled = build(tilted(), 7.0);
    for (const double size : {1.0, 3.0, 8.0}) {
        for (const bool maximal : {false, true}) {
            INFO("size " << size << " maximal " << maximal);
            const auto a = negative_of(base, size, maximal);
            CHECK(signature(a) == signature(negative_of(moved, size, maximal)));
            CHECK(signature(a) == signature(negative_of(scaled, 7.0 * size, maximal)));
            CHECK(a.bad_angles.size() == 3);
            CHECK(a.blend_groups.size() == 2);
        }
    }
}

TEST_CASE("negative metrics: a cusp between a plane and a cylinder is a tangential intersection",
          "[negative][tangential]") {
    const Tolerance tol = tolerance();
    SECTION("Figure 7 b: the caps' vertex angle of 0 at a cusp (one instance)") {
        // Outside the circle of radius 5 about (0, 5): the line y = 0 runs into (0, 0) and
        // the arc leaves it backwards, tangent to the line, for an eighth of a turn; then
        // straight to (-5, 5) and down.
        Model m;
        const double h = 5.0 * std::sqrt(0.5);
        const ProfileLoop p = {line_from({-5, 0}), arc_from({0, 0}, {0, 5}, false),
                               line_from({-h, 5.0 - h}), line_from({-5, 5})};
        const ProfileLoop loops[] = {p};
        make_extrusion(m, tilted(), loops, 3.0);
        for (const bool maximal : {false, true}) {
            INFO("maximal " << maximal);
            const auto r = negative_of(m, 1.0, maximal);
            REQUIRE(r.tangential_intersections.size() == 1);
            const auto& it = r.tangential_intersections[0];
            CHECK(*it.value < 1.0);  // the cap's vertex angle at the cusp
            CHECK(it.entities.front().kind == EntityKind::edge);
            // The cusp's 0-degree corners on both caps and its knife edge are bad angles.
            CHECK(r.bad_angles.size() == 3);
        }
        std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
        std::vector<SmallVertexAngle> none;
        CHECK(tangential_intersections(m, none, tol).empty());
    }
    SECTION("Figure 7 a: a smooth tangency has no small angle and is not counted") {
        // A line tangent to a quarter arc, continuing smoothly: (0,0) -> (5,0), a quarter
        // about (5, 3) to (8, 3), up to (8, 6), back.
        Model m;
        const ProfileLoop p = {line_from({0, 0}), arc_from({5, 0}, {5, 3}), line_from({8, 3}),
                               line_from({8, 6}), line_from({0, 6})};
        const ProfileLoop loops[] = {p};
        make_extrusion(m, tilted(), loops, 3.0);
        for (const bool maximal : {false, true}) {
            const auto r = negative_of(m, 1.0, maximal);
            CHECK(r.tangential_intersections.empty());
            CHECK(r.bad_angles.empty());
        }
    }
}

TEST_CASE("validate_for_complexity: inverted shells are flagged with their exact volume",
          "[negative][validator]") {
    // The inverted-shell rule screens each shell's volume sign with a low-order rule; a shell
    // found inverted must still report the full-accuracy volume as its deviation.
    const Tolerance tol = tolerance();
    auto inverted = [&](const Model& m) {
        std::vector<Diagnostic> out;
        for (const Diagnostic& d : validate_for_complexity(m, tol))
            if (d.kind == DiagnosticKind::inverted_shell)
                out.push_back(d);
        return out;
    };
    Model box;
    make_box(box, tilted(), 2.0, 3.0, 4.0);
    Model cyl;
    make_cylinder(cyl, tilted(), 1.5, 4.0);
    for (Model* m : {&box, &cyl}) {
        CHECK(inverted(*m).empty());
        const ShellId shell = *m->shells().begin();
        const double exact = *measures::shell_volume(*m, shell, tol);
        REQUIRE(exact > 0.0);
        // An outer shell marked as a void: it encloses positive volume.
        testing::unchecked(*m, shell).is_void = true;
        auto ds = inverted(*m);
        REQUIRE(ds.size() == 1);
        CHECK(ds[0].entity == ref(shell));
        CHECK(*ds[0].deviation == exact);  // the same computation, bit for bit
        testing::unchecked(*m, shell).is_void = false;
        // Every face pointing in: the outer shell encloses negative volume.
        for (const FaceId f : m->faces())
            m->set_face_sense(f, !m->face(f).same_sense);
        ds = inverted(*m);
        REQUIRE(ds.size() == 1);
        CHECK(*ds[0].deviation == -*measures::shell_volume(*m, shell, tol));
        CHECK(*ds[0].deviation == Approx(exact).epsilon(1e-9));
    }
}

namespace {

// What the angle-reading metrics say about a solid, on one view: the blend groups (their
// faces), the tangential intersections, the bad angles, the Cartesian edges, the sweep and
// C without the bad definitions (the validator reports a flag written against the loops).
struct AngleReadings {
    std::vector<std::vector<EntityRef>> blend_groups;
    std::size_t tangential = 0, bad_angles = 0, cartesian_edges = 0;
    double sweep = 0.0, c = 0.0;
    bool sweepable = false;
    std::string sweep_reason;
    std::vector<FaceId> sources, targets;
};

AngleReadings readings(const Model& m, TopologyView view) {
    ComplexityOptions o;
    o.element_size = 2.0;
    o.view = view;
    o.tolerance = tolerance();
    const ComplexityAnalysis ca(m, o);
    const SolidComplexity sc = ca.analyze(*m.solids().begin());
    AngleReadings r;
    for (const NegativeItem& g : sc.negative.blend_groups)
        r.blend_groups.push_back(g.entities);
    r.tangential = sc.negative.tangential_intersections.size();
    r.bad_angles = sc.negative.bad_angles.size();
    r.cartesian_edges = sc.base.cartesian_edge_count;
    r.sweep = sc.base.sweep.value;
    r.sweepable = sc.base.sweep.sweepable;
    r.sweep_reason = sc.base.sweep.reason;
    r.sources = sc.base.sweep.source_faces;
    r.targets = sc.base.sweep.target_faces;
    NegativeMetrics n = sc.negative.counts();
    n.bad_definitions = 0;
    r.c = combine(sc.base.metrics, n).c;
    return r;
}

void require_same(const AngleReadings& a, const AngleReadings& b) {
    CHECK(a.blend_groups == b.blend_groups);
    CHECK(a.tangential == b.tangential);
    CHECK(a.bad_angles == b.bad_angles);
    CHECK(a.cartesian_edges == b.cartesian_edges);
    CHECK(a.sweep == b.sweep);
    CHECK(a.sweepable == b.sweepable);
    CHECK(a.sweep_reason == b.sweep_reason);
    CHECK(a.sources == b.sources);
    CHECK(a.targets == b.targets);
    CHECK(a.c == b.c);
}

}  // namespace

TEST_CASE(
    "complexity: faces whose same_sense is written against their loops read as written "
    "the right way",
    "[negative][blend][sweep]") {
    // Each part, then the same part with the flags of its blend faces (and of one of two
    // coplanar faces) written the wrong way round, as some exporters do: the loops, which the
    // neighbouring faces share, still say which way each face points, and every metric that
    // reads an angle or a normal reads it from them (one measures::FaceSides per analysis).
    SECTION("an extruded rounded corner, one side split in two coplanar faces") {
        Model m;
        const ProfileLoop p = {line_from({0, 0}),  line_from({5, 0}),  arc_from({10, 0}, {10, 2}),
                               line_from({12, 2}), line_from({12, 6}), line_from({0, 6})};
        const ProfileLoop loops[] = {p};
        make_extrusion(m, tilted(), loops, 3.0);
        const AngleReadings file = readings(m, TopologyView::file);
        const AngleReadings maximal = readings(m, TopologyView::maximal);
        REQUIRE(file.blend_groups.size() == 1);
        CHECK(file.sweepable);
        // The two bottom faces meet at 180 degrees: Cartesian in the file view.
        const measures::FaceSides sides(m, tolerance());
        FaceId split;
        for (const EdgeId e : m.edges()) {
            const std::vector<FaceId> fs = edge_faces(m, e);
            const auto d = measures::dihedral_angle(m, e, tolerance(), sides);
            if (fs.size() == 2 && std::holds_alternative<Plane>(m.face_surface(fs[0])) &&
                std::holds_alternative<Plane>(m.face_surface(fs[1])) && d &&
                std::abs(*d - 180.0) < 1.0)
                split = fs[0];
        }
        REQUIRE(split.valid());
        std::size_t flipped = 0;
        for (const FaceId f : m.faces()) {
            if (!std::holds_alternative<Plane>(m.face_surface(f))) {
                m.set_face_sense(f, !m.face(f).same_sense);
                ++flipped;
            }
        }
        REQUIRE(flipped == 1);
        require_same(readings(m, TopologyView::file), file);
        require_same(readings(m, TopologyView::maximal), maximal);
        // One of the coplanar faces too: their edge is still at 180 degrees, Cartesian. (The
        // maximal view merges only faces of one sense, so it is not compared here.)
        m.set_face_sense(split, !m.face(split).same_sense);
        require_same(readings(m, TopologyView::file), file);
    }
    SECTION("a rounded box: quarter cylinders and sphere octants") {
        Model m;
        fixtures::make_rounded_box(m, tilted(), 10.0, 8.0, 6.0, 1.5);
        const AngleReadings file = readings(m, TopologyView::file);
        const AngleReadings maximal = readings(m, TopologyView::maximal);
        REQUIRE(file.blend_groups.size() == 1);
        std::size_t flipped = 0;
        for (const FaceId f : m.faces()) {
            if (!std::holds_alternative<Plane>(m.face_surface(f))) {
                m.set_face_sense(f, !m.face(f).same_sense);
                ++flipped;
            }
        }
        REQUIRE(flipped == 20);
        require_same(readings(m, TopologyView::file), file);
        require_same(readings(m, TopologyView::maximal), maximal);
    }
}

TEST_CASE(
    "negative metrics: a face whose area the file leaves in doubt is small only where "
    "all of its range is",
    "[negative]") {
    // A plate whose top and bottom loops fold their four corners back across themselves by
    // e (as a KiCad SO package writes its top face): the file leaves an area in doubt about
    // those ears, so the face's hydraulic radius is a range, decided against a limit only
    // outside it.
    const double w = 3, h = 2, e = 0.05;
    Model m;
    fixtures::make_folded_plate(m, tilted(), w, h, e, 1.0);
    const Tolerance tol = tolerance();
    std::vector<FaceId> caps;
    for (const FaceId f : m.faces())
        if (face_edges(m, f).size() == 8)
            caps.push_back(f);
    REQUIRE(caps.size() == 2);
    const measures::FaceMeasures measured(m, tol);
    const measures::FaceIntegrals fi = measured.integrals(caps[0]);
    REQUIRE(fi.ok());
    REQUIRE(fi.area_uncertainty > 0.0);
    EdgeLengths lengths(m);
    const double perimeter = lengths.face_perimeter(caps[0]);
    const Provenance prov(m);
    const auto at = [&](double area) {
        std::vector<NegativeItem> unmeasured;
        const FaceId one[] = {caps[0]};
        const auto small =
            small_faces(m, one, 4.0 * area / perimeter, prov, tol, lengths, unmeasured, &measured);
        return std::make_pair(small.size(), unmeasured);
    };
    const double u = fi.area_uncertainty;
    // The limit at the measured area: within the range, not decided, and said why.
    const auto [in_small, in_open] = at(fi.area);
    CHECK(in_small == 0);
    REQUIRE(in_open.size() == 1);
    CHECK_THAT(in_open[0].message, Catch::Contains("area not decided against the limit: its "
                                                   "loops as the file writes them cross"));
    // Above the whole range: small; below it: not, both decided.
    const auto [above_small, above_open] = at(fi.area + 2 * u);
    CHECK(above_small == 1);
    CHECK(above_open.empty());
    const auto [below_small, below_open] = at(fi.area - 2 * u);
    CHECK(below_small == 0);
    CHECK(below_open.empty());
}
