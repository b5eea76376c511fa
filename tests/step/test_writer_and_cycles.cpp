// The canonical writer and the reference-cycle finder.
#include <catch2/catch.hpp>

#include <bit>
#include <charconv>
#include <random>

#include "brepscope/step/part21_writer.hpp"
#include "brepscope/step/reference_cycles.hpp"
#include "step_test_support.hpp"

using namespace step_test;

TEST_CASE("reals are written in Part 21 form and read back exactly", "[step][writer]") {
    CHECK(format_real(1.0) == "1.");
    CHECK(format_real(-0.0) == "-0.");
    CHECK(format_real(0.5) == "0.5");
    CHECK(format_real(-2.5e-3) == "-0.0025");
    CHECK(format_real(1e20) == "1.E+20");
    CHECK(format_real(1.5e-7) == "1.5E-07");
    CHECK(format_real(5e-324) == "5.E-324");
    std::mt19937_64 rng(11);
    for (int i = 0; i < 10000; ++i) {
        const double v = std::bit_cast<double>(rng());
        if (!std::isfinite(v))
            continue;
        const std::string text = format_real(v);
        const ReadResult r = read_body("#1=A(" + text + ");\n");
        REQUIRE(r.diagnostics.empty());
        REQUIRE(std::bit_cast<std::uint64_t>(r.entities.find(1)->parameter(0).as_real()) ==
                std::bit_cast<std::uint64_t>(v));
    }
}

TEST_CASE("every value form round-trips through the writer", "[step][writer]") {
    const std::string body =
        "#1=A(0,-5,1.,-2.5E-3,'it''s \\X2\\00E9\\X0\\',.T.,\"0F3A\",#2,$,*,(1,(2,())),"
        "LENGTH_MEASURE(2.5),T1(T2((1,2))));\n"
        "#2=(B(1)C('x'));\n";
    const ReadResult r = read_body(body);
    REQUIRE(r.diagnostics.empty());
    std::string out;
    for (Entity e : r.entities)
        write_entity(e, out);
    CHECK(out ==
          "#1=A(0,-5,1.,-0.0025,'it''s \\X2\\00E9\\X0\\',.T.,\"0F3A\",#2,$,*,(1,(2,())),"
          "LENGTH_MEASURE(2.5),T1(T2((1,2))));\n"
          "#2=(B(1)C('x'));\n");
}

TEST_CASE("reference cycles are found iteratively and reported with their path", "[step][cycles]") {
    const ReadResult r =
        read_body("#1=A(#2);\n#2=B((#3,#5));\n#3=C(#1);\n#4=D(#4);\n#5=E();\n#6=F(#5);\n");
    REQUIRE(r.diagnostics.empty());
    const auto cycles = find_reference_cycles(r.entities);
    REQUIRE(cycles.size() == 2);
    auto ids = [&](const ReferenceCycle& c) {
        std::vector<EntityId> v;
        for (EntityIndex i : c.path)
            v.push_back(r.entities[i].id());
        return v;
    };
    CHECK(ids(cycles[0]) == std::vector<EntityId>{1, 2, 3});
    CHECK(ids(cycles[1]) == std::vector<EntityId>{4});
    const Diagnostic d = to_diagnostic(cycles[0], r.entities, "c.stp");
    CHECK(d.kind == DiagnosticKind::reference_cycle);
    CHECK(d.entity == EntityId{1});
    CHECK(d.line == kFirstDataLine);
    CHECK(d.message == "reference cycle: #1 A -> #2 B -> #3 C -> #1 A");
    // From a root that cannot reach a cycle, none is found.
    const EntityIndex root = r.entities.find(6)->index();
    CHECK(find_reference_cycles(r.entities, std::span(&root, 1)).empty());
}

TEST_CASE("a million-entity reference chain is walked without recursion", "[step][cycles]") {
    std::string body;
    const int n = 1'000'000;
    body.reserve(static_cast<std::size_t>(n) * 16);
    for (int i = 1; i < n; ++i)
        body += "#" + std::to_string(i) + "=N(#" + std::to_string(i + 1) + ");\n";
    body += "#" + std::to_string(n) + "=N(#1);\n";
    const ReadResult r = read_body(body);
    REQUIRE(r.diagnostics.empty());
    const auto cycles = find_reference_cycles(r.entities);
    REQUIRE(cycles.size() == 1);
    CHECK(cycles[0].path.size() == static_cast<std::size_t>(n));
    const Diagnostic d = to_diagnostic(cycles[0], r.entities);
    CHECK(d.message.find("... -> #1000000 N -> #1 N") != std::string::npos);
}
