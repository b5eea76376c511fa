#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/fixtures/catalog.hpp"
#include "brepscope/fixtures/families.hpp"
#include "brepscope/step/import.hpp"
#include "complexity/inverse_topology_count.hpp"
#include "complexity/sweep_detection.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;

namespace {

std::filesystem::path source_dir() {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    return src ? std::filesystem::path(src) : std::filesystem::path(BREPSCOPE_TEST_SOURCE_DIR);
}

SolidId only_solid(const Model& m) {
    return *m.solids().begin();
}

std::optional<Vector3> plane_normal(const Model& m, FaceId f) {
    const auto* p = std::get_if<Plane>(&m.face_surface(f));
    if (!p) {
        return std::nullopt;
    }
    return m.face(f).same_sense ? p->normal() : Vector3(-p->normal());
}

// What the fixture's expected values say about the base metrics of `r`, on a view whose
// counts are `counts`.
void check_expected(const fixtures::Fixture& fx, const BaseMetricsResult& r,
                    const fixtures::ViewCounts& counts) {
    const fixtures::Expected& e = fx.expected;
    CHECK(r.faces == counts.faces);
    CHECK(r.edges == counts.edges);
    CHECK(r.seam_edges == counts.seam_edges);
    CHECK(r.metrics.inverse_topology_count ==
          Approx(inverse_topology_count(counts.faces, counts.edges)));
    if (e.cartesian_edge_ratio) {
        CHECK(r.cartesian_ratio == Approx(*e.cartesian_edge_ratio));
    }
    if (e.sweepable) {
        CHECK(r.metrics.sweepable == *e.sweepable);
    }
    if (e.primitive) {
        CHECK(std::string(to_string(r.sweep.primitive)) == *e.primitive);
        CHECK(r.metrics.sweep_detection == kPrimitiveValue);
    }
    if (r.metrics.sweepable) {
        CHECK(r.metrics.sweep_detection == kSweepableValue);
    }
}

void check_fixture(const fixtures::Fixture& fx, const Model& m, const Tolerance& tol) {
    const SolidId s = only_solid(m);
    for (const TopologyView v : {TopologyView::file, TopologyView::maximal}) {
        INFO(fx.name << ", " << to_string(v) << " view");
        const BaseMetricsResult r = compute_base_metrics(m, s, {v, tol});
        INFO("sweep: " << r.sweep.reason);
        check_expected(fx, r, v == TopologyView::file ? fx.expected.file : fx.expected.maximal);
    }
}

}  // namespace

TEST_CASE("base metrics fixtures: every catalog part, built and read back from STEP",
          "[analysis][base][fixtures]") {
    for (const fixtures::Fixture& fx : fixtures::catalog()) {
        const Model built = fx.build_as_imported();
        check_fixture(fx, built, Tolerance());
        const auto path = source_dir() / "fixtures" / "step" / (fx.name + ".step");
        const step::ImportResult imp = step::import_file(path);
        INFO(path.string());
        REQUIRE(imp.solids.size() == 1);
        check_fixture(fx, imp.model, imp.tolerance);
    }
}

TEST_CASE("base metrics fixtures: prisms sweep along their extrusion, between their ends",
          "[analysis][base][fixtures]") {
    // Every prism of the catalog is extruded along z from z = 0: source and target are the
    // two end faces, planar with normals -z and +z, and every other face links them.
    for (const char* name : {"cube", "l_bracket", "holed_plate_6", "flange_7", "flange_12"}) {
        INFO(name);
        const fixtures::Fixture& fx = fixtures::fixture(name);
        const Model m = fx.build_as_imported();
        const BaseMetricsResult r = compute_base_metrics(m, only_solid(m));
        INFO(r.sweep.reason);
        REQUIRE(r.metrics.sweepable);
        REQUIRE(r.sweep.source_faces.size() == 1);
        REQUIRE(r.sweep.target_faces.size() == 1);
        const auto ns = plane_normal(m, r.sweep.source_faces[0]);
        const auto nt = plane_normal(m, r.sweep.target_faces[0]);
        REQUIRE(ns);
        REQUIRE(nt);
        CHECK(std::abs(ns->z()) == Approx(1.0));
        CHECK(ns->dot(*nt) == Approx(-1.0));
        CHECK(r.sweep.linking_faces.size() + 2 == r.faces);
        REQUIRE(r.sweep.direction);
        CHECK(r.sweep.direction->dot(*nt) == Approx(1.0));
    }
}

TEST_CASE("base metrics fixtures: the all-edges-blended brick is a partial sweep, not Cartesian",
          "[analysis][base][fixtures]") {
    const auto& cat = fixtures::catalog();
    const auto it = std::find_if(cat.begin(), cat.end(), [](const fixtures::Fixture& f) {
        return f.name == "rounded_brick";
    });
    if (it == cat.end()) {
        WARN("fixture rounded_brick is not in the catalog yet: blended-brick case skipped");
        return;
    }
    const Model m = it->build();
    for (const TopologyView v : {TopologyView::file, TopologyView::maximal}) {
        INFO(to_string(v) << " view");
        const BaseMetricsResult r = compute_base_metrics(m, only_solid(m), {v, Tolerance()});
        INFO(r.sweep.reason);
        CHECK_FALSE(r.metrics.sweepable);
        CHECK(r.sweep.primitive == Primitive::none);
        REQUIRE(r.sweep.partial);
        CHECK(r.metrics.sweep_detection > 0.0);
        CHECK(r.metrics.sweep_detection <= kPartialSweepCap);
        // No edge joins two planes: every plane meets quarter cylinders.
        CHECK(r.cartesian_edge_count == 0);
        CHECK(r.metrics.cartesian_edges == 0.0);
        // Three rings of 4 planes and 4 quarter cylinders round x, y and z (the cylinders
        // crossed along their length end on sphere octants, which are not submappable).
        REQUIRE(r.sweep.chains.size() == 3);
        for (const SweepChain& c : r.sweep.chains) {
            CHECK(c.faces.size() == 8);
        }
        CHECK(r.sweep.box_axes_equal == 3);
        CHECK(r.sweep.mb == 4.0);
        CHECK(r.sweep.unclamped > kPartialSweepCap);  // clamped
    }
}
