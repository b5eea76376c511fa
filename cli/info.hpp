#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "import_report.hpp"
#include "json.hpp"
#include "solid_measures.hpp"

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// `brepscope info FILE... [--json] [--mm]`. Exit codes as import_report.hpp says: 0 when
/// every file was read as a B-Rep without errors and measured whole, 1 when some file could
/// not be read, 2 on usage errors, kExitReadWithErrors when some file was read with
/// errors, kExitIncomplete when some solid has unmeasured faces.
int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// One file's info as `info --json` prints it (one JSON object) and as text.
Json file_json(const step::ImportResult& r);
void file_text(const step::ImportResult& r, std::ostream& out);
Json file_json(const step::ImportResult& r, const ImportMeasures& m);
void file_text(const step::ImportResult& r, const ImportMeasures& m, std::ostream& out);

}  // namespace brepscope::cli
