#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "measures_support.hpp"
#include "support/flipped_faces.hpp"

using namespace brepscope;
using namespace brepscope::topology;
using namespace brepscope::analysis::measures;
using namespace measures_test;

namespace {

constexpr double kAngleEps = 1e-9;  // degrees

std::vector<double> all_vertex_angles(const Model& m, FaceId f) {
    std::vector<double> out;
    for (const LoopId l : face_loops(m, f)) {
        for (const VertexAngle& a : loop_vertex_angles(m, l, Tolerance())) {
            out.push_back(a.degrees);
        }
    }
    return out;
}

std::size_t count_near(const std::vector<double>& v, double x) {
    return static_cast<std::size_t>(
        std::count_if(v.begin(), v.end(), [&](double a) { return std::abs(a - x) < kAngleEps; }));
}

}  // namespace

TEST_CASE("box: every vertex angle and dihedral angle is 90") {
    Model m;
    make_box(m, random_frame(1), 1, 2, 3);
    for (const FaceId f : m.faces()) {
        const auto a = all_vertex_angles(m, f);
        CHECK(a.size() == 4);
        CHECK(count_near(a, 90.0) == 4);
    }
    for (const EdgeId e : m.edges()) {
        for (const double frac : {0.0, 0.3, 1.0}) {
            const Edge& ed = m.edge(e);
            const auto d =
                dihedral_angle(m, e, ed.range.lo + frac * ed.range.length(), Tolerance());
            REQUIRE(d);
            CHECK(std::abs(*d - 90.0) < kAngleEps);
        }
    }
}

TEST_CASE("L-bracket: a 270 vertex on each cap, a 270 (concave) edge") {
    Model m;
    make_l_bracket(m, random_frame(2), 2, 2, 1, 1);
    std::size_t caps = 0;
    for (const FaceId f : m.faces()) {
        const auto a = all_vertex_angles(m, f);
        if (a.size() == 6) {
            ++caps;
            CHECK(count_near(a, 90.0) == 5);
            CHECK(count_near(a, 270.0) == 1);
        } else {
            CHECK(count_near(a, 90.0) == 4);
        }
    }
    CHECK(caps == 2);
    std::vector<double> d;
    for (const EdgeId e : m.edges()) {
        d.push_back(dihedral_angle(m, e, Tolerance()).value());
    }
    CHECK(d.size() == 18);
    CHECK(count_near(d, 270.0) == 1);
    CHECK(count_near(d, 90.0) == 17);
}

TEST_CASE("cylinder meeting planes tangentially: 180") {
    Model m;
    make_slot(m, random_frame(3));
    std::vector<double> d;
    for (const EdgeId e : m.edges()) {
        d.push_back(dihedral_angle(m, e, Tolerance()).value());
    }
    // Two vertical edges where the half-cylinder meets the flat sides.
    CHECK(count_near(d, 180.0) == 2);
    CHECK(count_near(d, 90.0) == d.size() - 2);
    for (const FaceId f : m.faces()) {
        if (std::holds_alternative<Plane>(m.face_surface(f)) &&
            all_vertex_angles(m, f).size() == 4) {
            const auto a = all_vertex_angles(m, f);
            if (count_near(a, 180.0) == 2) {
                CHECK(count_near(a, 90.0) == 2);  // a cap: line-arc junctions are smooth
            }
        }
    }
}

TEST_CASE("a face whose same_sense is written against its loops: the loops decide") {
    // The slot's half-cylinder with its flag flipped: its loops still run counter-clockwise
    // about the outward normal, and FaceSides reads that; the flag alone makes both tangent
    // edges knife edges and the cylinder's corners 270.
    Model m;
    make_slot(m, random_frame(3));
    const Tolerance tol;
    REQUIRE(test_support::flip_sense_of<CylindricalSurface>(m) == 1);
    const FaceSides by_loops(m, tol);
    std::vector<double> d, as_written;
    for (const EdgeId e : m.edges()) {
        d.push_back(dihedral_angle(m, e, tol, by_loops).value());
        as_written.push_back(dihedral_angle(m, e, tol).value());
    }
    CHECK(count_near(d, 180.0) == 2);
    CHECK(count_near(d, 90.0) == d.size() - 2);
    CHECK(count_near(as_written, 180.0) == 0);
    for (const FaceId f : m.faces()) {
        const bool cylinder = std::holds_alternative<CylindricalSurface>(m.face_surface(f));
        CHECK(by_loops.along_surface_normal(m, f) == (cylinder != m.face(f).same_sense));
        if (cylinder) {
            std::vector<double> a;
            for (const LoopId l : face_loops(m, f)) {
                for (const VertexAngle& va : loop_vertex_angles(m, l, tol, by_loops)) {
                    a.push_back(va.degrees);
                }
            }
            CHECK(count_near(a, 90.0) == 4);
        }
    }
}

TEST_CASE("wedge with a 15-degree edge: a bad angle") {
    Model m;
    make_wedge(m, random_frame(4), 4.0, 1.0, 15.0);
    std::vector<double> d;
    for (const EdgeId e : m.edges()) {
        d.push_back(dihedral_angle(m, e, Tolerance()).value());
    }
    CHECK(count_near(d, 15.0) == 1);
    CHECK(count_near(d, 75.0) == 1);
    CHECK(count_near(d, 90.0) == 7);
    std::size_t fifteen = 0;
    for (const FaceId f : m.faces()) {
        fifteen += count_near(all_vertex_angles(m, f), 15.0);
    }
    CHECK(fifteen == 2);  // top and bottom caps
}

TEST_CASE("seams and degenerate edges are not measured") {
    Model m;
    make_sphere(m, random_frame(5), 1.0);
    for (const EdgeId e : m.edges()) {
        CHECK_FALSE(dihedral_angle(m, e, Tolerance()));
    }
    for (const FaceId f : m.faces()) {
        CHECK(all_vertex_angles(m, f).empty());
    }
    Model c;
    make_cylinder(c, random_frame(6), 1.0, 2.0);
    std::size_t measured = 0;
    for (const EdgeId e : c.edges()) {
        if (const auto d = dihedral_angle(c, e, Tolerance())) {
            CHECK(std::abs(*d - 90.0) < kAngleEps);
            ++measured;
        } else {
            CHECK(is_seam(c, e));
        }
    }
    CHECK(measured == 2);
}

TEST_CASE("a regular B-spline face whose derivatives are shorter than the linear tolerance") {
    // The top of the unit box on a B-spline patch of the plane z = 1 (not a product of its
    // u and v curves, so Suv is not zero), with v running over [0, 5000]: |Sv| is about
    // 3e-4 per unit of v, below the linear tolerance of 1e-3, but no iso-line of the patch
    // collapses and every point of it is regular. The face is the same square whatever its
    // parametrisation: every angle is 90. (A B-spline sliver as narrow as the tolerance has
    // the same short derivatives.)
    const Tolerance tol(1e-3, 1e-9, 1e-9);
    constexpr double kLongRange = 5000.0;
    const std::vector<double> uk = {0, 0, 0, 0, 1, 1, 1, 1};
    const std::vector<double> vk = {0, 0, 0, 0, kLongRange, kLongRange, kLongRange, kLongRange};
    const double xs[] = {0.0, 0.1, 0.6, 1.0};
    const double ys[] = {0.0, 0.5, 0.7, 1.0};
    std::vector<Point3> poles;
    for (const double x : xs) {
        for (const double y : ys) {
            poles.emplace_back(-0.2 + 1.5 * x + 0.2 * x * y, -0.2 + 1.5 * y - 0.1 * x * y, 1.0);
        }
    }
    const BSplineSurface patch(3, 3, uk, vk, 4, 4, poles);
    const auto d = derivatives(Surface(patch), 0.5, 0.5 * kLongRange);
    REQUIRE(tol.is_zero_vector(d.dv));  // what the test is about
    Model m;
    make_box(m, Frame(), 1, 1, 1);
    std::size_t replaced = 0;
    for (const FaceId f : m.faces()) {
        const auto& pl = std::get<Plane>(m.face_surface(f));
        const Vector3 outward = m.face(f).same_sense ? pl.normal() : Vector3(-pl.normal());
        if (outward.z() < 0.5) {
            continue;
        }
        m.replace_surface(m.face(f).surface, patch);  // Su x Sv is +z, outward
        m.set_face_sense(f, true);
        for (const LoopId l : face_loops(m, f)) {
            for (const HalfEdgeId h : loop_half_edges(m, l)) {
                m.set_pcurve(h, PCurveId());
            }
        }
        ++replaced;
    }
    REQUIRE(replaced == 1);
    for (const EdgeId e : m.edges()) {
        const Edge& ed = m.edge(e);
        for (const double frac : {0.0, 0.5, 1.0}) {
            const auto a = dihedral_angle(m, e, ed.range.lo + frac * ed.range.length(), tol);
            REQUIRE(a);
            CHECK(std::abs(*a - 90.0) < kAngleEps);
        }
    }
    for (const FaceId f : m.faces()) {
        std::vector<double> a;
        for (const LoopId l : face_loops(m, f)) {
            for (const VertexAngle& va : loop_vertex_angles(m, l, tol)) {
                a.push_back(va.degrees);
            }
        }
        CHECK(count_near(a, 90.0) == 4);
    }
}

TEST_CASE("FaceSides keeps each edge point's (u, v) on its face, as projected once") {
    // A box whose top is a B-spline patch without p-curves: its edge points are projected.
    const Tolerance tol(1e-7, 1e-9, 1e-9);
    const std::vector<double> k = {0, 0, 0, 0, 1, 1, 1, 1};
    std::vector<Point3> poles;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            const double x = i / 3.0, y = j / 3.0;
            poles.emplace_back(-0.2 + 1.4 * x, -0.2 + 1.4 * y, 1.0);
        }
    }
    const BSplineSurface patch(3, 3, k, k, 4, 4, poles);
    Model m;
    make_box_with_bspline_top(m, patch);
    FaceId top;
    for (const FaceId f : m.faces()) {
        top = std::holds_alternative<BSplineSurface>(m.face_surface(f)) ? f : top;
    }
    REQUIRE(top.valid());
    std::vector<HalfEdgeId> hs;
    for (const LoopId l : face_loops(m, top)) {
        for (const HalfEdgeId h : loop_half_edges(m, l)) {
            hs.push_back(h);
        }
    }
    REQUIRE(hs.size() == 4);
    const FaceSides sides(m, tol);
    for (const HalfEdgeId h : hs) {
        const Edge& e = m.edge(m.half_edge(h).edge);
        for (const double frac : {0.0, 0.3, 1.0}) {
            const double t = e.range.lo + frac * e.range.length();
            const SurfaceProjection pr =
                project(m.face_surface(top), point(m.curve(e.curve), t), tol);
            const Point2 first = sides.uv_on_face(m, h, t, tol);
            const Point2 again = sides.uv_on_face(m, h, t, tol);
            // The projection's foot, and the same answer when asked again.
            CHECK(first.x() == pr.u);
            CHECK(first.y() == pr.v);
            CHECK(again == first);
            CHECK(tol.same_point(point(m.face_surface(top), first.x(), first.y()),
                                 point(m.curve(e.curve), t)));
        }
    }
    // Another tolerance is not the one the answers were kept for: found afresh.
    const Tolerance loose(1e-3, 1e-9, 1e-9);
    const Edge& e0 = m.edge(m.half_edge(hs[0]).edge);
    const SurfaceProjection loose_pr =
        project(m.face_surface(top), point(m.curve(e0.curve), e0.range.lo), loose);
    const Point2 loose_uv = sides.uv_on_face(m, hs[0], e0.range.lo, loose);
    CHECK(loose_uv.x() == loose_pr.u);
    CHECK(loose_uv.y() == loose_pr.v);
}

TEST_CASE("a corner at a sphere's pole, with no degenerate edge there, is measured") {
    // A spherical triangle: down the meridian at longitude 0 from the north pole, east along
    // the equator to longitude alpha, up that meridian back to the pole. The loop passes
    // through the pole vertex, as some exporters write sphere corners; the corner there is the
    // angle between the two meridian planes, alpha, a bad angle. (A healer that puts a
    // degenerate edge at such a pole hides the corner: no angle is measured across a
    // degenerate edge.)
    constexpr double kAlphaDegrees = 18.6989828041808;
    const double alpha = kAlphaDegrees * kPi / 180.0;
    const double r = 5.0;
    const Frame f = random_frame(8);
    const Vector3 x = f.x(), y = f.y(), z = f.z();
    const Vector3 xa = std::cos(alpha) * x + std::sin(alpha) * y;
    Model m;
    const ShellId shell = m.add_shell(SolidId(), false);
    const SurfaceId sphere = m.add_surface(SphericalSurface(f, r));
    const VertexId pole = m.add_vertex(f.origin() + r * z);
    const VertexId e0 = m.add_vertex(f.origin() + r * x);
    const VertexId ea = m.add_vertex(f.origin() + r * xa);
    // Meridians: Circle(Frame(o, n, d), r) is o + r (cos t d + sin t (n x d)), so n = d x z
    // puts the pole at t = pi/2.
    const EdgeId down =
        add_arc_edge(m, pole, e0, Circle(Frame(f.origin(), x.cross(z), x), r), 0.5 * kPi, 0.0);
    const EdgeId east = add_arc_edge(m, e0, ea, Circle(f, r), 0.0, alpha);
    const EdgeId up =
        add_arc_edge(m, ea, pole, Circle(Frame(f.origin(), xa.cross(z), xa), r), 0.0, 0.5 * kPi);
    const LoopSpec loop[] = {
        {{{down, true, std::nullopt}, {east, true, std::nullopt}, {up, true, std::nullopt}}, true}};
    const FaceId face = add_face_from_loops(m, shell, sphere, true, loop, Tolerance());
    const auto a = all_vertex_angles(m, face);
    REQUIRE(a.size() == 3);
    CHECK(count_near(a, 90.0) == 2);
    std::size_t at_pole = 0;
    for (const LoopId l : face_loops(m, face)) {
        for (const VertexAngle& va : loop_vertex_angles(m, l, Tolerance())) {
            if (va.vertex == pole) {
                CHECK(std::abs(va.degrees - kAlphaDegrees) < kAngleEps);
                ++at_pole;
            }
        }
    }
    CHECK(at_pole == 1);
}

TEST_CASE("lengths and perimeters") {
    Model m;
    make_two_hole_plate(m, random_frame(7));
    for (const FaceId f : m.faces()) {
        if (face_loops(m, f).size() == 3) {  // a cap
            CHECK(std::abs(face_perimeter(m, f) - (32 + 2 * kPi * 1.5)) < kRel * 40);
            const auto outer = outer_loop(m, f).value();
            CHECK(std::abs(loop_perimeter(m, outer) - 32) < kRel * 32);
        }
    }
    Model c;
    make_cylinder(c, random_frame(8), 1.5, 2.0);
    for (const FaceId f : c.faces()) {
        if (std::holds_alternative<CylindricalSurface>(c.face_surface(f))) {
            CHECK(std::abs(face_perimeter(c, f) - 2 * 2 * kPi * 1.5) < kRel * 20);
            CHECK(std::abs(face_perimeter(c, f, Seams::include) - (6 * kPi + 4.0)) < kRel * 20);
        }
    }
}

TEST_CASE("distance between the two circles of a thin annulus") {
    const double ro = 2.0, ri = 1.9;
    const Frame f = random_frame(9);
    Model m;
    const ProfileLoop outer = {arc_from({ro, 0}, {0, 0})};
    const ProfileLoop hole = {arc_from({ri, 0}, {0, 0})};
    const ProfileLoop loops[] = {outer, hole};
    make_extrusion(m, f, loops, 0.5);
    std::size_t checked = 0;
    for (const FaceId face : m.faces()) {
        const auto ls = face_loops(m, face);
        if (ls.size() != 2 || !std::holds_alternative<Plane>(m.face_surface(face))) {
            continue;
        }
        const auto d = loop_distance(m, ls[0], ls[1], Tolerance());
        REQUIRE(d);
        CHECK(std::abs(d->distance - (ro - ri)) < 1e-9);
        CHECK(std::abs((d->a - d->b).norm() - d->distance) < 1e-12);
        const Vector3 la = f.to_local(d->a), lb = f.to_local(d->b);
        CHECK(std::abs(std::hypot(la.x(), la.y()) - ro) +
                  std::abs(std::hypot(lb.x(), lb.y()) - ri) <
              2e-9);
        ++checked;
    }
    CHECK(checked == 2);
}

TEST_CASE("distance from a hole to a nearby outer boundary, with its location") {
    const Frame f = random_frame(10);
    Model m;
    make_plate_with_hole_near_edge(m, f);
    std::size_t checked = 0;
    for (const FaceId face : m.faces()) {
        const auto ls = face_loops(m, face);
        if (ls.size() != 2) {
            continue;
        }
        const auto d = loop_distance(m, ls[0], ls[1], Tolerance());
        REQUIRE(d);
        CHECK(std::abs(d->distance - 0.25) < 1e-9);
        const Vector3 la = f.to_local(d->a), lb = f.to_local(d->b);
        const Vector3 on_outer = m.loop(ls[0]).outer ? la : lb;
        const Vector3 on_hole = m.loop(ls[0]).outer ? lb : la;
        CHECK(std::abs(on_outer.x()) < 1e-9);
        CHECK(std::abs(on_outer.y() - 3) < 1e-6);
        CHECK(std::abs(on_hole.x() - 0.25) < 1e-9);
        ++checked;
    }
    CHECK(checked == 2);
}

TEST_CASE(
    "distances with kept polylines are the distances sampled afresh, each edge sampled once") {
    Model m;
    make_plate_with_hole_near_edge(m, random_frame(11));
    const EdgePolylines polylines(m);
    std::vector<const EdgePolyline*> first(m.edge_capacity(), nullptr);
    for (const EdgeId e : m.edges()) {
        first[e.index()] = &polylines(e);
    }
    for (const EdgeId a : m.edges()) {
        for (const EdgeId b : m.edges()) {
            const auto fresh = edge_distance(m, a, b, Tolerance());
            const auto kept = edge_distance(m, a, b, Tolerance(), polylines);
            REQUIRE(fresh.has_value() == kept.has_value());
            if (fresh) {
                CHECK(kept->distance == fresh->distance);
                CHECK(kept->a == fresh->a);
                CHECK(kept->t_b == fresh->t_b);
            }
        }
    }
    for (const FaceId face : m.faces()) {
        const auto ls = face_loops(m, face);
        if (ls.size() == 2) {
            const auto fresh = loop_distance(m, ls[0], ls[1], Tolerance());
            const auto kept = loop_distance(m, ls[0], ls[1], Tolerance(), polylines);
            REQUIRE(fresh);
            REQUIRE(kept);
            CHECK(kept->distance == fresh->distance);
        }
    }
    // Asked again, the same polyline (not a new sampling).
    for (const EdgeId e : m.edges()) {
        CHECK(&polylines(e) == first[e.index()]);
    }
}

TEST_CASE("edge to edge distance: skew lines") {
    Model m;
    const VertexId a0 = m.add_vertex({0, 0, 0}), a1 = m.add_vertex({1, 0, 0});
    const VertexId b0 = m.add_vertex({0.5, -1, 2}), b1 = m.add_vertex({0.5, 1, 2});
    const EdgeId ea = add_line_edge(m, a0, a1), eb = add_line_edge(m, b0, b1);
    const auto d = edge_distance(m, ea, eb, Tolerance());
    REQUIRE(d);
    CHECK(std::abs(d->distance - 2.0) < 1e-12);
    CHECK((d->a - Point3(0.5, 0, 0)).norm() < 1e-9);
    CHECK((d->b - Point3(0.5, 0, 2)).norm() < 1e-9);
}

TEST_CASE("tight bounding boxes from the geometry") {
    const Tolerance tol;
    {
        const Frame f = random_frame(11);
        const double r = 1.5, h = 2.0;
        Model m;
        const SolidId s = make_cylinder(m, f, r, h);
        const Box3 box = solid_box(m, s, tol);
        const Point3 c0 = f.origin(), c1 = f.origin() + h * f.z();
        for (int k = 0; k < 3; ++k) {
            const double ext = r * std::sqrt(1 - f.z()[k] * f.z()[k]);
            CHECK(std::abs(box.min()[k] - (std::min(c0[k], c1[k]) - ext)) < 1e-9);
            CHECK(std::abs(box.max()[k] - (std::max(c0[k], c1[k]) + ext)) < 1e-9);
        }
    }
    {
        const Frame f = random_frame(12);
        Model m;
        const SolidId s = make_sphere(m, f, 1.25);
        const Box3 box = solid_box(m, s, tol);
        for (int k = 0; k < 3; ++k) {
            CHECK(std::abs(box.min()[k] - (f.origin()[k] - 1.25)) < 1e-9);
            CHECK(std::abs(box.max()[k] - (f.origin()[k] + 1.25)) < 1e-9);
        }
    }
    {
        const Frame f = random_frame(13);
        const double R = 3.0, r = 0.5;
        Model m;
        const SolidId s = make_torus(m, f, R, r);
        const Box3 box = solid_box(m, s, tol);
        for (int k = 0; k < 3; ++k) {
            const double ext = R * std::sqrt(1 - f.z()[k] * f.z()[k]) + r;
            CHECK(std::abs(box.min()[k] - (f.origin()[k] - ext)) < 1e-9);
            CHECK(std::abs(box.max()[k] - (f.origin()[k] + ext)) < 1e-9);
        }
    }
}

TEST_CASE("a torus band's crest inside the face bounds its box") {
    // A seamless band of a torus about z between the circles 17 degrees below its equator and
    // 131 degrees round from it, over the crest (as files write such a face: two circles, no
    // seam): no edge reaches the crest circle (z = r) or the outer equator (radius R + r),
    // which bound the face. Along both the coordinate is flat, so its Hessian there is singular:
    // the search must still step across to them, not stop at the start nearest to them (which
    // leaves the box short by r (1 - cos) of that start's angle off the crest).
    const double R = 4.0, r = 1.0;
    const double a0 = -17.0 * kPi / 180.0, a1 = 131.0 * kPi / 180.0;
    const Tolerance tol;
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const auto circle = [&](double a) {
        const double z = r * std::sin(a), radius = R + r * std::cos(a);
        const VertexId v = m.add_vertex(Point3(radius, 0, z));
        const Frame level(Point3(0, 0, z), Vector3::UnitZ(), Vector3::UnitX());
        return m.add_edge(v, v, m.add_curve(Circle(level, radius)), {0.0, 2 * kPi});
    };
    const EdgeId low = circle(a0), high = circle(a1);
    const std::vector<LoopSpec> loops = {LoopSpec{{{low, true, std::nullopt}}, true},
                                         LoopSpec{{{high, false, std::nullopt}}, false}};
    const FaceId f =
        add_face_from_loops(m, sh, m.add_surface(ToroidalSurface(Frame(), R, r)), true, loops, tol);
    const Box3 box = face_box(m, f, tol);
    INFO("top " << box.max().z() << ", want " << r << "; outer " << box.max().x() << ", want "
                << R + r);
    CHECK(std::abs(box.max().z() - r) < 1e-9);
    CHECK(std::abs(box.max().x() - (R + r)) < 1e-9);
    CHECK(std::abs(box.min().y() + (R + r)) < 1e-9);
    // The lower circle is the lowest: the band's bottom is an edge's.
    CHECK(std::abs(box.min().z() - r * std::sin(a0)) < 1e-9);
}

TEST_CASE("edge box of a B-spline lying flat in part: the plateau and the bump both bound it") {
    // A quadratic B-spline in the plane z = 0 over its first half (x and y vary, z stays
    // 0 exactly: every sample there is a plateau of z) that rises to a bump past the middle:
    // its box's top is the bump's peak, found between samples, and its bottom the plateau.
    const Tolerance tol;
    Model m;
    const std::vector<Point3> poles = {{0, 0, 0},   {1, 0.5, 0}, {2, 0, 0}, {3, 0.5, 0},
                                       {4, 0, 0.8}, {5, 0.5, 0}, {6, 0, 0}};
    const std::vector<double> knots = {0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1};
    const CurveId c = m.add_curve(BSplineCurve(2, knots, poles));
    const EdgeId e =
        m.add_edge(m.add_vertex(poles.front()), m.add_vertex(poles.back()), c, {0.0, 1.0});
    const Box3 box = edge_box(m, e, tol);
    Box3 sampled;
    constexpr int kSamples = 200000;
    for (int i = 0; i <= kSamples; ++i)
        sampled.extend(point(m.curve(c), static_cast<double>(i) / kSamples));
    CHECK(box.min().z() == 0.0);
    CHECK(sampled.max().z() > 0.3);
    CHECK(box.max().z() >= sampled.max().z() - 1e-12);
    CHECK(box.max().z() <= sampled.max().z() + 1e-9);
    for (int k = 0; k < 2; ++k) {
        CHECK(box.min()[k] <= sampled.min()[k] + 1e-12);
        CHECK(box.max()[k] >= sampled.max()[k] - 1e-12);
    }
}

TEST_CASE("edge boxes of circle and ellipse arcs in closed form") {
    // Arcs of every size and start, across the 2π seam, in a random frame, against 20001
    // samples (whose box can only be smaller, by at most the sag between samples).
    const Tolerance tol;
    const Frame f = random_frame(14);
    for (const bool ellipse : {false, true}) {
        Model m;
        const CurveId c = ellipse ? m.add_curve(Ellipse(f, 2.0, 0.7)) : m.add_curve(Circle(f, 1.3));
        for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{0.0, 2.0 * kPi},
                                                                           {0.3, 1.1},
                                                                           {2.0, 5.9},
                                                                           {5.5, 7.0},
                                                                           {-1.0, 0.2},
                                                                           {1.0, 1.0001}}) {
            const Point3 a = point(m.curve(c), lo), b = point(m.curve(c), hi);
            const EdgeId e = m.add_edge(m.add_vertex(a), m.add_vertex(b), c, {lo, hi});
            const Box3 box = edge_box(m, e, tol);
            Box3 sampled;
            constexpr int kSamples = 20000;
            for (int i = 0; i <= kSamples; ++i)
                sampled.extend(point(m.curve(c), lo + (hi - lo) * i / kSamples));
            INFO((ellipse ? "ellipse" : "circle") << " [" << lo << ", " << hi << "]");
            for (int k = 0; k < 3; ++k) {
                CHECK(box.min()[k] <= sampled.min()[k] + 1e-12);
                CHECK(box.max()[k] >= sampled.max()[k] - 1e-12);
                CHECK(box.min()[k] >= sampled.min()[k] - 1e-7);
                CHECK(box.max()[k] <= sampled.max()[k] + 1e-7);
            }
        }
    }
}
