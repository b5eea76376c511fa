#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope info FILE... [--json] [--mm]`. Returns 0 when every file was read as a
/// B-Rep, 1 when some file could not be, 2 on usage errors.
int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
