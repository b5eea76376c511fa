#include "parser.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>

#include "brepscope/step/detail/tape.hpp"
#include "brepscope/step/string_codec.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace brepscope::step::detail {

namespace {

enum CharClass : std::uint8_t {
    c_blank = 1,            // space, tab, CR, LF, and '/' (a comment may start): skip_ws decides
    c_keyword_start = 2,    // A-Z a-z _ !
    c_keyword = 4,          // A-Z a-z 0-9 _
    c_digit = 8,            // 0-9
    c_string_special = 16,  // ' \ control characters and bytes >= 0x7F: leave the fast path
    c_hex = 32,             // 0-9 A-F (binary literals)
};

constexpr std::array<std::uint8_t, 256> make_classes() {
    std::array<std::uint8_t, 256> t{};
    for (int c = 0; c < 256; ++c) {
        std::uint8_t v = 0;
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '/')
            v |= c_blank;
        const bool alpha = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
        const bool digit = c >= '0' && c <= '9';
        if (alpha || c == '_' || c == '!')
            v |= c_keyword_start;
        if (alpha || digit || c == '_')
            v |= c_keyword;
        if (digit)
            v |= c_digit;
        if (c == '\'' || c == '\\' || c < 0x20 || c >= 0x7F)
            v |= c_string_special;
        if (digit || (c >= 'A' && c <= 'F'))
            v |= c_hex;
        t[static_cast<std::size_t>(c)] = v;
    }
    return t;
}
constexpr std::array<std::uint8_t, 256> kClass = make_classes();

inline bool is(char c, std::uint8_t cls) {
    return (kClass[static_cast<unsigned char>(c)] & cls) != 0;
}

constexpr std::size_t kMaxQuoted = 40;  // longest token excerpt quoted in a message

// 10^0 .. 10^22: the powers of ten that are exact doubles.
constexpr double kPowersOf10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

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

std::string hex_byte(unsigned char c) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    return std::string("byte 0x") + kDigits[c >> 4] + kDigits[c & 0xF];
}

std::string excerpt(const char* p, std::size_t n) {
    if (n <= kMaxQuoted)
        return std::string(p, n);
    return std::string(p, kMaxQuoted) + "...";
}

class Parser {
  public:
    Parser(std::string_view input, const ReadOptions& options, TableStorage& storage,
           ParseSummary& summary, DiagnosticSink& sink)
        : begin_(input.data()),
          p_(input.data()),
          end_(input.data() + input.size()),
          opt_(options),
          st_(storage),
          summary_(summary),
          sink_(sink) {}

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
    struct Frame {
        std::size_t start;     // first scratch slot of this list's elements
        std::uint32_t symbol;  // typed parameter's type
        bool typed;
    };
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
    std::string context() const {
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

    // The token at p, quoted, for "found ..." parts of messages.
    std::string describe(const char* p) const {
        if (p >= end_)
            return "the end of the input";
        const auto c = static_cast<unsigned char>(*p);
        if (is(*p, c_keyword_start)) {
            const char* q = p + 1;
            while (q < end_ && is(*q, c_keyword) &&
                   q - p <= static_cast<std::ptrdiff_t>(kMaxQuoted))
                ++q;
            return "'" + excerpt(p, static_cast<std::size_t>(q - p)) + "'";
        }
        if (c >= 0x21 && c <= 0x7E)
            return std::string("'") + static_cast<char>(c) + "'";
        if (c == ' ')
            return "' '";
        return hex_byte(c);
    }

    // "parameter 3 of #12 ADVANCED_FACE" or "element 2 of parameter 3 of ...": the value
    // being read (after == false) or just read (after == true).
    std::string position(bool after) const {
        if (frames_.empty())
            return context();
        const std::size_t top_end = frames_.size() > 1 ? frames_[1].start : scratch_.size();
        const std::size_t top = top_end - frames_[0].start;
        if (frames_.size() == 1)
            return "parameter " + std::to_string(after ? top : top + 1) + " of " + context();
        const Frame& f = frames_.back();
        const std::size_t k = scratch_.size() - f.start;
        std::string inner =
            f.typed ? "the value of " + std::string(st_.symbols.name(Symbol{f.symbol})) + "(...)"
                    : "element " + std::to_string(after ? k : k + 1);
        return inner + " of parameter " + std::to_string(top + 1) + " of " + context();
    }

    bool eof_error(const char* what = nullptr) {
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

    void skip_comment() {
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

    bool expect_semicolon(const char* after) {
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

    // Skips to just past the next ';' outside strings and comments: the recovery point. Also
    // stops before a line that starts with `#<digit>`, so an entity that lost its ';' does
    // not swallow the next one.
    void recover(bool entity_failed = false) {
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

    // Whether `q` is a `#<digit>` with only blanks before it on its line.
    bool starts_entity_line(const char* q) const {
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

    // Scans a keyword at p_ (which is a keyword start). The name is upper-cased (EXPRESS is
    // case-insensitive) into `name`, which may point into upper_.
    bool scan_keyword(std::string_view& name) {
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
        name = std::string_view(s, n);
        if (lower) {
            upper_.assign(s, n);
            for (char& c : upper_)
                if (c >= 'a' && c <= 'z')
                    c = static_cast<char>(c - 'a' + 'A');
            name = upper_;
        }
        return true;
    }

    bool keyword_symbol(Symbol& out) {
        std::string_view name;
        if (!scan_keyword(name))
            return false;
        out = st_.symbols.intern(name);
        return true;
    }

    // `#` has been consumed; reads the digits of an id: an entity's name (`#12=`) when
    // `name`, else a reference in a parameter.
    bool read_id(EntityId& id, const char* hash, bool name) {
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

    // ---------------------------------------------------------------- values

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
        std::string_view name(s, n);
        if (lower) {
            upper_.assign(s, n);
            for (char& c : upper_)
                if (c >= 'a' && c <= 'z')
                    c = static_cast<char>(c - 'a' + 'A');
            name = upper_;
        }
        ++p_;
        scratch_.push_back(box(Tag::enumeration, st_.symbols.intern(name).index));
        return true;
    }

    bool number_value() {
        const char* s = p_;
        const char* q = p_;
        const bool negative = *q == '-';
        if (*q == '+' || *q == '-')
            ++q;
        const char* digits = q;
        // The digits as an integer, for the exact fast path below; 19 digits cannot overflow.
        std::uint64_t mantissa = 0;
        int significant = 0;  // digits accumulated after leading zeros
        bool exact = true;    // every significant digit is in `mantissa`
        while (q < end_ && is(*q, c_digit)) {
            accumulate(mantissa, significant, exact, *q);
            ++q;
        }
        if (q == digits) {
            p_ = q;
            if (at_end())
                return eof_error();
            error(DiagnosticKind::syntax_error, q, [&] {
                return "expected a digit after the sign in " + position(false) + ", found " +
                       describe(q);
            });
            return false;
        }
        const char* int_end = q;
        bool real = false;
        bool point = false;
        std::int64_t exponent = 0;  // decimal exponent applying to `mantissa`
        if (q < end_ && *q == '.') {
            real = point = true;
            ++q;
            const char* f = q;
            while (q < end_ && is(*q, c_digit)) {
                accumulate(mantissa, significant, exact, *q);
                ++q;
            }
            exponent -= q - f;
        }
        if (q < end_ && (*q == 'E' || *q == 'e')) {
            real = true;
            ++q;
            const bool exp_negative = q < end_ && *q == '-';
            if (q < end_ && (*q == '+' || *q == '-'))
                ++q;
            const char* e = q;
            std::int64_t written = 0;
            while (q < end_ && is(*q, c_digit)) {
                if (written < 1'000'000'000)
                    written = written * 10 + (*q - '0');
                ++q;
            }
            exponent += exp_negative ? -written : written;
            if (q == e) {
                p_ = q;
                if (at_end())
                    return eof_error();
                error(DiagnosticKind::syntax_error, q, [&] {
                    return "expected exponent digits in the real '" +
                           excerpt(s, static_cast<std::size_t>(q - s)) + "' in " + position(false) +
                           ", found " + describe(q);
                });
                return false;
            }
        }
        p_ = q;
        const auto text = [&] { return excerpt(s, static_cast<std::size_t>(q - s)); };
        if (real) {
            if (!point) {
                report(DiagnosticKind::syntax_error, Severity::warning, s, [&] {
                    return "real '" + text() + "' in " + position(false) +
                           " has no decimal point; read as a real";
                });
            }
            double v = 0;
            if (exact && mantissa <= (std::uint64_t{1} << 53) && exponent >= -22 &&
                exponent <= 22) {
                // Clinger's fast path: mantissa and 10^|exponent| are exact doubles, so one
                // IEEE multiplication or division gives the correctly rounded result.
                const auto m = static_cast<double>(mantissa);
                v = exponent >= 0 ? m * kPowersOf10[exponent] : m / kPowersOf10[-exponent];
                scratch_.push_back(real_word(negative ? -v : v));
                return true;
            }
            if (exact && mantissa == 0) {
                scratch_.push_back(real_word(negative ? -0.0 : 0.0));
                return true;
            }
            const auto r = std::from_chars(*s == '+' ? s + 1 : s, q, v);
            if (r.ec == std::errc::result_out_of_range) {
                if (decimal_magnitude(digits, q) < 0) {
                    v = negative ? -0.0 : 0.0;  // below the smallest denormal: rounds to zero
                } else {
                    error(DiagnosticKind::number_out_of_range, s, [&] {
                        return "real '" + text() + "' in " + position(false) +
                               " is beyond the range of a double";
                    });
                    return false;
                }
            } else if (r.ec != std::errc() || r.ptr != q) {
                error(DiagnosticKind::syntax_error, s,
                      [&] { return "malformed real '" + text() + "' in " + position(false); });
                return false;
            }
            scratch_.push_back(real_word(v));
            return true;
        }
        // Integer: magnitude up to 2^63 - 1 (2^63 when negative).
        std::uint64_t m = 0;
        bool overflow = false;
        constexpr std::uint64_t kLimit = std::uint64_t{1} << 63;
        for (const char* d = digits; d < int_end; ++d) {
            const auto digit = static_cast<std::uint64_t>(*d - '0');
            if (m > (kLimit - digit) / 10) {
                overflow = true;
                break;
            }
            m = m * 10 + digit;
        }
        if (overflow || (!negative && m == kLimit)) {
            error(DiagnosticKind::number_out_of_range, s, [&] {
                return "integer '" + text() + "' in " + position(false) +
                       " does not fit in 64 bits";
            });
            return false;
        }
        const std::int64_t v =
            negative ? static_cast<std::int64_t>(0 - m) : static_cast<std::int64_t>(m);
        scratch_.push_back(v >= kInlineIntMin && v <= kInlineIntMax
                               ? box_integer(v)
                               : wide_word(Tag::wide_integer, v));
        return true;
    }

    static void accumulate(std::uint64_t& mantissa, int& significant, bool& exact, char digit) {
        if (significant == 0 && digit == '0')
            return;  // leading zeros change nothing
        if (significant < 19) {
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(digit - '0');
            ++significant;
        } else {
            exact = false;
        }
    }

    // Decimal exponent of the leading significant digit of a real's text (digits..end),
    // only to tell underflow from overflow.
    static std::int64_t decimal_magnitude(const char* digits, const char* end) {
        std::int64_t mag = 0;
        const char* q = digits;
        bool significant = false;
        std::int64_t int_digits = 0;
        for (; q < end && *q >= '0' && *q <= '9'; ++q) {
            significant |= *q != '0';
            if (significant)
                ++int_digits;
        }
        if (significant) {
            mag = int_digits - 1;
        } else if (q < end && *q == '.') {
            ++q;
            std::int64_t zeros = 0;
            while (q < end && *q == '0')
                ++zeros, ++q;
            mag = -zeros - 1;
        }
        while (q < end && *q != 'E' && *q != 'e')
            ++q;
        if (q < end) {
            ++q;
            const bool neg = q < end && *q == '-';
            if (q < end && (*q == '+' || *q == '-'))
                ++q;
            std::int64_t e = 0;
            for (; q < end && *q >= '0' && *q <= '9'; ++q)
                e = std::min<std::int64_t>(e * 10 + (*q - '0'), 1'000'000'000);
            mag += neg ? -e : e;
        }
        return mag;
    }

    // ---------------------------------------------------------------- parameter lists

    bool push_frame(const char* at, bool typed, std::uint32_t symbol) {
        if (frames_.size() >= opt_.max_nesting_depth) {
            error(DiagnosticKind::nesting_too_deep, at, [&] {
                return "lists nested deeper than " + std::to_string(opt_.max_nesting_depth) +
                       " levels in " + context();
            });
            return false;
        }
        frames_.push_back({scratch_.size(), symbol, typed});
        return true;
    }

    // Closes the innermost list or typed parameter. Returns true when that was the
    // outermost list, whose word is then in `out`; else its word joins the enclosing list.
    bool close_frame(std::uint64_t& out) {
        const Frame f = frames_.back();
        frames_.pop_back();
        auto& tape = st_.tape;
        std::uint64_t w;
        if (f.typed) {
            const std::uint64_t block = tape.size();
            tape.push_back(f.symbol);
            tape.push_back(scratch_.back());
            scratch_.pop_back();
            w = box(Tag::typed, block);
        } else if (scratch_.size() == f.start) {
            w = box(Tag::list, 0);
        } else {
            const std::uint64_t block = tape.size();
            tape.push_back(scratch_.size() - f.start);
            tape.append(scratch_.data() + f.start, scratch_.size() - f.start);
            scratch_.truncate(f.start);
            w = box(Tag::list, block);
        }
        if (frames_.empty()) {
            out = w;
            return true;
        }
        scratch_.push_back(w);
        return false;
    }

    // Parses the list at p_ (which is '(') with an explicit stack, so nesting depth costs
    // heap, not call stack. On failure the caller rolls the tape back.
    bool parse_list(std::uint64_t& out) {
        frames_.clear();
        scratch_.clear();
        if (!push_frame(p_, false, 0))
            return false;
        ++p_;
        bool want_value = true;
        for (;;) {
            if (p_ == end_)
                return eof_error();
            if (is(*p_, c_blank)) {
                skip_ws();
                if (p_ == end_)
                    return eof_error();
            }
            const char c = *p_;
            if (!want_value) {
                if (c == ',') {
                    if (frames_.back().typed) {
                        error(DiagnosticKind::syntax_error, p_, [&] {
                            return "expected ')' after " + position(true) + ", found ','";
                        });
                        return false;
                    }
                    ++p_;
                    want_value = true;
                    continue;
                }
                if (c == ')') {
                    ++p_;
                    if (close_frame(out))
                        return true;
                    continue;
                }
                error(DiagnosticKind::syntax_error, p_, [&] {
                    return std::string(frames_.back().typed ? "expected ')'"
                                                            : "expected ',' or ')'") +
                           " after " + position(true) + ", found " + describe(p_);
                });
                return false;
            }
            switch (c) {
                case '#': {
                    const char* at = p_++;
                    EntityId id = 0;
                    if (!read_id(id, at, false))
                        return false;
                    scratch_.push_back(
                        id <= kPayloadMask
                            ? box(Tag::reference, id)
                            : wide_word(Tag::wide_reference, static_cast<std::int64_t>(id)));
                    break;
                }
                case '\'':
                    if (!string_value())
                        return false;
                    break;
                case '+':
                case '-':
                    if (!number_value())
                        return false;
                    break;
                case '.':
                    if (!enumeration_value())
                        return false;
                    break;
                case '$':
                    ++p_;
                    scratch_.push_back(box(Tag::omitted, 0));
                    break;
                case '*':
                    ++p_;
                    scratch_.push_back(box(Tag::derived, 0));
                    break;
                case '"':
                    if (!binary_value())
                        return false;
                    break;
                case '(':
                    if (!push_frame(p_, false, 0))
                        return false;
                    ++p_;
                    continue;
                case ')': {
                    const Frame& f = frames_.back();
                    if (!f.typed && scratch_.size() == f.start) {
                        ++p_;
                        if (close_frame(out))
                            return true;
                        want_value = false;
                        continue;
                    }
                    error(DiagnosticKind::syntax_error, p_,
                          [&] { return "expected " + position(false) + ", found ')'"; });
                    return false;
                }
                default:
                    if (is(c, c_digit)) {
                        if (!number_value())
                            return false;
                    } else if (is(c, c_keyword_start)) {
                        const char* at = p_;
                        Symbol s;
                        if (!keyword_symbol(s))
                            return false;
                        skip_ws();
                        if (at_end())
                            return eof_error();
                        if (*p_ != '(') {
                            error(DiagnosticKind::syntax_error, p_, [&] {
                                return "expected '(' after the type name '" +
                                       std::string(st_.symbols.name(s)) + "' in " +
                                       position(false) + ", found " + describe(p_);
                            });
                            return false;
                        }
                        if (!push_frame(at, true, s.index))
                            return false;
                        ++p_;
                        continue;
                    } else {
                        error(DiagnosticKind::syntax_error, p_, [&] {
                            return "expected " + position(false) + ", found " + describe(p_);
                        });
                        return false;
                    }
            }
            want_value = false;
        }
    }

    // ---------------------------------------------------------------- structure

    struct Marks {
        std::size_t tape, arena, wide;
    };
    Marks marks() const { return {st_.tape.size(), st_.arena.size(), st_.wide.size()}; }
    void rollback(const Marks& m) {
        st_.tape.truncate(m.tape);
        st_.arena.truncate(m.arena);
        st_.wide.truncate(m.wide);
    }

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

    const char* const begin_;
    const char* p_;
    const char* const end_;
    const ReadOptions& opt_;
    TableStorage& st_;
    ParseSummary& summary_;
    DiagnosticSink& sink_;

    Where where_ = Where::top;
    EntityId entity_id_ = 0;
    Symbol entity_type_{};
    bool entity_has_type_ = false;
    Symbol header_type_{};
    bool eof_explained_ = false;  // an unterminated string/comment already explains the EOF

    PodBuffer<std::uint64_t> scratch_;  // elements of the open lists, innermost last
    std::vector<Frame> frames_;
    PodBuffer<std::uint64_t> complex_;
    std::string upper_;
    std::string decoded_;
    std::vector<StringIssue> issues_;
};

}  // namespace

void parse_exchange_structure(std::string_view input, const ReadOptions& options,
                              TableStorage& storage, ParseSummary& summary, DiagnosticSink& sink) {
    Parser(input, options, storage, summary, sink).run();
}

}  // namespace brepscope::step::detail
