// Reads a STEP file and prints what `brepscope analyze` finds: each solid's meshing
// complexity C (docs/complexity.md) and its cyclic groups about the axis its faces propose
// (docs/symmetry.md).
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/step/import.hpp"

using namespace brepscope;

int main(int argc, char** argv) {
    if (argc != 2)
        return std::fprintf(stderr, "usage: analyze_part FILE.step\n"), 2;
    const step::ImportResult r = step::import_file(argv[1]);
    // What both analyses share: each face measured once, one maximal view.
    const analysis::PartAnalysis part(r.model, r.tolerance);
    // analyze's default element size: 1/50 of the diagonal (docs/complexity.md, item 7).
    const double element_size = analysis::measures::model_size(r.model) / 50.0;
    const analysis::ComplexityAnalysis complexity(
        r.model, {.element_size = element_size, .tolerance = r.tolerance, .part = &part});
    std::vector<analysis::PlacedSolid> placed;
    for (const step::ImportedSolid& s : r.solids) {
        const analysis::SolidComplexity c = complexity.analyze(s.solid);
        std::printf("solid %zu: C %.6g (%s)\n", placed.size(), c.complexity.c,
                    std::string(analysis::verdict(c)).c_str());
        placed.push_back({s.solid, s.placement});
    }
    const analysis::SymmetryOptions so{.axis = std::nullopt, .face_areas = {}, .part = &part};
    const auto sym = analysis::analyze_symmetry(r.model, placed, so, r.tolerance);
    for (std::size_t i = 0; i < sym.solids.size(); ++i)
        for (const analysis::CyclicGroup& g : sym.solids[i].groups)
            std::printf("solid %zu: cyclic group of %zu faces, step %.6g deg%s\n", i, g.n,
                        g.step * 180.0 / std::numbers::pi, g.full_circle ? ", full circle" : "");
}
