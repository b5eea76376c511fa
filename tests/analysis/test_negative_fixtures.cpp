// The negative metrics of every catalog fixture against the values its builder states
// (fixtures::Expected: blend groups, tangential intersections, bad angles, small counts at
// given element sizes), built in memory and read back from its committed STEP file.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/fixtures/catalog.hpp"
#include "brepscope/step/import.hpp"

using namespace brepscope;

namespace {

void check_expected(const fixtures::Fixture& fx, const topology::Model& m, const Tolerance& tol,
                    const std::string& how) {
    const fixtures::Expected& e = fx.expected;
    const topology::SolidId solid = *m.solids().begin();
    // Sizes to test: those the fixture states small counts at, and one for the rest.
    std::vector<double> sizes;
    for (const auto& s : e.small)
        sizes.push_back(s.element_size);
    if (sizes.empty())
        sizes.push_back(1.0);
    for (const double size : sizes) {
        analysis::ComplexityOptions o;
        o.element_size = size;
        o.tolerance = tol;
        const analysis::ComplexityAnalysis ca(m, o);
        const analysis::SolidComplexity c = ca.analyze(solid);
        const auto& n = c.negative;
        INFO(fx.name << " (" << how << ") at element size " << size);
        if (e.blend_groups)
            CHECK(n.blend_groups.size() == *e.blend_groups);
        if (e.tangential_intersections)
            CHECK(n.tangential_intersections.size() == *e.tangential_intersections);
        if (e.bad_angles)
            CHECK(n.bad_angles.size() == *e.bad_angles);
        for (const auto& s : e.small) {
            if (s.element_size != size)
                continue;
            CHECK(n.small_edges.size() == s.small_edges);
            CHECK(n.small_faces.size() == s.small_faces);
            CHECK(n.close_loops.size() == s.close_loops);
        }
        // Fixtures are valid models: nothing for the validator, every face measured.
        CHECK(n.bad_definitions.empty());
        CHECK(n.unmeasured.empty());
    }
}

}  // namespace

TEST_CASE("negative metrics of every fixture match its stated values", "[negative][fixtures]") {
    const Tolerance tol(1e-7, 1e-9, 1e-9);
    for (const fixtures::Fixture& fx : fixtures::catalog())
        check_expected(fx, fx.build_as_imported(), tol, "built");
}

TEST_CASE("negative metrics of every fixture's STEP file match its stated values",
          "[negative][fixtures]") {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    const std::filesystem::path root = src ? src : BREPSCOPE_TEST_SOURCE_DIR;
    for (const fixtures::Fixture& fx : fixtures::catalog()) {
        const auto file = root / "fixtures" / "step" / (fx.name + ".step");
        if (!std::filesystem::exists(file)) {
            WARN(file.string() << " not committed yet: skipped");
            continue;
        }
        const step::ImportResult r = step::import_file(file);
        REQUIRE(r.solids.size() == 1);
        check_expected(fx, r.model, r.tolerance, "read from STEP");
    }
}

TEST_CASE("Figure 7 fixtures: the cusp is one tangential intersection, the smooth round none",
          "[negative][fixtures][tangential]") {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    const std::filesystem::path root = src ? src : BREPSCOPE_TEST_SOURCE_DIR;
    for (const char* name : {"tangent_round_7a", "tangent_cusp_7b"}) {
        const fixtures::Fixture& fx = fixtures::fixture(name);
        const bool cusp = fx.name == "tangent_cusp_7b";
        REQUIRE(fx.expected.tangential_intersections == std::size_t{cusp ? 1u : 0u});
        const auto file = root / "fixtures" / "step" / (fx.name + ".step");
        REQUIRE(std::filesystem::exists(file));
        const step::ImportResult r = step::import_file(file);
        REQUIRE(r.solids.size() == 1);
        for (const bool maximal : {false, true}) {
            INFO(name << (maximal ? ", maximal view" : ", file view"));
            analysis::ComplexityOptions o;
            o.element_size = 1.0;
            o.tolerance = r.tolerance;
            o.view = maximal ? analysis::TopologyView::maximal : analysis::TopologyView::file;
            const analysis::ComplexityAnalysis ca(r.model, o);
            const auto& n = ca.analyze(r.solids[0].solid).negative;
            REQUIRE(n.tangential_intersections.size() == (cusp ? 1u : 0u));
            if (!cusp)
                continue;
            // Counted for the cap's 0-degree corner, on the cusp edge x = 3, y = 0.
            const analysis::NegativeItem& it = n.tangential_intersections[0];
            REQUIRE(it.value);
            CHECK(*it.value < 1.0);
            REQUIRE(it.at);
            CHECK(r.tolerance.is_zero(std::hypot(it.at->x() - 3.0, it.at->y())));
        }
    }
}
