#pragma once

// Part 21's simple values (ISO 10303-21 6.4): numbers, strings, binaries and enumerations,
// each read at the cursor into one tape word. Strings, binaries and enumerations are
// defined here, inline, because the tape builder's list loop calls them for most
// parameters; numbers, the longest, are in number_value.cpp.

#include <cstdint>
#include <string>
#include <vector>

#include "brepscope/step/detail/tape.hpp"
#include "brepscope/step/string_codec.hpp"
#include "lexer.hpp"

namespace brepscope::step::detail {

class ValueReader : public Lexer {
  public:
    using Lexer::Lexer;

  protected:
    std::uint64_t put_arena(const char* s, std::size_t n) {
        if (n == 0)
            return 0;
        auto& a = st_.arena;
        const std::uint64_t at = a.size();
        std::uint64_t len = n;
        do {  // LEB128
            const auto b = static_cast<unsigned char>(len & 0x7F);
            len >>= 7;
            a.push_back(len ? static_cast<unsigned char>(b | 0x80) : b);
        } while (len);
        a.append(reinterpret_cast<const unsigned char*>(s), n);
        return at;
    }

    std::uint64_t wide_word(Tag tag, std::int64_t v) {
        st_.wide.push_back(v);
        return box(tag, st_.wide.size() - 1);
    }

    bool string_value() {
        const char* open = p_++;
        const char* s = p_;
        bool plain = true;
        for (;;) {
            while (p_ < end_ && !is(*p_, c_string_special))
                ++p_;
            if (p_ == end_) {
                eof_explained_ = true;
                error(DiagnosticKind::unterminated_string, open, [&] {
                    return "string in " + position(false) + " never ends: no closing quote";
                });
                return false;
            }
            if (*p_ == '\'') {
                if (p_ + 1 < end_ && p_[1] == '\'') {
                    plain = false;
                    p_ += 2;
                    continue;
                }
                break;
            }
            plain = false;
            ++p_;
        }
        const auto n = static_cast<std::size_t>(p_ - s);
        ++p_;
        std::uint64_t at;
        if (plain) {
            at = put_arena(s, n);
        } else {
            decoded_.clear();
            issues_.clear();
            decode_part21_string(std::string_view(s, n), decoded_, &issues_);
            for (const StringIssue& i : issues_) {
                report(i.kind, i.severity, s + i.position,
                       [&] { return i.message + " (" + position(false) + ")"; });
            }
            at = put_arena(decoded_.data(), decoded_.size());
        }
        scratch_.push_back(box(Tag::string, at));
        return true;
    }

    bool binary_value() {
        const char* open = p_++;
        const char* s = p_;
        while (p_ < end_ && is(*p_, c_hex))
            ++p_;
        if (p_ == end_) {
            eof_explained_ = true;
            error(DiagnosticKind::invalid_binary, open,
                  [&] { return "binary in " + position(false) + " never ends: no closing '\"'"; });
            return false;
        }
        if (*p_ != '"') {
            error(DiagnosticKind::invalid_binary, p_, [&] {
                return "expected a hexadecimal digit (0-9, A-F) or '\"' in the binary in " +
                       position(false) + ", found " + describe(p_);
            });
            return false;
        }
        if (p_ == s || *s > '3') {
            error(DiagnosticKind::invalid_binary, open, [&] {
                return "a binary starts with its count of unused bits, 0 to 3 (" + position(false) +
                       ")";
            });
            return false;
        }
        const std::uint64_t at = put_arena(s, static_cast<std::size_t>(p_ - s));
        ++p_;
        scratch_.push_back(box(Tag::binary, at));
        return true;
    }

    bool enumeration_value() {
        const char* open = p_++;
        const char* s = p_;
        bool lower = false;
        while (p_ < end_ && is(*p_, c_keyword)) {
            lower |= *p_ >= 'a';
            ++p_;
        }
        if (p_ == end_)
            return eof_error();
        const auto n = static_cast<std::size_t>(p_ - s);
        if (*p_ != '.' || n == 0 || is(*s, c_digit)) {
            error(DiagnosticKind::syntax_error, open, [&] {
                return "expected an enumeration like .T. in " + position(false) + ", found " +
                       (n == 0 ? describe(p_) : "'." + excerpt(s, n) + "' then " + describe(p_));
            });
            return false;
        }
        if (n > opt_.max_keyword_length) {
            error(DiagnosticKind::token_too_long, s, [&] {
                return "an enumeration of " + std::to_string(n) + " characters in " +
                       position(false) + " is longer than the limit of " +
                       std::to_string(opt_.max_keyword_length);
            });
            return false;
        }
        const std::string_view name = lower ? upper_case(s, n, upper_) : std::string_view(s, n);
        ++p_;
        scratch_.push_back(box(Tag::enumeration, st_.symbols.intern(name).index));
        return true;
    }

    bool number_value();

    PodBuffer<std::uint64_t> scratch_;  // the words of the open lists' elements, innermost last
    std::string decoded_;
    std::vector<StringIssue> issues_;
};

}  // namespace brepscope::step::detail
