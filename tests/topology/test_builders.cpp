#include <algorithm>
#include <cmath>
#include <numbers>

#include "support.hpp"

using namespace topo_test;

namespace {

struct Expect {
    std::size_t faces, edges, seams, degenerate, vertices;
};

void check_counts(const Model& m, const Expect& e) {
    const TopologyCounts c = counts(m);
    CHECK(c.solids == 1);
    CHECK(c.shells == 1);
    CHECK(c.faces == e.faces);
    CHECK(c.edges == e.edges);
    CHECK(c.seam_edges == e.seams);
    CHECK(c.degenerate_edges == e.degenerate);
    CHECK(c.model_edges == e.edges - e.seams - e.degenerate);
    CHECK(c.vertices == e.vertices);
    // The solid's own counts (as Open CASCADE's maps count them) say the same.
    const SolidCounts sc = count_solid(m, *m.solids().begin());
    CHECK(sc.shells == 1);
    CHECK(sc.faces == e.faces);
    CHECK(sc.edges == e.edges - e.seams - e.degenerate);
    CHECK(sc.seam_edges == e.seams);
    CHECK(sc.degenerate_edges == e.degenerate);
    CHECK(sc.vertices == e.vertices);
    // A builder's solid encloses a region: every edge balances (seams within their face).
    CHECK_FALSE(enclosure_defect(m, *m.shells().begin()).has_value());
}

ShellEuler euler_of_only_shell(const Model& m) {
    return shell_euler(m, *m.shells().begin());
}

}  // namespace

TEST_CASE("box: 6 faces, 12 edges, 8 vertices, valid, genus 0", "[topology][builders]") {
    Model m;
    make_box(m, tilted_frame(), 2.0, 3.0, 4.0);
    check_counts(m, {6, 12, 0, 0, 8});
    REQUIRE_VALID(m, test_tolerance());
    const ShellEuler eu = euler_of_only_shell(m);
    CHECK(eu.chi == 2);
    CHECK(eu.genus == 0);
    CHECK(eu.boundaries == 0);
    // Every face has 4 neighbours, every vertex a closed fan of 3 faces.
    for (const FaceId f : m.faces()) {
        CHECK(adjacent_faces(m, f).size() == 4);
    }
    for (const VertexId v : m.vertices()) {
        const VertexFan fan = vertex_fan(m, v);
        CHECK(fan.closed);
        CHECK(fan.manifold);
        CHECK(fan.outgoing.size() == 3);
        CHECK(vertex_faces(m, v).size() == 3);
    }
    // The outward normals: area of each face = product of its sides, and the face normal
    // points away from the box centre.
    const Point3 centre = tilted_frame().to_world(Vector3(1.0, 1.5, 2.0));
    double total = 0.0;
    for (const FaceId f : m.faces()) {
        const auto a = face_area(m, f, test_tolerance());
        REQUIRE(a);
        CHECK(*a > 0.0);
        total += *a;
        const Plane& p = std::get<Plane>(m.face_surface(f));
        CHECK((p.origin() - centre).dot(p.normal()) > 0.0);
    }
    CHECK(total == Approx(2.0 * (2 * 3 + 3 * 4 + 2 * 4)).epsilon(1e-12));
}

TEST_CASE("cylinder: 3 faces, 3 edges (1 seam), 2 vertices", "[topology][builders]") {
    Model m;
    make_cylinder(m, tilted_frame(), 1.5, 4.0);
    check_counts(m, {3, 3, 1, 0, 2});
    REQUIRE_VALID(m, test_tolerance());
    const ShellEuler eu = euler_of_only_shell(m);
    CHECK(eu.chi == 2);
    CHECK(eu.genus == 0);
    // The lateral face: one loop [circle, seam, circle, seam]; its area is 2π r h.
    for (const FaceId f : m.faces()) {
        if (std::holds_alternative<CylindricalSurface>(m.face_surface(f))) {
            REQUIRE(face_loops(m, f).size() == 1);
            CHECK(loop_half_edges(m, face_loops(m, f)[0]).size() == 4);
            const auto a = face_area(m, f, test_tolerance());
            REQUIRE(a);
            CHECK(*a == Approx(2.0 * std::numbers::pi * 1.5 * 4.0).epsilon(1e-9));
        } else {
            const auto a = face_area(m, f, test_tolerance());
            REQUIRE(a);
            CHECK(*a == Approx(std::numbers::pi * 1.5 * 1.5).epsilon(1e-9));
        }
        // The validator's screen: two coarse rules whose difference bounds the finer one's
        // error and stays a few percent of the area at most.
        const auto e = face_area_estimate(m, f, test_tolerance());
        const auto a = face_area(m, f, test_tolerance());
        REQUIRE(e);
        CHECK(std::abs(e->area - *a) <= e->error + 1e-12 * *a);
        CHECK(e->error < 0.05 * *a);  // 2 % on the full-circle cap, 0 on the lateral face
    }
    // The seam's two p-curves are a whole period apart in u.
    for (const EdgeId e : m.edges()) {
        if (is_seam(m, e)) {
            const auto hs = edge_half_edges(m, e);
            REQUIRE(hs.size() == 2);
            const Point2 a = point(m.pcurve(m.half_edge(hs[0]).pcurve), 0.5);
            const Point2 b = point(m.pcurve(m.half_edge(hs[1]).pcurve), 0.5);
            CHECK(std::abs(a.x() - b.x()) == Approx(2.0 * std::numbers::pi));
            CHECK(a.y() == Approx(b.y()));
        }
    }
}

TEST_CASE("cone: apex pole with a degenerate edge, or a pole vertex only", "[topology][builders]") {
    SECTION("degenerate edge at the apex") {
        Model m;
        make_cone(m, tilted_frame(), 2.0, 0.0, 3.0);
        check_counts(m, {2, 3, 1, 1, 2});
        REQUIRE_VALID(m, test_tolerance());
        const ShellEuler eu = euler_of_only_shell(m);
        CHECK(eu.chi == 2);
        CHECK(eu.genus == 0);
        CHECK(eu.degenerate_edges == 1);
        for (const FaceId f : m.faces()) {
            if (std::holds_alternative<ConicalSurface>(m.face_surface(f))) {
                const auto a = face_area(m, f, test_tolerance());
                REQUIRE(a);
                // Lateral area π r l, l the slant height.
                CHECK(*a == Approx(std::numbers::pi * 2.0 * std::hypot(2.0, 3.0)).epsilon(1e-9));
            }
        }
    }
    SECTION("pole vertex only") {
        Model m;
        BuildOptions o;
        o.degenerate_pole_edges = false;
        make_cone(m, tilted_frame(), 2.0, 0.0, 3.0, o);
        check_counts(m, {2, 2, 1, 0, 2});
        REQUIRE_VALID(m, test_tolerance());
        CHECK(euler_of_only_shell(m).genus == 0);
    }
    SECTION("frustum narrowing and widening") {
        for (const auto& [r0, r1] : {std::pair{2.0, 1.0}, std::pair{1.0, 2.5}}) {
            Model m;
            make_cone(m, tilted_frame(), r0, r1, 3.0);
            check_counts(m, {3, 3, 1, 0, 2});
            REQUIRE_VALID(m, test_tolerance());
            CHECK(euler_of_only_shell(m).genus == 0);
        }
    }
}

TEST_CASE("sphere: one face, a seam meridian, poles", "[topology][builders]") {
    SECTION("with degenerate edges") {
        Model m;
        make_sphere(m, tilted_frame(), 2.0);
        check_counts(m, {1, 3, 1, 2, 2});
        REQUIRE_VALID(m, test_tolerance());
        const ShellEuler eu = euler_of_only_shell(m);
        CHECK(eu.chi == 2);
        CHECK(eu.genus == 0);
        const auto a = face_area(m, *m.faces().begin(), test_tolerance());
        REQUIRE(a);
        CHECK(*a == Approx(4.0 * std::numbers::pi * 4.0).epsilon(1e-9));
        // The fan around a pole: the seam and the degenerate edge, one face.
        for (const VertexId v : m.vertices()) {
            CHECK(vertex_faces(m, v).size() == 1);
            CHECK(vertex_fan(m, v).closed);
        }
    }
    SECTION("pole vertices only") {
        Model m;
        BuildOptions o;
        o.degenerate_pole_edges = false;
        make_sphere(m, tilted_frame(), 2.0, o);
        check_counts(m, {1, 1, 1, 0, 2});
        REQUIRE_VALID(m, test_tolerance());
        CHECK(euler_of_only_shell(m).genus == 0);
        // A loop through the poles without degenerate edges has no meaningful (u, v) area.
        CHECK_FALSE(face_area(m, *m.faces().begin(), test_tolerance()).has_value());
    }
}

TEST_CASE("torus: one face, two seams, one vertex, genus 1", "[topology][builders]") {
    Model m;
    make_torus(m, tilted_frame(), 5.0, 1.5);
    check_counts(m, {1, 2, 2, 0, 1});
    REQUIRE_VALID(m, test_tolerance());
    const ShellEuler eu = euler_of_only_shell(m);
    CHECK(eu.chi == 0);
    CHECK(eu.genus == 1);
    const auto a = face_area(m, *m.faces().begin(), test_tolerance());
    REQUIRE(a);
    CHECK(*a == Approx(4.0 * std::numbers::pi * std::numbers::pi * 5.0 * 1.5).epsilon(1e-9));
}

TEST_CASE("extrusion of a profile with lines, arcs and holes", "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    SECTION("square with a square hole: genus 1") {
        Model m;
        const std::vector<ProfileLoop> loops = {
            {line_from({0, 0}), line_from({4, 0}), line_from({4, 4}), line_from({0, 4})},
            {line_from({1, 1}), line_from({1, 3}), line_from({3, 3}), line_from({3, 1})}};
        make_extrusion(m, tilted_frame(), loops, 2.0);
        check_counts(m, {10, 24, 0, 0, 16});
        REQUIRE_VALID(m, tol);
        const ShellEuler eu = euler_of_only_shell(m);
        CHECK(eu.genus == 1);
        double top = 0.0;
        for (const FaceId f : m.faces()) {
            if (face_loops(m, f).size() == 2) {
                CHECK(outer_loop(m, f).has_value());
                CHECK(inner_loops(m, f).size() == 1);
                CHECK(geometric_outer_loop(m, f, tol) == outer_loop(m, f));
                top = *face_area(m, f, tol);
            }
        }
        CHECK(top == Approx(16.0 - 4.0));
    }
    SECTION("slot with a circular hole (arcs both ways, given clockwise)") {
        Model m;
        // A stadium given clockwise and a hole given counter-clockwise: the builder
        // normalises both orientations.
        const std::vector<ProfileLoop> good = {{arc_from({4, 2}, {4, 1}, false), line_from({4, 0}),
                                                arc_from({0, 0}, {0, 1}, false), line_from({0, 2})},
                                               {arc_from({2.5, 1}, {2, 1})}};
        make_extrusion(m, tilted_frame(), good, 1.0);
        // faces: top, bottom, 4 sides, hole cylinder; edges: 4*3 + (2 circles + seam);
        // vertices: 8 + 2.
        check_counts(m, {7, 15, 1, 0, 10});
        REQUIRE_VALID(m, tol);
        CHECK(euler_of_only_shell(m).genus == 1);
        for (const FaceId f : m.faces()) {
            if (face_loops(m, f).size() == 2) {
                const double stadium_area = 4.0 * 2.0 + std::numbers::pi;
                CHECK(*face_area(m, f, tol) ==
                      Approx(stadium_area - std::numbers::pi * 0.25).epsilon(1e-9));
            }
        }
    }
}

TEST_CASE("revolution: a washer and a capped cylinder with a spherical end",
          "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    SECTION("washer (rectangle off the axis): genus 1") {
        Model m;
        make_revolution(
            m, tilted_frame(),
            {line_from({1, 0}), line_from({2, 0}), line_from({2, 1}), line_from({1, 1})});
        check_counts(m, {4, 6, 2, 0, 4});
        REQUIRE_VALID(m, tol);
        CHECK(euler_of_only_shell(m).genus == 1);
    }
    SECTION("cylinder with a hemispherical cap") {
        Model m;
        make_revolution(m, Frame(),
                        {line_from({0, 0}), line_from({1, 0}), arc_from({1, 2}, {0, 2}, true),
                         line_from({0, 3})});
        // disk, cylinder, hemisphere; circles at z=0 and z=2, seams of cylinder and
        // hemisphere, a degenerate edge at the top pole.
        check_counts(m, {3, 5, 2, 1, 3});
        REQUIRE_VALID(m, tol);
        CHECK(euler_of_only_shell(m).genus == 0);
        for (const FaceId f : m.faces()) {
            if (std::holds_alternative<SphericalSurface>(m.face_surface(f))) {
                CHECK(*face_area(m, f, tol) == Approx(2.0 * std::numbers::pi).epsilon(1e-9));
            }
        }
    }
}

TEST_CASE("assembly instances share one solid definition", "[topology][model]") {
    Model m;
    const SolidId s = make_box(m, Frame(), 1, 1, 1);
    const std::size_t faces_before = counts(m).faces;
    Transform t = Transform::Identity();
    t.translate(Vector3(5, 0, 0));
    const InstanceId a = m.add_instance(s, Transform::Identity(), "left");
    const InstanceId b = m.add_instance(s, t, "right");
    CHECK(counts(m).faces == faces_before);
    CHECK(counts(m).instances == 2);
    CHECK(m.instance(a).solid == m.instance(b).solid);
    const Point3 p = m.instance(b).placement * m.vertex(*m.vertices().begin()).point;
    CHECK(p.x() == Approx(5.0));
    REQUIRE_VALID(m, test_tolerance());
}

TEST_CASE("enclosure_defect names the first edge a missing face leaves unbalanced",
          "[topology][builders]") {
    Model m;
    make_box(m, tilted_frame(), 1, 2, 3);
    const ShellId shell = *m.shells().begin();
    REQUIRE_FALSE(enclosure_defect(m, shell).has_value());
    const FaceId gone = *m.faces().begin();
    std::vector<EdgeId> freed;
    for (const LoopId l : face_loops(m, gone)) {
        for (const HalfEdgeId h : loop_half_edges(m, l)) {
            freed.push_back(m.half_edge(h).edge);
        }
    }
    m.remove_face(gone);
    const auto d = enclosure_defect(m, shell);
    REQUIRE(d.has_value());
    CHECK(d->forward + d->backward == 1);
    CHECK(d->edge == *std::min_element(freed.begin(), freed.end()));
}
