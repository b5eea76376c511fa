#include <catch2/catch.hpp>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/step/import.hpp"
#include "step/step_test_support.hpp"

using namespace brepscope;
using namespace brepscope::analysis;

TEST_CASE("symmetry with a proposed axis runs on every corpus solid", "[symmetry][corpus]") {
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus not found: corpus symmetry test skipped");
        return;
    }
    for (const auto& file : step_test::corpus_files(*dir)) {
        const step::ImportResult r = step::import_file(file);
        std::vector<PlacedSolid> solids;
        for (const auto& s : r.solids)
            solids.push_back({s.solid, s.placement});
        SymmetryOptions o;
        o.axis = std::nullopt;
        ModelSymmetry sym;
        REQUIRE_NOTHROW(sym = analyze_symmetry(r.model, solids, o, r.tolerance));
        REQUIRE(sym.solids.size() == solids.size());
        // The axis, groups, patterns and area fractions of each file are pinned by its golden
        // result (tests/golden/README.md); here the invariants of every solid.
        INFO(file.filename().string());
        for (const SolidSymmetry& s : sym.solids) {
            double sum = s.area_fraction.axisymmetric + s.area_fraction.pseudo_axisymmetric +
                         s.area_fraction.cyclic + s.area_fraction.non_axisymmetric;
            if (s.total_area > 0.0)
                CHECK(sum == Approx(1.0).epsilon(1e-9));
            for (const CyclicGroup& g : s.groups) {
                CHECK(g.faces.size() >= 1);
                CHECK(g.n >= 2);
            }
        }
    }
}

TEST_CASE("NIST CTC 05 from two exporters: the same groups about z", "[symmetry][corpus]") {
    // ap203 lists a plate's hole loops before its outer loop and starts each hole circle at
    // an unrotated vertex; ap242-e1 does neither. Both must find the same cyclic faces,
    // among them three groups of 10 hole faces on a 12-position circle.
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus not found: CTC 05 symmetry comparison skipped");
        return;
    }
    std::vector<SolidSymmetry> results;
    for (const char* name : {"nist_ctc_05_asme1_ap203.stp", "nist_ctc_05_asme1_ap242-e1.stp"}) {
        const step::ImportResult r = step::import_file(*dir / name);
        REQUIRE(r.solids.size() == 1);
        const std::vector<PlacedSolid> solids{{r.solids[0].solid, r.solids[0].placement}};
        results.push_back(
            analyze_symmetry(r.model, solids, SymmetryOptions{}, r.tolerance).solids[0]);
    }
    const SolidSymmetry &a = results[0], &b = results[1];
    CHECK(a.groups.size() == b.groups.size());
    CHECK(a.area_fraction.cyclic == Approx(b.area_fraction.cyclic).epsilon(1e-6));
    for (const SolidSymmetry* s : {&a, &b}) {
        std::size_t gapped = 0;
        for (const CyclicGroup& g : s->groups)
            gapped += g.n == 10 && g.order == 12 && g.missing.size() == 2;
        CHECK(gapped == 3);
    }
}
