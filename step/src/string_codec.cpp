#include "brepscope/step/string_codec.hpp"

#include <cstdint>

#include "iso8859_tables.hpp"

namespace brepscope::step {

namespace {

constexpr char32_t kReplacement = 0xFFFD;

void append_utf8(std::string& out, char32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

int hex_value(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

// Reads `digits` hex digits at raw[i]; -1 if they are not all there.
std::int64_t read_hex(std::string_view raw, std::size_t i, int digits) {
    if (raw.size() - i < static_cast<std::size_t>(digits))
        return -1;
    std::int64_t v = 0;
    for (int k = 0; k < digits; ++k) {
        const int h = hex_value(raw[i + k]);
        if (h < 0)
            return -1;
        v = v * 16 + h;
    }
    return v;
}

bool starts(std::string_view raw, std::size_t i, std::string_view what) {
    return raw.substr(i, what.size()) == what;
}

// Length of a valid UTF-8 sequence at raw[i], or 0.
std::size_t utf8_length(std::string_view raw, std::size_t i) {
    const auto b0 = static_cast<unsigned char>(raw[i]);
    std::size_t n;
    char32_t min;
    char32_t cp;
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        n = 2, min = 0x80, cp = b0 & 0x1F;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        n = 3, min = 0x800, cp = b0 & 0x0F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        n = 4, min = 0x10000, cp = b0 & 0x07;
    } else {
        return 0;
    }
    if (raw.size() - i < n)
        return 0;
    for (std::size_t k = 1; k < n; ++k) {
        const auto b = static_cast<unsigned char>(raw[i + k]);
        if ((b & 0xC0) != 0x80)
            return 0;
        cp = (cp << 6) | (b & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

std::string hex_byte(unsigned c) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    return std::string("0x") + kDigits[(c >> 4) & 0xF] + kDigits[c & 0xF];
}

class Decoder {
  public:
    Decoder(std::string_view raw, std::string& out, std::vector<StringIssue>* issues)
        : raw_(raw), out_(out), issues_(issues) {}

    void run() {
        while (i_ < raw_.size()) {
            const auto c = static_cast<unsigned char>(raw_[i_]);
            if (c == '\'') {
                out_ += '\'';  // the lexer only lets doubled quotes through
                i_ += (i_ + 1 < raw_.size() && raw_[i_ + 1] == '\'') ? 2 : 1;
            } else if (c == '\r' || c == '\n') {
                ++i_;
            } else if (c == '\\') {
                directive();
            } else if (c < 0x20 || c == 0x7F) {
                issue(DiagnosticKind::invalid_string_encoding, Severity::warning, i_,
                      "control character " + hex_byte(c) + " in a string; kept");
                out_ += static_cast<char>(c);
                ++i_;
            } else if (c >= 0x80) {
                if (const std::size_t n = utf8_length(raw_, i_)) {
                    out_.append(raw_.substr(i_, n));
                    i_ += n;
                } else {
                    issue(DiagnosticKind::invalid_string_encoding, Severity::warning, i_,
                          "byte " + hex_byte(c) + " in a string is not UTF-8; read as ISO 8859-1");
                    append_utf8(out_, c);
                    ++i_;
                }
            } else {
                out_ += static_cast<char>(c);
                ++i_;
            }
        }
    }

  private:
    void issue(DiagnosticKind kind, Severity severity, std::size_t at, std::string message) {
        if (issues_)
            issues_->push_back({kind, severity, at, std::move(message)});
    }
    void bad(std::size_t at, std::string message) {
        issue(DiagnosticKind::invalid_string_encoding, Severity::error, at, std::move(message));
    }

    void directive() {
        const std::size_t at = i_;
        if (starts(raw_, i_, "\\\\")) {
            out_ += '\\';
            i_ += 2;
        } else if (starts(raw_, i_, "\\X\\")) {
            const std::int64_t v = read_hex(raw_, i_ + 3, 2);
            if (v < 0) {
                bad(at, "\\X\\ must be followed by two hexadecimal digits");
                append_utf8(out_, kReplacement);
                i_ += 3;
                return;
            }
            append_utf8(out_, static_cast<char32_t>(v));
            i_ += 5;
        } else if (starts(raw_, i_, "\\X2\\")) {
            i_ += 4;
            wide(4, at);
        } else if (starts(raw_, i_, "\\X4\\")) {
            i_ += 4;
            wide(8, at);
        } else if (starts(raw_, i_, "\\S\\")) {
            const auto c = i_ + 3 < raw_.size() ? static_cast<unsigned char>(raw_[i_ + 3]) : 0u;
            if (c < 0x20 || c > 0x7E) {
                bad(at, "\\S\\ must be followed by a printable character");
                append_utf8(out_, kReplacement);
                i_ += 3;
                return;
            }
            append_utf8(out_, high_half(c + 0x80, at));
            // A quote after \S\ is written doubled.
            i_ += (c == '\'' && i_ + 4 < raw_.size() && raw_[i_ + 4] == '\'') ? 5 : 4;
        } else if (i_ + 3 < raw_.size() && raw_[i_ + 1] == 'P' && raw_[i_ + 3] == '\\' &&
                   raw_[i_ + 2] >= 'A' && raw_[i_ + 2] <= 'I') {
            page_ = raw_[i_ + 2] - 'A' + 1;
            i_ += 4;
        } else {
            issue(DiagnosticKind::invalid_string_encoding, Severity::warning, at,
                  "unknown escape after '\\' in a string; the backslash is kept (write \\\\)");
            out_ += '\\';
            ++i_;
        }
    }

    // ISO 8859-<page_> byte in 0xA0..0xFF (\S\ maps 0x20..0x7E there, plus 0x80..0x9F).
    char32_t high_half(unsigned byte, std::size_t at) {
        if (page_ == 1 || byte < 0xA0)
            return byte;
        const std::uint16_t cp = detail::kIso8859High[page_ - 2][byte - 0xA0];
        if (cp == 0) {
            bad(at,
                "byte " + hex_byte(byte) + " is undefined in ISO 8859-" + std::to_string(page_));
            return kReplacement;
        }
        return cp;
    }

    // The body of \X2\ (4 hex digits per unit, UTF-16) or \X4\ (8 per unit) up to \X0\.
    void wide(int digits, std::size_t at) {
        char32_t high_surrogate = 0;
        for (;;) {
            if (starts(raw_, i_, "\\X0\\")) {
                i_ += 4;
                break;
            }
            const std::int64_t v = read_hex(raw_, i_, digits);
            if (v < 0) {
                bad(i_, std::string(digits == 4 ? "\\X2\\" : "\\X4\\") + " at position " +
                            std::to_string(at) + " needs groups of " + std::to_string(digits) +
                            " hexadecimal digits ended by \\X0\\");
                append_utf8(out_, kReplacement);
                // Drop the rest of the sequence up to its \X0\, if there is one.
                const std::size_t close = raw_.find("\\X0\\", i_);
                if (close != std::string_view::npos)
                    i_ = close + 4;
                return;
            }
            i_ += static_cast<std::size_t>(digits);
            auto cp = static_cast<char32_t>(v);
            if (high_surrogate != 0) {
                if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    append_utf8(out_, 0x10000 + ((high_surrogate - 0xD800) << 10) + (cp - 0xDC00));
                    high_surrogate = 0;
                    continue;
                }
                bad(at, "unpaired UTF-16 surrogate in \\X2\\");
                append_utf8(out_, kReplacement);
                high_surrogate = 0;
            }
            if (digits == 4 && cp >= 0xD800 && cp <= 0xDBFF) {
                high_surrogate = cp;
            } else if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) {
                bad(at, "code point " + std::to_string(static_cast<std::uint64_t>(v)) +
                            " is not a Unicode scalar value");
                append_utf8(out_, kReplacement);
            } else {
                append_utf8(out_, cp);
            }
        }
        if (high_surrogate != 0) {
            bad(at, "unpaired UTF-16 surrogate in \\X2\\");
            append_utf8(out_, kReplacement);
        }
    }

    std::string_view raw_;
    std::string& out_;
    std::vector<StringIssue>* issues_;
    std::size_t i_ = 0;
    int page_ = 1;
};

}  // namespace

void decode_part21_string(std::string_view raw, std::string& out,
                          std::vector<StringIssue>* issues) {
    Decoder(raw, out, issues).run();
}

std::string encode_part21_string(std::string_view s) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    std::string out = "'";
    std::size_t i = 0;
    auto hex = [&](std::uint32_t v, int digits) {
        for (int k = digits - 1; k >= 0; --k)
            out += kDigits[(v >> (4 * k)) & 0xF];
    };
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c <= 0x7E) {
            if (c == '\'')
                out += "''";
            else if (c == '\\')
                out += "\\\\";
            else
                out += static_cast<char>(c);
            ++i;
        } else if (c < 0x80) {
            out += "\\X\\";
            hex(c, 2);
            ++i;
        } else {
            // A run of non-ASCII code points; UCS-4 if any is beyond the BMP.
            std::vector<char32_t> run;
            while (i < s.size() && static_cast<unsigned char>(s[i]) >= 0x80) {
                const std::size_t n = utf8_length(s, i);
                char32_t cp;
                if (n == 0) {
                    cp = kReplacement;  // not UTF-8: callers promise it is
                    ++i;
                } else {
                    cp = static_cast<unsigned char>(s[i]) & (0x7F >> n);
                    for (std::size_t k = 1; k < n; ++k)
                        cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
                    i += n;
                }
                run.push_back(cp);
            }
            bool bmp = true;
            for (char32_t cp : run)
                bmp = bmp && cp < 0x10000;
            out += bmp ? "\\X2\\" : "\\X4\\";
            for (char32_t cp : run)
                hex(cp, bmp ? 4 : 8);
            out += "\\X0\\";
        }
    }
    out += '\'';
    return out;
}

}  // namespace brepscope::step
