// The exchange structure's sections (ISO 10303-21 5): the opening and closing keywords,
// the HEADER section's entities, the DATA sections' entity instances (simple and complex),
// and the sections brepscope does not read. The entry point of parsing.

#include <algorithm>
#include <new>
#include <string>
#include <string_view>

#include "../parser.hpp"
#include "tape_builder.hpp"

namespace brepscope::step::detail {

namespace {

class Parser final : public TapeBuilder {
  public:
    Parser(std::string_view input, const ReadOptions& options, TableStorage& storage,
           ParseSummary& summary, DiagnosticSink& sink)
        : TapeBuilder(input, options, storage, sink), summary_(summary) {}

    void run() {
        st_.tape.assign(1, 0);   // tape[0]: the empty list block shared by every `()`
        st_.arena.assign(1, 0);  // arena[0]: the empty string shared by every `''`
        const std::size_t n = static_cast<std::size_t>(end_ - begin_);
        // Rough sizes from real files (about one tape word per 8 bytes, one entity per 64),
        // so most files never reallocate. Untouched capacity costs address space only (big
        // blocks are mapped lazily, see PodBuffer); the caps keep even that bounded for a
        // huge hostile input, beyond them the buffers grow by mremap.
        try {
            st_.tape.reserve(std::min<std::size_t>(n / 8 + 64, std::size_t{1} << 26));
            st_.entities.reserve(std::min<std::size_t>(n / 64 + 16, std::size_t{1} << 23));
            st_.arena.reserve(std::min<std::size_t>(n / 32 + 64, std::size_t{1} << 26));
        } catch (const std::bad_alloc&) {
            // Address space is tight (strict overcommit): grow on demand instead.
        }

        skip_ws();
        if (!match_literal("ISO-10303-21")) {
            error(DiagnosticKind::not_step, p_, [&] {
                return "not a STEP file: expected 'ISO-10303-21;' at the start, found " +
                       describe(p_);
            });
            // Salvage a file that only lost its first line; give up on anything else.
            if (!looking_at_keyword("HEADER") && !looking_at_keyword("DATA"))
                return;
        } else {
            skip_ws();
            if (!expect_semicolon("after ISO-10303-21"))
                recover();
        }
        sections();
    }

  private:
    void sections() {
        bool seen_header = false;
        for (;;) {
            where_ = Where::top;
            skip_ws();
            if (at_end()) {
                eof_error("the file ends without END-ISO-10303-21; (truncated?)");
                return;
            }
            const char* tok = p_;
            std::string_view kw;
            if (!is(*p_, c_keyword_start)) {
                error(DiagnosticKind::syntax_error, p_, [&] {
                    return "expected HEADER;, DATA; or END-ISO-10303-21;, found " + describe(p_);
                });
                recover();
                continue;
            }
            if (!scan_keyword(kw)) {
                recover();
                continue;
            }
            if (kw == "HEADER") {
                if (seen_header) {
                    error(DiagnosticKind::syntax_error, tok,
                          [] { return std::string("a second HEADER section"); });
                }
                seen_header = true;
                summary_.header_section = true;
                skip_ws();
                if (!expect_semicolon("after HEADER")) {
                    recover();
                    continue;
                }
                header_section();
            } else if (kw == "DATA") {
                if (!seen_header) {
                    error(DiagnosticKind::header_error, tok, [] {
                        return std::string("no HEADER section before the first DATA section");
                    });
                    seen_header = true;
                }
                data_section();
            } else if (kw == "ANCHOR" || kw == "REFERENCE" || kw == "SIGNATURE") {
                report(DiagnosticKind::unsupported_section, Severity::warning, tok, [&] {
                    return "the " + std::string(kw) + " section is not supported; skipped";
                });
                skip_section();
            } else if (kw == "END" && match_literal("-ISO-10303-21")) {
                skip_ws();
                if (!expect_semicolon("after END-ISO-10303-21"))
                    return;
                skip_ws();
                if (!at_end()) {
                    report(DiagnosticKind::trailing_data, Severity::warning, p_,
                           [] { return std::string("data after END-ISO-10303-21; is ignored"); });
                }
                return;
            } else {
                error(DiagnosticKind::syntax_error, tok, [&] {
                    return "expected HEADER;, DATA; or END-ISO-10303-21;, found " + describe(tok);
                });
                recover();
            }
        }
    }

    void skip_section() {
        for (;;) {
            skip_ws();
            if (at_end()) {
                eof_explained_ = true;  // reported as unsupported already; say it once
                return;
            }
            if (looking_at_keyword("ENDSEC")) {
                p_ += 6;
                skip_ws();
                if (!expect_semicolon("after ENDSEC"))
                    recover();
                return;
            }
            recover();
        }
    }

    void header_section() {
        for (;;) {
            where_ = Where::top;
            skip_ws();
            if (at_end()) {
                eof_error("the HEADER section is not closed by ENDSEC; (truncated?)");
                return;
            }
            const char* tok = p_;
            if (!is(*p_, c_keyword_start)) {
                error(DiagnosticKind::syntax_error, p_,
                      [&] { return "expected a header entity or ENDSEC;, found " + describe(p_); });
                recover();
                continue;
            }
            std::string_view kw;
            if (!scan_keyword(kw)) {
                recover();
                continue;
            }
            if (kw == "ENDSEC") {
                skip_ws();
                if (!expect_semicolon("after ENDSEC"))
                    recover();
                return;
            }
            if (kw == "DATA" || kw == "END") {
                error(DiagnosticKind::syntax_error, tok,
                      [] { return std::string("the HEADER section is not closed by ENDSEC;"); });
                p_ = tok;
                return;
            }
            const Symbol type = st_.symbols.intern(kw);
            where_ = Where::header;
            header_type_ = type;
            const Marks m = marks();
            skip_ws();
            std::uint64_t w = 0;
            bool ok;
            if (at_end()) {
                ok = eof_error();
            } else if (*p_ != '(') {
                error(DiagnosticKind::syntax_error, p_, [&] {
                    return "expected '(' after " + context() + ", found " + describe(p_);
                });
                ok = false;
            } else {
                ok = parse_list(w);
                if (ok) {
                    skip_ws();
                    ok = expect_semicolon(("after " + context()).c_str());
                }
            }
            if (ok) {
                summary_.header.push_back({type, w, offset(tok)});
            } else {
                rollback(m);
                if (!at_end())
                    recover();
            }
        }
    }

    void data_section() {
        skip_ws();
        if (!at_end() && *p_ == '(') {
            // Edition 3: DATA('section name', ('SCHEMA')); read for syntax, not kept.
            where_ = Where::data_parameters;
            const Marks m = marks();
            std::uint64_t w;
            const bool ok = parse_list(w);
            rollback(m);
            if (!ok) {
                if (!at_end())
                    recover();
                where_ = Where::top;
            } else {
                skip_ws();
                if (!expect_semicolon("after DATA(...)"))
                    recover();
            }
        } else if (!expect_semicolon("after DATA")) {
            recover();
        }
        for (;;) {
            where_ = Where::top;
            skip_ws();
            if (at_end()) {
                eof_error("the DATA section is not closed by ENDSEC; (truncated?)");
                return;
            }
            if (*p_ == '#') {
                entity();
                continue;
            }
            const char* tok = p_;
            if (is(*p_, c_keyword_start)) {
                std::string_view kw;
                if (scan_keyword(kw)) {
                    if (kw == "ENDSEC") {
                        skip_ws();
                        if (!expect_semicolon("after ENDSEC"))
                            recover();
                        return;
                    }
                    if (kw == "DATA" || kw == "END") {
                        error(DiagnosticKind::syntax_error, tok, [] {
                            return std::string("the DATA section is not closed by ENDSEC;");
                        });
                        p_ = tok;
                        return;
                    }
                    p_ = tok;
                }
            }
            error(DiagnosticKind::syntax_error, tok, [&] {
                return "expected an entity instance '#id=...' or ENDSEC;, found " + describe(tok);
            });
            recover();
        }
    }

    void entity() {
        const char* start = p_++;
        where_ = Where::top;  // no id yet to name in diagnostics
        entity_has_type_ = false;
        entity_id_ = 0;
        EntityId id = 0;
        if (!read_id(id, start, true)) {
            if (!at_end())
                recover();
            return;
        }
        where_ = Where::entity;
        entity_id_ = id;
        const Marks m = marks();
        EntitySlot slot;
        slot.id = id;
        slot.source_offset = offset(start);
        slot.tape_begin = m.tape;
        if (!entity_body(slot)) {
            rollback(m);
            slot.flags = entity_malformed;
            slot.block = box(Tag::list, 0);
            slot.partials = entity_has_type_ ? 1 : 0;
            slot.type = entity_type_;
            st_.entities.push_back(slot);
            if (!at_end())
                recover(true);
            return;
        }
        st_.entities.push_back(slot);
    }

    bool entity_body(EntitySlot& slot) {
        skip_ws();
        if (at_end())
            return eof_error();
        if (*p_ != '=') {
            error(DiagnosticKind::syntax_error, p_, [&] {
                return "expected '=' after #" + std::to_string(entity_id_) + ", found " +
                       describe(p_);
            });
            return false;
        }
        ++p_;
        skip_ws();
        if (at_end())
            return eof_error();
        if (is(*p_, c_keyword_start)) {
            Symbol type;
            if (!keyword_symbol(type))
                return false;
            entity_type_ = type;
            entity_has_type_ = true;
            skip_ws();
            if (at_end())
                return eof_error();
            if (*p_ != '(') {
                error(DiagnosticKind::syntax_error, p_, [&] {
                    return "expected '(' after " + context() + ", found " + describe(p_);
                });
                return false;
            }
            if (!parse_list(slot.block))
                return false;
            slot.type = type;
            slot.partials = 1;
        } else if (*p_ == '(') {
            ++p_;
            complex_.clear();
            for (;;) {
                skip_ws();
                if (at_end())
                    return eof_error();
                if (*p_ == ')') {
                    ++p_;
                    break;
                }
                if (!is(*p_, c_keyword_start)) {
                    error(DiagnosticKind::syntax_error, p_, [&] {
                        return "expected a partial entity type or ')' in the complex instance " +
                               context() + ", found " + describe(p_);
                    });
                    return false;
                }
                Symbol type;
                if (!keyword_symbol(type))
                    return false;
                if (!entity_has_type_) {
                    entity_type_ = type;
                    entity_has_type_ = true;
                }
                skip_ws();
                if (at_end())
                    return eof_error();
                if (*p_ != '(') {
                    error(DiagnosticKind::syntax_error, p_, [&] {
                        return "expected '(' after the partial type '" +
                               std::string(st_.symbols.name(type)) + "' of " + context() +
                               ", found " + describe(p_);
                    });
                    return false;
                }
                std::uint64_t w;
                if (!parse_list(w))
                    return false;
                complex_.push_back(type.index);
                complex_.push_back(w);
            }
            if (complex_.empty()) {
                error(DiagnosticKind::syntax_error, p_ - 1, [&] {
                    return "the complex instance " + context() + " has no partial instances";
                });
                return false;
            }
            auto& tape = st_.tape;
            slot.block = tape.size();
            tape.push_back(complex_.size() / 2);
            tape.append(complex_.data(), complex_.size());
            slot.type = entity_type_;
            slot.partials = static_cast<std::uint32_t>(complex_.size() / 2);
            slot.flags = entity_complex;
        } else {
            error(DiagnosticKind::syntax_error, p_, [&] {
                return "expected an entity type name or '(' after #" + std::to_string(entity_id_) +
                       "=, found " + describe(p_);
            });
            return false;
        }
        skip_ws();
        if (at_end())
            return eof_error();
        if (*p_ != ';') {
            error(DiagnosticKind::syntax_error, p_, [&] {
                return "expected ';' after the parameters of " + context() + ", found " +
                       describe(p_);
            });
            return false;
        }
        ++p_;
        return true;
    }

    ParseSummary& summary_;
    PodBuffer<std::uint64_t> complex_;
};

}  // namespace

void parse_exchange_structure(std::string_view input, const ReadOptions& options,
                              TableStorage& storage, ParseSummary& summary, DiagnosticSink& sink) {
    Parser(input, options, storage, summary, sink).run();
}

}  // namespace brepscope::step::detail
