#include <cmath>
#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/topology/patterns.hpp"
#include "brepscope/kernel/topology/polyhedron.hpp"
#include "support.hpp"

using namespace topo_test;

namespace {

constexpr double kPi = std::numbers::pi;

// A triangular prism: bottom (0, 1, 2) seen from below, top (3, 4, 5), three quads.
std::vector<Point3> prism_points() {
    return {Point3(0, 0, 0), Point3(4, 0, 0), Point3(0, 3, 0),
            Point3(0, 0, 2), Point3(4, 0, 2), Point3(0, 3, 2)};
}
std::vector<std::vector<std::size_t>> prism_faces() {
    return {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
}

}  // namespace

TEST_CASE("polyhedron: a triangular prism, valid, outward, genus 0", "[topology][builders]") {
    Model m;
    const auto pts = prism_points();
    const auto faces = prism_faces();
    make_polyhedron(m, pts, faces);
    const TopologyCounts c = counts(m);
    CHECK(c.faces == 5);
    CHECK(c.edges == 9);
    CHECK(c.vertices == 6);
    REQUIRE_VALID(m, test_tolerance());
    const ShellEuler eu = shell_euler(m, *m.shells().begin());
    CHECK(eu.genus == 0);
    // Each face normal points away from the prism's centroid, and the areas add up.
    const Point3 centre(4.0 / 3.0, 1.0, 1.0);
    double total = 0.0;
    for (const FaceId f : m.faces()) {
        const Plane& p = std::get<Plane>(m.face_surface(f));
        CHECK((p.origin() - centre).dot(p.normal()) > 0.0);
        const auto a = face_area(m, f, test_tolerance());
        REQUIRE(a);
        total += *a;
    }
    CHECK(total == Approx(2 * 6.0 + (4 + 3 + 5) * 2.0).epsilon(1e-12));
}

TEST_CASE("polyhedron: bad input is refused with a GeometryError", "[topology][builders]") {
    const auto pts = prism_points();
    Model m;
    auto faces = prism_faces();
    faces[1] = {3, 5, 4};  // top reversed: sides used twice in one direction
    CHECK_THROWS_AS(make_polyhedron(m, pts, faces), GeometryError);
    faces = prism_faces();
    faces.pop_back();  // an open shell
    CHECK_THROWS_AS(make_polyhedron(m, pts, faces), GeometryError);
    faces = prism_faces();
    faces[0] = {0, 2, 9};
    CHECK_THROWS_AS(make_polyhedron(m, pts, faces), GeometryError);
    faces = prism_faces();
    faces[0] = {0, 2};
    CHECK_THROWS_AS(make_polyhedron(m, pts, faces), GeometryError);
    auto bent = pts;
    bent[4] = Point3(4.5, 0, 2);  // quad (1 2 5 4) no longer planar
    CHECK_THROWS_AS(make_polyhedron(m, bent, prism_faces()), GeometryError);
    CHECK(counts(m).faces == 0);  // nothing was added by a refused call
}

TEST_CASE("patterns: circular copies are exact rotations, linear copies a grid",
          "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    const ProfileLoop slot = {line_from({10, -1}), arc_from({12, -1}, {12, 0}, true),
                              line_from({12, 1}), arc_from({10, 1}, {10, 0}, true)};
    const auto ring = circular_pattern(slot, {0, 0}, 6);
    REQUIRE(ring.size() == 6);
    for (std::size_t k = 0; k < ring.size(); ++k) {
        const double a = 2 * kPi * static_cast<double>(k) / 6;
        const Eigen::Rotation2Dd rot(a);
        REQUIRE(ring[k].size() == slot.size());
        for (std::size_t i = 0; i < slot.size(); ++i) {
            CHECK(tol.same_point(ring[k][i].start, Point2(rot * slot[i].start)));
            CHECK(ring[k][i].arc_center.has_value() == slot[i].arc_center.has_value());
            if (slot[i].arc_center) {
                CHECK(tol.same_point(*ring[k][i].arc_center, Point2(rot * *slot[i].arc_center)));
            }
            CHECK(ring[k][i].ccw == slot[i].ccw);
        }
    }
    // A partial pattern about another centre.
    const auto fan = circular_pattern(slot, {5, 0}, 3, kPi / 2);
    CHECK(tol.same_point(fan[2][0].start, Point2(0, 1)));  // (10, -1) turned 180° about (5, 0)

    const auto grid = linear_pattern(circle_loop({1, 1}, 0.5), {3, 0}, 4, {0, 2}, 2);
    REQUIRE(grid.size() == 8);
    CHECK(tol.same_point(*grid[5][0].arc_center, Point2(4, 3)));  // i = 1, j = 1
    CHECK(tol.same_point(grid[5][0].start, Point2(4.5, 3)));

    // Holes patterned into an extruded plate: one cylinder face per copy.
    std::vector<ProfileLoop> loops = {circle_loop({0, 0}, 30)};
    const auto holes = circular_pattern(circle_loop({20, 0}, 3, 0.25), {0, 0}, 5);
    loops.insert(loops.end(), holes.begin(), holes.end());
    Model m;
    make_extrusion(m, Frame(), loops, 4.0);
    REQUIRE_VALID(m, tol);
    CHECK(counts(m).faces == 3 + 5);

    CHECK_THROWS_AS(circular_pattern(slot, {0, 0}, 0), GeometryError);
    CHECK_THROWS_AS(linear_pattern(slot, {1, 0}, 0), GeometryError);
    CHECK_THROWS_AS(circle_loop({0, 0}, 0.0), GeometryError);
}
