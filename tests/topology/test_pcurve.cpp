#include <cmath>
#include <numbers>

#include "support.hpp"

using namespace topo_test;

namespace {
const Tolerance kTol = test_tolerance();
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST_CASE("p-curves of curves in a plane are exact 2D images", "[topology][pcurve]") {
    const Frame f = tilted_frame();
    const Surface plane = Plane(f);
    // A circle in the plane, turning clockwise about the plane normal.
    const Circle c(Frame(f.to_world(Vector3(1, 2, 0)), -f.z(), f.x()), 0.75);
    const auto pc = pcurve_on_surface(plane, c, {0.3, 4.0}, kTol);
    REQUIRE(pc);
    CHECK(kind_name(*pc) == "conic2d");
    CHECK(pcurve_deviation(plane, *pc, c, {0.0, 2 * kPi}, 33) < 1e-12);
    // A B-spline in the plane.
    const BSplineCurve b(
        3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1},
        {f.to_world(Vector3(0, 0, 0)), f.to_world(Vector3(1, 2, 0)), f.to_world(Vector3(2, -1, 0)),
         f.to_world(Vector3(3, 1, 0)), f.to_world(Vector3(4, 0, 0))});
    const auto pb = pcurve_on_surface(plane, b, b.range(), kTol);
    REQUIRE(pb);
    CHECK(kind_name(*pb) == "bspline2d");
    CHECK(pcurve_deviation(plane, *pb, b, b.range(), 33) < 1e-12);
    // A circle tilted out of the plane has no p-curve there.
    const Circle tilted(Frame(f.origin(), f.x(), f.y()), 1.0);
    CHECK_FALSE(pcurve_on_surface(plane, tilted, {0, 1}, kTol));
}

TEST_CASE("p-curves of isolines on analytic surfaces are lines in (u, v)", "[topology][pcurve]") {
    const Frame f = tilted_frame();
    const Surface cyl = CylindricalSurface(f, 2.0);
    const Circle parallel(Frame(f.origin() + 3.0 * f.z(), f.z(), f.y()), 2.0);
    const auto p = pcurve_on_surface(cyl, parallel, {0.0, kPi}, kTol);
    REQUIRE(p);
    const PLine& l = std::get<PLine>(*p);
    CHECK(l.direction.x() == Approx(1.0));  // u advances with the circle...
    CHECK(l.direction.y() == Approx(0.0).margin(1e-12));
    CHECK(point(*p, 0.0).y() == Approx(3.0));  // ...at v = 3
    // The circle's x is the cylinder's y: u = t + π/2 (mod 2π).
    CHECK(std::fmod(point(*p, 0.0).x() + 2 * kPi, 2 * kPi) == Approx(kPi / 2));

    // A sphere's meridian from pole to pole.
    const Surface sph = SphericalSurface(f, 1.5);
    const Circle meridian(Frame(f.origin(), -f.y(), f.x()), 1.5);
    const auto m = pcurve_on_surface(sph, meridian, {-kPi / 2, kPi / 2}, kTol);
    REQUIRE(m);
    CHECK(pcurve_deviation(sph, *m, meridian, {-kPi / 2, kPi / 2}, 17) < 1e-9);
    // An oblique section of a cylinder is an ellipse: not an isoline.
    const Ellipse oblique(Frame(f.origin(), f.z() + 0.5 * f.x(), f.y()), 2.0 * std::hypot(1, 0.5),
                          2.0);
    CHECK_FALSE(pcurve_on_surface(cyl, oblique, {0.0, 1.0}, kTol));
}

TEST_CASE("period offsets align p-curves across the seam", "[topology][pcurve]") {
    const Surface torus = ToroidalSurface(Frame(), 3.0, 1.0);
    const Vector2 off = period_offset(torus, Point2(0.1, 6.2), Point2(6.3, 0.05));
    CHECK(off.x() == Approx(2 * kPi));
    CHECK(off.y() == Approx(-2 * kPi));
    const Surface plane = Plane(Frame());
    CHECK(period_offset(plane, Point2(0, 0), Point2(100, 100)).isZero());
    const PCurve l = PLine{Point2(0, 1), Vector2(1, 0)};
    CHECK(point(shifted(l, off), 0.5).isApprox(Point2(0.5 + 2 * kPi, 1 - 2 * kPi)));
}

TEST_CASE("a planar face bounded by a B-spline edge validates", "[topology][pcurve]") {
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const VertexId a = m.add_vertex({0, 0, 0}), b = m.add_vertex({4, 0, 0});
    const CurveId arc = m.add_curve(
        BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1, 1}, {{4, 0, 0}, {4, 3, 0}, {0, 3, 0}, {0, 0, 0}}));
    const EdgeId base = add_line_edge(m, a, b);
    const EdgeId top = m.add_edge(b, a, arc, {0, 1});
    const LoopSpec l{{{base, true, {}}, {top, true, {}}}, true};
    const FaceId f =
        add_face_from_loops(m, sh, m.add_surface(Plane(Frame())), true, std::span(&l, 1), kTol);
    REQUIRE_VALID(m, kTol);
    const auto hs = loop_half_edges(m, *outer_loop(m, f));
    CHECK(kind_name(m.pcurve(m.half_edge(hs[1]).pcurve)) == "bspline2d");
    // Area under the cubic Bézier: exact by Green's theorem on the control polygon formula.
    CHECK(*face_area(m, f, kTol) == Approx(4.0 * 3.0 * 0.6).epsilon(1e-9));
}

TEST_CASE("vertex fans at seams and poles", "[topology][queries]") {
    Model m;
    make_cone(m, Frame(), 1.0, 0.0, 2.0);
    for (const VertexId v : m.vertices()) {
        const VertexFan fan = vertex_fan(m, v);
        CHECK(fan.closed);
        CHECK(fan.manifold);
        const auto faces = vertex_faces(m, v);
        if (vertex_edges(m, v).size() == 2 && m.edge(vertex_edges(m, v)[1]).degenerate) {
            CHECK(faces.size() == 1);  // the apex: only the cone face
        } else {
            CHECK(faces.size() == 2);  // the rim vertex: cone and base
        }
    }
    for (const EdgeId e : m.edges()) {
        if (is_degenerate(m, e)) {
            CHECK(use_count(m, e) == 1);
        } else if (is_seam(m, e)) {
            CHECK(edge_faces(m, e).size() == 1);
        } else {
            CHECK(edge_faces(m, e).size() == 2);
        }
    }
}
