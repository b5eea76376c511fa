#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/kernel/frame.hpp"
#include "json.hpp"

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// `brepscope symmetry FILE... [--axis ox,oy,oz,dx,dy,dz|x|y|z|auto] [--json]`: face
/// classes, cyclic groups, patterns, interactions and area fractions of every solid, about
/// the given axis or (the default) a proposed one. Exit codes as for info.
int run_symmetry(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// The symmetry of every placed solid of an import about `axis` (nullopt: proposed), the
/// faces measured in `part` when given.
analysis::ModelSymmetry analyse_symmetry(const step::ImportResult& r,
                                         const std::optional<Axis>& axis,
                                         const analysis::PartAnalysis* part = nullptr);

/// Parses an --axis value: "auto" (nullopt), "x", "y", "z" (through the origin), or six
/// numbers ox,oy,oz,dx,dy,dz with a non-zero direction; false on anything else.
bool parse_axis_arg(std::string_view s, std::optional<Axis>& axis);

/// One imported file's symmetry about `axis` (nullopt: proposed), as `symmetry --json`
/// prints it (one object) and as text, for commands that include it (analyze).
/// `part`: the model's shared analysis state (faces measured once, maximal view, face
/// sides), shared with the other analyses; null: built here. `with_diagnostics`: the
/// import's diagnostics in the object, as `symmetry --json` prints it (analyze prints them
/// with the info).
/// The JSON is written with kSymmetryJson (json.hpp).
Json symmetry_json(const step::ImportResult& r, const std::optional<Axis>& axis,
                   const analysis::PartAnalysis* part = nullptr, bool with_diagnostics = false);
/// The same from a symmetry already computed for the import (analyse_symmetry).
Json symmetry_json(const step::ImportResult& r, const analysis::ModelSymmetry& symmetry,
                   bool with_diagnostics = false);
void symmetry_text(const step::ImportResult& r, const std::optional<Axis>& axis, std::ostream& out,
                   const analysis::PartAnalysis* part = nullptr);

}  // namespace brepscope::cli
