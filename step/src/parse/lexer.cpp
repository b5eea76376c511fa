#include "lexer.hpp"

#include <bit>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace brepscope::step::detail {

namespace {

// The first of `;`, `'`, `/`, CR or LF at or after p: where recovery must look closer.
// Vectorised, so skipping a huge run of garbage costs a fraction of a cycle per byte.
const char* find_recovery_stop(const char* p, const char* end) {
#if defined(__SSE2__)
    const __m128i semicolon = _mm_set1_epi8(';');
    const __m128i quote = _mm_set1_epi8('\'');
    const __m128i slash = _mm_set1_epi8('/');
    const __m128i lf = _mm_set1_epi8('\n');
    const __m128i cr = _mm_set1_epi8('\r');
    while (end - p >= 16) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        const __m128i hit =
            _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, semicolon), _mm_cmpeq_epi8(v, quote)),
                         _mm_or_si128(_mm_cmpeq_epi8(v, slash),
                                      _mm_or_si128(_mm_cmpeq_epi8(v, lf), _mm_cmpeq_epi8(v, cr))));
        const auto mask = static_cast<unsigned>(_mm_movemask_epi8(hit));
        if (mask != 0)
            return p + std::countr_zero(mask);
        p += 16;
    }
#endif
    while (p < end && *p != ';' && *p != '\'' && *p != '/' && *p != '\n' && *p != '\r')
        ++p;
    return p;
}

}  // namespace

std::string Lexer::context() const {
    switch (where_) {
        case Where::entity: {
            std::string s = "#" + std::to_string(entity_id_);
            if (entity_has_type_) {
                s += ' ';
                s += st_.symbols.name(entity_type_);
            }
            return s;
        }
        case Where::header:
            return "header entity " + std::string(st_.symbols.name(header_type_));
        case Where::data_parameters:
            return "the DATA section's parameters";
        case Where::top:
            break;
    }
    return "the file";
}

std::string Lexer::describe(const char* p) const {
    if (p >= end_)
        return "the end of the input";
    const auto c = static_cast<unsigned char>(*p);
    if (is(*p, c_keyword_start)) {
        const char* q = p + 1;
        while (q < end_ && is(*q, c_keyword) && q - p <= static_cast<std::ptrdiff_t>(kMaxQuoted))
            ++q;
        return "'" + excerpt(p, static_cast<std::size_t>(q - p)) + "'";
    }
    if (c >= 0x21 && c <= 0x7E)
        return std::string("'") + static_cast<char>(c) + "'";
    if (c == ' ')
        return "' '";
    return hex_byte(c);
}

std::string Lexer::position(bool) const {
    return context();
}

bool Lexer::eof_error(const char* what) {
    if (!eof_explained_) {
        eof_explained_ = true;
        error(DiagnosticKind::unexpected_end, end_, [&] {
            if (what)
                return std::string(what);
            return "the input ends inside " + context() + "; the file is truncated";
        });
    }
    return false;
}

void Lexer::skip_comment() {
    const char* open = p_;
    p_ += 2;
    for (;;) {
        const void* star = std::memchr(p_, '*', static_cast<std::size_t>(end_ - p_));
        if (star == nullptr) {
            p_ = end_;
            eof_explained_ = true;
            error(DiagnosticKind::unterminated_comment, open,
                  [] { return std::string("comment never ends: no closing */"); });
            return;
        }
        p_ = static_cast<const char*>(star) + 1;
        if (p_ < end_ && *p_ == '/') {
            ++p_;
            return;
        }
    }
}

bool Lexer::expect_semicolon(const char* after) {
    if (!at_end() && *p_ == ';') {
        ++p_;
        return true;
    }
    if (at_end())
        return eof_error();
    error(DiagnosticKind::syntax_error, p_,
          [&] { return std::string("expected ';' ") + after + ", found " + describe(p_); });
    return false;
}

void Lexer::recover(bool entity_failed) {
    if (entity_failed && starts_entity_line(p_))
        return;  // the error token is the next entity: nothing to skip
    while (p_ < end_) {
        p_ = find_recovery_stop(p_, end_);
        if (p_ == end_)
            return;
        const char c = *p_;
        if (c == ';') {
            ++p_;
            return;
        }
        if (c == '\n' || c == '\r') {
            const char* q = p_ + 1;
            while (q < end_ && (*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r'))
                ++q;
            if (end_ - q >= 2 && *q == '#' && is(q[1], c_digit)) {
                p_ = q;
                return;
            }
            p_ = q;
            continue;
        }
        if (c == '\'') {
            const void* q = std::memchr(p_ + 1, '\'', static_cast<std::size_t>(end_ - p_ - 1));
            p_ = q ? static_cast<const char*>(q) + 1 : end_;
        } else if (c == '/' && p_ + 1 < end_ && p_[1] == '*') {
            skip_comment();
        } else {
            ++p_;
        }
    }
}

bool Lexer::starts_entity_line(const char* q) const {
    if (end_ - q < 2 || *q != '#' || !is(q[1], c_digit))
        return false;
    for (const char* b = q; b > begin_; --b) {
        const char c = b[-1];
        if (c == '\n' || c == '\r')
            return true;
        if (c != ' ' && c != '\t')
            return false;
    }
    return true;
}

bool Lexer::scan_keyword(std::string_view& name) {
    const char* s = p_;
    if (*p_ == '!')
        ++p_;
    bool lower = false;
    while (p_ < end_ && is(*p_, c_keyword)) {
        lower |= *p_ >= 'a';
        ++p_;
    }
    const auto n = static_cast<std::size_t>(p_ - s);
    if (n > opt_.max_keyword_length) {
        error(DiagnosticKind::token_too_long, s, [&] {
            return "a name of " + std::to_string(n) + " characters in " + context() +
                   " is longer than the limit of " + std::to_string(opt_.max_keyword_length) +
                   " ('" + excerpt(s, n) + "')";
        });
        return false;
    }
    if (n == 1 && *s == '!') {
        error(DiagnosticKind::syntax_error, s, [&] {
            return "expected a user-defined name after '!' in " + context() + ", found " +
                   describe(p_);
        });
        return false;
    }
    name = lower ? upper_case(s, n, upper_) : std::string_view(s, n);
    return true;
}

bool Lexer::read_id(EntityId& id, const char* hash, bool name) {
    const char* s = p_;
    std::uint64_t v = 0;
    bool overflow = false;
    constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    while (p_ < end_ && is(*p_, c_digit)) {
        const auto d = static_cast<std::uint64_t>(*p_ - '0');
        if (v > (kMax - d) / 10)
            overflow = true;
        else
            v = v * 10 + d;
        ++p_;
    }
    if (p_ == s) {
        if (at_end())
            return eof_error();
        error(DiagnosticKind::syntax_error, hash, [&] {
            return "expected digits after '#' in " +
                   (name ? std::string("an entity name") : position(false)) + ", found " +
                   describe(p_);
        });
        return false;
    }
    if (overflow) {
        error(DiagnosticKind::id_out_of_range, hash, [&] {
            return "entity id #" + excerpt(s, static_cast<std::size_t>(p_ - s)) +
                   (name ? std::string() : " in " + position(false)) +
                   " is beyond the largest id, 2^63 - 1";
        });
        return false;
    }
    id = v;
    return true;
}

}  // namespace brepscope::step::detail
