#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope analyze FILE... [--element-size S] [--view maximal|file] [--json] [--all]
/// [--timing]`: each file's info, then its meshing complexity (element size by default
/// kDefaultElementSizeFraction of the part's diagonal). Exit codes as for info.
int run_analyze(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
