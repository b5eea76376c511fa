#include "json.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace brepscope::cli {

namespace {

bool degree_key(std::string_view key) {
    return key.ends_with("_deg");
}

// json_number and json_string appended to o, without a string of their own each.
void append_number(double v, int significant_digits, std::string& o) {
    if (!std::isfinite(v)) {
        o += "null";
        return;
    }
    std::array<char, 64> buf{};
    const auto res = significant_digits > 0
                         ? std::to_chars(buf.data(), buf.data() + buf.size(), v,
                                         std::chars_format::general, significant_digits)
                         : std::to_chars(buf.data(), buf.data() + buf.size(), v);
    o.append(buf.data(), res.ptr);
}

template <class Integer>
void append_integer(Integer v, std::string& o) {
    std::array<char, 24> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    o.append(buf.data(), res.ptr);
}

void append_string(std::string_view s, std::string& o) {
    o += '"';
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"':
                o += "\\\"";
                break;
            case '\\':
                o += "\\\\";
                break;
            case '\n':
                o += "\\n";
                break;
            case '\r':
                o += "\\r";
                break;
            case '\t':
                o += "\\t";
                break;
            default:
                if (c < 0x20) {
                    static constexpr char kHex[] = "0123456789abcdef";
                    o += "\\u00";
                    o += kHex[c >> 4];
                    o += kHex[c & 15];
                } else {
                    o += ch;
                }
        }
    }
    o += '"';
}

void write(const Json& v, const JsonStyle& style, bool degrees, std::string& o) {
    switch (v.type()) {
        case Json::value_t::null:
        case Json::value_t::discarded:
            o += "null";
            return;
        case Json::value_t::boolean:
            o += v.get<bool>() ? "true" : "false";
            return;
        case Json::value_t::number_integer:
            append_integer(v.get<std::int64_t>(), o);
            return;
        case Json::value_t::number_unsigned:
            append_integer(v.get<std::uint64_t>(), o);
            return;
        case Json::value_t::number_float:
            append_number(v.get<double>(), degrees ? style.degree_digits : 0, o);
            return;
        case Json::value_t::string:
            append_string(v.get_ref<const std::string&>(), o);
            return;
        case Json::value_t::array: {
            o += '[';
            bool first = true;
            for (const Json& e : v) {
                if (!first)
                    o += ", ";
                first = false;
                write(e, style, degrees, o);  // an array of angles is angles
            }
            o += ']';
            return;
        }
        case Json::value_t::object: {
            o += '{';
            bool first = true;
            for (const auto& [key, member] : v.get_ref<const Json::object_t&>()) {
                if (!first)
                    o += ", ";
                first = false;
                append_string(key, o);
                o += ": ";
                write(member, style, degree_key(key), o);
            }
            o += '}';
            return;
        }
        case Json::value_t::binary:
            break;
    }
    throw std::logic_error("json_text: binary values have no JSON text");
}

}  // namespace

std::string json_text(const Json& v, const JsonStyle& style) {
    std::string o;
    write(v, style, false, o);
    return o;
}

std::string json_number(double v, int significant_digits) {
    std::string o;
    append_number(v, significant_digits, o);
    return o;
}

std::string json_string(std::string_view s) {
    std::string o;
    append_string(s, o);
    return o;
}

}  // namespace brepscope::cli
