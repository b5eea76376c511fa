#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "analyze.hpp"
#include "cli/cli_run.hpp"
#include "symmetry.hpp"

namespace {

using cli_test::fixture_file;
using cli_test::Run;

Run run(const std::vector<std::string>& args) {
    return cli_test::run_command(brepscope::cli::run_symmetry, args);
}

}  // namespace

TEST_CASE("brepscope symmetry: usage errors exit 2, unreadable files 1", "[symmetry][cli]") {
    CHECK(run({}).rc == 2);
    CHECK(run({"--frobnicate", "x.stp"}).rc == 2);
    CHECK(run({"x.stp", "--axis"}).rc == 2);
    for (const std::string bad :
         {"1,2,3", "0,0,0,0,0,0", "a,b,c,d,e,f", "0,0,0,0,0,1,7", "nan,0,0,0,0,1"}) {
        const Run r = run({"x.stp", "--axis", bad});
        CHECK(r.rc == 2);
        CHECK(r.err.find("bad axis") != std::string::npos);
    }
    const Run missing = run({"/nonexistent/part.stp"});
    CHECK(missing.rc == 1);
    CHECK(missing.err.find("no B-Rep solid") != std::string::npos);
}

TEST_CASE("brepscope symmetry: an axis direction of any finite size is normalised",
          "[symmetry][cli]") {
    // Its norm overflows (1e308) or underflows (1e-320), its direction does not.
    using brepscope::Axis;
    using brepscope::Vector3;
    std::optional<Axis> axis;
    REQUIRE(brepscope::cli::parse_axis_arg("0,0,0,0,0,1e308", axis));
    REQUIRE(axis.has_value());
    CHECK((axis->direction - Vector3::UnitZ()).norm() < 1e-15);
    REQUIRE(brepscope::cli::parse_axis_arg("1,2,3,-1e308,0,-1e308", axis));
    CHECK((axis->direction - Vector3(-1, 0, -1).normalized()).norm() < 1e-15);
    REQUIRE(brepscope::cli::parse_axis_arg("0,0,0,1e-320,0,0", axis));
    CHECK((axis->direction - Vector3::UnitX()).norm() < 1e-15);
}

TEST_CASE("brepscope symmetry --json on the 12-hole flange", "[symmetry][cli]") {
    const auto file = fixture_file("flange_12");
    if (!std::filesystem::exists(file)) {
        WARN("flange_12.step not generated: skipped");
        return;
    }
    const Run r = run({file.string(), "--json"});
    REQUIRE(r.rc == 0);
    for (const char* key :
         {"\"file\": ",
          "\"axis\": {\"origin\": [0, 0, 0], \"direction\": [0, 0, 1], \"source\": \"auto\"",
          "\"dominant\": true, \"symmetric_fraction\": 1}", "\"solids\": [{\"index\": 0",
          "\"faces\": [{\"id\": 0, \"step_id\": ", "\"class\": \"pseudo_axisymmetric\"",
          "\"class\": \"cyclic\"", "\"groups\": [{\"n\": 12, \"step_deg\": 30",
          "\"full_circle\": true", "\"patterns\": [{\"n\": 12", "\"instances\": [[",
          "\"shared_edges\": 0", "\"span_deg\": ", "\"cut_angles_deg\": [", "\"interactions\": []",
          "\"area_fraction\": {\"axisymmetric\": ", "\"pseudo_axisymmetric\": ",
          "\"non_axisymmetric\": 0}"}) {
        INFO(key);
        CHECK(r.out.find(key) != std::string::npos);
    }
    // Byte-identical on a second run; the axis proposed by default is what --axis auto
    // gives, and the z axis given by name finds the same groups.
    CHECK(run({file.string(), "--json"}).out == r.out);
    const Run a = run({file.string(), "--axis", "auto", "--json"});
    REQUIRE(a.rc == 0);
    CHECK(a.out == r.out);
    const Run z = run({file.string(), "--axis", "z", "--json"});
    REQUIRE(z.rc == 0);
    CHECK(z.out.find("\"source\": \"given\"") != std::string::npos);
    CHECK(z.out.find("\"groups\": [{\"n\": 12, \"step_deg\": 30") != std::string::npos);
    const Run t = run({file.string(), "--axis=0,0,0,0,0,1"});
    REQUIRE(t.rc == 0);
    CHECK(t.out.find("group 0: n 12, step 30 deg, full circle") != std::string::npos);
}

TEST_CASE("brepscope analyze includes the symmetry", "[symmetry][cli]") {
    const auto file = fixture_file("flange_7");
    if (!std::filesystem::exists(file)) {
        WARN("flange_7.step not generated: skipped");
        return;
    }
    auto analyze = [](std::vector<std::string> args, std::string& out) {
        std::vector<std::string_view> views(args.begin(), args.end());
        std::ostringstream o, e;
        const int rc = brepscope::cli::run_analyze(views, o, e);
        out = o.str();
        return rc;
    };
    std::string out;
    REQUIRE(analyze({file.string(), "--json", "--axis", "auto"}, out) == 0);
    CHECK(out.find("\"symmetry\": {\"file\": ") != std::string::npos);
    CHECK(out.find("\"source\": \"auto\"") != std::string::npos);
    CHECK(out.find("\"groups\": [{\"n\": 7,") != std::string::npos);
    REQUIRE(analyze({file.string()}, out) == 0);
    CHECK(out.find("group 0: n 7,") != std::string::npos);
    CHECK(analyze({file.string(), "--axis", "0,0,1"}, out) == 2);
}

TEST_CASE("brepscope symmetry: mixed orders offer the common sector", "[symmetry][cli]") {
    const std::string file = fixture_file("two_orders_4_18").string();
    const Run j = run({file, "--json"});
    REQUIRE(j.rc == 0);
    CHECK(j.out.find("\"kind\": \"mixed_orders\"") != std::string::npos);
    CHECK(j.out.find("\"common_sector\": {\"order\": 2, \"step_deg\": 180, "
                     "\"covers_all_groups\": true}") != std::string::npos);
    const Run t = run({file});
    REQUIRE(t.rc == 0);
    CHECK(t.out.find("common sector 180 deg: 2 copies repeat every group") != std::string::npos);
}

TEST_CASE("brepscope symmetry: a proposed axis tied with others says so", "[symmetry][cli]") {
    // The six equal holes of the holed plate tie: the axis taken is the first by position,
    // and the text and every candidate's "ties" say how many it was chosen among. The
    // flange's bore carries more than any bolt hole: no tie.
    const Run t = run({fixture_file("holed_plate_6").string()});
    REQUIRE(t.rc == 0);
    CHECK(t.out.find("; 5 other axes equally supported, this one first by position)") !=
          std::string::npos);
    const Run j = run({fixture_file("holed_plate_6").string(), "--json"});
    REQUIRE(j.rc == 0);
    CHECK(j.out.find("\"faces\": 1, \"ties\": 5}") != std::string::npos);
    const Run f = run({fixture_file("flange_7").string()});
    REQUIRE(f.rc == 0);
    CHECK(f.out.find("equally supported") == std::string::npos);
    const Run fj = run({fixture_file("flange_7").string(), "--json"});
    CHECK(fj.out.find("\"ties\": 0}") != std::string::npos);
}

TEST_CASE("brepscope symmetry: a prismatic part has no dominant axis and no groups",
          "[symmetry][cli]") {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    const std::filesystem::path corpus =
        std::filesystem::path(src ? src : BREPSCOPE_TEST_SOURCE_DIR).parent_path() / "shared" /
        "corpus" / "step" / "nist_ctc_01_asme1_ap203.stp";
    if (!std::filesystem::exists(corpus)) {
        WARN("../shared/corpus is absent: skipped");
        return;
    }
    const Run j = run({corpus.string(), "--json"});
    REQUIRE(j.rc == 0);
    CHECK(j.out.find("\"dominant\": false") != std::string::npos);
    CHECK(j.out.find("\"groups\": []") != std::string::npos);
    CHECK(j.out.find("\"class\": \"cyclic\"") == std::string::npos);
    CHECK(j.out.find("\"cyclic\": 0,") != std::string::npos);
    const Run t = run({corpus.string()});
    CHECK(t.out.find("no dominant axis: ") != std::string::npos);
    // About an axis given, the groups are reported as found (the user asked for that axis).
    const Run z = run({corpus.string(), "--axis", "z", "--json"});
    CHECK(z.out.find("\"groups\": [{") != std::string::npos);
    // A cube: no candidate at all, nothing symmetric about the fallback axis either.
    const Run cube = run({fixture_file("cube").string(), "--json"});
    CHECK(cube.out.find("\"dominant\": false") != std::string::npos);
}
