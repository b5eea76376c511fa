// The few pieces of text handling the commands share: numbers read from arguments whole,
// lines trimmed, and text put into HTML or SVG.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace brepscope::cli {

/// `s` read as a number of T, all of it (no trailing text, no leading space).
template <class T>
bool parse_exact(std::string_view s, T& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// A length such as an element size: a finite number greater than zero.
inline bool parse_positive(std::string_view s, double& v) {
    return parse_exact(s, v) && std::isfinite(v) && v > 0.0;
}

/// `s` without leading and trailing blanks (spaces, tabs, line ends).
inline std::string trimmed(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(first, last - first + 1));
}

/// `s` as HTML or SVG text or attribute value (& < > " escaped).
inline std::string markup_escaped(std::string_view s) {
    std::string o;
    o.reserve(s.size());
    for (const char c : s) {
        switch (c) {
            case '&':
                o += "&amp;";
                break;
            case '<':
                o += "&lt;";
                break;
            case '>':
                o += "&gt;";
                break;
            case '"':
                o += "&quot;";
                break;
            default:
                o += c;
        }
    }
    return o;
}

}  // namespace brepscope::cli
