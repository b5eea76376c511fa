#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope query FILE [--classify X,Y,Z]... [--distance X,Y,Z]... [--ray OX,OY,OZ,DX,DY,DZ]...
/// [--points FILE --as classify|distance|ray] [--all] [--threads N] [--json]`: point
/// containment, closest boundary point and ray hits on the file's placed solids, in the
/// file's length unit (topology::QueryIndex). Exit code 3 when a containment is unknown.
int run_query(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
