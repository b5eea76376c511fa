// The exchange structure: header, sections, comments, line ends.
#include <catch2/catch.hpp>

#include "brepscope/step/schema.hpp"
#include "step_test_support.hpp"

using namespace step_test;

TEST_CASE("the header's three entities are decoded and schema names parsed", "[step][structure]") {
    const std::string file =
        "ISO-10303-21;\n"
        "HEADER;\n"
        "FILE_DESCRIPTION(('a part','second line'),'2;1');\n"
        "FILE_NAME('p\\X2\\00E9\\X0\\ce.stp','2019-05-24T09:14:03',('Ann','Bob'),('ACME'),\n"
        "  'ST-DEVELOPER v16','SolidWorks 2018','none');\n"
        "FILE_SCHEMA(('AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF { 1 0 10303 442 1 1 4 }',"
        "'CONFIG_CONTROL_DESIGN'));\n"
        "ENDSEC;\nDATA;\n#1=A();\nENDSEC;\nEND-ISO-10303-21;\n";
    const ReadResult r = read_part21(file);
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    const Header& h = r.header;
    CHECK(h.has_file_description);
    CHECK(h.has_file_name);
    CHECK(h.has_file_schema);
    CHECK(h.description == std::vector<std::string>{"a part", "second line"});
    CHECK(h.implementation_level == "2;1");
    CHECK(h.name ==
          "p\xC3\xA9"
          "ce.stp");
    CHECK(h.time_stamp == "2019-05-24T09:14:03");
    CHECK(h.author == std::vector<std::string>{"Ann", "Bob"});
    CHECK(h.organization == std::vector<std::string>{"ACME"});
    CHECK(h.preprocessor_version == "ST-DEVELOPER v16");
    CHECK(h.originating_system == "SolidWorks 2018");
    CHECK(h.authorization == "none");
    REQUIRE(h.schemas.size() == 2);
    CHECK(h.schemas[0].name == "AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF");
    CHECK(h.schemas[0].object_identifier == "{ 1 0 10303 442 1 1 4 }");
    CHECK(h.schemas[1].name == "CONFIG_CONTROL_DESIGN");
    CHECK(h.schemas[1].object_identifier.empty());
    CHECK(is_supported_schema(h.schemas[0].name));
    CHECK_FALSE(is_supported_schema("IFC4"));
    CHECK(r.entities.size() == 1);
}

TEST_CASE("several DATA sections share one id space, with edition 3 section parameters",
          "[step][structure]") {
    const std::string file = std::string(kHeader) +
                             "#1=A(#3);\nENDSEC;\n"
                             "DATA('second',('AUTOMOTIVE_DESIGN'));\n#3=B(#1);\nENDSEC;\n"
                             "DATA;\n#4=C(#1,#3);\nENDSEC;\nEND-ISO-10303-21;\n";
    const ReadResult r = read_part21(file);
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    REQUIRE(r.entities.size() == 3);
    CHECK(r.entities.find(1)->parameter(0).referenced_entity()->type() == "B");
    CHECK(r.entities.find(3)->parameter(0).referenced_entity()->type() == "A");
    CHECK(r.entities.find(4)->parameter(1).referenced_entity()->id() == 3);
    CHECK(r.entities.find(3)->line() == kFirstDataLine + 3);
}

TEST_CASE("comments are skipped anywhere between tokens", "[step][structure]") {
    const std::string file =
        "/* leading */ISO-10303-21/*a*/;\n"
        "HEADER/*b*/;/*c*/\n"
        "FILE_DESCRIPTION(/*d*/('x')/*e*/,'2;1')/*f*/;\n"
        "FILE_NAME('n','t',(''),(''),'','','');\n"
        "/* a\nmulti-line ** comment * / */FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\n"
        "ENDSEC;\nDATA;\n"
        "/**/#1/**/=/**/A/**/(/**/1/**/,/**/'not /* a comment */'/**/,(/*x*/2/*y*/)/**/)/**/;\n"
        "#2=(/*p*/B(/**/)/*q*/C(#1)/*r*/);/* end of line */\n"
        "ENDSEC;/**/END-ISO-10303-21;/* trailing comment */\n";
    const ReadResult r = read_part21(file);
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    const Entity a = *r.entities.find(1);
    REQUIRE(a.parameters().size() == 3);
    CHECK(a.parameter(0).as_integer() == 1);
    CHECK(a.parameter(1).as_string() == "not /* a comment */");
    CHECK(a.parameter(2).as_list()[0].as_integer() == 2);
    const Entity b = *r.entities.find(2);
    CHECK(b.partial_count() == 2);
    CHECK(b.partial(1).parameters[0].referenced_entity()->id() == 1);
    CHECK(a.line() == 9);
    CHECK(b.line() == 10);
}

TEST_CASE("LF, CRLF and lone CR line ends all count lines", "[step][structure]") {
    for (const std::string eol : {"\n", "\r\n", "\r"}) {
        std::string file;
        for (char c : wrap("#1=A();\n\n#2=B('wrapped\nstring');\n#3=C();\n")) {
            if (c == '\n')
                file += eol;
            else
                file += c;
        }
        const ReadResult r = read_part21(file);
        INFO("eol size " << eol.size() << "\n" << dump(r));
        REQUIRE(r.diagnostics.empty());
        CHECK(r.entities.find(1)->line() == kFirstDataLine);
        CHECK(r.entities.find(2)->line() == kFirstDataLine + 2);
        CHECK(r.entities.find(3)->line() == kFirstDataLine + 4);
        CHECK(r.entities.find(2)->parameter(0).as_string() == "wrappedstring");
    }
}

TEST_CASE("a diagnostic's column counts bytes from the start of its line", "[step][structure]") {
    const ReadResult r = read_part21(wrap("#1=A();\r\n   #2=B(1 2);\r\n"));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].line == kFirstDataLine + 1);
    CHECK(r.diagnostics[0].column == 11);  // the `2`
    CHECK(r.diagnostics[0].entity == EntityId{2});
}

TEST_CASE("unsupported sections are skipped with a warning; trailing data is noted",
          "[step][structure]") {
    const std::string file = std::string(kHeader) +
                             "#1=A();\nENDSEC;\n"
                             "ANCHOR;\n<a>=#1;\nENDSEC;\n"
                             "DATA;\n#2=B();\nENDSEC;\nEND-ISO-10303-21;\ngarbage after the end";
    const ReadResult r = read_part21(file);
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 2);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::unsupported_section);
    CHECK(r.diagnostics[0].severity == Severity::warning);
    CHECK(r.diagnostics[0].line == kFirstDataLine + 2);
    CHECK(r.diagnostics[1].kind == DiagnosticKind::trailing_data);
    CHECK(r.diagnostics[1].line == kFirstDataLine + 9);
    CHECK(r.error_count() == 0);
    CHECK(r.entities.size() == 2);
}

TEST_CASE("an empty DATA section and an empty file body are fine", "[step][structure]") {
    const ReadResult r = read_body("");
    INFO(dump(r));
    CHECK(r.diagnostics.empty());
    CHECK(r.entities.empty());
    CHECK(r.header.schemas.size() == 1);
}

TEST_CASE("the schema names brepscope reads", "[step][structure]") {
    CHECK(is_supported_schema("AUTOMOTIVE_DESIGN"));
    CHECK(is_supported_schema("config_control_design"));
    CHECK(parse_schema_name("AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }").name ==
          "AUTOMOTIVE_DESIGN");
    CHECK(parse_schema_name("  X{1 2}").object_identifier == "{1 2}");
}
