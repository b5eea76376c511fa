// Numbers (ISO 10303-21 6.4.2, 6.4.3): an integer in 64 bits, or a real converted to the
// correctly rounded double; the exact fast path first, from_chars for the rest.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "values.hpp"

namespace brepscope::step::detail {

namespace {

// 10^0 .. 10^22: the powers of ten that are exact doubles.
constexpr double kPowersOf10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

void accumulate(std::uint64_t& mantissa, int& significant, bool& exact, char digit) {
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
std::int64_t decimal_magnitude(const char* digits, const char* end) {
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

// Clinger's fast path: when every significant digit is in `mantissa`, and mantissa and
// 10^|exponent| are exact doubles, one IEEE multiplication or division gives the correctly
// rounded result. False when it does not apply.
bool exact_real(std::uint64_t mantissa, std::int64_t exponent, bool exact, bool negative,
                double& v) {
    if (!exact)
        return false;
    if (mantissa <= (std::uint64_t{1} << 53) && exponent >= -22 && exponent <= 22) {
        const auto m = static_cast<double>(mantissa);
        const double x = exponent >= 0 ? m * kPowersOf10[exponent] : m / kPowersOf10[-exponent];
        v = negative ? -x : x;
        return true;
    }
    if (mantissa == 0) {
        v = negative ? -0.0 : 0.0;
        return true;
    }
    return false;
}

enum class RealConversion : std::uint8_t { ok, out_of_range, malformed };

// The real s..end (its digits from `digits`) that the fast path cannot take, by
// from_chars. One below the smallest denormal rounds to zero rather than failing.
RealConversion convert_real(const char* s, const char* digits, const char* end, bool negative,
                            double& v) {
    const auto r = std::from_chars(*s == '+' ? s + 1 : s, end, v);
    if (r.ec == std::errc::result_out_of_range) {
        if (decimal_magnitude(digits, end) >= 0)
            return RealConversion::out_of_range;
        v = negative ? -0.0 : 0.0;
        return RealConversion::ok;
    }
    if (r.ec != std::errc() || r.ptr != end)
        return RealConversion::malformed;
    return RealConversion::ok;
}

// An integer's digits as 64 bits: magnitude up to 2^63 - 1 (2^63 when negative). False
// when it does not fit.
bool integer_of(const char* digits, const char* end, bool negative, std::int64_t& v) {
    std::uint64_t m = 0;
    constexpr std::uint64_t kLimit = std::uint64_t{1} << 63;
    for (const char* d = digits; d < end; ++d) {
        const auto digit = static_cast<std::uint64_t>(*d - '0');
        if (m > (kLimit - digit) / 10)
            return false;
        m = m * 10 + digit;
    }
    if (!negative && m == kLimit)
        return false;
    v = negative ? static_cast<std::int64_t>(0 - m) : static_cast<std::int64_t>(m);
    return true;
}

}  // namespace

bool ValueReader::number_value() {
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
        if (!exact_real(mantissa, exponent, exact, negative, v)) {
            switch (convert_real(s, digits, q, negative, v)) {
                case RealConversion::ok:
                    break;
                case RealConversion::out_of_range:
                    error(DiagnosticKind::number_out_of_range, s, [&] {
                        return "real '" + text() + "' in " + position(false) +
                               " is beyond the range of a double";
                    });
                    return false;
                case RealConversion::malformed:
                    error(DiagnosticKind::syntax_error, s,
                          [&] { return "malformed real '" + text() + "' in " + position(false); });
                    return false;
            }
        }
        scratch_.push_back(real_word(v));
        return true;
    }
    std::int64_t v = 0;
    if (!integer_of(digits, int_end, negative, v)) {
        error(DiagnosticKind::number_out_of_range, s, [&] {
            return "integer '" + text() + "' in " + position(false) + " does not fit in 64 bits";
        });
        return false;
    }
    scratch_.push_back(v >= kInlineIntMin && v <= kInlineIntMax ? box_integer(v)
                                                                : wide_word(Tag::wide_integer, v));
    return true;
}

}  // namespace brepscope::step::detail
