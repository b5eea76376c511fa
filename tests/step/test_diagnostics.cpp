// Syntax errors: exact messages, locations, and recovery that keeps the rest of the file.
#include <catch2/catch.hpp>

#include <filesystem>

#include "step_test_support.hpp"

using namespace step_test;

TEST_CASE("a missing ')' is named by parameter, entity and type", "[step][diagnostics]") {
    const auto r = read_body(
        "#1=VERTEX_POINT('',#2);\n"
        "#1234=ADVANCED_FACE('',(#1),#2;\n"
        "#2=CARTESIAN_POINT('',(0.,0.,0.));\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    const Diagnostic& d = r.diagnostics[0];
    CHECK(d.kind == DiagnosticKind::syntax_error);
    CHECK(d.severity == Severity::error);
    CHECK(d.message == "expected ',' or ')' after parameter 3 of #1234 ADVANCED_FACE, found ';'");
    CHECK(d.file == "test.stp");
    CHECK(d.line == kFirstDataLine + 1);
    CHECK(d.column == 31);
    CHECK(d.entity == EntityId{1234});
    CHECK(to_string(d) == "test.stp:9:31: error: #1234: " + d.message);
    // Recovery: the entities around it are read; the bad one is kept, marked malformed.
    REQUIRE(r.entities.size() == 3);
    const Entity bad = *r.entities.find(1234);
    CHECK(bad.is_malformed());
    CHECK(bad.type() == "ADVANCED_FACE");
    CHECK(bad.parameters().empty());
    CHECK(bad.line() == kFirstDataLine + 1);
    CHECK(r.entities.find(2)->parameter(1).as_list().size() == 3);
    CHECK(r.entities.find(1)->parameter(1).referenced_entity()->type() == "CARTESIAN_POINT");
}

TEST_CASE("each syntax error has its own exact message", "[step][diagnostics]") {
    struct Case {
        const char* entity;
        DiagnosticKind kind;
        const char* message;
        std::uint64_t column;
    };
    const Case cases[] = {
        {"#1=A(1,,2);", DiagnosticKind::syntax_error, "expected parameter 2 of #1 A, found ','", 8},
        {"#1=A((1,2);", DiagnosticKind::syntax_error,
         "expected ',' or ')' after parameter 1 of #1 A, found ';'", 11},
        {"#1=A(1,(2,3 4));", DiagnosticKind::syntax_error,
         "expected ',' or ')' after element 2 of parameter 2 of #1 A, found '4'", 13},
        {"#1=A(LENGTH_MEASURE(1,2));", DiagnosticKind::syntax_error,
         "expected ')' after the value of LENGTH_MEASURE(...) of parameter 1 of #1 A, found ','",
         22},
        {"#1=A(LENGTH_MEASURE());", DiagnosticKind::syntax_error,
         "expected the value of LENGTH_MEASURE(...) of parameter 1 of #1 A, found ')'", 21},
        {"#1=A(NAN);", DiagnosticKind::syntax_error,
         "expected '(' after the type name 'NAN' in parameter 1 of #1 A, found ')'", 9},
        {"#1=A(1.E);", DiagnosticKind::syntax_error,
         "expected exponent digits in the real '1.E' in parameter 1 of #1 A, found ')'", 9},
        {"#1=A(-);", DiagnosticKind::syntax_error,
         "expected a digit after the sign in parameter 1 of #1 A, found ')'", 7},
        {"#1=A(.T);", DiagnosticKind::syntax_error,
         "expected an enumeration like .T. in parameter 1 of #1 A, found '.T' then ')'", 6},
        {"#1=A(\"4F\");", DiagnosticKind::invalid_binary,
         "a binary starts with its count of unused bits, 0 to 3 (parameter 1 of #1 A)", 6},
        {"#1=A(\"0G\");", DiagnosticKind::invalid_binary,
         "expected a hexadecimal digit (0-9, A-F) or '\"' in the binary in parameter 1 of #1 A, "
         "found 'G'",
         8},
        {"#1=A(#);", DiagnosticKind::syntax_error,
         "expected digits after '#' in parameter 1 of #1 A, found ')'", 6},
        {"#1=A(@5);", DiagnosticKind::syntax_error, "expected parameter 1 of #1 A, found '@'", 6},
        {"#1=A(1)x;", DiagnosticKind::syntax_error,
         "expected ';' after the parameters of #1 A, found 'x'", 8},
        {"#1 A();", DiagnosticKind::syntax_error, "expected '=' after #1, found 'A'", 4},
        {"#=A();", DiagnosticKind::syntax_error,
         "expected digits after '#' in an entity name, found '='", 1},
        {"#1=();", DiagnosticKind::syntax_error, "the complex instance #1 has no partial instances",
         5},
        {"#1=(A()1);", DiagnosticKind::syntax_error,
         "expected a partial entity type or ')' in the complex instance #1 A, found '1'", 8},
        {"#1=A(1.E999);", DiagnosticKind::number_out_of_range,
         "real '1.E999' in parameter 1 of #1 A is beyond the range of a double", 6},
        {"#1=A(99999999999999999999);", DiagnosticKind::number_out_of_range,
         "integer '99999999999999999999' in parameter 1 of #1 A does not fit in 64 bits", 6},
        {"#1=A(9223372036854775808);", DiagnosticKind::number_out_of_range,
         "integer '9223372036854775808' in parameter 1 of #1 A does not fit in 64 bits", 6},
        {"#1=A('\x01');", DiagnosticKind::invalid_string_encoding,
         "control character 0x01 in a string; kept (parameter 1 of #1 A)", 7},
        {"ENDSECX;", DiagnosticKind::syntax_error,
         "expected an entity instance '#id=...' or ENDSEC;, found 'ENDSECX'", 1},
        {"\x01;", DiagnosticKind::syntax_error,
         "expected an entity instance '#id=...' or ENDSEC;, found byte 0x01", 1},
    };
    for (const Case& c : cases) {
        const auto r = read_body(std::string(c.entity) + "\n#7=OK();\n");
        INFO(c.entity << "\n" << dump(r));
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].kind == c.kind);
        CHECK(r.diagnostics[0].message == c.message);
        CHECK(r.diagnostics[0].line == kFirstDataLine);
        CHECK(r.diagnostics[0].column == c.column);
        // Whatever follows is still read.
        REQUIRE(r.entities.find(7).has_value());
        CHECK(r.entities.find(7)->type() == "OK");
    }
}

TEST_CASE("a lost ';' costs one entity, not the next", "[step][diagnostics]") {
    const auto r = read_body("#1=A(1)\n#2=B(2);\n#3=C(#1,#2);\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].message == "expected ';' after the parameters of #1 A, found '#'");
    CHECK(r.entities.find(1)->is_malformed());
    CHECK(r.entities.find(2)->parameter(0).as_integer() == 2);
    CHECK(r.entities.find(3)->parameter(0).referenced_entity()->id() == 1);
}

TEST_CASE("a ';' inside a string does not end recovery early", "[step][diagnostics]") {
    const auto r = read_body("#1=A(1 'x;y' ;\n#2=B();\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.entities.size() == 2);
    CHECK(r.entities.find(2)->type() == "B");
}

TEST_CASE("duplicate ids are reported; references use the first", "[step][diagnostics]") {
    const auto r = read_body("#1=A();\n#1=B();\n#2=C(#1);\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    const Diagnostic& d = r.diagnostics[0];
    CHECK(d.kind == DiagnosticKind::duplicate_id);
    CHECK(d.line == kFirstDataLine + 1);
    CHECK(d.entity == EntityId{1});
    CHECK(d.message == "duplicate entity id #1; references use the first definition, #1 A");
    CHECK(r.entities.size() == 3);
    CHECK(r.entities.find(1)->type() == "A");
    CHECK(r.entities.find(2)->parameter(0).referenced_entity()->type() == "A");
}

TEST_CASE("dangling references are reported once per entity and id", "[step][diagnostics]") {
    const auto r = read_body("#1=A(#99,(#99,#98),#1);\n#2=B(#99);\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 3);
    for (const Diagnostic& d : r.diagnostics)
        CHECK(d.kind == DiagnosticKind::dangling_reference);
    CHECK(r.diagnostics[0].message == "#1 A refers to #99, which is not defined");
    CHECK(r.diagnostics[1].message == "#1 A refers to #98, which is not defined");
    CHECK(r.diagnostics[2].message == "#2 B refers to #99, which is not defined");
    CHECK(r.diagnostics[2].line == kFirstDataLine + 1);
    const Value v = r.entities.find(1)->parameter(0);
    CHECK(v.is_reference());
    CHECK(v.reference_id() == 99);
    CHECK_FALSE(v.referenced_entity().has_value());
    CHECK(r.entities.find(1)->parameter(2).referenced_entity()->id() == 1);
}

TEST_CASE("missing or ill-typed header entities", "[step][diagnostics]") {
    const std::string file =
        "ISO-10303-21;\nHEADER;\nFILE_NAME('n',42,(''),(''),'','','');\nENDSEC;\n"
        "DATA;\n#1=A();\nENDSEC;\nEND-ISO-10303-21;\n";
    const auto r = read_part21(file);
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 3);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::header_error);
    CHECK(r.diagnostics[0].severity == Severity::warning);
    CHECK(r.diagnostics[0].message == "FILE_NAME: time_stamp should be a string, not integer");
    CHECK(r.diagnostics[0].line == 3);
    CHECK(r.diagnostics[1].message == "the HEADER section has no FILE_DESCRIPTION");
    CHECK(r.diagnostics[1].severity == Severity::error);
    CHECK(r.diagnostics[2].message == "the HEADER section has no FILE_SCHEMA");
    CHECK(r.header.name == "n");
    CHECK(r.entities.size() == 1);
}

TEST_CASE("section structure errors are recovered from", "[step][diagnostics]") {
    SECTION("HEADER not closed before DATA") {
        const auto r = read_part21(
            "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),"
            "'','','');\nFILE_SCHEMA(('X'));\nDATA;\n#1=A();\nENDSEC;\nEND-ISO-10303-21;\n");
        INFO(dump(r));
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].message == "the HEADER section is not closed by ENDSEC;");
        CHECK(r.diagnostics[0].line == 6);
        CHECK(r.entities.size() == 1);
        CHECK(r.header.schemas.size() == 1);
    }
    SECTION("DATA not closed before END-ISO-10303-21") {
        const auto r = read_part21(std::string(kHeader) + "#1=A();\nEND-ISO-10303-21;\n");
        INFO(dump(r));
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].message == "the DATA section is not closed by ENDSEC;");
        CHECK(r.entities.size() == 1);
    }
    SECTION("no HEADER at all") {
        const auto r = read_part21("ISO-10303-21;\nDATA;\n#1=A();\nENDSEC;\nEND-ISO-10303-21;\n");
        INFO(dump(r));
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].kind == DiagnosticKind::header_error);
        CHECK(r.diagnostics[0].message == "no HEADER section before the first DATA section");
        CHECK(r.entities.size() == 1);
    }
    SECTION("the first line is missing") {
        const auto r = read_part21(wrap("#1=A();\n").substr(14));
        INFO(dump(r));
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].kind == DiagnosticKind::not_step);
        CHECK(r.entities.size() == 1);
    }
}

TEST_CASE("diagnostics beyond the limit are counted, not kept", "[step][diagnostics]") {
    std::string body;
    for (int i = 1; i <= 50; ++i)
        body += "#" + std::to_string(i) + "=A(,);\n";
    ReadOptions options;
    options.max_diagnostics = 10;
    const auto r = read_body(body, options);
    REQUIRE(r.diagnostics.size() == 11);
    CHECK(r.diagnostics[9].entity == EntityId{10});
    CHECK(r.diagnostics[10].kind == DiagnosticKind::too_many_diagnostics);
    CHECK(r.diagnostics[10].message == "40 further diagnostics were not kept (limit 10)");
    CHECK(r.suppressed_diagnostics == 40);
    CHECK(r.entities.size() == 50);
    CHECK(r.has_errors());
}

TEST_CASE("errors can be raised as a ReadError carrying the diagnostics", "[step][diagnostics]") {
    const auto bad = read_body("#1=A(,);\n#2=B(,);\n");
    try {
        bad.throw_if_errors();
        FAIL("no exception");
    } catch (const ReadError& e) {
        CHECK(e.diagnostics.size() == 2);
        CHECK(std::string(e.what()) ==
              "test.stp:8:6: error: #1: expected parameter 1 of #1 A, found ',' (and 1 more "
              "errors)");
    }
    const auto warned = read_body("#1=A(1E5);\n");
    REQUIRE(warned.diagnostics.size() == 1);
    CHECK(warned.diagnostics[0].severity == Severity::warning);
    CHECK(warned.entities.find(1)->parameter(0).as_real() == 1e5);
    CHECK_NOTHROW(warned.throw_if_errors());
}

TEST_CASE("files that cannot be read give an io_error", "[step][diagnostics]") {
    const auto missing = read_file("/nonexistent/brepscope/part.stp");
    REQUIRE(missing.diagnostics.size() == 1);
    CHECK(missing.diagnostics[0].kind == DiagnosticKind::io_error);
    CHECK(missing.diagnostics[0].file == "/nonexistent/brepscope/part.stp");
    CHECK(missing.diagnostics[0].message.find("No such file") != std::string::npos);
    const auto dir = read_file(std::filesystem::temp_directory_path());
    REQUIRE(dir.diagnostics.size() == 1);
    CHECK(dir.diagnostics[0].kind == DiagnosticKind::io_error);
}

TEST_CASE("an empty input is not a STEP file", "[step][diagnostics]") {
    const auto r = read_part21("");
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::not_step);
    CHECK(r.diagnostics[0].message ==
          "not a STEP file: expected 'ISO-10303-21;' at the start, found the end of the input");
    CHECK(r.entities.empty());
}
