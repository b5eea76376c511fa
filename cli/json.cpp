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
            o += std::to_string(v.get<std::int64_t>());
            return;
        case Json::value_t::number_unsigned:
            o += std::to_string(v.get<std::uint64_t>());
            return;
        case Json::value_t::number_float:
            o += json_number(v.get<double>(), degrees ? style.degree_digits : 0);
            return;
        case Json::value_t::string:
            o += json_string(v.get_ref<const std::string&>());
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
            for (const auto& [key, member] : v.items()) {
                if (!first)
                    o += ", ";
                first = false;
                o += json_string(key);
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
    if (!std::isfinite(v))
        return "null";
    std::array<char, 64> buf{};
    const auto res = significant_digits > 0
                         ? std::to_chars(buf.data(), buf.data() + buf.size(), v,
                                         std::chars_format::general, significant_digits)
                         : std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return std::string(buf.data(), res.ptr);
}

std::string json_string(std::string_view s) {
    std::string o = "\"";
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
    return o;
}

}  // namespace brepscope::cli
