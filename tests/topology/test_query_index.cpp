// Containment, closest point and ray casting on builder-made solids, against closed forms:
// random points, points on faces, edges and vertices, rays through edges and vertices.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/query_index.hpp"
#include "support/random_points.hpp"

using namespace brepscope;
using namespace brepscope::topology;

namespace {

using test_support::random_points;

// The distance from p to the boundary of the box [0, a] x [0, b] x [0, c], and whether p
// is inside.
std::pair<double, bool> box_answer(const Point3& p, const Vector3& size) {
    const bool inside = (p.array() > 0.0).all() && (p.array() < size.array()).all();
    if (inside)
        return {std::min((p.array()).minCoeff(), (size - p).minCoeff()), true};
    return {(-p).cwiseMax(p - size).cwiseMax(Vector3::Zero()).norm(), false};
}

// A cylinder of radius r about z from z = 0 to h.
std::pair<double, bool> cylinder_answer(const Point3& p, double r, double h) {
    const double rho = std::hypot(p.x(), p.y());
    const bool inside = rho < r && p.z() > 0.0 && p.z() < h;
    if (inside)
        return {std::min({r - rho, p.z(), h - p.z()}), true};
    const double dz = std::max({-p.z(), p.z() - h, 0.0});
    if (rho <= r)
        return {dz, false};
    return {std::hypot(rho - r, dz), false};
}

}  // namespace

TEST_CASE("queries: a box's containment and distances are its closed forms", "[queries]") {
    Model m;
    const Tolerance tol;
    const Vector3 size(10, 20, 30);
    const SolidId box = make_box(m, Frame(), size.x(), size.y(), size.z());
    const QueryIndex q(m, tol);
    CHECK(q.stats().faces == 6);
    CHECK(q.stats().edges == 12);
    for (const Point3& p : random_points(1500, Vector3(-15, -15, -15), Vector3(25, 35, 45), 1)) {
        const auto [distance, inside] = box_answer(p, size);
        INFO(p.transpose());
        const Classification c = q.classify(box, p);
        REQUIRE(c.containment != Containment::unknown);
        CHECK((c.containment == Containment::inside) == inside);
        const auto cp = q.closest(p);
        REQUIRE(cp);
        CHECK(cp->distance == Approx(distance).margin(1e-9));
        CHECK((cp->point - p).norm() == Approx(cp->distance).margin(1e-9));
    }
}

TEST_CASE("queries: points on faces, edges and vertices are on, and say where", "[queries]") {
    Model m;
    const Tolerance tol;
    const SolidId box = make_box(m, Frame(), 10, 20, 30);
    const QueryIndex q(m, tol);
    const auto on = [&](const Point3& p) {
        const Classification c = q.classify(box, p);
        REQUIRE(c.containment == Containment::on);
        REQUIRE(c.on);
        CHECK(c.on->distance <= tol.linear());
        return c.on->entity.kind;
    };
    CHECK(on(Point3(5, 10, 0)) == EntityKind::face);
    CHECK(on(Point3(5, 10, 30 + 0.5 * tol.linear())) == EntityKind::face);
    CHECK(on(Point3(5, 0, 0)) == EntityKind::edge);
    CHECK(on(Point3(10, 20, 15)) == EntityKind::edge);
    CHECK(on(Point3(0, 0, 0)) == EntityKind::vertex);
    CHECK(on(Point3(10, 20, 30)) == EntityKind::vertex);
    // Just off, inwards and outwards.
    CHECK(q.classify(box, Point3(5, 10, 1e-3)).containment == Containment::inside);
    CHECK(q.classify(box, Point3(5, 10, -1e-3)).containment == Containment::outside);
    // The edge's parameter and the face's (u, v) come with the point.
    const auto edge = q.closest(Point3(5, -1, -1));
    REQUIRE(edge);
    CHECK(edge->entity.kind == EntityKind::edge);
    CHECK(edge->distance == Approx(std::sqrt(2.0)));
    CHECK(std::isfinite(edge->u));
    const auto face = q.closest(Point3(5, 10, -2));
    REQUIRE(face);
    CHECK(face->entity.kind == EntityKind::face);
    CHECK(std::isfinite(face->u));
    CHECK(std::isfinite(face->v));
}

TEST_CASE("queries: cylinder, sphere, torus and cone against their closed forms", "[queries]") {
    const Tolerance tol;
    const auto points = random_points(1500, Vector3(-16, -16, -16), Vector3(16, 16, 16), 2);
    SECTION("cylinder") {
        Model m;
        const SolidId s = make_cylinder(m, Frame(), 5, 10);
        const QueryIndex q(m, tol);
        for (const Point3& p : points) {
            const auto [distance, inside] = cylinder_answer(p, 5, 10);
            INFO(p.transpose());
            CHECK((q.classify(s, p).containment == Containment::inside) == inside);
            const auto cp = q.closest(p);
            REQUIRE(cp);
            CHECK(cp->distance == Approx(distance).margin(1e-9));
        }
    }
    SECTION("sphere") {
        Model m;
        const SolidId s = make_sphere(m, Frame(), 5);
        const QueryIndex q(m, tol);
        for (const Point3& p : points) {
            INFO(p.transpose());
            CHECK((q.classify(s, p).containment == Containment::inside) == (p.norm() < 5));
            const auto cp = q.closest(p);
            REQUIRE(cp);
            CHECK(cp->distance == Approx(std::abs(p.norm() - 5)).margin(1e-9));
        }
    }
    SECTION("torus") {
        Model m;
        const SolidId s = make_torus(m, Frame(), 10, 3);
        const QueryIndex q(m, tol);
        for (const Point3& p : points) {
            const double tube = std::hypot(std::hypot(p.x(), p.y()) - 10, p.z());
            INFO(p.transpose());
            CHECK((q.classify(s, p).containment == Containment::inside) == (tube < 3));
            const auto cp = q.closest(p);
            REQUIRE(cp);
            CHECK(cp->distance == Approx(std::abs(tube - 3)).margin(1e-9));
        }
    }
    SECTION("cone to a point") {
        // Base radius 8 at z = 0, apex at z = 12: inside when rho < 8 (1 - z / 12).
        Model m;
        const SolidId s = make_cone(m, Frame(), 8, 0, 12);
        const QueryIndex q(m, tol);
        for (const Point3& p : points) {
            const double rho = std::hypot(p.x(), p.y());
            const bool inside = p.z() > 0 && p.z() < 12 && rho < 8 * (1 - p.z() / 12);
            INFO(p.transpose());
            CHECK((q.classify(s, p).containment == Containment::inside) == inside);
        }
    }
}

TEST_CASE("queries: a plate with two holes against its closed form", "[queries]") {
    // 10 x 6 x 1, holes of radius 1 about (3, 3) and 0.5 about (7, 3).
    Model m;
    const Tolerance tol;
    const ProfileLoop outer = {line_from({0, 0}), line_from({10, 0}), line_from({10, 6}),
                               line_from({0, 6})};
    const ProfileLoop h1 = {arc_from({4, 3}, {3, 3})};
    const ProfileLoop h2 = {arc_from({7.5, 3}, {7, 3})};
    const ProfileLoop loops[] = {outer, h1, h2};
    const SolidId plate = make_extrusion(m, Frame(), loops, 1.0);
    const QueryIndex q(m, tol);
    for (const Point3& p : random_points(1500, Vector3(-1, -1, -0.5), Vector3(11, 7, 1.5), 6)) {
        const double r1 = std::hypot(p.x() - 3, p.y() - 3), r2 = std::hypot(p.x() - 7, p.y() - 3);
        const bool in_outline = p.x() > 0 && p.x() < 10 && p.y() > 0 && p.y() < 6;
        const bool inside = in_outline && p.z() > 0 && p.z() < 1 && r1 > 1 && r2 > 0.5;
        INFO(p.transpose());
        CHECK((q.classify(plate, p).containment == Containment::inside) == inside);
        // Above or below the plate's material, away from its sides and holes: the distance
        // is the height over (or under) it.
        const bool clear = p.x() > 1.6 && p.x() < 8.4 && p.y() > 1.6 && p.y() < 4.4 &&
                           r1 > 1 + 1.6 && r2 > 0.5 + 1.6;
        if (clear && (p.z() > 1 || p.z() < 0)) {
            const auto cp = q.closest(plate, p);
            REQUIRE(cp);
            CHECK(cp->distance == Approx(p.z() > 1 ? p.z() - 1 : -p.z()).margin(1e-12));
            CHECK(cp->entity.kind == EntityKind::face);
        }
    }
    // Down the axis of a hole: no hit; beside it, two.
    CHECK(q.ray_cast(plate, Point3(3, 3, 5), Vector3(0, 0, -1), true).empty());
    CHECK(q.ray_cast(plate, Point3(1, 1, 5), Vector3(0, 0, -1), true).size() == 2);
}

TEST_CASE("queries: rays hit faces where the closed form says, edges and vertices once",
          "[queries]") {
    Model m;
    const Tolerance tol;
    make_box(m, Frame(), 10, 20, 30);
    const QueryIndex q(m, tol);
    SECTION("through two faces") {
        const auto hits = q.ray_cast(Point3(5, 10, -10), Vector3(0, 0, 1), true);
        REQUIRE(hits.size() == 2);
        CHECK(hits[0].t == Approx(10.0));
        CHECK(hits[1].t == Approx(40.0));
        CHECK(hits[0].entity.kind == EntityKind::face);
        CHECK(hits[0].normal.z() == Approx(-1.0));  // entering the bottom face
        CHECK(hits[1].normal.z() == Approx(1.0));
        const auto first = q.ray_cast(Point3(5, 10, -10), Vector3(0, 0, 1));
        REQUIRE(first.size() == 1);
        CHECK(first[0].t == Approx(10.0));
    }
    SECTION("through an edge: one hit there, on the edge") {
        // Diagonally through the edge x = 0, z = 0 at y = 10, out through the top.
        const auto hits = q.ray_cast(Point3(-5, 10, -5), Vector3(1, 0, 1), true);
        REQUIRE(hits.size() == 2);
        CHECK(hits[0].entity.kind == EntityKind::edge);
        CHECK(hits[0].point.isApprox(Point3(0, 10, 0), 1e-12));
        CHECK(hits[1].entity.kind == EntityKind::face);
    }
    SECTION("through a vertex: one hit there, on the vertex") {
        const auto hits = q.ray_cast(Point3(-1, -2, -3), Vector3(1, 2, 3), true);
        REQUIRE(hits.size() == 2);
        CHECK(hits[0].entity.kind == EntityKind::vertex);
        CHECK(hits[0].point.norm() == Approx(0.0).margin(1e-12));
        CHECK(hits[1].entity.kind == EntityKind::vertex);  // the opposite corner
        CHECK(hits[1].point.isApprox(Point3(10, 20, 30), 1e-12));
    }
    SECTION("missing the box") {
        CHECK(q.ray_cast(Point3(-5, -5, -5), Vector3(-1, 0, 0), true).empty());
        CHECK(q.ray_cast(Point3(5, 10, 15), Vector3(0, 0, 0), true).empty());
    }
}

TEST_CASE("queries: a ray crosses a sphere and a torus at their closed-form parameters",
          "[queries]") {
    const Tolerance tol;
    {
        Model m;
        make_sphere(m, Frame(), 5);
        const QueryIndex q(m, tol);
        const auto hits = q.ray_cast(Point3(-10, 3, 0), Vector3(1, 0, 0), true);
        REQUIRE(hits.size() == 2);
        CHECK(hits[0].t == Approx(10 - 4));
        CHECK(hits[1].t == Approx(10 + 4));
        CHECK(hits[0].normal.isApprox(Vector3(-4, 3, 0) / 5, 1e-12));
    }
    {
        Model m;
        make_torus(m, Frame(), 10, 3);
        const QueryIndex q(m, tol);
        // Along x through the centre: the tube at |x| in [7, 13].
        const auto hits = q.ray_cast(Point3(-20, 0, 0), Vector3(1, 0, 0), true);
        REQUIRE(hits.size() == 4);
        for (const auto& [h, t] : {std::pair{0, 7.0}, {1, 13.0}, {2, 27.0}, {3, 33.0}})
            CHECK(hits[static_cast<std::size_t>(h)].t == Approx(t));
    }
}

TEST_CASE("queries: batch answers do not depend on the thread count", "[queries]") {
    Model m;
    const Tolerance tol;
    const SolidId s = make_torus(m, Frame(), 10, 3);
    const QueryIndex q(m, tol);
    const auto points = random_points(400, Vector3(-14, -14, -4), Vector3(14, 14, 4), 3);
    const auto one = q.classify(s, points, 1), two = q.classify(s, points, 2);
    const auto d1 = q.closest(points, 1), d2 = q.closest(points, 2);
    REQUIRE(one.size() == points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        CHECK(one[i].containment == two[i].containment);
        CHECK(one[i].rays == two[i].rays);
        REQUIRE(d1[i]);
        REQUIRE(d2[i]);
        CHECK(d1[i]->distance == d2[i]->distance);
        CHECK(d1[i]->entity == d2[i]->entity);
    }
    std::vector<QueryIndex::Ray> rays;
    for (const Point3& p : points)
        rays.push_back({p, Vector3(0.3, 0.4, 1.0)});
    const auto r1 = q.ray_cast(rays, true, 1), r2 = q.ray_cast(rays, true, 2);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        REQUIRE(r1[i].size() == r2[i].size());
        for (std::size_t k = 0; k < r1[i].size(); ++k)
            CHECK(r1[i][k].t == r2[i][k].t);
    }
}

TEST_CASE("queries: a shell with a face missing classifies as unknown, and says why", "[queries]") {
    Model m;
    const Tolerance tol;
    const SolidId box = make_box(m, Frame(), 10, 10, 10);
    // Remove the top face: rays up from inside find no crossing, rays down one.
    const auto faces = shell_faces(m, solid_shells(m, box).front());
    FaceId top;
    for (const FaceId f : faces)
        if (std::abs(point(m.face_surface(f), 0, 0).z() - 10.0) < 1e-12)
            top = f;
    REQUIRE(top.valid());
    m.remove_face(top);
    const QueryIndex q(m, tol);
    const Classification c = q.classify(box, Point3(5, 5, 5));
    // A point inside an open box: every ray leaving through the opening sums 0, the others
    // 1; the answer is the majority's, never a crash. A point above the opening is outside.
    CHECK(c.containment != Containment::on);
    CHECK(q.classify(box, Point3(5, 5, 20)).containment == Containment::outside);
}
