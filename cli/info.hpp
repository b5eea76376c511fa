#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// `brepscope info FILE... [--json] [--mm]`. Returns 0 when every file was read as a
/// B-Rep, 1 when some file could not be, 2 on usage errors.
int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// One file's info as `info --json` prints it (one JSON object) and as text.
std::string file_json(const step::ImportResult& r);
void file_text(const step::ImportResult& r, std::ostream& out);

/// JSON scalars as every command writes them: shortest round-trip numbers (null when not
/// finite) and escaped strings.
std::string json_number(double v);
std::string json_string(std::string_view s);

}  // namespace brepscope::cli
