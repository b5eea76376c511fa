// The real files of ../shared/corpus/step: read cleanly, counted independently.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "brepscope/step/part21_writer.hpp"
#include "brepscope/step/reference_cycles.hpp"
#include "brepscope/step/schema.hpp"
#include "step_test_support.hpp"

using namespace step_test;

namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Lines that start an entity instance, `#12=` or `#12 = `, counted with a regex: an
// algorithm independent of the reader's.
std::size_t count_instance_lines(const std::string& text) {
    static const std::regex start(R"(^#[0-9]+ *=)");
    std::size_t n = 0;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (std::regex_search(line, start))
            ++n;
    return n;
}

std::size_t count_type(const EntityTable& t, const std::string& type) {
    for (const auto& [name, n] : t.type_counts())
        if (name == type)
            return n;
    return 0;
}

std::size_t count_complex(const EntityTable& t) {
    std::size_t n = 0;
    for (Entity e : t)
        n += e.is_complex();
    return n;
}

}  // namespace

TEST_CASE("every corpus file reads with zero diagnostics", "[step][corpus]") {
    const auto dir = corpus_dir();
    if (!dir) {
        WARN("SKIP: ../shared/corpus/step not found next to the project");
        return;
    }
    const auto files = corpus_files(*dir);
    CHECK(files.size() == 33);
    std::size_t entities = 0;
    for (const auto& f : files) {
        const ReadResult r = read_file(f);
        INFO(f.filename().string() << "\n" << dump(r));
        CHECK(r.diagnostics.empty());
        CHECK(r.entities.size() == count_instance_lines(slurp(f)));
        REQUIRE_FALSE(r.header.schemas.empty());
        CHECK(is_supported_schema(r.header.schemas[0].name));
        for (Entity e : r.entities)
            CHECK_FALSE(e.is_malformed());
        entities += r.entities.size();
    }
    CHECK(entities > 400'000);
}

TEST_CASE("entity counts per type match grep on two corpus files", "[step][corpus]") {
    const auto dir = corpus_dir();
    if (!dir) {
        WARN("SKIP: ../shared/corpus/step not found next to the project");
        return;
    }
    // Counts from `grep -c '= *TYPE(' file` (and `grep -c '^#[0-9]* *='` for the total;
    // complex instances: lines `#n = (`).
    struct Expected {
        const char* file;
        std::size_t total;
        std::size_t complex;
        std::map<std::string, std::size_t> types;
    };
    const Expected expected[] = {
        {"as1-oc-214.stp",
         6425,
         403,
         {{"CARTESIAN_POINT", 3506},
          {"DIRECTION", 288},
          {"ADVANCED_FACE", 53},
          {"EDGE_CURVE", 126},
          {"ORIENTED_EDGE", 252},
          {"VERTEX_POINT", 84},
          {"B_SPLINE_CURVE_WITH_KNOTS", 112},
          {"CIRCLE", 0},
          {"PLANE", 25},
          {"AXIS2_PLACEMENT_3D", 39}}},
        {"nist_ctc_01_asme1_ap242-e1.stp",
         4350,
         67,
         {{"CARTESIAN_POINT", 395},
          {"DIRECTION", 46},
          {"ADVANCED_FACE", 117},
          {"EDGE_CURVE", 318},
          {"ORIENTED_EDGE", 636},
          {"VERTEX_POINT", 206},
          {"B_SPLINE_CURVE_WITH_KNOTS", 14},
          {"CIRCLE", 90},
          {"PLANE", 79},
          {"CYLINDRICAL_SURFACE", 57},
          {"AXIS2_PLACEMENT_3D", 257}}},
    };
    for (const Expected& e : expected) {
        const ReadResult r = read_file(*dir / e.file);
        INFO(e.file);
        REQUIRE(r.diagnostics.empty());
        CHECK(r.entities.size() == e.total);
        CHECK(count_complex(r.entities) == e.complex);
        for (const auto& [type, n] : e.types) {
            INFO(type);
            CHECK(count_type(r.entities, type) == n);
        }
    }
    // Spot values, read by eye from the files.
    const ReadResult as1 = read_file(*dir / "as1-oc-214.stp");
    const Entity p16 = *as1.entities.find(16);
    CHECK(p16.type() == "CARTESIAN_POINT");
    CHECK(p16.line() == 27);  // grep -n '^#16 ' as1-oc-214.stp
    CHECK(p16.parameter(1).as_list()[0].as_real() == -10.0);
    CHECK(p16.parameter(1).as_list()[1].as_real() == 75.0);
    CHECK(as1.entities.find(7)->parameter(3).as_list()[0].referenced_entity()->type() ==
          "PRODUCT_CONTEXT");
    CHECK(as1.header.schemas[0].name == "AUTOMOTIVE_DESIGN");
    CHECK(as1.header.originating_system == "Open CASCADE 6.1");
    const Entity units = *as1.entities.find(32);
    CHECK(units.is_complex());
    CHECK(units.find_partial("SI_UNIT")->parameters[0].as_enumeration() == "MILLI");
}

TEST_CASE("corpus files write back canonically and deterministically", "[step][corpus]") {
    const auto dir = corpus_dir();
    if (!dir) {
        WARN("SKIP: ../shared/corpus/step not found next to the project");
        return;
    }
    for (const auto& f : corpus_files(*dir)) {
        INFO(f.filename().string());
        const ReadResult a = read_file(f);
        const std::string text = write_part21(a.header, a.entities);
        const ReadResult b = read_part21(text, "rewritten");
        INFO(dump(b));
        REQUIRE(b.diagnostics.empty());
        REQUIRE(b.entities.size() == a.entities.size());
        CHECK(write_part21(b.header, b.entities) == text);
        CHECK(write_part21(read_file(f).header, read_file(f).entities) == text);
    }
}

TEST_CASE("corpus files have no reference cycles", "[step][corpus]") {
    const auto dir = corpus_dir();
    if (!dir) {
        WARN("SKIP: ../shared/corpus/step not found next to the project");
        return;
    }
    for (const auto& f : corpus_files(*dir)) {
        const ReadResult r = read_file(f);
        INFO(f.filename().string());
        CHECK(find_reference_cycles(r.entities).empty());
    }
}
