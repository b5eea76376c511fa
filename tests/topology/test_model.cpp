#include "support.hpp"

using namespace topo_test;

TEST_CASE("ids are typed, ordered and invalid by default", "[topology][model]") {
    const FaceId none;
    CHECK_FALSE(none.valid());
    CHECK(FaceId(3) < FaceId(4));
    CHECK(FaceId::from_index(7).index() == 7);
    CHECK(ref(EdgeId(2)) == EntityRef{EntityKind::edge, 2});
    CHECK(to_string(EntityKind::half_edge) == "half_edge");
}

TEST_CASE("hand-built square face: links, queries and a free boundary", "[topology][model]") {
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const SurfaceId pl = m.add_surface(Plane(Frame()));
    const VertexId a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}),
                   c = m.add_vertex({1, 1, 0}), d = m.add_vertex({0, 1, 0});
    const EdgeId ab = add_line_edge(m, a, b), bc = add_line_edge(m, b, c),
                 cd = add_line_edge(m, c, d), da = add_line_edge(m, d, a);
    const LoopSpec loop{{{ab, true, {}}, {bc, true, {}}, {cd, true, {}}, {da, true, {}}}, true};
    const FaceId f = add_face_from_loops(m, sh, pl, true, std::span(&loop, 1), test_tolerance());
    REQUIRE_VALID(m, test_tolerance());

    const LoopId l = *outer_loop(m, f);
    const auto hs = loop_half_edges(m, l);
    REQUIRE(hs.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(m.end_vertex(hs[i]) == m.start_vertex(hs[(i + 1) % 4]));
        CHECK(face_of(m, hs[i]) == f);
        CHECK_FALSE(partner(m, hs[i]).has_value());  // free edges
        CHECK(use_count(m, m.half_edge(hs[i]).edge) == 1);
    }
    CHECK(edge_faces(m, ab) == std::vector<FaceId>{f});
    CHECK(vertex_edges(m, a) == std::vector<EdgeId>{ab, da});
    const VertexFan fan = vertex_fan(m, a);
    CHECK_FALSE(fan.closed);
    CHECK(fan.outgoing.size() == 1);
    const ShellEuler eu = shell_euler(m, sh);
    CHECK(eu.boundaries == 1);
    CHECK(eu.chi == 1);
    CHECK(eu.genus == 0);
    CHECK(*face_area(m, f, test_tolerance()) == Approx(1.0));
    // The p-curves were computed: lines in the plane's (u, v) = (x, y).
    const PCurve& p = m.pcurve(m.half_edge(hs[1]).pcurve);
    CHECK(point(p, 0.5).isApprox(Point2(1.0, 0.5)));
}

TEST_CASE("models hold several solids, void shells and free shells", "[topology][model]") {
    Model m;
    const SolidId outer = make_box(m, Frame(), 4, 4, 4);
    // A void: a box shell with its faces pointing inward, added to the same solid.
    const ShellId v = m.add_shell(outer, true, true);
    CHECK(solid_shells(m, outer).size() == 2);
    CHECK(m.shell(solid_shells(m, outer)[1]).is_void);
    const ShellId free = m.add_shell(SolidId(), false);
    CHECK_FALSE(m.shell(free).solid.valid());
    make_sphere(m, Frame(Point3(10, 0, 0), Vector3::UnitZ(), Vector3::UnitX()), 1.0);
    CHECK(counts(m).solids == 2);
    CHECK(counts(m).shells == 4);
    (void)v;
}

TEST_CASE("source STEP ids travel with entities through compaction", "[topology][model]") {
    Model m;
    make_box(m, Frame(), 1, 1, 1);
    const FaceId f = FaceId(3);
    m.set_source_id(ref(f), 1234);
    CHECK(m.source_id(ref(f)) == 1234);
    CHECK_FALSE(m.source_id(ref(FaceId(2))).has_value());
    m.remove_face(FaceId(0));
    Compaction c;
    const Model k = m.compacted(&c);
    CHECK_FALSE(c.face[0].valid());
    CHECK(c.face[3] == FaceId(2));
    CHECK(k.source_id(ref(FaceId(2))) == 1234);
    CHECK(counts(k).faces == 5);
    REQUIRE_STRUCTURE(k);
}

TEST_CASE("copies are independent and deterministic", "[topology][model]") {
    Model a;
    make_torus(a, tilted_frame(), 4, 1);
    Model b = a;
    b.split_edge(EdgeId(0), 1.0);
    CHECK(counts(a).edges == 2);
    CHECK(counts(b).edges == 3);
    Model c;
    make_torus(c, tilted_frame(), 4, 1);
    CHECK(c.memory_bytes() == a.memory_bytes());
    for (const VertexId v : a.vertices()) {
        CHECK(a.vertex(v).point == c.vertex(v).point);
    }
}

TEST_CASE("operations refuse invalid input with structured errors", "[topology][model]") {
    Model m;
    make_box(m, Frame(), 1, 1, 1);
    try {
        m.merge_faces(EdgeId(99), Tolerance());
        FAIL("expected a TopologyError");
    } catch (const TopologyError& e) {
        CHECK(e.kind() == TopologyError::Kind::invalid_reference);
        CHECK(e.entities() == std::vector<EntityRef>{ref(EdgeId(99))});
    }
    // Two perpendicular faces can be merged topologically (the maximal view checks
    // geometry), but a vertex of valence 3 cannot merge edges.
    try {
        m.merge_edges(VertexId(0), Tolerance());
        FAIL("expected a TopologyError");
    } catch (const TopologyError& e) {
        CHECK(e.kind() == TopologyError::Kind::precondition_failed);
    }
    CHECK_THROWS_AS(m.split_edge(EdgeId(0), 1.5), TopologyError);
    REQUIRE_STRUCTURE(m);
}

TEST_CASE("the named changes check their ids and leave the structure whole", "[topology][model]") {
    Model m;
    make_box(m, Frame(), 1, 1, 1);
    const FaceId f(0);
    const EdgeId e(0);
    const SurfaceId was_surface = m.face(f).surface;
    const bool was_sense = m.face(f).same_sense;
    const SurfaceId other = m.add_surface(Plane(Frame()));
    m.set_face_surface(f, other, !was_sense);
    CHECK(m.face(f).surface == other);
    CHECK(m.face(f).same_sense == !was_sense);
    const auto refused = [](auto&& change, EntityRef named) {
        try {
            change();
            FAIL("expected a TopologyError");
        } catch (const TopologyError& err) {
            CHECK(err.kind() == TopologyError::Kind::invalid_reference);
            CHECK(err.entities() == std::vector<EntityRef>{named});
        }
    };
    refused([&] { m.set_face_surface(FaceId(99), other, true); }, ref(FaceId(99)));
    refused([&] { m.set_face_surface(f, SurfaceId(99), true); }, ref(SurfaceId(99)));
    refused([&] { m.set_pcurve(HalfEdgeId(999), PCurveId()); }, ref(HalfEdgeId(999)));
    refused([&] { m.move_vertex(VertexId(99), Point3::Zero()); }, ref(VertexId(99)));
    refused([&] { m.replace_curve(CurveId(99), Line(Point3::Zero(), Vector3::UnitX())); },
            ref(CurveId(99)));
    // An edge's range must stay bounded and increasing.
    const CurveId c = m.edge(e).curve;
    const Interval range = m.edge(e).range;
    CHECK_THROWS_AS(m.set_edge_curve(e, c, Interval{range.lo, range.lo}, true), TopologyError);
    CHECK(m.edge(e).range.hi == range.hi);  // a refused change changes nothing
    const VertexId v = m.edge(e).start;
    const Point3 was_point = m.vertex(v).point;
    m.move_vertex(v, Point3(0.25, 0.0, 0.0));
    CHECK(m.vertex(v).point == Point3(0.25, 0.0, 0.0));
    m.move_vertex(v, was_point);
    m.set_face_surface(f, was_surface, was_sense);
    REQUIRE_VALID(m, test_tolerance());

    // A degenerate edge (a pole) has no curve to be put on.
    Model pole_model;
    const VertexId apex = pole_model.add_vertex({0, 0, 0});
    const CurveId line = pole_model.add_curve(Line(Point3::Zero(), Vector3::UnitX()));
    const EdgeId pole = pole_model.add_degenerate_edge(apex, Interval{0.0, 1.0});
    CHECK_THROWS_AS(pole_model.set_edge_curve(pole, line, Interval{0.0, 1.0}, true), TopologyError);
}
