#pragma once

// The parameter tape's word encoding. Every value is one 64-bit word, so a parameter list is
// an array and `list[i]` is O(1): a real is its IEEE bits; everything else is "boxed" in the
// negative-NaN space, which parsing never produces (no NaN literal exists and overflow is an
// error): sign 1, exponent all ones, a 4-bit tag and a 48-bit payload.
//
// Blocks (pointed to by list / typed payloads, as tape offsets):
//   list:    [count][element 0]...[element count-1]
//   typed:   [symbol][value]
//   complex: [n][symbol 0][list word 0]...[symbol n-1][list word n-1]
// Counts and symbols are raw words below 2^48, so they never look like boxed references.

#include <bit>
#include <cstdint>

namespace brepscope::step::detail {

enum class Tag : std::uint8_t {
    real = 0,
    integer = 1,         // payload: 48-bit two's complement
    wide_integer = 2,    // payload: index into TableStorage::wide
    string = 3,          // payload: arena offset of [varint length][UTF-8 bytes]
    enumeration = 4,     // payload: symbol
    binary = 5,          // payload: arena offset of [varint length][hex digits]
    reference = 6,       // payload: entity id (unresolved: no such entity)
    wide_reference = 7,  // payload: index into TableStorage::wide holding the id
    entity = 8,          // payload: entity index (a resolved reference)
    omitted = 9,         // `$`
    derived = 10,        // `*`
    list = 11,           // payload: tape offset of a list block
    typed = 12,          // payload: tape offset of a typed block
};

inline constexpr int kPayloadBits = 48;
inline constexpr std::uint64_t kPayloadMask = (std::uint64_t{1} << kPayloadBits) - 1;
inline constexpr std::uint64_t kBoxBase = 0xFFF0'0000'0000'0000ULL;
inline constexpr std::int64_t kInlineIntMin = -(std::int64_t{1} << (kPayloadBits - 1));
inline constexpr std::int64_t kInlineIntMax = (std::int64_t{1} << (kPayloadBits - 1)) - 1;

constexpr std::uint64_t box(Tag t, std::uint64_t payload) {
    return kBoxBase | (std::uint64_t{static_cast<std::uint8_t>(t)} << kPayloadBits) | payload;
}
constexpr Tag tag_of(std::uint64_t w) {
    if ((w >> 52) != 0xFFF)
        return Tag::real;
    return static_cast<Tag>((w >> kPayloadBits) & 0xF);  // -inf has tag bits 0: a real
}
constexpr std::uint64_t payload_of(std::uint64_t w) {
    return w & kPayloadMask;
}
constexpr std::int64_t inline_integer(std::uint64_t w) {
    const std::uint64_t p = payload_of(w);
    // Sign-extend the 48-bit payload.
    return static_cast<std::int64_t>(p << (64 - kPayloadBits)) >> (64 - kPayloadBits);
}
constexpr std::uint64_t box_integer(std::int64_t v) {
    return box(Tag::integer, static_cast<std::uint64_t>(v) & kPayloadMask);
}
inline std::uint64_t real_word(double d) {
    return std::bit_cast<std::uint64_t>(d);
}
inline double word_real(std::uint64_t w) {
    return std::bit_cast<double>(w);
}

}  // namespace brepscope::step::detail
