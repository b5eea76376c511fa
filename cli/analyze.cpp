#include "analyze.hpp"

#include <ostream>
#include <string>

#include "brepscope/analysis/measures/tessellation.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "symmetry.hpp"

namespace brepscope::cli {

double default_element_size(const topology::Model& model) {
    const double diagonal = analysis::measures::model_size(model);
    return diagonal > 0.0 ? kDefaultElementSizeFraction * diagonal : 1.0;
}

std::optional<Axis> analyze_axis(const ComplexityCliOptions& o) {
    std::optional<Axis> axis;
    if (!o.axis.empty())
        parse_axis_arg(o.axis, axis);
    return axis;
}

AnalyzeJson analyze_json(const step::ImportResult& r, double element_size,
                         const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                         const analysis::ModelSymmetry* symmetry) {
    const ImportMeasures measures = measure_import(r, part.measures());
    bool ok = true, complete = true;
    Json j;
    j["info"] = file_json(r, measures);
    j["complexity"] = complexity_json(r, element_size, o, part, false, &ok, &complete);
    j["symmetry"] =
        symmetry ? symmetry_json(r, *symmetry) : symmetry_json(r, analyze_axis(o), &part);
    AnalyzeJson a;
    a.json = json_text(j, kSymmetryJson);
    a.exit_code = import_exit_code(r);
    if (!ok)
        a.exit_code = worse_exit_code(a.exit_code, kExitUnreadable);
    else if (!complete || !measures_complete(measures))
        a.exit_code = worse_exit_code(a.exit_code, kExitIncomplete);
    return a;
}

int run_analyze_files(const ComplexityCliOptions& o, std::ostream& out, std::ostream& err) {
    int rc = 0;
    for (const std::string_view f : o.files) {
        const step::ImportResult r = import_for_analysis(f, o, "analyze", err);
        rc = worse_exit_code(rc, import_exit_code(r));
        const double size = o.element_size ? *o.element_size : default_element_size(r.model);
        // One analysis state for the file: every face measured once, for the info's solid
        // measures and boxes, the validator, the complexity's small faces and sweep, and the
        // symmetry's face areas; one maximal view and one reading of its face sides for the
        // complexity and the symmetry.
        const analysis::PartAnalysis part(r.model, r.tolerance);
        part.measures().measure_all(o.threads);
        if (o.json) {
            const AnalyzeJson a = analyze_json(r, size, o, part);
            out << a.json << "\n";
            rc = worse_exit_code(rc, a.exit_code);
            continue;
        }
        const ImportMeasures measures = measure_import(r, part.measures());
        file_text(r, measures, out);
        bool complete = true;
        const bool ok = complexity_text(r, size, o, part, out, false, &complete);
        symmetry_text(r, analyze_axis(o), out, &part);
        if (!ok)
            rc = worse_exit_code(rc, kExitUnreadable);
        else if (!complete || !measures_complete(measures))
            rc = worse_exit_code(rc, kExitIncomplete);
    }
    return rc;
}

int run_analyze(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    const auto o = parse_complexity_args(args, "analyze", err);
    return o ? run_analyze_files(*o, out, err) : kExitUsage;
}

}  // namespace brepscope::cli
