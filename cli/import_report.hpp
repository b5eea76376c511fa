#pragma once

#include <iosfwd>
#include <string>

#include "brepscope/kernel/topology/model.hpp"
#include "json.hpp"

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// Exit codes of every command that reads files, by precedence (the worst file decides):
/// 2 bad arguments; 1 some file could not be read or has no B-Rep; kExitReadWithErrors
/// some file was read with errors (an entity the reader or the importer could not use, so
/// what it held is missing from the answers); kExitIncomplete some answer is incomplete (a
/// face that could not be measured); 0 otherwise.
inline constexpr int kExitUnreadable = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitIncomplete = 3;
inline constexpr int kExitReadWithErrors = 4;

/// 1 when `r` holds no B-Rep, kExitReadWithErrors when it has error diagnostics, else 0.
int import_exit_code(const step::ImportResult& r);
/// The code of the two that the precedence above puts first.
int worse_exit_code(int a, int b);

/// The import's diagnostics added to a JSON object as its next members: `"diagnostics":
/// [{kind, severity, line, column, step_id, message, root_cause}...],
/// "suppressed_diagnostics": N, "errors": E`.
void add_import_diagnostics(Json& object, const step::ImportResult& r);
/// One indented `file:line:column: severity: #id: kind: message` line per diagnostic, and
/// how many more were not kept.
void import_diagnostics_text(const step::ImportResult& r, std::ostream& out);

/// Why the solid's shells bound no region, so that it has no volume (topology::
/// enclosure_defect), naming the shell and the first unbalanced edge by their STEP #ids;
/// empty when they do bound one.
std::string enclosure_problem(const topology::Model& model, topology::SolidId solid);

/// Whether any shell of the solid has a face (a solid without one has no answers at all).
bool has_faces(const topology::Model& model, topology::SolidId solid);

}  // namespace brepscope::cli
