#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope sector FILE -o SECTOR.step [--pattern K] [--solid I] [--axis ...|auto]
/// [--json]`: one sector of a cyclic solid cut out as a solid of its own and written as
/// STEP (docs/sector.md), with what it stands for. Exit codes as for info, and 3 when no
/// sector could be cut, the sector does not stand for the whole part (the part does not
/// repeat every sector) or the validator finds anything in it.
int run_sector(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
