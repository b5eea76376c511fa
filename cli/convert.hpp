#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope convert IN OUT [--pcurves]`: between STEP and brepscope's native file (by
/// OUT's extension: .bsm native, .step / .stp / .p21 STEP; IN is recognised by its first
/// bytes). A native file keeps the import exactly (docs/native-format.md); --pcurves keeps
/// the STEP file's p-curves in it (what `tessellate` uses). Exit codes as every command
/// that reads files; nothing is written when IN holds no B-Rep.
int run_convert(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
