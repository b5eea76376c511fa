#include <map>
#include <numbers>
#include <random>

#include "brepscope/kernel/nurbs_construction.hpp"
#include "brepscope/kernel/surface_projection.hpp"

#include "support.hpp"

using namespace topo_test;

namespace {

const Tolerance kTol = test_tolerance();

HalfEdgeId leaving(const Model& m, FaceId face, VertexId v) {
    for (const HalfEdgeId h : loop_half_edges(m, *outer_loop(m, face))) {
        if (m.start_vertex(h) == v) {
            return h;
        }
    }
    return HalfEdgeId();
}

void require_same_counts(const Model& a, const Model& b) {
    const TopologyCounts x = counts(a), y = counts(b);
    CHECK(x.faces == y.faces);
    CHECK(x.edges == y.edges);
    CHECK(x.seam_edges == y.seam_edges);
    CHECK(x.degenerate_edges == y.degenerate_edges);
    CHECK(x.model_edges == y.model_edges);
    CHECK(x.vertices == y.vertices);
    CHECK(x.loops == y.loops);
}

// A 2 x 1 sheet in z = 0: the unit squares [0, 1] x [0, 1] on `left` (used with
// `left_sense`) and [1, 2] x [0, 1] on `right`, sharing the edge x = 1; the right face is
// added first when `right_first` (a merge keeps the lower id). Its edges along y = 0.
// The model validated, its maximal view built, and the view validated too.
MaximalView validated_view(const Model& m) {
    REQUIRE_VALID(m, kTol);
    MaximalView mv = maximal_view(m, kTol);
    REQUIRE_VALID(mv.model, kTol);
    return mv;
}

struct TwoSquares {
    EdgeId left_bottom, right_bottom;
};
TwoSquares two_squares(Model& m, SurfaceId left, bool left_sense, SurfaceId right, bool right_sense,
                       bool right_first) {
    const ShellId sh = m.add_shell(SolidId(), false);
    std::vector<VertexId> v;
    for (const auto& [x, y] :
         std::vector<std::pair<double, double>>{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}) {
        v.push_back(m.add_vertex({x, y, 0}));
    }
    const EdgeId e01 = add_line_edge(m, v[0], v[1]), e12 = add_line_edge(m, v[1], v[2]),
                 e23 = add_line_edge(m, v[2], v[3]), e34 = add_line_edge(m, v[3], v[4]),
                 e45 = add_line_edge(m, v[4], v[5]), e50 = add_line_edge(m, v[5], v[0]),
                 e14 = add_line_edge(m, v[1], v[4]);
    const LoopSpec l{{{e01, true, {}}, {e14, true, {}}, {e45, true, {}}, {e50, true, {}}}, true};
    const LoopSpec r{{{e12, true, {}}, {e23, true, {}}, {e34, true, {}}, {e14, false, {}}}, true};
    if (right_first) {
        add_face_from_loops(m, sh, right, right_sense, std::span(&r, 1), kTol);
    }
    add_face_from_loops(m, sh, left, left_sense, std::span(&l, 1), kTol);
    if (!right_first) {
        add_face_from_loops(m, sh, right, right_sense, std::span(&r, 1), kTol);
    }
    return {e01, e12};
}

}  // namespace

TEST_CASE("maximal view: a split box face merges back", "[topology][maximal]") {
    Model box;
    make_box(box, tilted_frame(), 2, 3, 4);
    Model m = box;
    const FaceId top = FaceId(1);
    const auto hs = loop_half_edges(m, *outer_loop(m, top));
    const EdgeId e0 = m.half_edge(hs[0]).edge, e2 = m.half_edge(hs[2]).edge;
    const SplitEdge s0 = m.split_edge(e0, 0.5), s2 = m.split_edge(e2, 0.5);
    const CurveId chord_curve = m.add_curve(
        Line(m.vertex(s0.vertex).point, m.vertex(s2.vertex).point - m.vertex(s0.vertex).point));
    const SplitFace sf = m.split_face(leaving(m, top, s0.vertex), leaving(m, top, s2.vertex),
                                      chord_curve, {0.0, 1.0}, true, kTol);
    REQUIRE_VALID(m, kTol);
    REQUIRE(counts(m).faces == 7);

    const MaximalView v = maximal_view(m, kTol);
    require_same_counts(v.model, box);
    REQUIRE_VALID(v.model, kTol);
    // Both halves map to one maximal face made of exactly them.
    const FaceId merged = v.face_map[top.index()];
    CHECK(v.face_map[sf.face.index()] == merged);
    CHECK(v.face_origins[merged.index()] == std::vector<FaceId>{top, sf.face});
    CHECK(*face_area(v.model, merged, kTol) == Approx(6.0));
    // The chord vanished inside it; each split edge's halves form one maximal edge.
    CHECK_FALSE(v.edge_map[sf.edge.index()].valid());
    CHECK(v.vanished_into[sf.edge.index()] == merged);
    CHECK(v.edge_map[e0.index()] == v.edge_map[s0.edge.index()]);
    CHECK(v.edge_origins[v.edge_map[e0.index()].index()] == std::vector<EdgeId>{e0, s0.edge});
    CHECK_FALSE(v.vertex_map[s0.vertex.index()].valid());
    // Untouched faces map one to one.
    for (const FaceId f : {FaceId(0), FaceId(2), FaceId(5)}) {
        CHECK(v.face_origins[v.face_map[f.index()].index()] == std::vector<FaceId>{f});
    }
}

TEST_CASE("maximal view: a cylinder split into two half-faces", "[topology][maximal]") {
    Model cyl;
    make_cylinder(cyl, tilted_frame(), 1.5, 2.0);
    const double pi = std::numbers::pi;

    SECTION("split by operations on one surface") {
        Model m = cyl;
        FaceId lateral;
        std::vector<VertexId> at_pi;
        for (const FaceId f : m.faces()) {
            if (std::holds_alternative<CylindricalSurface>(m.face_surface(f))) {
                lateral = f;
            }
        }
        for (const EdgeId e : std::vector<EdgeId>(m.edges().begin(), m.edges().end())) {
            if (std::holds_alternative<Circle>(m.curve(m.edge(e).curve))) {
                at_pi.push_back(m.split_edge(e, pi).vertex);
            }
        }
        const CurveId line = m.add_curve(
            Line(m.vertex(at_pi[0]).point, m.vertex(at_pi[1]).point - m.vertex(at_pi[0]).point));
        const SplitFace sf =
            m.split_face(leaving(m, lateral, at_pi[0]), leaving(m, lateral, at_pi[1]), line,
                         {0.0, 1.0}, true, kTol);
        REQUIRE_VALID(m, kTol);
        const TopologyCounts split = counts(m);
        CHECK(split.faces == 4);
        CHECK(split.edges == 6);
        CHECK(split.seam_edges == 0);  // the old seam now separates the two halves
        CHECK(split.vertices == 4);

        const MaximalView v = maximal_view(m, kTol);
        require_same_counts(v.model, cyl);
        CHECK(counts(v.model).model_edges == 2);
        REQUIRE_VALID(v.model, kTol);
        CHECK(v.face_map[lateral.index()] == v.face_map[sf.face.index()]);
        CHECK(*face_area(v.model, v.face_map[lateral.index()], kTol) ==
              Approx(2 * pi * 1.5 * 2.0).epsilon(1e-9));
        require_same_counts(maximal_view(v.model, kTol).model, v.model);  // idempotent
    }

    SECTION("two half-cylinders on different surface entities, as some exporters write") {
        Model m;
        const ShellId sh = m.add_shell(m.add_solid(), true);
        const Frame f0(Point3::Zero(), Vector3::UnitZ(), Vector3::UnitX());
        const Frame f1(Point3::Zero(), Vector3::UnitZ(), Vector3::UnitY());  // u shifted by π/2
        const double r = 1.5, h = 2.0;
        std::array<VertexId, 4> v = {m.add_vertex({r, 0, 0}), m.add_vertex({-r, 0, 0}),
                                     m.add_vertex({r, 0, h}), m.add_vertex({-r, 0, h})};
        const Circle bottom(f0, r);
        const Circle top(Frame(Point3(0, 0, h), Vector3::UnitZ(), Vector3::UnitX()), r);
        const EdgeId b0 = add_arc_edge(m, v[0], v[1], bottom, 0, pi);
        const EdgeId b1 = add_arc_edge(m, v[1], v[0], bottom, pi, 2 * pi);
        const EdgeId t0 = add_arc_edge(m, v[2], v[3], top, 0, pi);
        const EdgeId t1 = add_arc_edge(m, v[3], v[2], top, pi, 2 * pi);
        const EdgeId l0 = add_line_edge(m, v[0], v[2]);
        const EdgeId l1 = add_line_edge(m, v[1], v[3]);
        const SurfaceId s0 = m.add_surface(CylindricalSurface(f0, r));
        const SurfaceId s1 = m.add_surface(CylindricalSurface(f1, r));
        const LoopSpec half0{{{b0, true, {}}, {l1, true, {}}, {t0, false, {}}, {l0, false, {}}},
                             true};
        const LoopSpec half1{{{b1, true, {}}, {l0, true, {}}, {t1, false, {}}, {l1, false, {}}},
                             true};
        const FaceId a = add_face_from_loops(m, sh, s0, true, std::span(&half0, 1), kTol);
        const FaceId b = add_face_from_loops(m, sh, s1, true, std::span(&half1, 1), kTol);
        const SurfaceId pb =
            m.add_surface(Plane(Frame(Point3::Zero(), -Vector3::UnitZ(), Vector3::UnitX())));
        const SurfaceId pt =
            m.add_surface(Plane(Frame(Point3(0, 0, h), Vector3::UnitZ(), Vector3::UnitX())));
        const LoopSpec lb{{{b1, false, {}}, {b0, false, {}}}, true};
        const LoopSpec lt{{{t0, true, {}}, {t1, true, {}}}, true};
        add_face_from_loops(m, sh, pb, true, std::span(&lb, 1), kTol);
        add_face_from_loops(m, sh, pt, true, std::span(&lt, 1), kTol);
        REQUIRE_VALID(m, kTol);

        const MaximalView mv = maximal_view(m, kTol);
        require_same_counts(mv.model, cyl);
        REQUIRE_VALID(mv.model, kTol);
        CHECK(mv.face_map[a.index()] == mv.face_map[b.index()]);
        CHECK(mv.face_origins[mv.face_map[a.index()].index()] == std::vector<FaceId>{a, b});
        // One of the two lines became the seam, the other vanished inside the face.
        const bool l0_seam = mv.edge_map[l0.index()].valid();
        const EdgeId kept = l0_seam ? l0 : l1, gone = l0_seam ? l1 : l0;
        CHECK(is_seam(mv.model, mv.edge_map[kept.index()]));
        CHECK(mv.vanished_into[gone.index()] == mv.face_map[a.index()]);
        CHECK(mv.edge_map[b0.index()] == mv.edge_map[b1.index()]);
    }
}

TEST_CASE("maximal view: coplanar faces on different plane entities", "[topology][maximal]") {
    Model m;
    const SurfaceId p0 = m.add_surface(Plane(Frame()));
    // The same plane, another frame and the opposite normal (the face flips its sense).
    const SurfaceId p1 =
        m.add_surface(Plane(Frame(Point3(5, 5, 0), -Vector3::UnitZ(), Vector3(1, 1, 0))));
    const TwoSquares sq = two_squares(m, p0, true, p1, false, false);
    const MaximalView mv = validated_view(m);
    const TopologyCounts c = counts(mv.model);
    CHECK(c.faces == 1);
    CHECK(c.edges == 4);
    CHECK(c.vertices == 4);
    CHECK(*face_area(mv.model, FaceId(0), kTol) == Approx(2.0));
    CHECK(mv.edge_origins[mv.edge_map[sq.left_bottom.index()].index()] ==
          std::vector<EdgeId>{sq.left_bottom, sq.right_bottom});
}

TEST_CASE("maximal view: two U-shaped faces make a plate with a hole", "[topology][maximal]") {
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const SurfaceId pl = m.add_surface(Plane(Frame()));
    std::map<std::pair<double, double>, VertexId> vs;
    std::map<std::pair<VertexId, VertexId>, EdgeId> es;
    auto vert = [&](double x, double y) {
        auto it = vs.find({x, y});
        if (it == vs.end()) {
            it = vs.emplace(std::pair{x, y}, m.add_vertex({x, y, 0})).first;
        }
        return it->second;
    };
    auto face = [&](const std::vector<std::pair<double, double>>& pts) {
        LoopSpec l;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const VertexId a = vert(pts[i].first, pts[i].second);
            const VertexId b =
                vert(pts[(i + 1) % pts.size()].first, pts[(i + 1) % pts.size()].second);
            const auto key = std::minmax(a, b);
            auto it = es.find(key);
            if (it == es.end()) {
                it = es.emplace(key, add_line_edge(m, key.first, key.second)).first;
            }
            l.coedges.push_back({it->second, a == key.first, std::nullopt});
        }
        add_face_from_loops(m, sh, pl, true, std::span(&l, 1), kTol);
    };
    face({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {2, 3}, {2, 4}, {0, 4}});
    face({{2, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 3}, {3, 3}, {3, 1}, {2, 1}});
    const MaximalView mv = validated_view(m);
    const TopologyCounts c = counts(mv.model);
    CHECK(c.faces == 1);
    CHECK(c.loops == 2);
    CHECK(c.edges == 8);
    CHECK(c.vertices == 8);
    CHECK(outer_loop(mv.model, FaceId(0)).has_value());
    CHECK(inner_loops(mv.model, FaceId(0)).size() == 1);
    CHECK(*face_area(mv.model, FaceId(0), kTol) == Approx(12.0));
    const ShellEuler eu = shell_euler(mv.model, ShellId(0));
    CHECK(eu.boundaries == 2);
    CHECK(eu.genus == 0);
}

TEST_CASE("maximal view: nothing to merge leaves the model unchanged", "[topology][maximal]") {
    std::vector<Model> models(5);
    make_box(models[0], tilted_frame(), 1, 2, 3);
    make_sphere(models[1], tilted_frame(), 2);
    make_torus(models[2], tilted_frame(), 3, 1);
    make_cone(models[3], tilted_frame(), 2, 0, 1);
    make_extrusion(models[4], Frame(),
                   std::vector<ProfileLoop>{{line_from({0, 0}), arc_from({3, 0}, {3, 1}, true),
                                             line_from({3, 2}), line_from({0, 2})}},
                   1.0);
    for (const Model& m : models) {
        const MaximalView v = maximal_view(m, kTol);
        require_same_counts(v.model, m);
        REQUIRE_VALID(v.model, kTol);
        for (const FaceId f : m.faces()) {
            CHECK(v.face_map[f.index()] == f);
            CHECK(v.face_origins[f.index()] == std::vector<FaceId>{f});
        }
        for (const EdgeId e : m.edges()) {
            CHECK(v.edge_map[e.index()] == e);
        }
    }
}

TEST_CASE("maximal view undoes random splits of a cylinder (property test)",
          "[topology][maximal][property]") {
    std::mt19937 rng(77);
    const double pi = std::numbers::pi;
    for (int trial = 0; trial < 6; ++trial) {
        Model m;
        make_cylinder(m, tilted_frame(), 1.0, 3.0);
        Model original = m;
        const int k = 1 + trial % 4;
        std::vector<double> angles;
        for (int i = 0; i < k; ++i) {
            angles.push_back(std::uniform_real_distribution<double>(0.1, 2 * pi - 0.1)(rng));
        }
        std::sort(angles.begin(), angles.end());
        // Split both circles at every angle (the piece holding the angle), then the lateral
        // face along the ruling between each pair of new vertices.
        std::vector<std::pair<VertexId, VertexId>> rulings;
        for (const double t : angles) {
            std::vector<VertexId> made;
            for (const EdgeId e : std::vector<EdgeId>(m.edges().begin(), m.edges().end())) {
                const Edge& ed = m.edge(e);
                if (std::holds_alternative<Circle>(m.curve(ed.curve)) && ed.range.lo < t &&
                    t < ed.range.hi) {
                    made.push_back(m.split_edge(e, t).vertex);
                }
            }
            REQUIRE(made.size() == 2);
            rulings.emplace_back(made[0], made[1]);
        }
        for (const auto& [a, b] : rulings) {
            bool done = false;
            for (const FaceId f : std::vector<FaceId>(m.faces().begin(), m.faces().end())) {
                if (!std::holds_alternative<CylindricalSurface>(m.face_surface(f))) {
                    continue;
                }
                const HalfEdgeId ha = leaving(m, f, a), hb = leaving(m, f, b);
                if (ha.valid() && hb.valid()) {
                    const CurveId c =
                        m.add_curve(Line(m.vertex(a).point, m.vertex(b).point - m.vertex(a).point));
                    m.split_face(ha, hb, c, {0.0, 1.0}, true, kTol);
                    done = true;
                    break;
                }
            }
            REQUIRE(done);
        }
        INFO("trial " << trial << ", " << k << " rulings");
        REQUIRE_VALID(m, kTol);
        CHECK(counts(m).faces == 2 + static_cast<std::size_t>(k) + 1);
        const MaximalView v = maximal_view(m, kTol);
        require_same_counts(v.model, original);
        REQUIRE_VALID(v.model, kTol);
    }
}

TEST_CASE("maximal view: two B-spline pieces of one cylinder become one face",
          "[topology][maximal]") {
    // A sheet: the cylinder of radius 10 from 0 to 144 degrees, z in [0, 5], written as two
    // faces on two NURBS patches cut at 60 degrees (exact circle arcs ruled up).
    const double r = 10.0, h = 5.0, a0 = 0.0, am = std::numbers::pi / 3,
                 a1 = 0.8 * std::numbers::pi;
    auto at = [&](double a, double z) { return Point3(r * std::cos(a), r * std::sin(a), z); };
    auto level = [&](double z) {
        return Frame(Point3(0, 0, z), Vector3::UnitZ(), Vector3::UnitX());
    };
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const VertexId b0 = m.add_vertex(at(a0, 0)), bm = m.add_vertex(at(am, 0)),
                   b1 = m.add_vertex(at(a1, 0)), t0 = m.add_vertex(at(a0, h)),
                   tm = m.add_vertex(at(am, h)), t1 = m.add_vertex(at(a1, h));
    auto arc = [&](VertexId s, VertexId e, double z, double from, double to) {
        return m.add_edge(s, e, m.add_curve(nurbs_arc(level(z), r, from, to, kTol)), {0.0, 1.0});
    };
    const EdgeId low1 = arc(b0, bm, 0, a0, am), low2 = arc(bm, b1, 0, am, a1);
    const EdgeId high1 = arc(t0, tm, h, a0, am), high2 = arc(tm, t1, h, am, a1);
    const EdgeId up0 = add_line_edge(m, b0, t0), upm = add_line_edge(m, bm, tm),
                 up1 = add_line_edge(m, b1, t1);
    auto piece = [&](double from, double to) {
        return ruled_surface(nurbs_arc(level(0), r, from, to, kTol),
                             nurbs_arc(level(h), r, from, to, kTol), kTol);
    };
    const LoopSpec l1{{{low1, true, {}}, {upm, true, {}}, {high1, false, {}}, {up0, false, {}}},
                      true};
    const LoopSpec l2{{{low2, true, {}}, {up1, true, {}}, {high2, false, {}}, {upm, false, {}}},
                      true};
    const FaceId f1 = add_face_from_loops(m, sh, m.add_surface(piece(a0, am)), true,
                                          std::span<const LoopSpec>(&l1, 1), kTol);
    const FaceId f2 = add_face_from_loops(m, sh, m.add_surface(piece(am, a1)), true,
                                          std::span<const LoopSpec>(&l2, 1), kTol);
    REQUIRE_VALID(m, kTol);
    const double area = r * a1 * h;
    CHECK(*face_area(m, f1, kTol) + *face_area(m, f2, kTol) == Approx(area).epsilon(1e-9));

    const MaximalView v = maximal_view(m, kTol);
    REQUIRE_VALID(v.model, kTol);
    const TopologyCounts c = counts(v.model);
    CHECK(c.faces == 1);
    // The cut between the pieces is gone; the sheet's free boundary keeps its arc pieces
    // (two edges of one face, on different curves, may be a corner of a free boundary).
    CHECK(c.model_edges == 6);
    CHECK(c.vertices == 6);
    CHECK_FALSE(v.edge_map[upm.index()].valid());
    CHECK(v.face_map[f1.index()] == v.face_map[f2.index()]);
    CHECK(v.face_origins[v.face_map[f1.index()].index()] == std::vector<FaceId>{f1, f2});
    CHECK(*face_area(v.model, v.face_map[f1.index()], kTol) == Approx(area).epsilon(1e-9));
}

TEST_CASE("maximal view: a band written as two halves on overlapping patches is one band",
          "[topology][maximal]") {
    // The side of a cylinder of radius 10, z in [0, 5], as two faces each on its own NURBS
    // patch that runs 10 degrees past the cuts at 0 and 180 degrees (pole rows that do not
    // meet), bounded by NURBS half circles: one band once merged.
    const double r = 10.0, h = 5.0, pi = std::numbers::pi, margin = pi / 18;
    auto level = [&](double z) {
        return Frame(Point3(0, 0, z), Vector3::UnitZ(), Vector3::UnitX());
    };
    Model m;
    const ShellId sh = m.add_shell(SolidId(), false);
    const VertexId b0 = m.add_vertex(Point3(r, 0, 0)), b1 = m.add_vertex(Point3(-r, 0, 0)),
                   t0 = m.add_vertex(Point3(r, 0, h)), t1 = m.add_vertex(Point3(-r, 0, h));
    auto arc = [&](VertexId s, VertexId e, double z, double from, double to) {
        return m.add_edge(s, e, m.add_curve(nurbs_arc(level(z), r, from, to, kTol)), {0.0, 1.0});
    };
    const EdgeId low0 = arc(b0, b1, 0, 0, pi), low1 = arc(b1, b0, 0, pi, 2 * pi);
    const EdgeId high0 = arc(t0, t1, h, 0, pi), high1 = arc(t1, t0, h, pi, 2 * pi);
    const EdgeId up0 = add_line_edge(m, b0, t0), up1 = add_line_edge(m, b1, t1);
    auto patch = [&](double from, double to) {
        return m.add_surface(ruled_surface(nurbs_arc(level(0), r, from, to, kTol),
                                           nurbs_arc(level(h), r, from, to, kTol), kTol));
    };
    const LoopSpec l0{{{low0, true, {}}, {up1, true, {}}, {high0, false, {}}, {up0, false, {}}},
                      true};
    const LoopSpec l1{{{low1, true, {}}, {up0, true, {}}, {high1, false, {}}, {up1, false, {}}},
                      true};
    const FaceId f0 = add_face_from_loops(m, sh, patch(-margin, pi + margin), true,
                                          std::span<const LoopSpec>(&l0, 1), kTol);
    const FaceId f1 = add_face_from_loops(m, sh, patch(pi - margin, 2 * pi + margin), true,
                                          std::span<const LoopSpec>(&l1, 1), kTol);
    REQUIRE_VALID(m, kTol);

    const MaximalView v = maximal_view(m, kTol);
    REQUIRE_VALID(v.model, kTol);
    const TopologyCounts c = counts(v.model);
    CHECK(c.faces == 1);
    // The cuts are gone; the sheet's free boundary keeps its half circles (two edges of one
    // face on different curves may be a corner of a free boundary; between two faces, as in
    // the cylinder_nurbs_halves fixture, they join into one closed edge).
    CHECK(c.model_edges == 4);
    CHECK(c.vertices == 4);
    CHECK(c.loops == 2);
    CHECK_FALSE(v.edge_map[up0.index()].valid());
    CHECK_FALSE(v.edge_map[up1.index()].valid());
    const FaceId band = v.face_map[f0.index()];
    CHECK(v.face_map[f1.index()] == band);
    // The band's surface holds both halves: points of each lie on it.
    const Surface& s = v.model.face_surface(band);
    REQUIRE(std::holds_alternative<BSplineSurface>(s));
    for (int k = 0; k <= 36; ++k) {
        const double a = 2 * pi * k / 36;
        for (const double z : {0.0, 2.5, 5.0}) {
            CHECK(project(s, Point3(r * std::cos(a), r * std::sin(a), z), kTol).distance <= 1e-9);
        }
    }
}

TEST_CASE("maximal view: a B-spline face lying on its planar neighbour merges into it",
          "[topology][maximal]") {
    // A 2 x 1 sheet: [0, 1] x [0, 1] on the plane z = 0, [1, 2] x [0, 1] on a biquadratic
    // patch whose boundary lies on that plane and whose middle pole is raised by `bump`
    // (the patch's middle then lies bump / 4 off the plane).
    const auto sheet = [](double bump) {
        Model m;
        std::vector<Point3> poles;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                poles.emplace_back(1.0 + 0.5 * i, 0.5 * j, i == 1 && j == 1 ? bump : 0.0);
            }
        }
        const SurfaceId patch = m.add_surface(
            BSplineSurface(2, 2, {0, 0, 0, 1, 1, 1}, {0, 0, 0, 1, 1, 1}, 3, 3, poles));
        // The plane's normal is -z, so the plane face is used against it; the patch comes
        // first, so that the merge keeps it and must move it onto the plane.
        const SurfaceId plane =
            m.add_surface(Plane(Frame(Point3::Zero(), -Vector3::UnitZ(), Vector3::UnitX())));
        two_squares(m, plane, false, patch, true, true);
        return m;
    };
    SECTION("on the plane: one planar face") {
        const Model m = sheet(0.0);
        const MaximalView mv = validated_view(m);
        const TopologyCounts c = counts(mv.model);
        CHECK(c.faces == 1);
        CHECK(c.edges == 4);
        const FaceId f = *mv.model.faces().begin();
        CHECK(std::holds_alternative<Plane>(mv.model.face_surface(f)));
        CHECK(mv.face_origins[f.index()] == std::vector<FaceId>{FaceId(0), FaceId(1)});
        // It faces as both pieces did (+z: against the plane's normal) and measures as the
        // whole sheet.
        CHECK_FALSE(mv.model.face(f).same_sense);
        CHECK(*face_area(mv.model, f, kTol) == Approx(2.0));
    }
    SECTION("its middle ten tolerances off the plane: two faces") {
        const Model m = sheet(40.0 * kTol.linear());
        REQUIRE_VALID(m, kTol);
        const MaximalView mv = maximal_view(m, kTol);
        CHECK(counts(mv.model).faces == 2);
    }
    SECTION("within the linear tolerance of the plane but tilted against it: two faces") {
        // Its middle a tenth of the tolerance off, its normals up to 4e-8 rad off: what a
        // fitted surface, not the plane itself, looks like.
        const Model m = sheet(0.4 * kTol.linear());
        REQUIRE_VALID(m, kTol);
        const MaximalView mv = maximal_view(m, kTol);
        CHECK(counts(mv.model).faces == 2);
    }
}
