#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "brepscope/step/import.hpp"

namespace brepscope::step {

// A STEP import saved as a brepscope native file (docs/native-format.md): the kernel model's
// sections (brepscope/kernel/native/model_codec.hpp) and what the import found besides —
// header, schema, units and tolerance, the placed solids and shells, the counts of what was
// skipped or is not B-Rep, every diagnostic with its file, line, column and #id, and the
// line of every entity read — so that every command gives from the native file what it
// gives from the STEP file.

/// The import as a native file's bytes. Deterministic (timings are not stored). Throws
/// std::invalid_argument for a model with a non-finite coordinate.
std::string write_native(const ImportResult& result);
/// write_native() to a file; throws std::runtime_error when it cannot be written.
void write_native(const ImportResult& result, const std::filesystem::path& path);

/// The import a native file holds, labelled `file_name`. Never throws for bad bytes: a file
/// that cannot be read (bad magic, newer major version, truncated, a checksum, an id out of
/// range, inconsistent topology) gives an ImportResult without a B-Rep and one
/// native_format error naming the section and byte offset. Options:
/// `entity_lines` keeps the stored lines (else they are dropped, as a STEP import drops
/// them); a `target_length_unit_m` other than the file's is refused with an error (a native
/// file holds the model in the unit it was converted in); `attach_pcurves` with a file
/// converted without p-curves adds a warning saying so.
ImportResult read_native(std::string_view bytes, std::string_view file_name,
                         const ImportOptions& options = {});

}  // namespace brepscope::step
