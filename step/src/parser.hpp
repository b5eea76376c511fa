#pragma once

// The one-pass Part 21 parser: bytes in, tape + entity slots + raw diagnostics out. One pass,
// in layers (parse/): the lexer (stage one: blanks, comments, keywords, ids, recovery), the
// simple values (numbers, strings, binaries, enumerations), the tape builder (stage two:
// parameter lists onto the tape) and the sections (HEADER, DATA, entity instances), where
// parse_exchange_structure is.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/step/detail/table_storage.hpp"
#include "brepscope/step/reader.hpp"

namespace brepscope::step::detail {

/// A diagnostic located by byte offset; lines and columns are computed once, after parsing.
struct RawDiagnostic {
    DiagnosticKind kind;
    Severity severity;
    std::uint64_t offset;
    std::optional<EntityId> entity;
    std::string message;
};

/// Keeps the first `max` diagnostics and counts the rest, so garbage input costs bounded memory.
class DiagnosticSink {
  public:
    explicit DiagnosticSink(std::size_t max) : max_(max) {}
    /// False once full: callers skip building messages nobody will read.
    bool accepting() const { return list_.size() < max_; }
    void add(DiagnosticKind kind, Severity severity, std::uint64_t offset,
             std::optional<EntityId> entity, std::string message) {
        if (severity == Severity::error)
            ++errors_;
        if (!accepting()) {
            ++suppressed_;
            return;
        }
        list_.push_back({kind, severity, offset, entity, std::move(message)});
    }
    void count_suppressed(Severity severity) {
        if (severity == Severity::error)
            ++errors_;
        ++suppressed_;
    }
    std::vector<RawDiagnostic>& list() { return list_; }
    std::size_t suppressed() const { return suppressed_; }
    std::size_t errors() const { return errors_; }

  private:
    std::size_t max_;
    std::vector<RawDiagnostic> list_;
    std::size_t suppressed_ = 0;
    std::size_t errors_ = 0;
};

/// A HEADER section instance, e.g. FILE_NAME(...), whose parameters are on the tape.
struct HeaderInstance {
    Symbol type;
    std::uint64_t list_word;
    std::uint64_t offset;
};

/// What the parse found besides the table.
struct ParseSummary {
    std::vector<HeaderInstance> header;
    bool header_section = false;  // a HEADER section was seen
};

/// Parses `input` into `storage` (tape, arena, symbols, entity slots in file order).
/// Does not build the id index nor resolve references (see reader.cpp).
void parse_exchange_structure(std::string_view input, const ReadOptions& options,
                              TableStorage& storage, ParseSummary& summary, DiagnosticSink& sink);

}  // namespace brepscope::step::detail
