#pragma once

// Stage one of parsing: the lexer. A cursor over the input's bytes that skips blanks and
// comments, reads keywords and entity ids, and after an error skips to where parsing can
// go on. It also keeps what is being read (section, entity), so that every diagnostic,
// wherever raised, names it.

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "../parser.hpp"
#include "brepscope/step/detail/table_storage.hpp"
#include "char_classes.hpp"

namespace brepscope::step::detail {

class Lexer {
  public:
    Lexer(std::string_view input, const ReadOptions& options, TableStorage& storage,
          DiagnosticSink& sink)
        : begin_(input.data()),
          p_(input.data()),
          end_(input.data() + input.size()),
          opt_(options),
          st_(storage),
          sink_(sink) {}
    virtual ~Lexer() = default;

  protected:
    enum class Where : std::uint8_t { top, header, data_parameters, entity };

    // ---------------------------------------------------------------- diagnostics

    std::uint64_t offset(const char* p) const { return static_cast<std::uint64_t>(p - begin_); }

    std::optional<EntityId> current_entity() const {
        if (where_ == Where::entity)
            return entity_id_;
        return std::nullopt;
    }

    template <class MakeMessage>
    void report(DiagnosticKind kind, Severity severity, const char* at, MakeMessage&& make) {
        if (!sink_.accepting()) {
            sink_.count_suppressed(severity);
            return;
        }
        sink_.add(kind, severity, offset(at), current_entity(), make());
    }
    template <class MakeMessage>
    void error(DiagnosticKind kind, const char* at, MakeMessage&& make) {
        report(kind, Severity::error, at, make);
    }

    // What the parser was reading, for messages: "#12 CARTESIAN_POINT", "FILE_NAME", ...
    std::string context() const;

    // The token at p, quoted, for "found ..." parts of messages.
    std::string describe(const char* p) const;

    // The value being read (after == false) or just read (after == true), for messages;
    // the lexer knows only the entity, the tape builder names the parameter. Virtual: it is
    // asked on error paths only.
    virtual std::string position(bool after) const;

    bool eof_error(const char* what = nullptr);

    // ---------------------------------------------------------------- lexing

    bool at_end() const { return p_ == end_; }

    void skip_ws() {
        while (p_ < end_) {
            const char c = *p_;
            if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
                ++p_;
            } else if (c == '/' && p_ + 1 < end_ && p_[1] == '*') {
                skip_comment();
            } else {
                return;
            }
        }
    }

    void skip_comment();

    bool match_literal(std::string_view s) {
        if (static_cast<std::size_t>(end_ - p_) < s.size() ||
            std::memcmp(p_, s.data(), s.size()) != 0)
            return false;
        p_ += s.size();
        return true;
    }

    bool looking_at_keyword(std::string_view s) const {
        if (static_cast<std::size_t>(end_ - p_) < s.size() ||
            std::memcmp(p_, s.data(), s.size()) != 0)
            return false;
        return p_ + s.size() == end_ || !is(p_[s.size()], c_keyword);
    }

    bool expect_semicolon(const char* after);

    // Skips to just past the next ';' outside strings and comments: the recovery point. Also
    // stops before a line that starts with `#<digit>`, so an entity that lost its ';' does
    // not swallow the next one.
    void recover(bool entity_failed = false);

    // Whether `q` is a `#<digit>` with only blanks before it on its line.
    bool starts_entity_line(const char* q) const;

    // Scans a keyword at p_ (which is a keyword start). The name is upper-cased (EXPRESS is
    // case-insensitive) into `name`, which may point into upper_.
    bool scan_keyword(std::string_view& name);

    bool keyword_symbol(Symbol& out) {
        std::string_view name;
        if (!scan_keyword(name))
            return false;
        out = st_.symbols.intern(name);
        return true;
    }

    // `#` has been consumed; reads the digits of an id: an entity's name (`#12=`) when
    // `name`, else a reference in a parameter.
    bool read_id(EntityId& id, const char* hash, bool name);

    const char* const begin_;
    const char* p_;
    const char* const end_;
    const ReadOptions& opt_;
    TableStorage& st_;
    DiagnosticSink& sink_;

    // What is being read, set by the sections as they go.
    Where where_ = Where::top;
    EntityId entity_id_ = 0;
    Symbol entity_type_{};
    bool entity_has_type_ = false;
    Symbol header_type_{};
    bool eof_explained_ = false;  // an unterminated string/comment already explains the EOF

    std::string upper_;  // an upper-cased keyword or enumeration
};

}  // namespace brepscope::step::detail
