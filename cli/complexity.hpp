#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/analysis/topology_view.hpp"
#include "json.hpp"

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

/// The complexity of every placed solid of an imported file, as JSON (one object) or text.
/// `ok`, when given, is set false when some solid could not be analysed (the error is in the
/// output); `complete`, when given, is set false when some item could not be measured.
/// `part`: the model's shared analysis state (its faces measured once, its views and
/// validator diagnostics), shared with the other analyses of the file. The import's
/// diagnostics are included (`with_diagnostics`, `file_line`) unless the caller prints them.
Json complexity_json(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     bool with_diagnostics = true, bool* ok = nullptr, bool* complete = nullptr);
/// The same as the text `complexity --json` prints; returns `ok`.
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

/// Reads `file` as `o` asks (each definition once with --definitions); when it holds no
/// B-Rep, says so on `err` for `command`.
step::ImportResult import_for_analysis(std::string_view file, const ComplexityCliOptions& o,
                                       std::string_view command, std::ostream& err);

}  // namespace brepscope::cli
