#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/analysis/topology_view.hpp"

namespace brepscope::analysis {
struct ModelSymmetry;
}

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// Options shared by `complexity` and `analyze`.
struct ComplexityCliOptions {
    /// Model units; nullopt: the command's default (complexity requires it).
    std::optional<double> element_size;
    analysis::TopologyView view = analysis::TopologyView::maximal;
    bool json = false;
    bool all = false;     ///< every item, not the first few
    bool timing = false;  ///< add analysis seconds (makes output vary between runs)
    /// Threads measuring the faces (0, the default: one per core); the output does not
    /// depend on it.
    unsigned threads = 0;
    /// Each B-Rep once, at its first placement (step::PlacementListing::first).
    bool definitions = false;
    /// analyze: the symmetry axis as --axis gives it (empty: proposed).
    std::string_view axis;
    std::vector<std::string_view> files;
};

/// Parses `FILE... [--element-size S] [--view maximal|file] [--json] [--all] [--timing]
/// [--threads N] [--definitions]`;
/// on a usage error writes the message to `err` and returns nullopt.
std::optional<ComplexityCliOptions> parse_complexity_args(std::span<const std::string_view> args,
                                                          std::string_view command,
                                                          std::ostream& err);

/// When `analyze` is given no element size: this fraction of the bounding-box diagonal of
/// the file's model (about 50 elements along the part's longest extent), so the default
/// scales with the part.
inline constexpr double kDefaultElementSizeFraction = 1.0 / 50.0;

/// analyze's element size when none is given: kDefaultElementSizeFraction of the model's
/// bounding-box diagonal (1 for a model with no extent).
double default_element_size(const topology::Model& model);

/// One imported file's `analyze --json` object (info, the complexity as `o` asks, the
/// symmetry about o.axis or a proposed one), its faces measured once in `part`, and the
/// exit code analyze gives the file (import_report.hpp). `symmetry`: the file's symmetry about
/// that axis when the caller has it (analyse_symmetry), else computed here.
struct AnalyzeJson {
    std::string json;
    int exit_code = 0;
};
AnalyzeJson analyze_json(const step::ImportResult& r, double element_size,
                         const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                         const analysis::ModelSymmetry* symmetry = nullptr);

/// The complexity of every placed solid of an imported file, as JSON (one object) or text.
/// Returns false when some solid could not be analysed (the error is in the output);
/// `complete`, when given, is set false when some item could not be measured.
/// `part`: the model's shared analysis state (its faces measured once, its views and
/// validator diagnostics), shared with the other analyses of the file. The import's
/// diagnostics are included (`with_diagnostics`, `file_line`) unless the caller prints them.
bool complexity_json(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     std::string& json, bool with_diagnostics = true, bool* complete = nullptr);
/// `file_line`: start with the file name and the import's diagnostics (analyze has printed
/// them with the info).
bool complexity_text(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     std::ostream& out, bool file_line = true, bool* complete = nullptr);

/// `brepscope complexity FILE... --element-size S [--view maximal|file] [--json] [--all]`.
/// Exit codes as import_report.hpp says (1 also when a solid could not be analysed).
int run_complexity(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// Reads each file and prints its complexity (after its info when `with_info`).
int run_complexity_files(const ComplexityCliOptions& o, bool with_info, std::ostream& out,
                         std::ostream& err);

}  // namespace brepscope::cli
