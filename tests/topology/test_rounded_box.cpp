#include <cmath>
#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/rounded_box.hpp"
#include "support.hpp"

using namespace topo_test;

namespace {

constexpr double kPi = std::numbers::pi;

// The outward normal of face f at point p (on its surface).
Vector3 face_normal(const Model& m, FaceId f, const Point3& p, const Tolerance& tol) {
    const Surface& s = m.face_surface(f);
    const SurfaceProjection pr = project(s, p, tol);
    const Vector3 n = *unit_normal(s, pr.u, pr.v, tol);
    return m.face(f).same_sense ? n : Vector3(-n);
}

// Edges whose two faces meet tangentially (same outward normal at the edge's middle).
std::size_t tangent_edges(const Model& m, const Tolerance& tol) {
    std::size_t n = 0;
    for (const EdgeId e : m.edges()) {
        const Edge& ed = m.edge(e);
        if (ed.degenerate) {
            continue;
        }
        const auto faces = edge_faces(m, e);
        REQUIRE(faces.size() == 2);
        const Point3 mid = point(m.curve(ed.curve), 0.5 * (ed.range.lo + ed.range.hi));
        if (tol.same_direction(face_normal(m, faces[0], mid, tol),
                               face_normal(m, faces[1], mid, tol))) {
            ++n;
        }
    }
    return n;
}

double total_area(const Model& m, const Tolerance& tol) {
    double a = 0.0;
    for (const FaceId f : m.faces()) {
        const auto fa = face_area(m, f, tol);
        REQUIRE(fa);
        a += *fa;
    }
    return a;
}

}  // namespace

TEST_CASE("rounded box: 26 faces, 48 edges, 24 vertices, every edge tangent",
          "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    for (const bool poles : {true, false}) {
        INFO("degenerate pole edges " << poles);
        BuildOptions o;
        o.degenerate_pole_edges = poles;
        o.tolerance = tol;
        Model m;
        make_rounded_box(m, tilted_frame(), 10, 8, 6, 1, o);
        const TopologyCounts c = counts(m);
        CHECK(c.faces == 26);
        CHECK(c.model_edges == 48);
        CHECK(c.seam_edges == 0);
        CHECK(c.degenerate_edges == (poles ? 8 : 0));
        CHECK(c.vertices == 24);
        REQUIRE_VALID(m, tol);
        CHECK(shell_euler(m, *m.shells().begin()).genus == 0);
        CHECK(tangent_edges(m, tol) == 48);
        std::size_t planes = 0, cylinders = 0, spheres = 0;
        for (const FaceId f : m.faces()) {
            const Surface& s = m.face_surface(f);
            planes += std::holds_alternative<Plane>(s);
            cylinders += std::holds_alternative<CylindricalSurface>(s);
            spheres += std::holds_alternative<SphericalSurface>(s);
        }
        CHECK(planes == 6);
        CHECK(cylinders == 12);
        CHECK(spheres == 8);
        if (!poles) {
            continue;  // face_area needs the degenerate edge to close an octant in (u, v)
        }
        // Flat faces (dx−2r)(dy−2r)..., quarter cylinders, a whole sphere from the octants.
        const double a = 8, b = 6, h = 4, r = 1;
        const double area =
            2 * (a * b + b * h + a * h) + kPi * r * (a + b + h) * 2 + 4 * kPi * r * r;
        CHECK(total_area(m, tol) == Approx(area).epsilon(1e-9));
    }
}

TEST_CASE("box with disjoint rounded edges: each adds a tangent quarter cylinder",
          "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    const double d = 10, r = 1.5;
    // Two parallel edges, and three edges along three different axes.
    const std::vector<std::vector<BoxEdge>> cases = {
        {{0, 0, 1}, {0, 1, 0}},
        {{0, 0, 0}, {1, 0, 1}, {2, 1, 1}},
    };
    for (const auto& rounded : cases) {
        INFO(rounded.size() << " rounded edges");
        Model m;
        BuildOptions o;
        o.tolerance = tol;
        make_box_with_rounded_edges(m, tilted_frame(), d, d, d, r, rounded, o);
        const std::size_t n = rounded.size();
        const TopologyCounts c = counts(m);
        CHECK(c.faces == 6 + n);
        CHECK(c.model_edges == 12 + 3 * n);
        CHECK(c.vertices == 8 + 2 * n);
        REQUIRE_VALID(m, tol);
        CHECK(tangent_edges(m, tol) == 2 * n);  // the two lines along each cylinder
        const double area =
            6 * d * d - n * (2 * r * d + 2 * (r * r - kPi * r * r / 4) - kPi * r / 2 * d);
        CHECK(total_area(m, tol) == Approx(area).epsilon(1e-9));
    }
    Model m;
    const std::vector<BoxEdge> touching = {{0, 0, 0}, {1, 0, 0}};  // share corner 0
    CHECK_THROWS_AS(make_box_with_rounded_edges(m, Frame(), d, d, d, r, touching), GeometryError);
    const std::vector<BoxEdge> bad = {{3, 0, 0}};
    CHECK_THROWS_AS(make_box_with_rounded_edges(m, Frame(), d, d, d, r, bad), GeometryError);
    CHECK_THROWS_AS(make_rounded_box(m, Frame(), d, d, d, 5.0), GeometryError);
}
