// Every Part 21 value form, read exactly.
#include <catch2/catch.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "brepscope/step/entity_table.hpp"
#include "step_test_support.hpp"

using namespace step_test;

namespace {

// Parameters of the single entity #1 in `body`, asserting a clean read.
struct One {
    ReadResult r;
    Entity e() const { return *r.entities.find(1); }
    Value p(std::size_t i) const { return e().parameter(i); }
};

One one(std::string_view body) {
    One o{read_body(body)};
    INFO(dump(o.r));
    REQUIRE(o.r.diagnostics.empty());
    REQUIRE(o.r.entities.find(1).has_value());
    return o;
}

}  // namespace

TEST_CASE("integers: signs, zero and the full 64-bit range", "[step][values]") {
    const auto o =
        one("#1=X(0,-5,+7,42,9223372036854775807,-9223372036854775808,140737488355327,"
            "140737488355328,-140737488355328,-140737488355329);\n");
    const std::int64_t expected[] = {0,
                                     -5,
                                     7,
                                     42,
                                     std::numeric_limits<std::int64_t>::max(),
                                     std::numeric_limits<std::int64_t>::min(),
                                     (std::int64_t{1} << 47) - 1,
                                     std::int64_t{1} << 47,
                                     -(std::int64_t{1} << 47),
                                     -(std::int64_t{1} << 47) - 1};
    REQUIRE(o.e().parameters().size() == 10);
    for (std::size_t i = 0; i < 10; ++i) {
        CHECK(o.p(i).kind() == ValueKind::integer);
        CHECK(o.p(i).as_integer() == expected[i]);
        CHECK(o.p(i).as_number() == static_cast<double>(expected[i]));
    }
}

TEST_CASE("reals in every form parse to the correctly rounded double", "[step][values]") {
    const auto o =
        one("#1=X(1.,-2.5E-3,1.E+2,0.E+000,-0.,1.5e3,+3.25,0.30000000000000004,"
            "1.7976931348623157E308,4.9E-324,1.E-400,123456789012345678901234567890.,"
            "0.000000000000000000000000000001,2.2250738585072014E-308);\n");
    const double expected[] = {1.0,
                               -2.5e-3,
                               100.0,
                               0.0,
                               -0.0,
                               1500.0,
                               3.25,
                               0.30000000000000004,
                               1.7976931348623157e308,
                               4.9e-324,
                               0.0,
                               123456789012345678901234567890.0,
                               1e-30,
                               2.2250738585072014e-308};
    REQUIRE(o.e().parameters().size() == std::size(expected));
    for (std::size_t i = 0; i < std::size(expected); ++i) {
        INFO("parameter " << i);
        CHECK(o.p(i).kind() == ValueKind::real);
        CHECK(std::bit_cast<std::uint64_t>(o.p(i).as_real()) ==
              std::bit_cast<std::uint64_t>(expected[i]));
    }
}

TEST_CASE("random doubles survive %.17g, %.6E and %g text bit for bit", "[step][values]") {
    std::mt19937_64 rng(2024);
    std::uniform_int_distribution<std::uint64_t> bits;
    std::uniform_real_distribution<double> unit(-1000.0, 1000.0);
    std::string body = "#1=X(";
    std::vector<double> want;
    for (int i = 0; i < 3000; ++i) {
        double v = i % 3 == 0 ? unit(rng) : std::bit_cast<double>(bits(rng));
        if (!std::isfinite(v))
            continue;
        char buf[64];
        const char* format = i % 3 == 0 ? "%.6E" : (i % 3 == 1 ? "%.17E" : "%.17g");
        std::snprintf(buf, sizeof buf, format, v);
        std::string text = buf;
        // Part 21 needs a decimal point: 1E5 -> 1.E5.
        const std::size_t e = text.find_first_of("eE");
        if (text.find('.') == std::string::npos)
            text.insert(e == std::string::npos ? text.size() : e, ".");
        double exact = 0;
        std::from_chars(text.data(), text.data() + text.size(), exact);
        if (!want.empty())
            body += ',';
        body += text;
        want.push_back(exact);
    }
    body += ");\n";
    const auto o = one(body);
    const List p = o.e().parameters();
    REQUIRE(p.size() == want.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < want.size(); ++i)
        mismatches +=
            std::bit_cast<std::uint64_t>(p[i].as_real()) != std::bit_cast<std::uint64_t>(want[i]);
    CHECK(mismatches == 0);
}

TEST_CASE("strings, enumerations, binaries, omitted and derived values", "[step][values]") {
    const auto o = one("#1=X('',  'it''s', .T., .MILLI., .f., \"0F3A\", \"2\", $, *);\n");
    CHECK(o.p(0).as_string().empty());
    CHECK(o.p(1).as_string() == "it's");
    CHECK(o.p(2).as_enumeration() == "T");
    CHECK(o.p(2).as_logical() == Logical::true_value);
    CHECK(o.p(3).as_enumeration() == "MILLI");
    CHECK_FALSE(o.p(3).as_logical().has_value());
    CHECK(o.p(4).as_enumeration() == "F");  // case-folded
    CHECK(o.p(4).as_logical() == Logical::false_value);
    CHECK(o.p(5).kind() == ValueKind::binary);
    CHECK(o.p(5).as_binary() == "0F3A");
    CHECK(o.p(6).as_binary() == "2");
    CHECK(o.p(7).is_omitted());
    CHECK(o.p(8).is_derived());
    CHECK(o.r.entities.symbol("MILLI").has_value());
    CHECK(o.p(3).enumeration_symbol() == *o.r.entities.symbol("MILLI"));
}

TEST_CASE("long and short logical forms", "[step][values]") {
    const auto o = one("#1=X(.TRUE.,.FALSE.,.U.,.UNKNOWN.);\n");
    CHECK(o.p(0).as_logical() == Logical::true_value);
    CHECK(o.p(1).as_logical() == Logical::false_value);
    CHECK(o.p(2).as_logical() == Logical::unknown);
    CHECK(o.p(3).as_logical() == Logical::unknown);
}

TEST_CASE("references resolve forwards and backwards in O(1)", "[step][values]") {
    const auto r = read_body(
        "#10=A(#30,#20);\n"
        "#20=B(#10);\n"
        "#30=C((#20,#10),#10);\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    const Entity a = *r.entities.find(10);
    CHECK(a.parameter(0).reference_id() == 30);
    REQUIRE(a.parameter(0).referenced_entity().has_value());
    CHECK(a.parameter(0).referenced_entity()->type() == "C");
    CHECK(a.parameter(1).referenced_entity()->id() == 20);
    const Entity c = *r.entities.find(30);
    CHECK(c.parameter(0).as_list()[1].referenced_entity()->type() == "A");
    CHECK(*c.parameter(1).referenced_index() == a.index());
    CHECK_FALSE(r.entities.find(11).has_value());
    CHECK_FALSE(r.entities.find(0).has_value());
}

TEST_CASE("sparse huge ids use the hash index", "[step][values]") {
    const auto r = read_body(
        "#9000000000000000000=A(#5);\n"
        "#5=B(#9000000000000000000,#281474976710656);\n"
        "#281474976710656=C();\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    const Entity b = *r.entities.find(5);
    CHECK(b.parameter(0).reference_id() == 9000000000000000000ULL);
    CHECK(b.parameter(0).referenced_entity()->type() == "A");
    CHECK(b.parameter(1).reference_id() == 281474976710656ULL);  // 2^48: a wide reference
    CHECK(b.parameter(1).referenced_entity()->type() == "C");
    CHECK(r.entities.find(9000000000000000000ULL)->parameter(0).referenced_entity()->id() == 5);
}

TEST_CASE("nested lists, empty lists and O(1) element access", "[step][values]") {
    const auto o = one("#1=X((1,2),(3,(4,(5,()))),(),((((6)))));\n");
    const List p = o.e().parameters();
    REQUIRE(p.size() == 4);
    CHECK(p[0].as_list().size() == 2);
    CHECK(p[0].as_list()[1].as_integer() == 2);
    const List deep = p[1].as_list()[1].as_list()[1].as_list();
    CHECK(deep[0].as_integer() == 5);
    CHECK(deep[1].as_list().empty());
    CHECK(p[2].as_list().empty());
    CHECK(p[3].as_list()[0].as_list()[0].as_list()[0].as_list()[0].as_integer() == 6);
    int sum = 0;
    for (Value v : p[0].as_list())
        sum += static_cast<int>(v.as_integer());
    CHECK(sum == 3);
}

TEST_CASE("typed parameters, nested and holding lists", "[step][values]") {
    const auto o =
        one("#1=X(LENGTH_MEASURE(2.5),POSITIVE_LENGTH_MEASURE(LENGTH_MEASURE(1.)),"
            "LIST_OF_REAL((1.,2.)),DESCRIPTIVE_MEASURE('x'), Count_Measure ( 3 ));\n");
    CHECK(o.p(0).kind() == ValueKind::typed);
    CHECK(o.p(0).typed_name() == "LENGTH_MEASURE");
    CHECK(o.p(0).typed_value().as_real() == 2.5);
    CHECK(o.p(1).typed_value().typed_name() == "LENGTH_MEASURE");
    CHECK(o.p(1).typed_value().typed_value().as_real() == 1.0);
    CHECK(o.p(2).typed_value().as_list()[1].as_real() == 2.0);
    CHECK(o.p(3).typed_value().as_string() == "x");
    CHECK(o.p(4).typed_name() == "COUNT_MEASURE");
    CHECK(o.p(4).typed_value().as_integer() == 3);
}

TEST_CASE("complex instances keep every partial and its parameters", "[step][values]") {
    const auto r = read_body(
        "#5=(BOUNDED_CURVE() B_SPLINE_CURVE(2,(#6,#7,#8),.UNSPECIFIED.,.F.,.F.)\n"
        "B_SPLINE_CURVE_WITH_KNOTS((3,3),(0.,1.),.UNSPECIFIED.) CURVE()\n"
        "GEOMETRIC_REPRESENTATION_ITEM() RATIONAL_B_SPLINE_CURVE((1.,0.5,1.))\n"
        "REPRESENTATION_ITEM(''));\n"
        "#6=CARTESIAN_POINT('',(0.,0.,0.));\n#7=CARTESIAN_POINT('',(1.,1.,0.));\n"
        "#8=CARTESIAN_POINT('',(2.,0.,0.));\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    const Entity e = *r.entities.find(5);
    CHECK(e.is_complex());
    CHECK(e.partial_count() == 7);
    CHECK(e.type() == "BOUNDED_CURVE");
    CHECK(e.parameters().empty());
    CHECK(e.partial(1).type_name == "B_SPLINE_CURVE");
    CHECK(e.partial(1).parameters[0].as_integer() == 2);
    CHECK(e.partial(1).parameters[1].as_list()[2].referenced_entity()->id() == 8);
    const auto rational = e.find_partial("RATIONAL_B_SPLINE_CURVE");
    REQUIRE(rational.has_value());
    CHECK(rational->parameters[0].as_list()[1].as_real() == 0.5);
    CHECK_FALSE(e.find_partial("SURFACE").has_value());
    CHECK(e.partial(6).parameters[0].as_string().empty());
    const auto counts = r.entities.type_counts();
    REQUIRE(counts.size() == 2);
    CHECK(counts[0].first ==
          "(BOUNDED_CURVE B_SPLINE_CURVE B_SPLINE_CURVE_WITH_KNOTS CURVE "
          "GEOMETRIC_REPRESENTATION_ITEM RATIONAL_B_SPLINE_CURVE REPRESENTATION_ITEM)");
    CHECK(counts[1] == std::pair<std::string, std::size_t>("CARTESIAN_POINT", 3));
}

TEST_CASE("user-defined keywords and lower-case names", "[step][values]") {
    const auto r = read_body("#1=!MY_ENTITY(!MY_TYPE(1));\n#2=cartesian_point('',(0.,1.,2.));\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    CHECK(r.entities.find(1)->type() == "!MY_ENTITY");
    CHECK(r.entities.find(1)->parameter(0).typed_name() == "!MY_TYPE");
    CHECK(r.entities.find(2)->type() == "CARTESIAN_POINT");
}

TEST_CASE("asking a value for the wrong kind throws a ValueKindError", "[step][values]") {
    const auto o = one("#1=X(1,2.,'s',#1,(1));\n");
    CHECK_THROWS_AS(o.p(0).as_real(), ValueKindError);
    CHECK(o.p(0).as_number() == 1.0);  // EXPRESS NUMBER accepts integers
    CHECK_THROWS_AS(o.p(1).as_integer(), ValueKindError);
    CHECK_THROWS_AS(o.p(2).as_list(), ValueKindError);
    CHECK_THROWS_AS(o.p(3).as_string(), ValueKindError);
    CHECK_THROWS_AS(o.p(4).as_enumeration(), ValueKindError);
    CHECK_THROWS_AS(o.p(4).typed_name(), ValueKindError);
    CHECK_THROWS_AS(o.e().parameter(5), std::out_of_range);
    try {
        (void)o.p(2).as_real();
    } catch (const ValueKindError& e) {
        CHECK(e.expected == ValueKind::real);
        CHECK(e.actual == ValueKind::string);
        CHECK(std::string(e.what()) == "expected real, found string");
    }
}

TEST_CASE("entities iterate in file order with their source lines", "[step][values]") {
    const auto r = read_body("#3=A();\n\n#1=B();  #2=C(\n1);\n");
    REQUIRE(r.diagnostics.empty());
    REQUIRE(r.entities.size() == 3);
    std::vector<std::pair<EntityId, std::uint32_t>> seen;
    for (Entity e : r.entities)
        seen.emplace_back(e.id(), e.line());
    CHECK(seen == std::vector<std::pair<EntityId, std::uint32_t>>{
                      {3, kFirstDataLine}, {1, kFirstDataLine + 2}, {2, kFirstDataLine + 2}});
    CHECK(r.entities[0].index() == 0);
    CHECK_THROWS_AS(r.entities.at(3), std::out_of_range);
}
