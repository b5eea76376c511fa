#include <algorithm>
#include <map>
#include <random>

#include "support.hpp"
#include "support/unchecked_access.hpp"

using namespace topo_test;
using brepscope::topology::testing::unchecked;

namespace {

// Planar faces in z = 0 from point lists, in one open shell; each list is traversed in the
// order given (counter-clockwise about +z is a correctly oriented face with same_sense).
struct Sheet {
    Model m;
    ShellId shell;
    SurfaceId plane;
    std::vector<VertexId> v;
    std::map<std::pair<std::size_t, std::size_t>, EdgeId> edges;

    Sheet() {
        shell = m.add_shell(SolidId(), false);
        plane = m.add_surface(Plane(Frame()));
    }
    std::size_t point(double x, double y) {
        v.push_back(m.add_vertex(Point3(x, y, 0)));
        return v.size() - 1;
    }
    CoedgeSpec coedge(std::size_t a, std::size_t b) {
        const auto key = std::minmax(a, b);
        auto it = edges.find(key);
        if (it == edges.end()) {
            it = edges.emplace(key, add_line_edge(m, v[key.first], v[key.second])).first;
        }
        return {it->second, a < b, std::nullopt};
    }
    FaceId face(const std::vector<std::size_t>& ring, bool same_sense = true) {
        LoopSpec l;
        for (std::size_t i = 0; i < ring.size(); ++i) {
            l.coedges.push_back(coedge(ring[i], ring[(i + 1) % ring.size()]));
        }
        return add_face_from_loops(m, shell, plane, same_sense, std::span(&l, 1), test_tolerance());
    }
};

const Tolerance kTol = test_tolerance();

void require_only(const std::vector<Diagnostic>& ds, DiagnosticKind kind,
                  std::vector<EntityRef> entities) {
    INFO(describe(ds));
    std::vector<EntityRef> got;
    for (const Diagnostic& d : ds) {
        CHECK(d.kind == kind);
        got.push_back(d.entity);
    }
    std::sort(got.begin(), got.end());
    std::sort(entities.begin(), entities.end());
    REQUIRE(got == entities);
}

}  // namespace

TEST_CASE("validator: partner symmetry", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    const auto hs = edge_half_edges(m, EdgeId(5));
    REQUIRE(hs.size() == 2);
    unchecked(m, hs[1]).radial_next = hs[1];  // a ring that never returns to the first half-edge
    const auto ds = check(m, kTol);
    require_only(ds, DiagnosticKind::partner_asymmetric, {ref(hs[1])});
    CHECK(ds[0].related == std::vector<EntityRef>{ref(EdgeId(5))});
}

TEST_CASE("validator: loop next-chain not a cycle", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    const LoopId l = LoopId(2);
    const auto hs = loop_half_edges(m, l);
    unchecked(m, hs[1]).next = hs[3];  // skips hs[2]
    require_only(check(m, kTol), DiagnosticKind::loop_not_closed, {ref(l)});
}

TEST_CASE("validator: vertex continuity along a loop", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(1, 0), c = s.point(1, 1), d = s.point(0, 1);
    const auto d2 = s.point(0, 1.001);  // a second vertex near d
    LoopSpec l;
    l.coedges = {s.coedge(a, b), s.coedge(b, c), s.coedge(c, d), s.coedge(d2, a)};
    const FaceId f = add_face_from_loops(s.m, s.shell, s.plane, true, std::span(&l, 1), kTol);
    const auto ds = check(s.m, kTol);
    require_only(ds, DiagnosticKind::loop_vertex_gap, {ref(*outer_loop(s.m, f))});
    REQUIRE(ds[0].deviation);
    CHECK(*ds[0].deviation == Approx(0.001));
}

TEST_CASE("validator: vertex-edge disk cycle", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    // Vertex 0 claims an edge of the opposite corner.
    const EdgeId far = vertex_edges(m, VertexId(7))[0];
    unchecked(m, VertexId(0)).first_edge = far;
    require_only(check(m, kTol), DiagnosticKind::disk_cycle_broken, {ref(VertexId(0))});
}

TEST_CASE("validator: face loop list and dangling references", "[topology][validator]") {
    SECTION("a face that lost its loop list") {
        Model m;
        make_box(m, Frame(), 2, 3, 4);
        unchecked(m, FaceId(4)).first_loop = LoopId();
        require_only(check(m, kTol), DiagnosticKind::list_inconsistent, {ref(FaceId(4))});
    }
    SECTION("a half-edge naming a missing p-curve") {
        Model m;
        make_box(m, Frame(), 2, 3, 4);
        unchecked(m, HalfEdgeId(9)).pcurve = PCurveId(100000);
        require_only(check(m, kTol), DiagnosticKind::invalid_reference, {ref(HalfEdgeId(9))});
    }
}

TEST_CASE("validator: vertex off its curves", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    m.move_vertex(VertexId(0), m.vertex(VertexId(0)).point + Vector3(0.01, 0, 0));
    const auto ds = check(m, kTol);
    require_only(ds, DiagnosticKind::vertex_off_curve, {ref(VertexId(0))});
    CHECK(ds[0].related.size() == 3);
    CHECK(*ds[0].deviation == Approx(0.01));
}

TEST_CASE("validator: edge curve off its faces' surfaces", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    // Bend edge 0 outward: a quadratic through both ends whose middle bulges off both faces.
    const EdgeId e = EdgeId(0);
    const Edge& ed = m.edge(e);
    const Point3 a = m.vertex(ed.start).point, b = m.vertex(ed.end).point;
    std::vector<FaceId> fs = edge_faces(m, e);
    REQUIRE(fs.size() == 2);
    Vector3 out = Vector3::Zero();
    for (const FaceId f : fs) {
        out += std::get<Plane>(m.face_surface(f)).normal();
    }
    const Point3 mid = 0.5 * (a + b) + 0.05 * out;
    m.replace_curve(ed.curve,
                    BSplineCurve(2, {0, 0, 0, 1, 1, 1}, {a, 2.0 * mid - 0.5 * (a + b), b}));
    const auto ds = check(m, kTol);
    require_only(ds, DiagnosticKind::edge_off_surface, {ref(e)});
    CHECK(ds[0].related.size() == 2);
    CHECK(*ds[0].deviation == Approx(0.05).epsilon(0.05));
}

TEST_CASE("validator: p-curve disagreeing with its edge", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    const HalfEdgeId h = HalfEdgeId(0);
    PCurve& p = unchecked(m, m.half_edge(h).pcurve);
    p = shifted(p, Vector2(0.0, -0.1));
    const auto ds = check(m, kTol);
    require_only(ds, DiagnosticKind::pcurve_off_curve, {ref(h)});
    CHECK(*ds[0].deviation == Approx(0.1));
}

TEST_CASE("validator: degenerate edge away from any pole", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(1, 0), c = s.point(1, 1), d = s.point(0, 1);
    const EdgeId deg = s.m.add_degenerate_edge(s.v[a], {0.0, 1.0});
    LoopSpec l;
    l.coedges = {
        s.coedge(a, b), s.coedge(b, c), s.coedge(c, d), s.coedge(d, a), {deg, true, std::nullopt}};
    add_face_from_loops(s.m, s.shell, s.plane, true, std::span(&l, 1), kTol);
    require_only(check(s.m, kTol), DiagnosticKind::degenerate_edge_not_at_pole, {ref(deg)});
}

TEST_CASE("validator: zero-length edge (a warning)", "[topology][validator]") {
    Model m;
    const VertexId a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1e-8, 0, 0});
    const EdgeId e = add_line_edge(m, a, b);
    const auto ds = check(m, kTol);
    require_only(ds, DiagnosticKind::zero_length_edge, {ref(e)});
    CHECK(ds[0].severity == Severity::warning);
}

TEST_CASE("validator: orientation across a manifold edge", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(1, 0), c = s.point(1, 1), d = s.point(0, 1);
    const auto e = s.point(2, 0), f = s.point(2, 1);
    s.face({a, b, c, d});
    SECTION("consistent") {
        s.face({b, e, f, c});
        REQUIRE_VALID(s.m, kTol);
    }
    SECTION("the second face reversed (and its sense flipped, so it is valid alone)") {
        s.face({c, f, e, b}, false);
        require_only(check(s.m, kTol), DiagnosticKind::orientation_inconsistent,
                     {ref(s.edges.at({b, c}))});
    }
}

TEST_CASE("validator: closed shell with free edges", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    const std::vector<EdgeId> lost = face_edges(m, FaceId(1));
    m.remove_face(FaceId(1));
    std::vector<EntityRef> want;
    for (const EdgeId e : lost) {
        want.push_back(ref(e));
    }
    require_only(check(m, kTol), DiagnosticKind::shell_not_closed, want);
    // Declared open, the same shell is fine.
    unchecked(m, *m.shells().begin()).closed = false;
    REQUIRE_VALID(m, kTol);
}

TEST_CASE("validator: self-intersecting loop in (u, v)", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(2, 0), c = s.point(0, 1), d = s.point(2, 3);
    const FaceId f = s.face({a, b, c, d});
    const auto ds = check(s.m, kTol);
    require_only(ds, DiagnosticKind::loop_self_intersection, {ref(*outer_loop(s.m, f))});
    // Related: the face and the two crossing half-edges (b→c and d→a).
    CHECK(ds[0].related.size() == 3);
}

TEST_CASE("first_self_intersection: junction points repeated or a tolerance apart",
          "[topology][validator]") {
    // A square whose corners are sampled twice (the end of one piece and the start of the
    // next), the second copy within the parametric tolerance: the segments on either side of a
    // corner are adjacent, so nothing crosses. (Each copy lies a hair behind its corner, so the
    // segments after it cut the ones before: as a crossing of non-adjacent segments that was a
    // false self-intersection.)
    const double e = 5e-10;
    const std::vector<Point2> square = {{0, 0},   {0.5, 0},   {1, 0},         {1 - e, -e},
                                        {1, 0.5}, {1, 1},     {1 + e, 1 - e}, {0.5, 1},
                                        {0, 1},   {e, 1 + e}, {0, 0.5}};
    CHECK_FALSE(first_self_intersection(square, true, kTol));
    // A corner whose two pieces miss each other by 1e-4 (a vertex tolerance) crosses there;
    // a caller that passes crossings within that of a corner over gets none.
    const std::vector<Point2> missed = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1e-4, -1e-4}};
    REQUIRE(first_self_intersection(missed, true, kTol));
    const auto near_origin = [](const Point2& x) { return x.norm() <= 1e-3; };
    CHECK_FALSE(first_self_intersection(missed, true, kTol, near_origin));
    // A figure of eight crosses away from its corners whatever the caller says of corners.
    const std::vector<Point2> eight = {{0, 0}, {2, 0}, {0, 1}, {2, 3}};
    CHECK(first_self_intersection(eight, true, kTol, near_origin));
}

TEST_CASE("validator: loop orientation", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(1, 0), c = s.point(1, 1), d = s.point(0, 1);
    const FaceId f = s.face({a, d, c, b});  // clockwise about the face normal
    require_only(check(s.m, kTol), DiagnosticKind::loop_orientation, {ref(*outer_loop(s.m, f))});
}

TEST_CASE("validator: zero-area face", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(1, 0), c = s.point(0.5, 1e-9);
    const FaceId f = s.face({a, b, c});
    const auto ds = check(s.m, kTol);
    require_only(ds, DiagnosticKind::zero_area_face, {ref(f)});
    CHECK(*ds[0].deviation == Approx(0.5e-9).epsilon(1e-3));
}

TEST_CASE("validator: the zero-area rule takes a caller's face areas", "[topology][validator]") {
    Sheet s;
    const auto a = s.point(0, 0), b = s.point(1, 0), c = s.point(0.5, 1e-9);
    const FaceId f = s.face({a, b, c});
    CheckOptions o;
    // The caller's measure is the one judged: a thin face it measures large passes, and a
    // fat one it measures tiny is flagged with the caller's value.
    o.face_area = [](const Model&, FaceId) -> std::optional<double> { return 0.5; };
    REQUIRE(check(s.m, kTol, o).empty());
    Sheet fat;
    const FaceId g = fat.face({fat.point(0, 0), fat.point(1, 0), fat.point(0, 1)});
    REQUIRE(check(fat.m, kTol).empty());
    o.face_area = [](const Model&, FaceId) -> std::optional<double> { return 1e-12; };
    const auto ds = check(fat.m, kTol, o);
    require_only(ds, DiagnosticKind::zero_area_face, {ref(g)});
    CHECK(*ds[0].deviation == 1e-12);
    // No value from the caller: the kernel's own area decides.
    o.face_area = [](const Model&, FaceId) -> std::optional<double> { return std::nullopt; };
    require_only(check(s.m, kTol, o), DiagnosticKind::zero_area_face, {ref(f)});
}

TEST_CASE("validator: inverted shells through the volume hook", "[topology][validator]") {
    Model m;
    const SolidId so = make_box(m, Frame(), 2, 3, 4);
    const ShellId outer = solid_shells(m, so)[0];
    const ShellId cavity = m.add_shell(so, true, true);
    CheckOptions o;
    o.shell_volume = [&](const Model&, ShellId s) -> std::optional<double> {
        return s == outer ? -24.0 : 1.0;  // both wrong
    };
    const auto ds = check(m, kTol, o);
    require_only(ds, DiagnosticKind::inverted_shell, {ref(outer), ref(cavity)});
    CHECK(*ds[0].deviation == Approx(24.0));
    o.shell_volume = [&](const Model&, ShellId s) -> std::optional<double> {
        return s == outer ? 24.0 : -1.0;
    };
    CHECK(check(m, kTol, o).empty());
}

TEST_CASE("validator: NURBS data and degenerate NURBS", "[topology][validator]") {
    SECTION("raw data as a file might state it") {
        const std::vector<double> dec = {0, 0, 0, 0.6, 0.4, 1, 1, 1};
        const auto d1 = check_bspline_curve_data(2, dec, 5, {});
        REQUIRE(d1.size() == 1);
        CHECK(d1[0].kind == DiagnosticKind::invalid_nurbs);
        const std::vector<double> k = {0, 0, 0, 1, 1, 1};
        CHECK(check_bspline_curve_data(2, k, 4, {}).size() == 1);  // pole count
        const std::vector<double> w = {1, -0.5, 1};
        CHECK(check_bspline_curve_data(2, k, 3, w).size() == 1);  // weight sign
        CHECK(check_bspline_curve_data(2, k, 3, {}).empty());
        CHECK(check_bspline_surface_data(2, 2, k, k, 3, 3, std::vector<double>(8, 1.0)).size() ==
              1);
    }
    SECTION("knots no double resolves: huge beside the shortest span, or beyond 1e50") {
        const auto one = [](const std::vector<double>& kn, std::size_t poles) {
            const auto d = check_bspline_curve_data(2, kn, poles, {});
            REQUIRE(d.size() == 1);
            CHECK(d[0].kind == DiagnosticKind::invalid_nurbs);
            CHECK(d[0].message.find("cannot be resolved") != std::string::npos);
        };
        one({0, 0, 0, 0.5, 1e308, 1e308, 1e308}, 4);        // a span of 0.5 beside 1e308
        one({0, 0, 0, 1e-300, 2e-300, 2e-300, 2e-300}, 4);  // spans below 1e-50
        one({0, 0, 0, 1e60, 2e60, 2e60, 2e60}, 4);          // derivatives squared underflow
        // Ordinary ones: unit, arc-length in millimetres, a 1e-6 span beside 1e3.
        const std::vector<double> unit = {0, 0, 0, 0.5, 1, 1, 1};
        const std::vector<double> mm = {0, 0, 0, 1e-6, 1e3, 1e3, 1e3};
        CHECK(check_bspline_curve_data(2, unit, 4, {}).empty());
        CHECK(check_bspline_curve_data(2, mm, 4, {}).empty());
        // Weights: 1e308 overflows the weighted poles; 1e-300 beside 1 vanishes.
        const std::vector<double> huge = {1, 1e308, 1, 1}, tiny = {1, 1e-300, 1, 1};
        const std::vector<double> conic = {1, 0.7071067811865476, 1, 1};
        CHECK(check_bspline_curve_data(2, unit, 4, huge).size() == 1);
        CHECK(check_bspline_curve_data(2, unit, 4, tiny).size() == 1);
        CHECK(check_bspline_curve_data(2, unit, 4, conic).empty());
    }
    SECTION("a B-spline edge with a zero derivative") {
        Model m;
        const std::vector<Point3> poles = {{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {2, 0, 0}};
        const CurveId c = m.add_curve(BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1, 1}, poles));
        const VertexId a = m.add_vertex({0, 0, 0}), b = m.add_vertex({2, 0, 0});
        const EdgeId e = m.add_edge(a, b, c, {0, 1});
        const auto ds = check(m, kTol);
        require_only(ds, DiagnosticKind::degenerate_nurbs, {ref(c)});
        CHECK(ds[0].related == std::vector<EntityRef>{ref(e)});
    }
}

TEST_CASE("validator: diagnostics carry STEP ids and count entities", "[topology][validator]") {
    Model m;
    make_box(m, Frame(), 2, 3, 4);
    m.set_source_id(ref(VertexId(0)), 4711);
    m.move_vertex(VertexId(0), m.vertex(VertexId(0)).point + Vector3(0, 0, 0.5));
    m.move_vertex(VertexId(7), m.vertex(VertexId(7)).point + Vector3(0, 0, 0.5));
    const auto ds = check(m, kTol);
    REQUIRE(ds.size() == 2);
    CHECK(ds[0].step_id == 4711);
    CHECK_FALSE(ds[1].step_id.has_value());
    CHECK(count_flagged_entities(ds) == 2);
    CHECK(format(ds[0]).find("#4711") != std::string::npos);
}

namespace {

// One link or flag of one entity changed at random: to another id of the arena, to no id,
// past the arena, or a flag flipped (a killed entity, a reversed half-edge).
void corrupt(Model& m, std::mt19937& rng) {
    const auto pick = [&](std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    };
    const auto id = [&]<class IdT>(IdT, std::size_t capacity) {
        switch (pick(4)) {
            case 0:
                return IdT();
            case 1:
                return IdT::from_index(capacity + pick(3));
            default:
                return IdT::from_index(pick(capacity));
        }
    };
    const std::size_t nv = m.vertex_capacity(), ne = m.edge_capacity(), nh = m.half_edge_capacity(),
                      nl = m.loop_capacity(), nf = m.face_capacity(), ns = m.shell_capacity();
    switch (pick(6)) {
        case 0: {
            Vertex& v = unchecked(m, VertexId::from_index(pick(nv)));
            pick(4) == 0 ? void(v.alive = !v.alive) : void(v.first_edge = id(EdgeId(), ne));
            break;
        }
        case 1: {
            Edge& e = unchecked(m, EdgeId::from_index(pick(ne)));
            switch (pick(7)) {
                case 0:
                    e.start = id(VertexId(), nv);
                    break;
                case 1:
                    e.end = id(VertexId(), nv);
                    break;
                case 2:
                    e.first_half_edge = id(HalfEdgeId(), nh);
                    break;
                case 3:
                    e.next_at_start = id(EdgeId(), ne);
                    break;
                case 4:
                    e.next_at_end = id(EdgeId(), ne);
                    break;
                case 5:
                    e.alive = !e.alive;
                    break;
                default:
                    e.degenerate = !e.degenerate;
                    break;
            }
            break;
        }
        case 2: {
            HalfEdge& h = unchecked(m, HalfEdgeId::from_index(pick(nh)));
            switch (pick(8)) {
                case 0:
                    h.edge = id(EdgeId(), ne);
                    break;
                case 1:
                    h.loop = id(LoopId(), nl);
                    break;
                case 2:
                    h.next = id(HalfEdgeId(), nh);
                    break;
                case 3:
                    h.prev = id(HalfEdgeId(), nh);
                    break;
                case 4:
                    h.radial_next = id(HalfEdgeId(), nh);
                    break;
                case 5:
                    h.pcurve = id(PCurveId(), m.pcurve_count() + 1);
                    break;
                case 6:
                    h.alive = !h.alive;
                    break;
                default:
                    h.forward = !h.forward;
                    break;
            }
            break;
        }
        case 3: {
            Loop& l = unchecked(m, LoopId::from_index(pick(nl)));
            switch (pick(6)) {
                case 0:
                    l.face = id(FaceId(), nf);
                    break;
                case 1:
                    l.first = id(HalfEdgeId(), nh);
                    break;
                case 2:
                    l.vertex = id(VertexId(), nv);
                    break;
                case 3:
                    l.prev = id(LoopId(), nl);
                    break;
                case 4:
                    l.next = id(LoopId(), nl);
                    break;
                default:
                    l.alive = !l.alive;
                    break;
            }
            break;
        }
        case 4: {
            Face& f = unchecked(m, FaceId::from_index(pick(nf)));
            switch (pick(5)) {
                case 0:
                    f.shell = id(ShellId(), ns);
                    break;
                case 1:
                    f.first_loop = id(LoopId(), nl);
                    break;
                case 2:
                    f.prev = id(FaceId(), nf);
                    break;
                case 3:
                    f.next = id(FaceId(), nf);
                    break;
                default:
                    f.alive = !f.alive;
                    break;
            }
            break;
        }
        default: {
            Shell& s = unchecked(m, ShellId::from_index(pick(ns)));
            pick(2) == 0 ? void(s.first_face = id(FaceId(), nf)) : void(s.alive = !s.alive);
            break;
        }
    }
}

// A vertex loop that holds half-edges: the one case the screen leaves to the rules although
// they find nothing.
bool vertex_loop_holds_half_edges(const Model& m) {
    for (const HalfEdgeId h : m.half_edges()) {
        const LoopId l = m.half_edge(h).loop;
        if (m.contains(l) && !m.loop(l).first.valid()) {
            return true;
        }
    }
    return false;
}

}  // namespace

TEST_CASE("validator: the structural screen passes exactly what the rules pass",
          "[topology][validator]") {
    std::vector<Model> parts(6);
    make_box(parts[0], Frame(), 2, 3, 4);
    make_cylinder(parts[1], tilted_frame(), 1.5, 2.0);
    make_cone(parts[2], Frame(), 1.0, 0.0, 2.0);
    make_sphere(parts[3], Frame(), 1.0);
    make_torus(parts[4], tilted_frame(), 3.0, 1.0);
    {
        // Two solids, one with a through hole (inner loops, more than one shell).
        const ProfileLoop outer{line_from({0, 0}), line_from({4, 0}), line_from({4, 3}),
                                line_from({0, 3})};
        const ProfileLoop hole{arc_from({1, 1.5}, {1.5, 1.5}), arc_from({2, 1.5}, {1.5, 1.5})};
        const ProfileLoop loops[] = {outer, hole};
        make_extrusion(parts[5], Frame(), loops, 1.0);
        make_box(parts[5], tilted_frame(), 1, 1, 1);
    }
    CheckOptions rules_only;
    rules_only.geometry = false;
    std::mt19937 rng(20261224);
    std::size_t refused_and_found = 0, refused_not_found = 0, passed = 0;
    for (const Model& part : parts) {
        REQUIRE(structure_is_sound(part));
        REQUIRE(check(part, kTol, rules_only).empty());
        for (int trial = 0; trial < 400; ++trial) {
            Model m = part;
            for (int k = 0, n = trial % 3 + 1; k < n; ++k) {
                corrupt(m, rng);
            }
            const std::vector<Diagnostic> rules = check(m, kTol, rules_only);
            const bool sound = structure_is_sound(m);
            INFO(describe(rules));
            // The screen never hides a finding, and check_structure gives the rules' own.
            REQUIRE(!(sound && !rules.empty()));
            REQUIRE(describe(check_structure(m)) == describe(rules));
            if (sound) {
                ++passed;
            } else if (!rules.empty()) {
                ++refused_and_found;
            } else {
                CHECK(vertex_loop_holds_half_edges(m));
                ++refused_not_found;
            }
        }
    }
    // Most changes break something; some (a link to where it already pointed, a flag the
    // rules do not read) do not, and the screen passes those too.
    CHECK(refused_and_found > 1500);
    CHECK(passed > 50);
    WARN("screen: " << passed << " passed, " << refused_and_found << " refused with findings, "
                    << refused_not_found << " refused without");
}
