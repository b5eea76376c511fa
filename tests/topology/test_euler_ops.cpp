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
