#include "fuzz_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/step/import.hpp"

namespace brepscope::fuzz {

namespace {

double size_of(const step::ImportResult& r) {
    const double s = analysis::measures::model_size(r.model);
    return std::isfinite(s) ? s : 1.0;
}

[[noreturn]] void finding(const char* what, double value) {
    std::fprintf(stderr, "pipeline finding: %s (%g)\n", what, value);
    std::abort();
}

}  // namespace

std::vector<EntityGraph> load_bases(const std::filesystem::path& dir) {
    // Small parts, one of each surface kind and convention, so that a run spends its time
    // past the parser rather than reading big files.
    static constexpr const char* kNames[] = {"cube.step",
                                             "cylinder.step",
                                             "sphere.step",
                                             "torus.step",
                                             "cone.step",
                                             "tetrahedron.step",
                                             "l_bracket.step",
                                             "holed_plate_6.step",
                                             "cylinder_nurbs_halves.step",
                                             "sphere_vertex_loop.step",
                                             "torus_occt_loop.step",
                                             "cone_apex_vertex_loop.step",
                                             "wedge_15deg.step",
                                             "flange_3.step"};
    std::vector<EntityGraph> out;
    for (const char* name : kNames) {
        std::ifstream in(dir / name, std::ios::binary);
        if (!in)
            continue;
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        out.push_back(parse_graph(text));
    }
    return out;
}

void run_pipeline(std::string_view text, PipelineCounts& counts) {
    ++counts.runs;
    // The import's contract: never an exception, whatever the data.
    const step::ImportResult r = step::import_part21(text, "fuzz.step");
    if (!r.has_brep())
        return;
    ++counts.with_brep;
    try {
        const analysis::PartAnalysis part(r.model, r.tolerance);
        (void)part.diagnostics();
        for (const step::ImportedSolid& s : r.solids) {
            const analysis::measures::MassTable t = part.measures().solid_table(s.solid);
            if (t.total.failed_faces.empty()) {
                // A measure given as complete must be a number.
                // (A round-off below zero is allowed: an empty sheet sums to -1e-15.)
                const double round_off = 1e-12 * std::max(1.0, size_of(r) * size_of(r));
                if (!std::isfinite(t.total.area) || t.total.area < -round_off)
                    finding("complete area not a finite non-negative number", t.total.area);
                if (!std::isfinite(t.total.volume))
                    finding("complete volume not finite", t.total.volume);
            }
        }
        const double size = part.measures().model_size();
        analysis::ComplexityOptions co;
        co.element_size = size > 0.0 && std::isfinite(size) ? size / 50.0 : 1.0;
        co.tolerance = r.tolerance;
        co.part = &part;
        const analysis::ComplexityAnalysis ca(r.model, co);
        for (const step::ImportedSolid& s : r.solids) {
            const analysis::SolidComplexity c = ca.analyze(s.solid);
            if (c.negative.unmeasured.empty() && !std::isfinite(c.complexity.c))
                finding("complete complexity not finite", c.complexity.c);
        }
        std::vector<analysis::PlacedSolid> placed;
        for (const step::ImportedSolid& s : r.solids)
            placed.push_back({s.solid, s.placement});
        analysis::SymmetryOptions so;
        so.part = &part;
        (void)analysis::analyze_symmetry(r.model, placed, so, r.tolerance);
    } catch (const std::exception&) {
        // An analysis may refuse a model it cannot work on, with a message the CLI prints.
        ++counts.analysis_errors;
    }
}

}  // namespace brepscope::fuzz
