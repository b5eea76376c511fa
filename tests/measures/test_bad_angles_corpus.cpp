// Bad angles (vertex and dihedral angles below 20 or above 340 degrees) on the exports of three
// NIST parts: each part's exports agree, whatever their flags and B-spline slivers. nist_ctc_02's
// first AP242 export writes some faces' same_sense against their loops (the loops decide);
// nist_ftc_07's AP242 export has B-spline slivers narrower than its linear tolerance, where the
// kernel's normal would take a regular point for a pole; nist_ctc_04's AP203 export has sphere
// corners at the poles with no degenerate edge, which are real corners of 18.7 degrees.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "support/corpus.hpp"

using namespace brepscope;
using namespace brepscope::analysis;

namespace {

// The complexity paper's bad angles of the file's first solid, on the file view.
std::vector<NegativeItem> bad_angles_of(const std::filesystem::path& file) {
    const step::ImportResult r = step::import_file(file);
    REQUIRE(!r.solids.empty());
    const topology::SolidId solid = r.solids.front().solid;
    NegativeOptions o;
    o.element_size = 2.0;
    o.tolerance = r.tolerance;
    const Provenance prov(r.model);
    return compute_negative_metrics(r.model, solid, prov, solid, {}, o).bad_angles;
}

}  // namespace

TEST_CASE("corpus: the exports of one NIST part have the same bad angles", "[corpus]") {
    const auto dir = test_support::corpus_step_dir();
    if (!dir) {
        WARN("corpus not found beside the source folder: skipping the bad-angle check");
        return;
    }
    struct Part {
        std::vector<std::string> exports;
        std::size_t bad_angles;
    };
    const Part parts[] = {
        {{"nist_ctc_02_asme1_ap203.stp", "nist_ctc_02_asme1_ap242-e1.stp",
          "nist_ctc_02_asme1_ap242-e2.stp", "nist_ctc_02_asme1_rc.stp"},
         12},
        {{"nist_ctc_04_asme1_ap203.stp", "nist_ctc_04_asme1_ap242-e1.stp",
          "nist_ctc_04_asme1_rd.stp"},
         8},
        {{"nist_ftc_07_asme1_ap242-e2.stp", "nist_ftc_07_asme1_rd.stp"}, 0},
    };
    for (const Part& p : parts) {
        for (const std::string& name : p.exports) {
            INFO(name);
            CHECK(bad_angles_of(*dir / name).size() == p.bad_angles);
        }
    }
}

TEST_CASE("corpus: nist_ctc_04's sphere corners at a pole are the meridian planes' angle",
          "[corpus]") {
    const auto dir = test_support::corpus_step_dir();
    if (!dir) {
        WARN("corpus not found beside the source folder: skipping the sphere-corner check");
        return;
    }
    // The corner's meridians (#6003, #6005 on face #1521) lie in planes with normals
    // (0, -1, 0) and (-0.320596174316878, -0.947215969572611, 0).
    const double expected = std::acos(0.947215969572611) * 180.0 / std::numbers::pi;
    constexpr double kDegrees = 1e-6;  // the file's directions have 15 digits
    std::size_t corners = 0;
    for (const NegativeItem& it : bad_angles_of(*dir / "nist_ctc_04_asme1_ap203.stp")) {
        if (it.kind == "vertex_angle" && *it.value > 1.0) {
            CHECK(std::abs(*it.value - expected) < kDegrees);
            ++corners;
        }
    }
    CHECK(corners == 4);
}
