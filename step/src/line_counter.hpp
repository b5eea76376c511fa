#pragma once

// Lines are computed after parsing, from byte offsets, so the parser's hot loop never counts
// them. A line ends at LF, CRLF or a lone CR.

#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace brepscope::step::detail {

class LineCounter {
  public:
    explicit LineCounter(std::string_view text)
        : begin_(text.data()), end_(text.data() + text.size()), pos_(begin_), line_start_(begin_) {}

    /// Moves to `offset` (never backwards) and returns its 1-based line.
    std::uint64_t line_at(std::uint64_t offset) {
        const char* target = begin_ + std::min<std::uint64_t>(offset, size());
        advance(target);
        return line_;
    }
    /// 1-based byte column of the offset last passed to line_at.
    std::uint64_t column_of(std::uint64_t offset) const {
        return begin_ + offset - line_start_ + 1;
    }

  private:
    std::uint64_t size() const { return static_cast<std::uint64_t>(end_ - begin_); }

    bool breaks_at(const char* q) const {
        return *q == '\n' || (*q == '\r' && (q + 1 == end_ || q[1] != '\n'));
    }

    void advance(const char* target) {
        const char* q = pos_;
#if defined(__SSE2__)
        const __m128i lf = _mm_set1_epi8('\n');
        const __m128i cr = _mm_set1_epi8('\r');
        while (target - q >= 16 && end_ - q >= 17) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
            const __m128i next = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q + 1));
            const __m128i is_lf = _mm_cmpeq_epi8(v, lf);
            const __m128i lone_cr =
                _mm_andnot_si128(_mm_cmpeq_epi8(next, lf), _mm_cmpeq_epi8(v, cr));
            const auto mask =
                static_cast<unsigned>(_mm_movemask_epi8(_mm_or_si128(is_lf, lone_cr)));
            if (mask != 0) {
                line_ += static_cast<unsigned>(std::popcount(mask));
                line_start_ = q + (31 - std::countl_zero(mask)) + 1;
            }
            q += 16;
        }
        // The last partial block, masked to the target, while a 17-byte load stays in bounds.
        if (target > q && end_ - q >= 17) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
            const __m128i next = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q + 1));
            const __m128i is_lf = _mm_cmpeq_epi8(v, lf);
            const __m128i lone_cr =
                _mm_andnot_si128(_mm_cmpeq_epi8(next, lf), _mm_cmpeq_epi8(v, cr));
            const unsigned valid = (1u << (target - q)) - 1;
            const auto mask =
                static_cast<unsigned>(_mm_movemask_epi8(_mm_or_si128(is_lf, lone_cr))) & valid;
            if (mask != 0) {
                line_ += static_cast<unsigned>(std::popcount(mask));
                line_start_ = q + (31 - std::countl_zero(mask)) + 1;
            }
            q = target;
        }
#endif
        for (; q < target; ++q) {
            if (breaks_at(q)) {
                ++line_;
                line_start_ = q + 1;
            }
        }
        pos_ = q;
    }

    const char* begin_;
    const char* end_;
    const char* pos_;
    const char* line_start_;
    std::uint64_t line_ = 1;
};

}  // namespace brepscope::step::detail
