#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Geometry>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/fixtures/builders/revolved.hpp"
#include "brepscope/fixtures/builders/split_box.hpp"
#include "brepscope/kernel/topology/builders.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;

namespace {

const Tolerance kTol;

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
    const SolidId s = fixtures::make_split_box(m, Frame(), 3, 2, 1);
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

namespace {

// A part made in `frame` with lengths times `scale`.
using PartMaker = SolidId (*)(Model&, const Frame&, double);

SolidId cube_part(Model& m, const Frame& f, double s) {
    return make_box(m, f, 2 * s, 3 * s, 4 * s);
}
SolidId l_part(Model& m, const Frame& f, double s) {
    return fixtures::make_l_bracket(m, f, 5 * s, 4 * s, 1 * s, 3 * s);
}
SolidId plate_part(Model& m, const Frame& f, double s) {
    return fixtures::make_plate_with_hole_row(m, f, 10 * s, 6 * s, 1 * s, 2);
}
SolidId domed_part(Model& m, const Frame& f, double s) {
    return fixtures::make_domed_cylinder(m, f, 1 * s, 2 * s);
}
SolidId torus_part(Model& m, const Frame& f, double s) {
    return make_torus(m, f, 3 * s, 1 * s);
}

// A random rigid frame (rotation from a random unit quaternion, translation in a cube).
Frame random_frame(std::mt19937& rng) {
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
    const Eigen::Matrix3d r = q.toRotationMatrix();
    return Frame(Point3(u(rng), u(rng), u(rng)), r.col(2), r.col(0));
}

void require_same(const BaseMetricsResult& a, const BaseMetricsResult& b) {
    CHECK(a.faces == b.faces);
    CHECK(a.edges == b.edges);
    CHECK(a.metrics.inverse_topology_count == Approx(b.metrics.inverse_topology_count));
    CHECK(a.cartesian_edge_count == b.cartesian_edge_count);
    CHECK(a.metrics.cartesian_edges == Approx(b.metrics.cartesian_edges));
    CHECK(a.metrics.sweepable == b.metrics.sweepable);
    CHECK(a.sweep.primitive == b.sweep.primitive);
    CHECK(a.sweep.source_faces == b.sweep.source_faces);
    CHECK(a.sweep.target_faces == b.sweep.target_faces);
    CHECK(a.sweep.chains.size() == b.sweep.chains.size());
    CHECK(a.sweep.box_axes_equal == b.sweep.box_axes_equal);
    CHECK(a.sweep.unclamped == Approx(b.sweep.unclamped).epsilon(1e-6));
    CHECK(a.metrics.sweep_detection == Approx(b.metrics.sweep_detection).epsilon(1e-6));
}

}  // namespace

TEST_CASE("base metrics: unchanged under random rigid motions and uniform scaling",
          "[analysis][base]") {
    std::mt19937 rng(20261213);
    const std::pair<const char*, PartMaker> parts[] = {{"cube", cube_part},
                                                       {"L-bracket", l_part},
                                                       {"plate with holes", plate_part},
                                                       {"domed cylinder", domed_part},
                                                       {"torus", torus_part}};
    for (const auto& [name, make] : parts) {
        Model m0;
        const SolidId s0 = make(m0, Frame(), 1.0);
        const BaseMetricsResult ref = metrics(m0, s0, TopologyView::maximal);
        for (int trial = 0; trial < 3; ++trial) {
            INFO(name << ", trial " << trial);
            Model m;
            const SolidId s = make(m, random_frame(rng), 1.0);
            require_same(compute_base_metrics(m, s, {TopologyView::maximal, kTol}), ref);
        }
        for (const double scale : {1e-3, 250.0}) {
            INFO(name << ", scale " << scale);
            Model m;
            const SolidId s = make(m, random_frame(rng), scale);
            const Tolerance tol = kTol.with_linear(kTol.linear() * scale);
            require_same(compute_base_metrics(m, s, {TopologyView::maximal, tol}), ref);
        }
    }
}

TEST_CASE("base metrics: a split face changes the file view, not the maximal view",
          "[analysis][base]") {
    Model box;
    const SolidId b = make_box(box, Frame(), 3, 2, 1);
    Model split;
    const SolidId s = fixtures::make_split_box(split, Frame(), 3, 2, 1);
    const BaseMetricsResult ref = metrics(box, b, TopologyView::file);
    require_same(metrics(split, s, TopologyView::maximal), ref);
    CHECK(metrics(split, s, TopologyView::file).faces == ref.faces + 1);
}
