#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace brepscope::step {

/// The number after `#` in a STEP file (`#123` has id 123).
using EntityId = std::uint64_t;

/// What went wrong; stable, so callers and tests can branch on it rather than on text.
enum class DiagnosticKind : std::uint8_t {
    io_error,                 // the file could not be opened, mapped or read
    not_step,                 // no `ISO-10303-21;` at the start
    syntax_error,             // an unexpected token: "expected X ..., found Y"
    unexpected_end,           // the input ends inside an entity, a section or the file
    unterminated_string,      // a `'` string runs to the end of the input
    unterminated_comment,     // a `/*` comment runs to the end of the input
    invalid_string_encoding,  // a bad `\X2\`, `\S\`, ... directive or a stray byte
    invalid_binary,           // a `"..."` binary that is not hexadecimal
    number_out_of_range,      // an integer beyond 64 bits or a real beyond double
    id_out_of_range,          // an entity id beyond 2^63 - 1
    nesting_too_deep,         // more nested `(` than ReadOptions::max_nesting_depth
    token_too_long,           // a keyword longer than ReadOptions::max_keyword_length
    duplicate_id,             // two entities with the same `#id`
    dangling_reference,       // `#id` used but never defined
    reference_cycle,          // an entity reaches itself through references
    header_error,             // FILE_DESCRIPTION, FILE_NAME or FILE_SCHEMA missing or malformed
    unsupported_section,      // an ANCHOR, REFERENCE or SIGNATURE section (skipped)
    trailing_data,            // bytes after `END-ISO-10303-21;`
    too_many_diagnostics,     // ReadOptions::max_diagnostics reached; later ones are counted only
};

enum class Severity : std::uint8_t { warning, error };

/// One problem found in a file, located precisely enough to open an editor on it.
struct Diagnostic {
    DiagnosticKind kind = DiagnosticKind::syntax_error;
    Severity severity = Severity::error;
    std::string message;
    std::string file;                ///< as given to the reader; may be empty for in-memory input
    std::uint64_t line = 0;          ///< 1-based; 0 when the problem has no position (I/O)
    std::uint64_t column = 0;        ///< 1-based, in bytes
    std::uint64_t offset = 0;        ///< byte offset in the input
    std::optional<EntityId> entity;  ///< the `#id` the problem belongs to, if any
};

std::string_view to_string(DiagnosticKind kind);
std::string_view to_string(Severity severity);

/// `file:line:column: error: #id: message` (the parts that are known).
std::string to_string(const Diagnostic& diagnostic);

}  // namespace brepscope::step
