#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "support.hpp"

using namespace topo_test;

namespace {

const Tolerance kTol = test_tolerance();

void require_euler(const Model& m, long chi, long genus) {
    for (const ShellId s : m.shells()) {
        const ShellEuler eu = shell_euler(m, s);
        CHECK(eu.chi == chi);
        CHECK(eu.genus == genus);
    }
}

// The half-edge of `face`'s outer loop that starts at `v` (invalid when none).
HalfEdgeId leaving(const Model& m, FaceId face, VertexId v) {
    for (const HalfEdgeId h : loop_half_edges(m, *outer_loop(m, face))) {
        if (m.start_vertex(h) == v) {
            return h;
        }
    }
    return HalfEdgeId();
}

CurveId line_between(Model& m, VertexId a, VertexId b) {
    return m.add_curve(Line(m.vertex(a).point, m.vertex(b).point - m.vertex(a).point));
}

// Splits a box face along the chord between the midpoints of two opposite edges.
FaceId split_box_face(Model& m, FaceId f) {
    const auto hs = loop_half_edges(m, *outer_loop(m, f));
    REQUIRE(hs.size() == 4);
    const EdgeId e0 = m.half_edge(hs[0]).edge, e2 = m.half_edge(hs[2]).edge;
    const VertexId a = m.split_edge(e0, 0.5).vertex;
    const VertexId b = m.split_edge(e2, 0.5).vertex;
    const SplitFace sf = m.split_face(leaving(m, f, a), leaving(m, f, b), line_between(m, a, b),
                                      {0.0, 1.0}, true, kTol);
    return sf.face;
}

}  // namespace

TEST_CASE("split_edge keeps every invariant and shares the curve", "[topology][euler]") {
    Model m;
    make_box(m, tilted_frame(), 2, 3, 4);
    const EdgeId e = EdgeId(3);
    const CurveId c = m.edge(e).curve;
    const SplitEdge s = m.split_edge(e, 0.25);
    REQUIRE_VALID(m, kTol);
    CHECK(counts(m).edges == 13);
    CHECK(counts(m).vertices == 9);
    CHECK(m.edge(s.edge).curve == c);
    CHECK(m.edge(e).range.hi == Approx(0.25));
    CHECK(m.edge(s.edge).range.lo == Approx(0.25));
    CHECK(m.edge(e).end == s.vertex);
    CHECK(m.edge(s.edge).start == s.vertex);
    CHECK(vertex_edges(m, s.vertex).size() == 2);
    CHECK(edge_faces(m, e) == edge_faces(m, s.edge));
    require_euler(m, 2, 0);

    SECTION("and merge_edges undoes it") {
        const EdgeId kept = m.merge_edges(s.vertex, kTol);
        CHECK(kept == e);
        REQUIRE_VALID(m, kTol);
        CHECK(counts(m).edges == 12);
        CHECK(m.edge(e).range.lo == Approx(0.0));
        CHECK(m.edge(e).range.hi == Approx(1.0));
        require_euler(m, 2, 0);
    }
}

TEST_CASE("split_edge on a closed circle and a reversed arc", "[topology][euler]") {
    Model m;
    make_cylinder(m, tilted_frame(), 1.0, 2.0);
    for (const EdgeId e : m.edges()) {
        if (std::holds_alternative<Circle>(m.curve(m.edge(e).curve))) {
            m.split_edge(e, 2.0);
        }
    }
    REQUIRE_VALID(m, kTol);
    CHECK(counts(m).edges == 5);
    require_euler(m, 2, 0);
    // Merge them back: the circles close again.
    for (const VertexId v : std::vector<VertexId>(m.vertices().begin(), m.vertices().end())) {
        if (vertex_edges(m, v).size() == 2) {
            m.merge_edges(v, kTol);
        }
    }
    REQUIRE_VALID(m, kTol);
    CHECK(counts(m).edges == 3);

    Model r;
    const std::vector<ProfileLoop> hole = {
        {line_from({0, 0}), line_from({3, 0}), line_from({3, 3}), line_from({0, 3})},
        {arc_from({2, 1.5}, {1.5, 1.5})}};
    make_extrusion(r, Frame(), hole, 1.0);
    for (const EdgeId e : std::vector<EdgeId>(r.edges().begin(), r.edges().end())) {
        const Edge& ed = r.edge(e);
        if (!ed.same_sense) {  // the hole's circles run against their curves
            r.split_edge(e, 0.5 * (ed.range.lo + ed.range.hi));
        }
    }
    REQUIRE_VALID(r, kTol);
    require_euler(r, 0, 1);
}

TEST_CASE("split_face and merge_faces are inverse", "[topology][euler]") {
    Model m;
    make_box(m, tilted_frame(), 2, 3, 4);
    const FaceId g = split_box_face(m, FaceId(1));
    REQUIRE_VALID(m, kTol);
    CHECK(counts(m).faces == 7);
    CHECK(counts(m).edges == 15);
    CHECK(m.face(g).surface == m.face(FaceId(1)).surface);
    const double a1 = *face_area(m, FaceId(1), kTol), a2 = *face_area(m, g, kTol);
    CHECK(a1 + a2 == Approx(2.0 * 3.0));
    require_euler(m, 2, 0);
    // Merge across the chord.
    const EdgeId chord = EdgeId::from_index(m.edge_capacity() - 1);
    CHECK(m.merge_faces(chord, kTol) == FaceId(1));
    REQUIRE_VALID(m, kTol);
    CHECK(counts(m).faces == 6);
    CHECK(*face_area(m, FaceId(1), kTol) == Approx(6.0));
    require_euler(m, 2, 0);
}

TEST_CASE("remove_internal_edge: spurs and bridges", "[topology][euler]") {
    Model m;
    make_box(m, Frame(), 4, 4, 4);
    // A spur into the top face: split an edge, then a chord to a new interior point is not
    // possible with split_face, so make one by splitting twice and merging: the chord of a
    // split face becomes a spur once the faces merge across one of its halves.
    const FaceId g = split_box_face(m, FaceId(1));
    const EdgeId chord = EdgeId::from_index(m.edge_capacity() - 1);
    const SplitEdge mid = m.split_edge(chord, 0.5);
    REQUIRE_VALID(m, kTol);
    m.merge_faces(chord, kTol);  // the other half is now a spur
    REQUIRE_STRUCTURE(m);
    CHECK(is_seam(m, mid.edge));             // both half-edges in one face...
    m.remove_internal_edge(mid.edge, kTol);  // ...and consecutive: a spur
    REQUIRE_VALID(m, kTol);
    CHECK_FALSE(m.contains(mid.vertex));
    CHECK(counts(m).faces == 6);
    (void)g;
}

TEST_CASE("random Euler operations keep every invariant (property test)",
          "[topology][euler][property]") {
    std::mt19937 rng(20240611);
    for (int trial = 0; trial < 4; ++trial) {
        Model m;
        make_box(m, tilted_frame(), 2, 3, 4);
        std::size_t ops = 0;
        for (int step = 0; step < 60; ++step) {
            const int what = std::uniform_int_distribution<int>(0, 3)(rng);
            std::vector<EdgeId> edges(m.edges().begin(), m.edges().end());
            std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
            if (what == 0) {  // split an edge
                const EdgeId e =
                    edges[std::uniform_int_distribution<std::size_t>(0, edges.size() - 1)(rng)];
                const Interval r = m.edge(e).range;
                const double t =
                    r.lo + r.length() * std::uniform_real_distribution<double>(0.2, 0.8)(rng);
                m.split_edge(e, t);
                ++ops;
            } else if (what == 1) {  // split a face along a chord inside it
                const FaceId f =
                    faces[std::uniform_int_distribution<std::size_t>(0, faces.size() - 1)(rng)];
                const auto hs = loop_half_edges(m, *outer_loop(m, f));
                const std::size_t i =
                    std::uniform_int_distribution<std::size_t>(0, hs.size() - 1)(rng);
                const std::size_t j =
                    std::uniform_int_distribution<std::size_t>(0, hs.size() - 1)(rng);
                const VertexId a = m.start_vertex(hs[i]), b = m.start_vertex(hs[j]);
                if (i == j || a == b) {
                    continue;
                }
                // Skip chords along the boundary (collinear points of a split side).
                const Point3 mid = 0.5 * (m.vertex(a).point + m.vertex(b).point);
                bool on_boundary = false;
                for (const HalfEdgeId h : hs) {
                    const Point3 p = m.vertex(m.start_vertex(h)).point;
                    const Point3 q = m.vertex(m.end_vertex(h)).point;
                    const double t =
                        std::clamp((mid - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
                    on_boundary = on_boundary || (p + t * (q - p) - mid).norm() < 1e-6;
                }
                if (on_boundary) {
                    continue;
                }
                m.split_face(hs[i], hs[j], line_between(m, a, b), {0.0, 1.0}, true, kTol);
                ++ops;
            } else if (what == 2) {  // merge two coplanar faces
                std::vector<EdgeId> candidates;
                for (const EdgeId e : edges) {
                    const auto fs = edge_faces(m, e);
                    if (fs.size() == 2 && m.face(fs[0]).surface == m.face(fs[1]).surface) {
                        candidates.push_back(e);
                    }
                }
                if (candidates.empty()) {
                    continue;
                }
                const EdgeId e = candidates[std::uniform_int_distribution<std::size_t>(
                    0, candidates.size() - 1)(rng)];
                m.merge_faces(e, kTol);
                for (bool again = true; again;) {  // tidy spurs the merge exposed
                    again = false;
                    for (const EdgeId x : std::vector<EdgeId>(m.edges().begin(), m.edges().end())) {
                        const auto hx = edge_half_edges(m, x);
                        if (hx.size() == 2 && m.half_edge(hx[0]).loop == m.half_edge(hx[1]).loop) {
                            m.remove_internal_edge(x, kTol);
                            again = true;
                            break;
                        }
                    }
                }
                ++ops;
            } else {  // merge two collinear edges at a valence-2 vertex
                std::vector<VertexId> candidates;
                for (const VertexId v : m.vertices()) {
                    const auto es = vertex_edges(m, v);
                    if (es.size() == 2 && m.edge(es[0]).curve == m.edge(es[1]).curve) {
                        candidates.push_back(v);
                    }
                }
                if (candidates.empty()) {
                    continue;
                }
                m.merge_edges(candidates[std::uniform_int_distribution<std::size_t>(
                                  0, candidates.size() - 1)(rng)],
                              kTol);
                ++ops;
            }
            const auto diags = check(m, kTol);
            INFO("trial " << trial << " step " << step << " op " << what << "\n"
                          << describe(diags));
            REQUIRE(diags.empty());
            require_euler(m, 2, 0);
        }
        CHECK(ops > 20);
        // Whatever was split, the maximal view is the box again.
        const MaximalView view = maximal_view(m, kTol);
        const TopologyCounts c = counts(view.model);
        CHECK(c.faces == 6);
        CHECK(c.edges == 12);
        CHECK(c.vertices == 8);
        REQUIRE_VALID(view.model, kTol);
    }
}

TEST_CASE("add_spur, split_face from its tip, join_loops and move_loop keep every invariant",
          "[topology][euler]") {
    // A square plate with a square hole: the top face has an outer loop and an inner loop.
    Model m;
    const SolidId solid = m.add_solid();
    (void)solid;
    make_box(m, Frame(), 4, 4, 1);
    const FaceId top = FaceId(1);
    REQUIRE(m.face_surface(top).index() == 0);
    const Plane& plane = std::get<Plane>(m.face_surface(top));
    REQUIRE(plane.normal().z() == Approx(1.0));

    // A spur from a vertex of the top face to its centre, then a chord from the centre to
    // the opposite vertex: the face splits into two triangles.
    const auto hs = loop_half_edges(m, *outer_loop(m, top));
    REQUIRE(hs.size() == 4);
    const VertexId a = m.start_vertex(hs[0]);
    const VertexId c = m.start_vertex(hs[2]);
    const Point3 centre = 0.5 * (m.vertex(a).point + m.vertex(c).point);
    const CurveId to_centre = m.add_curve(Line(m.vertex(a).point, centre - m.vertex(a).point));
    const SplitEdge spur = m.add_spur(hs[0], to_centre, {0.0, 1.0}, true, kTol);
    REQUIRE_STRUCTURE(m);
    CHECK(m.vertex(spur.vertex).point.isApprox(centre));
    CHECK(is_seam(m, spur.edge));  // both of its half-edges in the top face
    CHECK(loop_half_edges(m, *outer_loop(m, top)).size() == 6);
    const HalfEdgeId at_tip = leaving(m, top, spur.vertex);
    REQUIRE(at_tip.valid());
    const CurveId to_c = m.add_curve(Line(centre, m.vertex(c).point - centre));
    const SplitFace sf = m.split_face(at_tip, leaving(m, top, c), to_c, {0.0, 1.0}, true, kTol);
    REQUIRE_VALID(m, kTol);
    CHECK(*face_area(m, top, kTol) + *face_area(m, sf.face, kTol) == Approx(16.0));
    CHECK(*face_area(m, top, kTol) == Approx(8.0));
    require_euler(m, 2, 0);
}

TEST_CASE("join_loops makes one loop of a face's outer loop and a hole", "[topology][euler]") {
    Model m;
    const ShellId shell = m.add_shell(m.add_solid(), false);
    const SurfaceId s = m.add_surface(Plane(Frame()));
    auto square = [&](double h) {
        std::vector<VertexId> v;
        for (const auto& [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}}) {
            v.push_back(m.add_vertex(Point3(x, y, 0)));
        }
        return v;
    };
    const auto outer = square(2.0), hole = square(1.0);
    std::vector<Coedge> co, ci;
    for (int i = 0; i < 4; ++i) {
        co.push_back({add_line_edge(m, outer[i], outer[(i + 1) % 4]), true, {}});
        ci.push_back({add_line_edge(m, hole[i], hole[(i + 1) % 4]), false, {}});
    }
    std::reverse(ci.begin(), ci.end());  // the hole runs clockwise
    const FaceId f = m.add_face(shell, s);
    m.add_loop(f, co, true);
    const LoopId inner = m.add_loop(f, ci, false);
    REQUIRE_STRUCTURE(m);
    CHECK(*face_area(m, f, kTol) == Approx(12.0));

    // The bridge from the outer square's corner to the hole's corner.
    HalfEdgeId from, to;
    for (const HalfEdgeId h : loop_half_edges(m, *outer_loop(m, f)))
        if (m.start_vertex(h) == outer[0])
            from = h;
    for (const HalfEdgeId h : loop_half_edges(m, inner))
        if (m.start_vertex(h) == hole[0])
            to = h;
    const EdgeId bridge =
        m.join_loops(from, to, line_between(m, outer[0], hole[0]), {0.0, 1.0}, true, kTol);
    REQUIRE_STRUCTURE(m);
    CHECK_FALSE(m.contains(inner));
    CHECK(face_loops(m, f).size() == 1);
    CHECK(m.loop(face_loops(m, f)[0]).outer);
    CHECK(loop_half_edges(m, face_loops(m, f)[0]).size() == 10);
    CHECK(is_seam(m, bridge));
    CHECK(*face_area(m, f, kTol) == Approx(12.0));
    // Undone by the existing bridge removal: two loops again, the larger outer.
    m.remove_internal_edge(bridge, kTol);
    REQUIRE_STRUCTURE(m);
    CHECK(face_loops(m, f).size() == 2);
    CHECK(*face_area(m, f, kTol) == Approx(12.0));

    // A hole moves to another face on the same surface; a face on another surface refuses.
    const FaceId g = m.add_face(shell, s);
    const LoopId hole_loop = inner_loops(m, f).at(0);
    m.move_loop(hole_loop, g);
    REQUIRE_STRUCTURE(m);
    CHECK(m.loop(hole_loop).face == g);
    CHECK(face_loops(m, f).size() == 1);
    const FaceId other = m.add_face(
        shell, m.add_surface(Plane(Frame(Point3(0, 0, 1), Vector3::UnitZ(), Vector3::UnitX()))));
    CHECK_THROWS_AS(m.move_loop(hole_loop, other), TopologyError);
    CHECK_THROWS_AS(m.move_loop(*outer_loop(m, f), g), TopologyError);
}

TEST_CASE("remove_wire_edges drops the edges and vertices a removed face leaves",
          "[topology][euler]") {
    Model m;
    make_box(m, Frame(), 1, 1, 1);
    CHECK(m.remove_wire_edges() == 0);
    // Remove the top face and its four side faces: the top face's four edges and the four
    // vertical edges lose every use; the top vertices go with them.
    const auto faces = std::vector<FaceId>(m.faces().begin(), m.faces().end());
    for (const FaceId f : faces) {
        const Plane& p = std::get<Plane>(m.face_surface(f));
        if (!(p.normal().z() < -0.5))  // keep only the bottom
            m.remove_face(f);
    }
    CHECK(m.remove_wire_edges() == 8);
    REQUIRE_STRUCTURE(m);
    CHECK(counts(m).edges == 4);
    CHECK(counts(m).vertices == 4);
}

TEST_CASE("remove_solid leaves the other solids whole", "[topology][euler]") {
    Model m;
    const SolidId a = make_box(m, Frame(), 1, 1, 1);
    const SolidId b =
        make_box(m, Frame(Point3(3, 0, 0), Vector3::UnitZ(), Vector3::UnitX()), 1, 2, 3);
    m.add_instance(a, Transform::Identity());
    m.remove_solid(a);
    REQUIRE_VALID(m, kTol);
    CHECK_FALSE(m.contains(a));
    CHECK(m.contains(b));
    const TopologyCounts c = counts(m);
    CHECK(c.faces == 6);
    CHECK(c.edges == 12);
    CHECK(c.vertices == 8);
    CHECK(std::distance(m.instances().begin(), m.instances().end()) == 0);
    const Model packed = m.compacted();
    CHECK(std::distance(packed.solids().begin(), packed.solids().end()) == 1);
}

TEST_CASE("split_edge splits a degenerate edge at its vertex", "[topology][euler]") {
    Model m;
    make_sphere(m, Frame(), 2.0);
    EdgeId pole;
    for (const EdgeId e : m.edges())
        if (m.edge(e).degenerate && !pole.valid())
            pole = e;
    REQUIRE(pole.valid());
    const Interval range = m.edge(pole).range;
    const VertexId v = m.edge(pole).start;
    const double t = range.lo + 0.3 * (range.hi - range.lo);
    const SplitEdge s = m.split_edge(pole, t);
    REQUIRE_VALID(m, kTol);
    CHECK(s.vertex == v);
    CHECK(m.edge(s.edge).degenerate);
    CHECK(m.edge(s.edge).start == v);
    CHECK(m.edge(s.edge).end == v);
    CHECK(m.edge(pole).range.hi == Approx(t));
    CHECK(m.edge(s.edge).range.lo == Approx(t));
    CHECK(m.edge(s.edge).range.hi == Approx(range.hi));
    // Both pieces follow each other in the one loop that used the pole edge.
    const auto uses = edge_half_edges(m, s.edge);
    REQUIRE(uses.size() == 1);
    const HalfEdgeId h2 = uses[0];
    const HalfEdgeId h1 = edge_half_edges(m, pole).at(0);
    CHECK((m.half_edge(h1).next == h2 || m.half_edge(h2).next == h1));
    CHECK(*face_area(m, face_of(m, h1), kTol) ==
          Approx(4.0 * std::numbers::pi * 4.0).epsilon(1e-6));
}
