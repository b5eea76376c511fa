// Every solid of the shared corpus through the complexity report at element size 2 (model
// units); deterministic output. Skips when ../shared/corpus is absent.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/step/import.hpp"
#include "complexity.hpp"
#include "support/corpus.hpp"

using namespace brepscope;

namespace {

std::vector<std::filesystem::path> corpus_files() {
    return test_support::corpus_step_files();
}

constexpr double kCorpusElementSize = 2.0;
// The corpus is analysed in this many test cases (CTest runs them in parallel).
constexpr std::size_t kCorpusParts = 4;

void check_part(std::size_t part) {
    const auto files = corpus_files();
    if (files.empty()) {
        WARN("../shared/corpus/step is absent: corpus complexity test skipped");
        return;
    }
    for (std::size_t i = part; i < files.size(); i += kCorpusParts) {
        const std::filesystem::path& f = files[i];
        INFO(f.filename().string());
        const step::ImportResult r = step::import_file(f);
        analysis::ComplexityOptions o;
        o.element_size = kCorpusElementSize;
        o.tolerance = r.tolerance;
        if (r.solids.empty()) {
            CHECK(f.filename().string().find("-tg") != std::string::npos);  // tessellated only
            continue;
        }
        const analysis::ComplexityAnalysis ca(r.model, o);
        std::vector<topology::SolidId> done;
        for (const auto& s : r.solids) {
            if (std::find(done.begin(), done.end(), s.solid) != done.end())
                continue;
            done.push_back(s.solid);
            analysis::SolidComplexity c;
            REQUIRE_NOTHROW(c = ca.analyze(s.solid));
            CHECK(c.complexity.c >= 0.0);
            CHECK(c.complexity.c <= 1.0);
            if (c.complexity.c > 0.0)
                CHECK(c.complexity.log10_c == Approx(std::log10(c.complexity.c)));
            CHECK(c.complexity.negative_sum == c.negative.counts().sum());
            // Every item names entities of the view (bad definitions: of the file model) and,
            // the corpus being STEP files, at least one source #id.
            const topology::Model& vm = ca.view().model();
            auto check_items = [&](const std::vector<analysis::NegativeItem>& items,
                                   const topology::Model& m) {
                for (const auto& it : items) {
                    REQUIRE_FALSE(it.entities.empty());
                    for (const auto& e : it.entities)
                        CHECK(e.index < m.capacity(e.kind));
                    CHECK_FALSE(it.step_ids.empty());
                }
            };
            const auto& n = c.negative;
            for (const auto* items : {&n.small_edges, &n.small_faces, &n.close_loops, &n.bad_angles,
                                      &n.blend_groups, &n.tangential_intersections})
                check_items(*items, vm);
            check_items(n.bad_definitions, r.model);
        }
    }
}

}  // namespace

TEST_CASE("complexity corpus 1/4: every solid analysed at element size 2", "[complexity][corpus]") {
    check_part(0);
}
TEST_CASE("complexity corpus 2/4: every solid analysed at element size 2", "[complexity][corpus]") {
    check_part(1);
}
TEST_CASE("complexity corpus 3/4: every solid analysed at element size 2", "[complexity][corpus]") {
    check_part(2);
}
TEST_CASE("complexity corpus 4/4: every solid analysed at element size 2", "[complexity][corpus]") {
    check_part(3);
}

TEST_CASE("complexity corpus: the JSON report is byte-identical across two runs",
          "[complexity][corpus]") {
    const auto files = corpus_files();
    if (files.empty()) {
        WARN("../shared/corpus/step is absent: corpus determinism test skipped");
        return;
    }
    // Two exporters (one file in inches), both views; each run reads the file again.
    const std::vector<std::string> names = {"nist_ctc_03_asme1_ap242-e2.stp", "dm1-id-214.stp"};
    for (const std::string& name : names) {
        const auto it = std::find_if(files.begin(), files.end(),
                                     [&](const auto& p) { return p.filename() == name; });
        if (it == files.end())
            continue;
        for (const auto view : {analysis::TopologyView::maximal, analysis::TopologyView::file}) {
            INFO(name << " " << analysis::to_string(view));
            cli::ComplexityCliOptions o;
            o.view = view;
            std::string a, b;
            // The second run measures the faces on two threads first: the same bytes.
            const step::ImportResult ra = step::import_file(*it), rb = step::import_file(*it);
            const analysis::PartAnalysis fa(ra.model, ra.tolerance);
            const analysis::PartAnalysis fb(rb.model, rb.tolerance);
            fb.measures().measure_all(2);
            CHECK(cli::complexity_json(ra, kCorpusElementSize, o, fa, a));
            CHECK(cli::complexity_json(rb, kCorpusElementSize, o, fb, b));
            CHECK(a == b);
            CHECK(a.find("\"solids\": [{") != std::string::npos);
        }
    }
}
