#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/step/diagnostic.hpp"

namespace brepscope::step {

/// A problem inside one string literal; `position` is a byte offset into the raw text.
struct StringIssue {
    DiagnosticKind kind;
    Severity severity;
    std::size_t position;
    std::string message;
};

/// Decodes the text between the quotes of a Part 21 string to UTF-8, appending to `out`:
/// `''` and `\\`, `\X\hh` (ISO 8859-1), `\X2\...\X0\` (UTF-16), `\X4\...\X0\` (UCS-4),
/// `\S\c` in the page chosen by `\PA\`..`\PI\` (ISO 8859-1..9). Line breaks are not part of
/// the value (long strings are wrapped). Raw UTF-8 is kept; other bytes >= 0x80 are read as
/// ISO 8859-1 with a warning. The output is always valid UTF-8.
void decode_part21_string(std::string_view raw, std::string& out,
                          std::vector<StringIssue>* issues = nullptr);

/// Encodes valid UTF-8 as a Part 21 string literal, quotes included, using only printable
/// ASCII (`\X2\` / `\X4\` for the rest), so decode(encode(s)) == s.
std::string encode_part21_string(std::string_view utf8);

}  // namespace brepscope::step
