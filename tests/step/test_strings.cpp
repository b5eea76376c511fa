// Part 21 string encodings, decoded to UTF-8.
#include <catch2/catch.hpp>

#include <random>

#include "brepscope/step/string_codec.hpp"
#include "step_test_support.hpp"

using namespace step_test;

namespace {

struct Decoded {
    std::string text;
    std::vector<StringIssue> issues;
};

Decoded decode(std::string_view raw) {
    Decoded d;
    decode_part21_string(raw, d.text, &d.issues);
    return d;
}

std::string clean(std::string_view raw) {
    const Decoded d = decode(raw);
    INFO("raw: " << raw);
    for (const auto& i : d.issues)
        INFO("issue: " << i.message);
    CHECK(d.issues.empty());
    return d.text;
}

bool valid_utf8(std::string_view s) {
    std::string round;
    std::vector<StringIssue> issues;
    decode_part21_string(s, round, &issues);
    for (const auto& i : issues)
        if (i.message.find("not UTF-8") != std::string::npos)
            return false;
    return true;
}

}  // namespace

TEST_CASE("quotes and backslashes", "[step][strings]") {
    CHECK(clean("it''s") == "it's");
    CHECK(clean("a\\\\b") == "a\\b");
    CHECK(clean("''''") == "''");
    CHECK(clean("") == "");
}

TEST_CASE("\\X\\ reads one ISO 8859-1 byte", "[step][strings]") {
    CHECK(clean("caf\\X\\E9") == "caf\xC3\xA9");
    CHECK(clean("\\X\\0A") == "\n");
    CHECK(clean("\\X\\41\\X\\42") == "AB");
}

TEST_CASE("\\X2\\ reads UTF-16 including surrogate pairs", "[step][strings]") {
    // From io1-cm-214.stp: katakana "burendo".
    CHECK(clean("\\X2\\30D630EC30F330C9\\X0\\ R1") ==
          "\xE3\x83\x96\xE3\x83\xAC\xE3\x83\xB3\xE3\x83\x89 R1");
    CHECK(clean("\\X2\\00E9\\X0\\t\\X2\\00E9\\X0\\") == "\xC3\xA9t\xC3\xA9");
    CHECK(clean("\\X2\\D83DDE00\\X0\\") == "\xF0\x9F\x98\x80");
    CHECK(clean("\\X2\\\\X0\\") == "");
}

TEST_CASE("\\X4\\ reads UCS-4", "[step][strings]") {
    CHECK(clean("\\X4\\0001F6000000004100000042\\X0\\") ==
          "\xF0\x9F\x98\x80"
          "AB");
}

TEST_CASE("\\S\\ reads the upper half of the ISO 8859 page set by \\P?\\", "[step][strings]") {
    CHECK(clean("\\S\\a") == "\xC3\xA1");                            // default 8859-1: U+00E1
    CHECK(clean("\\PE\\\\S\\a") == "\xD1\x81");                      // 8859-5: U+0441 CYRILLIC ES
    CHECK(clean("\\PB\\\\S\\9") == "\xC5\xA1");                      // 8859-2: U+0161 s WITH CARON
    CHECK(clean("\\PH\\\\S\\`") == "\xD7\x90");                      // 8859-8: U+05D0 ALEF
    CHECK(clean("\\PG\\\\S\\a\\PA\\\\S\\a") == "\xCE\xB1\xC3\xA1");  // 8859-7 alpha, then 8859-1
    CHECK(clean("\\S\\''") == "\xC2\xA7");  // a quote after \S\ is doubled: U+00A7
}

TEST_CASE("line breaks inside strings are not part of the value", "[step][strings]") {
    // NIST files wrap long strings: 'nist_ctc_01_\r\nasme1_rd-None'.
    CHECK(clean("nist_ctc_01_\r\nasme1_rd") == "nist_ctc_01_asme1_rd");
    CHECK(clean("a\nb\rc") == "abc");
}

TEST_CASE("raw UTF-8 is kept; other high bytes read as ISO 8859-1 with a warning",
          "[step][strings]") {
    CHECK(clean("h\xC3\xA9llo \xE2\x82\xAC") == "h\xC3\xA9llo \xE2\x82\xAC");
    const Decoded d = decode("caf\xE9!");
    CHECK(d.text == "caf\xC3\xA9!");
    REQUIRE(d.issues.size() == 1);
    CHECK(d.issues[0].severity == Severity::warning);
    CHECK(d.issues[0].position == 3);
    CHECK(d.issues[0].message == "byte 0xE9 in a string is not UTF-8; read as ISO 8859-1");
}

TEST_CASE("malformed directives are errors and decode to U+FFFD", "[step][strings]") {
    const std::string fffd = "\xEF\xBF\xBD";
    struct Case {
        const char* raw;
        std::string text;
        std::size_t position;
        Severity severity;
    };
    const Case cases[] = {
        {"\\X2\\00E\\X0\\", fffd, 4, Severity::error},          // 3 hex digits
        {"\\X2\\00E9", "\xC3\xA9" + fffd, 8, Severity::error},  // no \X0\ .
        {"\\X4\\00110000\\X0\\", fffd, 0, Severity::error},     // beyond U+10FFFF
        {"\\X2\\D83D\\X0\\", fffd, 0, Severity::error},         // unpaired surrogate
        {"\\X2\\DE00\\X0\\", fffd, 0, Severity::error},         // lone low surrogate
        {"\\X\\G1", fffd + "G1", 0, Severity::error},
        {"\\S\\", fffd, 0, Severity::error},
        {"\\PC\\\\S\\%", fffd, 4, Severity::error},      // 0xA5 is undefined in ISO 8859-3
        {"C:\\temp", "C:\\temp", 2, Severity::warning},  // an unescaped backslash is kept
        {"tab\there", "tab\there", 3, Severity::warning},
    };
    for (const Case& c : cases) {
        INFO("raw: " << c.raw);
        const Decoded d = decode(c.raw);
        CHECK(d.text == c.text);
        REQUIRE(d.issues.size() == 1);
        CHECK(d.issues[0].kind == DiagnosticKind::invalid_string_encoding);
        CHECK(d.issues[0].severity == c.severity);
        CHECK(d.issues[0].position == c.position);
    }
}

TEST_CASE("encoding then decoding gives the text back", "[step][strings]") {
    const std::string samples[] = {
        "",
        "plain",
        "it's",
        "back\\slash",
        "caf\xC3\xA9",
        "\xF0\x9F\x98\x80 smile",
        "line\nbreak\ttab",
        "\xE3\x83\x96\xE3\x83\xAC mixed \xC3\xA9\xF0\x9F\x98\x80",
    };
    for (const std::string& s : samples) {
        const std::string encoded = encode_part21_string(s);
        INFO(encoded);
        for (char c : encoded)
            CHECK((c >= 0x20 && c <= 0x7E));
        REQUIRE(encoded.size() >= 2);
        CHECK(clean(std::string_view(encoded).substr(1, encoded.size() - 2)) == s);
    }
    CHECK(encode_part21_string("it's") == "'it''s'");
    CHECK(encode_part21_string("\xC3\xA9") == "'\\X2\\00E9\\X0\\'");
    CHECK(encode_part21_string("\xF0\x9F\x98\x80") == "'\\X4\\0001F600\\X0\\'");
    CHECK(encode_part21_string("\n") == "'\\X\\0A'");
}

TEST_CASE("decoding random bytes always yields valid UTF-8", "[step][strings]") {
    std::mt19937 rng(7);
    const char alphabet[] = "\\X2S0PAE'9\xC3\xA9\xFF\r\nD8";
    std::uniform_int_distribution<std::size_t> pick(0, sizeof alphabet - 2);
    std::uniform_int_distribution<int> len(0, 40);
    for (int i = 0; i < 2000; ++i) {
        std::string raw;
        for (int k = len(rng); k > 0; --k)
            raw += alphabet[pick(rng)];
        std::string out;
        decode_part21_string(raw, out);
        INFO("raw: " << raw);
        REQUIRE(valid_utf8(out));
    }
}

TEST_CASE("string problems in a file are located on their line and entity", "[step][strings]") {
    const auto r = read_body("#1=A('ok');\n#2=B('x\\X2\\00\\X0\\');\n#3=C('\\X2\\00E9\\X0\\');\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    const Diagnostic& d = r.diagnostics[0];
    CHECK(d.kind == DiagnosticKind::invalid_string_encoding);
    CHECK(d.severity == Severity::error);
    CHECK(d.entity == EntityId{2});
    CHECK(d.line == kFirstDataLine + 1);
    CHECK(d.column == 12);  // the first bad group, after `#2=B('x\X2\`
    // The entity is kept, with what could be decoded.
    CHECK(r.entities.find(2)->parameter(0).as_string() == "x\xEF\xBF\xBD");
    CHECK(r.entities.find(3)->parameter(0).as_string() == "\xC3\xA9");
}
