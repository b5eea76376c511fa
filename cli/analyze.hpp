#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/kernel/frame.hpp"
#include "complexity.hpp"

namespace brepscope::analysis {
struct ModelSymmetry;
}

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// `brepscope analyze FILE... [--element-size S] [--view maximal|file] [--json] [--all]
/// [--timing] [--threads N] [--definitions] [--axis A]`: each file's info, then its meshing
/// complexity (element size by default kDefaultElementSizeFraction of the part's diagonal)
/// and its symmetry (about --axis, else a proposed axis). Exit codes as for info.
int run_analyze(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// `analyze` on the files of options parsed by parse_complexity_args (batch's workers run
/// it on one file).
int run_analyze_files(const ComplexityCliOptions& o, std::ostream& out, std::ostream& err);

/// When `analyze` is given no element size: this fraction of the bounding-box diagonal of
/// the file's model (about 50 elements along the part's longest extent), so the default
/// scales with the part.
inline constexpr double kDefaultElementSizeFraction = 1.0 / 50.0;

/// analyze's element size when none is given: kDefaultElementSizeFraction of the model's
/// bounding-box diagonal (1 for a model with no extent).
double default_element_size(const topology::Model& model);

/// analyze's symmetry axis: as --axis gives it (validated by the parser), else proposed.
std::optional<Axis> analyze_axis(const ComplexityCliOptions& o);

/// One imported file's `analyze --json` object (info, the complexity as `o` asks, the
/// symmetry about o.axis or a proposed one), its faces measured once in `part`, and the
/// exit code analyze gives the file (import_report.hpp). `symmetry`: the file's symmetry about
/// that axis when the caller has it (analyse_symmetry), else computed here. Written with
/// kSymmetryJson (json.hpp).
struct AnalyzeJson {
    std::string json;
    int exit_code = 0;
};
AnalyzeJson analyze_json(const step::ImportResult& r, double element_size,
                         const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                         const analysis::ModelSymmetry* symmetry = nullptr);

}  // namespace brepscope::cli
