#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope check FILE... [--json]`: every finding about each file, one per entity: the
/// reader's and the importer's diagnostics, the validator's (structure and geometry of the
/// model read), and the faces that could not be measured; each with file, line, column when
/// known, STEP #id, kind, message and a hint where one exists, then a summary.
/// Exit code per file, the worst deciding: 1 unreadable or no B-Rep; kExitReadWithErrors
/// some finding is an error; kExitIncomplete a face could not be measured; 0 otherwise
/// (warnings alone); 2 bad arguments.
int run_check(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
