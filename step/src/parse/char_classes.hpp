#pragma once

// The byte classes of Part 21's lexical elements, one table lookup per byte, and the
// excerpts of tokens that messages quote.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace brepscope::step::detail {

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
inline constexpr std::array<std::uint8_t, 256> kClass = make_classes();

inline bool is(char c, std::uint8_t cls) {
    return (kClass[static_cast<unsigned char>(c)] & cls) != 0;
}

inline constexpr std::size_t kMaxQuoted = 40;  // longest token excerpt quoted in a message

inline std::string hex_byte(unsigned char c) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    return std::string("byte 0x") + kDigits[c >> 4] + kDigits[c & 0xF];
}

// The n characters at s in upper case, in `buffer`: a keyword or enumeration written in
// lower case reads as the upper-case name the schema uses.
inline std::string_view upper_case(const char* s, std::size_t n, std::string& buffer) {
    buffer.assign(s, n);
    for (char& c : buffer)
        if (c >= 'a' && c <= 'z')
            c = static_cast<char>(c - 'a' + 'A');
    return buffer;
}

inline std::string excerpt(const char* p, std::size_t n) {
    if (n <= kMaxQuoted)
        return std::string(p, n);
    return std::string(p, kMaxQuoted) + "...";
}

}  // namespace brepscope::step::detail
