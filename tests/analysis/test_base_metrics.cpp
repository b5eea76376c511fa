#include <catch2/catch.hpp>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/queries.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;

namespace {

const Tolerance kTol;

HalfEdgeId leaving(const Model& m, FaceId face, VertexId v) {
    for (const HalfEdgeId h : loop_half_edges(m, *outer_loop(m, face))) {
        if (m.start_vertex(h) == v) {
            return h;
        }
    }
    return HalfEdgeId();
}

// A box whose top face is split in two by a chord between the mid-points of two opposite
// edges: 7 faces, 15 edges.
SolidId make_split_box(Model& m, double dx, double dy, double dz) {
    const SolidId s = make_box(m, Frame(), dx, dy, dz);
    const FaceId top(1);
    const auto hs = loop_half_edges(m, *outer_loop(m, top));
    const EdgeId e0 = m.half_edge(hs[0]).edge, e2 = m.half_edge(hs[2]).edge;
    const SplitEdge s0 = m.split_edge(e0, 0.5), s2 = m.split_edge(e2, 0.5);
    const CurveId chord = m.add_curve(
        Line(m.vertex(s0.vertex).point, m.vertex(s2.vertex).point - m.vertex(s0.vertex).point));
    m.split_face(leaving(m, top, s0.vertex), leaving(m, top, s2.vertex), chord, {0.0, 1.0}, true,
                 kTol);
    return s;
}

BaseMetricsResult metrics(const Model& m, SolidId s, TopologyView view) {
    return compute_base_metrics(m, s, {view, kTol});
}

}  // namespace

TEST_CASE("base metrics: a cube scores I = 1 and all edges Cartesian", "[analysis][base]") {
    Model m;
    const SolidId s = make_box(m, Frame(), 2, 2, 2);
    for (const TopologyView v : {TopologyView::file, TopologyView::maximal}) {
        const BaseMetricsResult r = metrics(m, s, v);
        CHECK(r.faces == 6);
        CHECK(r.edges == 12);
        CHECK(r.metrics.inverse_topology_count == Approx(1.0));
        CHECK(r.cartesian_edge_count == 12);
        CHECK(r.metrics.cartesian_edges == Approx(1.0));
        CHECK(r.cartesian_weight == Approx(0.6));
    }
}

TEST_CASE("base metrics: a split cube has the closed-form I on the file view, 1 on the maximal",
          "[analysis][base]") {
    Model m;
    const SolidId s = make_split_box(m, 3, 2, 1);
    const BaseMetricsResult file = metrics(m, s, TopologyView::file);
    CHECK(file.faces == 7);
    CHECK(file.edges == 15);
    CHECK(file.metrics.inverse_topology_count == Approx((6.0 / 7.0 + 12.0 / 15.0) / 2.0));
    // The chord is a 180-degree edge between two planes: Cartesian too.
    CHECK(file.cartesian_edge_count == 15);
    const BaseMetricsResult maximal = metrics(m, s, TopologyView::maximal);
    CHECK(maximal.faces == 6);
    CHECK(maximal.edges == 12);
    CHECK(maximal.metrics.inverse_topology_count == Approx(1.0));
}

TEST_CASE("base metrics: seams and poles are counted apart, not in E", "[analysis][base]") {
    Model m;
    const SolidId cyl = make_cylinder(m, Frame(), 1.0, 2.0);
    const SolidId sph = make_sphere(m, Frame(), 1.0);
    const BaseMetricsResult c = metrics(m, cyl, TopologyView::file);
    CHECK(c.faces == 3);
    CHECK(c.edges == 2);
    CHECK(c.seam_edges == 1);
    CHECK(c.metrics.inverse_topology_count == Approx(1.0));
    CHECK(c.cartesian_edge_count == 0);
    CHECK(c.metrics.cartesian_edges == 0.0);
    const BaseMetricsResult s = metrics(m, sph, TopologyView::file);
    CHECK(s.faces == 1);
    CHECK(s.edges == 0);
    CHECK(s.seam_edges == 1);
    CHECK(s.degenerate_edges == 2);
    CHECK(s.metrics.inverse_topology_count == Approx(1.0));
}
