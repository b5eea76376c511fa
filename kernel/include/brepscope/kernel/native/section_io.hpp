#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "brepscope/kernel/native/format_error.hpp"

namespace brepscope::native {

// Values in a native file are little-endian and fixed-width: u8/u32/u64/i64 integers and
// IEEE-754 binary64 reals, copied bit for bit (a NaN's payload and the sign of zero
// survive), so writing what was read gives the same bytes.

namespace detail {
template <class T>
T to_little(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (std::endian::native == std::endian::little || sizeof(T) == 1) {
        return v;
    } else {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
            const unsigned char t = b[i];
            b[i] = b[sizeof(T) - 1 - i];
            b[sizeof(T) - 1 - i] = t;
        }
        std::memcpy(&v, b, sizeof(T));
        return v;
    }
}
}  // namespace detail

/// Appends values to one section's payload.
class SectionWriter {
  public:
    void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
    void boolean(bool v) { u8(v ? 1 : 0); }
    void u32(std::uint32_t v) { put(v); }
    void u64(std::uint64_t v) { put(v); }
    void i64(std::int64_t v) { put(v); }
    void f64(double v) { put(v); }
    /// An unsigned LEB128 varint: 7 bits a byte, low first (1 byte below 128, at most 10).
    void varint(std::uint64_t v) {
        while (v >= 0x80) {
            out_.push_back(static_cast<char>((v & 0x7F) | 0x80));
            v >>= 7;
        }
        out_.push_back(static_cast<char>(v));
    }
    /// A signed value as a zigzag varint (small magnitudes of either sign take one byte).
    void zigzag(std::int64_t v) {
        varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
    }
    /// A length (u32) and the bytes.
    void string(std::string_view s) {
        u32(static_cast<std::uint32_t>(s.size()));
        out_.append(s);
    }
    /// `n` reals without a count (the reader knows n from an earlier field).
    void f64s(const double* v, std::size_t n) {
        if (n == 0) {
            return;
        }
        if constexpr (std::endian::native == std::endian::little) {
            out_.append(reinterpret_cast<const char*>(v), n * sizeof(double));
        } else {
            for (std::size_t i = 0; i < n; ++i) {
                f64(v[i]);
            }
        }
    }
    std::size_t size() const { return out_.size(); }
    std::string take() && { return std::move(out_); }
    const std::string& bytes() const { return out_; }

  private:
    template <class T>
    void put(T v) {
        const T le = detail::to_little(v);
        out_.append(reinterpret_cast<const char*>(&le), sizeof(T));
    }
    std::string out_;
};

/// Reads one section's payload; every read is bounds-checked, and a failure throws
/// FormatError naming the section and the absolute byte offset in the file.
class SectionReader {
  public:
    SectionReader(std::string section, std::string_view bytes, std::uint64_t file_offset)
        : section_(std::move(section)), bytes_(bytes), base_(file_offset) {}

    std::uint8_t u8() { return get<std::uint8_t>(); }
    bool boolean() {
        const std::uint64_t at = offset();
        const std::uint8_t v = u8();
        if (v > 1) [[unlikely]] {
            bad_flag(at, v);
        }
        return v == 1;
    }
    std::uint32_t u32() { return get<std::uint32_t>(); }
    std::uint64_t u64() { return get<std::uint64_t>(); }
    std::int64_t i64() { return get<std::int64_t>(); }
    double f64() { return get<double>(); }
    /// A real that must be finite.
    double finite() {
        const std::uint64_t at = offset();
        const double v = f64();
        if (!std::isfinite(v)) [[unlikely]] {
            non_finite(at);
        }
        return v;
    }
    std::uint64_t varint() {
        // Most varints are one byte (small deltas): no loop for those.
        if (pos_ < bytes_.size() && static_cast<std::uint8_t>(bytes_[pos_]) < 0x80) [[likely]] {
            return static_cast<std::uint8_t>(bytes_[pos_++]);
        }
        return long_varint();
    }
    std::int64_t zigzag() {
        const std::uint64_t v = varint();
        return static_cast<std::int64_t>((v >> 1) ^ (~(v & 1) + 1));
    }
    std::string string() {
        const std::uint32_t n = u32();
        need(n, "string");
        std::string s(bytes_.substr(pos_, n));
        pos_ += n;
        return s;
    }
    void f64s(double* v, std::size_t n) {
        if (n == 0) {
            return;  // v may be null (an empty vector's data())
        }
        need(n * sizeof(double), "reals");
        if constexpr (std::endian::native == std::endian::little) {
            std::memcpy(v, bytes_.data() + pos_, n * sizeof(double));
            pos_ += n * sizeof(double);
        } else {
            for (std::size_t i = 0; i < n; ++i) {
                v[i] = f64();
            }
        }
    }
    /// A count of items each at least `min_item_bytes` long, checked against what is left
    /// (so a hostile count cannot make the reader allocate beyond the file's size).
    std::size_t count(std::size_t min_item_bytes, const char* what) {
        const std::uint64_t at = offset();
        const std::uint64_t n = u64();
        const std::uint64_t left = bytes_.size() - pos_;
        if (min_item_bytes > 0 && n > left / min_item_bytes) {
            fail_at(at, std::string("a count of ") + std::to_string(n) + " " + what +
                            " does not fit in the " + std::to_string(left) +
                            " bytes left in the section");
        }
        return static_cast<std::size_t>(n);
    }
    bool at_end() const { return pos_ == bytes_.size(); }
    std::size_t remaining() const { return bytes_.size() - pos_; }
    void expect_end() {
        if (!at_end()) {
            fail(std::to_string(bytes_.size() - pos_) + " bytes after the last record");
        }
    }
    /// Absolute offset in the file of the next byte to read.
    std::uint64_t offset() const { return base_ + pos_; }
    const std::string& section() const { return section_; }
    [[noreturn]] void fail(const std::string& message) const { fail_at(offset(), message); }
    [[noreturn]] [[gnu::noinline]] [[gnu::cold]] void bad_flag(std::uint64_t at,
                                                               std::uint8_t v) const {
        fail_at(at, "a flag byte is " + std::to_string(v) + ", not 0 or 1");
    }
    [[noreturn]] [[gnu::noinline]] [[gnu::cold]] void non_finite(std::uint64_t at) const {
        fail_at(at, "a non-finite real");
    }
    [[noreturn]] void fail_at(std::uint64_t at, const std::string& message) const {
        throw FormatError(section_, at, message);
    }

  private:
    std::uint64_t long_varint() {
        const std::uint64_t at = offset();
        std::uint64_t v = 0;
        for (int shift = 0;; shift += 7) {
            need(1, "varint");
            const auto b = static_cast<std::uint8_t>(bytes_[pos_++]);
            // The tenth byte may hold only the 64th bit.
            if (shift == 63 && b > 1) [[unlikely]] {
                fail_at(at, "a varint beyond 64 bits");
            }
            v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
            if ((b & 0x80) == 0) {
                return v;
            }
        }
    }
    void need(std::size_t n, const char* what) const {
        if (n > bytes_.size() - pos_) [[unlikely]] {
            ended(n, what);
        }
    }
    [[noreturn]] [[gnu::noinline]] [[gnu::cold]] void ended(std::size_t n, const char* what) const {
        fail(std::string("the section ends inside a ") + what + " (" + std::to_string(n) +
             " bytes needed, " + std::to_string(bytes_.size() - pos_) + " left)");
    }
    template <class T>
    T get() {
        need(sizeof(T), "value");
        T v;
        std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return detail::to_little(v);
    }

    std::string section_;
    std::string_view bytes_;
    std::uint64_t base_;
    std::size_t pos_ = 0;
};

}  // namespace brepscope::native
