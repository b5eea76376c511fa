#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// `brepscope symmetry FILE... [--axis ox,oy,oz,dx,dy,dz|auto] [--json]`: face classes,
/// cyclic groups, patterns, interactions and area fractions of every solid, about the
/// given axis (default z through the origin) or a proposed one. Exit codes as for info.
int run_symmetry(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// The `symmetry --json` object of one imported file, about `axis_arg` (as --axis takes
/// it; empty for the default), for commands that include it (analyze).
std::string symmetry_json(const step::ImportResult& r, std::string_view axis_arg);

}  // namespace brepscope::cli
