#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "brepscope/step/import.hpp"
#include "complexity/cartesian_edges.hpp"
#include "complexity/sweep_detection.hpp"
#include "session/solid_faces.hpp"
#include "step/step_test_support.hpp"

using namespace brepscope;
using namespace brepscope::analysis;

namespace {

// The distinct solid definitions of an import (assemblies place some several times).
std::vector<topology::SolidId> definitions(const step::ImportResult& r) {
    std::set<topology::SolidId> seen;
    std::vector<topology::SolidId> out;
    for (const step::ImportedSolid& s : r.solids) {
        if (seen.insert(s.solid).second) {
            out.push_back(s.solid);
        }
    }
    return out;
}

void check_solid(const BaseMetricsResult& r) {
    CHECK(r.faces > 0);
    CHECK(r.metrics.inverse_topology_count > 0.0);
    CHECK(r.metrics.inverse_topology_count <= 1.0);
    const double b3 = r.metrics.cartesian_edges;
    CHECK((b3 == 0.0 || (b3 >= kCartesianRatioFloor && b3 <= 1.0)));
    CHECK(r.cartesian_edge_count <= r.edges);
    const SweepResult& s = r.sweep;
    CHECK_FALSE(s.reason.empty());
    CHECK(s.faces.size() == r.faces);
    if (s.sweepable) {
        CHECK(s.value == kSweepableValue);
        CHECK_FALSE(s.source_faces.empty());
        CHECK_FALSE(s.target_faces.empty());
        CHECK(s.source_faces.size() + s.target_faces.size() + s.linking_faces.size() == r.faces);
    } else if (s.primitive != Primitive::none) {
        CHECK(s.value == kPrimitiveValue);
    } else {
        CHECK(s.partial);
        CHECK(s.value >= 0.0);
        CHECK(s.value <= kPartialSweepCap);
    }
}

void run_corpus(TopologyView view) {
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus/step is absent: corpus base metrics skipped");
        return;
    }
    std::size_t solids = 0;
    for (const auto& path : step_test::corpus_files(*dir)) {
        INFO(path.filename().string() << " (" << to_string(view) << " view)");
        const step::ImportResult imp = step::import_file(path);
        const ViewedModel vm(imp.model, view, imp.tolerance);
        for (const topology::SolidId s : definitions(imp)) {
            INFO("solid " << s.value());
            BaseMetricsResult r;
            REQUIRE_NOTHROW(r = compute_base_metrics(vm, s, imp.tolerance));
            check_solid(r);
            ++solids;
        }
    }
    CHECK(solids > 30);
}

}  // namespace

TEST_CASE("base metrics corpus: every solid on the file view", "[analysis][base][corpus]") {
    run_corpus(TopologyView::file);
}

TEST_CASE("base metrics corpus: every solid on the maximal view", "[analysis][base][corpus]") {
    run_corpus(TopologyView::maximal);
}

TEST_CASE("base metrics corpus: exports of one NIST part agree better on the maximal view",
          "[analysis][base][corpus]") {
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus/step is absent: export spread test skipped");
        return;
    }
    struct Spread {
        std::size_t lo = SIZE_MAX, hi = 0;
        void add(std::size_t x) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        std::size_t width() const { return hi - lo; }
    };
    for (const std::string part : {"nist_ctc_02_", "nist_ctc_04_", "nist_ctc_05_"}) {
        Spread faces[2], edges[2];  // [file, maximal]
        std::size_t exports = 0;
        for (const auto& path : step_test::corpus_files(*dir)) {
            if (path.filename().string().rfind(part, 0) != 0) {
                continue;
            }
            ++exports;
            const step::ImportResult imp = step::import_file(path);
            REQUIRE(definitions(imp).size() == 1);
            const topology::SolidId s = definitions(imp)[0];
            for (const TopologyView v : {TopologyView::file, TopologyView::maximal}) {
                const ViewedModel vm(imp.model, v, imp.tolerance);
                const std::size_t i = v == TopologyView::file ? 0 : 1;
                faces[i].add(solid_faces(vm.model(), s).size());
                edges[i].add(solid_model_edges(vm.model(), s).size());
            }
        }
        INFO(part << ": F file " << faces[0].lo << ".." << faces[0].hi << ", maximal "
                  << faces[1].lo << ".." << faces[1].hi << "; E file " << edges[0].lo << ".."
                  << edges[0].hi << ", maximal " << edges[1].lo << ".." << edges[1].hi);
        REQUIRE(exports >= 3);
        REQUIRE(faces[0].width() > 0);
        CHECK(3 * faces[1].width() <= faces[0].width());
        CHECK(3 * edges[1].width() <= edges[0].width());
    }
}

TEST_CASE("base metrics corpus: exports of the same part have the same maximal topology",
          "[analysis][base][corpus]") {
    // Exports that carry one geometry (area and volume agree to 1e-5; the other exports of
    // these parts leave features out). ctc_02 rc writes each of six B-spline bands as two
    // patches fitted apart, each running past the cut; ctc_04 rd splits periodic faces.
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus/step is absent: same-part maximal topology test skipped");
        return;
    }
    const std::vector<std::vector<std::string>> same_part = {
        {"nist_ctc_02_asme1_ap203.stp", "nist_ctc_02_asme1_ap242-e1.stp",
         "nist_ctc_02_asme1_rc.stp"},
        {"nist_ctc_04_asme1_ap203.stp", "nist_ctc_04_asme1_rd.stp"}};
    for (const auto& files : same_part) {
        std::vector<std::pair<std::size_t, std::size_t>> counts;
        for (const std::string& name : files) {
            const step::ImportResult imp = step::import_file(*dir / name);
            REQUIRE(definitions(imp).size() == 1);
            const topology::SolidId s = definitions(imp)[0];
            const ViewedModel vm(imp.model, TopologyView::maximal, imp.tolerance);
            counts.emplace_back(solid_faces(vm.model(), s).size(),
                                solid_model_edges(vm.model(), s).size());
            INFO(name << ": maximal F " << counts.back().first << " E " << counts.back().second);
            CHECK(counts.back() == counts.front());
        }
    }
}

TEST_CASE("base metrics corpus: no loop of ctc_02 crosses itself in (u, v)",
          "[analysis][base][corpus]") {
    // Every loop_self_intersection the validator once reported on these exports was a
    // junction: two pieces' images a round-off or a tolerance apart at a vertex, or a
    // closed B-spline band's loop not unwrapped across its closing line.
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus/step is absent: ctc_02 self-intersection test skipped");
        return;
    }
    for (const std::string name : {"nist_ctc_02_asme1_ap203.stp", "nist_ctc_02_asme1_ap242-e2.stp",
                                   "nist_ctc_02_asme1_rc.stp"}) {
        const step::ImportResult imp = step::import_file(*dir / name);
        std::size_t crossings = 0;
        for (const topology::Diagnostic& d : topology::check(imp.model, imp.tolerance)) {
            crossings += d.kind == topology::DiagnosticKind::loop_self_intersection ? 1 : 0;
        }
        INFO(name);
        CHECK(crossings == 0);
    }
}

TEST_CASE("base metrics corpus: ftc_09's two exports sweep alike", "[analysis][base][corpus]") {
    // Its four 45-degree countersinks put two edges each at 135 degrees, between the
    // Cartesian types 1 and 0: rd's analytic cones read one edge on each side, ap242-e1's
    // B-spline cones both on the far side. Sweep detection takes either reading there.
    const auto dir = step_test::corpus_dir();
    if (!dir) {
        WARN("../shared/corpus/step is absent: ftc_09 sweep test skipped");
        return;
    }
    std::vector<std::pair<std::size_t, std::size_t>> caps;
    for (const std::string name : {"nist_ftc_09_asme1_rd.stp", "nist_ftc_09_asme1_ap242-e1.stp"}) {
        const step::ImportResult imp = step::import_file(*dir / name);
        REQUIRE(definitions(imp).size() == 1);
        const ViewedModel vm(imp.model, TopologyView::maximal, imp.tolerance);
        const BaseMetricsResult r = compute_base_metrics(vm, definitions(imp)[0], imp.tolerance);
        INFO(name << ": " << r.sweep.reason);
        CHECK(r.sweep.sweepable);
        caps.emplace_back(r.sweep.source_faces.size(), r.sweep.target_faces.size());
    }
    CHECK(caps[0] == caps[1]);
}
